# bsdrake default scenario: the paper's robot (docs/model.md).
# Every key is optional; an unknown key or out-of-range value is an error.
robot:
  legs: 5
  modules_per_leg: 6
  body_circumradius: 0.10     # m
  body_thickness: 0.03        # m
  body_mass: 1.0              # kg
  module_length: 0.09         # m (6 x 0.09 = the paper's 54 cm leg)
  module_width: 0.04          # m
  module_mass: 0.15           # kg
  contact_sphere_radius: 0.01 # m
  spheres_per_module: 1
  touch_pad_thickness: 0.004  # m
  leg_bumpers: false          # true closes the pad-free module ends (docs/model.md); the committed results are without
  joint_limit_margin: 0.05    # rad beyond +-angle_max
  effort_limit: 3.0           # N m (1.0 stalls every base servo: docs/model.md)
  servo_reflected_inertia: 0.001  # kg m^2
  servo_kp: 100.0             # N m / rad
  servo_kd: 1.0               # N m s / rad
  servo_speed: 5.2            # rad/s (assumed: ~0.2 s per 60 deg)
  friction: 0.8
faults: []                    # broken modules, e.g. {leg: 2, module: all, mode: limp} (docs/model.md)
sensing:                      # noise on what the robot measures (docs/path-following.md)
  pose_noise_mm: 0.0
  heading_noise_deg: 0.0
  touch_dropout: 0.0
  seed: 0
  pose_filter: false          # fuse the measured x, y with the expected move (docs/path-following.md)
states:
  levels: 16
  angle_max: 1.0471975511965976   # pi/3
  home_angle: 0.0
plant:                        # Drake's MultibodyPlantConfig
  time_step: 0.005
  discrete_contact_approximation: lagged
  contact_model: point
  use_sampled_output_ports: false
  penetration_allowance: 0.001
  stiction_tolerance: 0.0001
  sap_near_rigid_threshold: 1.0
  contact_surface_representation: polygon
  adjacent_bodies_collision_filters: true
controller:
  servo_frame_period: 0.02
  settle_angle_tolerance: 0.05
  settle_speed_tolerance: 0.1
  step_timeout: 0.7
  rest_linear_speed: 0.002
  rest_angular_speed: 0.02
  rest_duration: 0.06
  rest_timeout: 1.0
  module_grouping: robot      # one LeafSystem for all 30 machines (fastest; see README)
fitness:
  target_distance_mm: 20.0
  n_min: 1
  n_max: 6
  off_home_penalty_mm: 10.0   # per module not back at HOME at the end (ours; 0 = eq. 4)
  failure_fitness: 1000.0
  swing_weight: 0.0           # ours: the search minimises F + weight x (d_swing - free) (0 = F alone)
  swing_free_mm: 0.0          # the swing that costs nothing
  plays: 1                    # ours: plays back to back per evaluation, the worst scored (1 = the paper's)
  played_after: []            # ours: chromosomes each played before one more scored play ([] = none)
  plays_score: worst          # ours: how the plays make one record: worst or mean
rotation:                     # turning on the spot (bsdrake evolve --rotation ccw|cw)
  target_deg: 10.0            # yaw to reach [deg], in (0, 90]
  yaw_weight_mm_per_deg: null # null: the body corners' arc, 1.745 mm per degree
library:                      # bsdrake table2: choosing a primitive library that chains
  tolerance_mm: 3.0           # every move after any primitive within this of its library move
  tolerance_deg: 2.0          # ... and its heading within this
  candidates: 30              # per direction: the best records by F
  max_swaps: 60               # candidate swaps before keeping the best set found
  max_swing_mm: null          # leave out candidates that swing more than this in a step
  repertoire: 0               # alternatives per direction beside the library (recovery rule)
  symmetric_repertoire: false # and every primitive's mirror image and 72-degree rotations
demo:
  chromosome: ["f00000777777777777777777777777"]
  directions_deg: [0, 45, 90, 135, 180, 225, 270, 315]
ga:                           # Table 1 of the paper (the `paper` profile)
  population: 55
  generations: 400
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit          # P_M per bit
  resize_probability: 0.005   # per chromosome: delete or insert one state
  fitness_offset: 100.0       # C in F' = C - F
  windowing: false            # true: C = the generation's worst finite F
  min_weight: 1.0e-06
  elitism: 0
  search: ga                  # or random (the baseline), local or hybrid (ours: local_search)
local_search:                 # ours, for ga.search local and hybrid (docs/ga.md)
  budget: 3000                # simulations in all for the run
  batch: 8                    # neighbours simulated together each round
  patience: 32                # neighbours without improving the walk before a kick
  max_modules: 4              # a kick: modules of one state moved, at most ...
  max_step: 2                 # ... by this many levels
  state_move_probability: 0.1 # ... or a varied copy of a state inserted
  starts: 3                   # best records of each --from run to start from
  mirror: false               # true: and the mirror images of the mirrored goal's
map:                          # ours: the map of moves (bsdrake map, docs/ga.md)
  cell_mm: 2.0                # cells over the move (dx, dy) [mm] ...
  max_move_mm: 40.0           # ... up to this far in x and y
  min_move_mm: 5.0            # a move at least this long is a step
  max_turn_move_mm: 5.0       # a move at most this long is a turn, binned by yaw:
  yaw_cell_deg: 2.0           #   cells of this [deg] ...
  max_yaw_deg: 20.0           #   ... up to this either way
  swing_weight: 0.25          # quality: F toward the cell's move, worst play, plus
  swing_free_mm: 10.0         #   this weight x the swing beyond this [mm]
  seeds_per_cell: 1           # committed records simulated again per cell
  max_seeds: 0                # at most this many seeds, spread over the cells (0: all)
  batch: 16                   # candidates simulated together each round
  simulations: 2000           # simulations of the search, after the seeds
  parent_tournament: 2        # a parent: the best of this many elites drawn at random
  crossover_probability: 0.2  # variation: the GA's operators on elites ...
  mutation_probability: 0.01
  resize_probability: 0.05
  neighbour_probability: 0.5  # ... else one module moved one level
  improve_probability: 0.0    # from improve_from simulations on, this share improves ...
  improve_max_fitness_mm: 5.0 #   ... an elite with F above 3 mm, at most this ...
  improve_from: 0             #   ... by one or two nearest neighbours
  seed: 1
