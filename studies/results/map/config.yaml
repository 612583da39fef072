robot:
  legs: 5
  modules_per_leg: 6
  body_circumradius: 0.1
  body_thickness: 0.03
  body_mass: 1.0
  module_length: 0.09
  module_width: 0.04
  module_mass: 0.15
  contact_sphere_radius: 0.01
  spheres_per_module: 1
  touch_pad_thickness: 0.004
  leg_bumpers: true
  joint_limit_margin: 0.05
  effort_limit: 3.0
  servo_reflected_inertia: 0.001
  servo_kp: 100.0
  servo_kd: 1.0
  servo_speed: 5.2
  friction: 0.8
faults: []
sensing:
  pose_noise_mm: 0.0
  heading_noise_deg: 0.0
  touch_dropout: 0.0
  seed: 0
  pose_filter: false
states:
  levels: 16
  angle_max: 1.0471975511965976
  home_angle: 0.0
plant:
  time_step: 0.005
  use_sampled_output_ports: false
  penetration_allowance: 0.001
  stiction_tolerance: 0.0001
  contact_model: point
  discrete_contact_approximation: lagged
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
  module_grouping: robot
fitness:
  target_distance_mm: 20.0
  n_min: 1
  n_max: 6
  off_home_penalty_mm: 10.0
  failure_fitness: 1000.0
  swing_weight: 0.0
  swing_free_mm: 0.0
  plays: 2
  played_after:
  - - 7d126fc334cd3a0899c96c87b90823
  plays_score: worst
rotation:
  target_deg: 10.0
  yaw_weight_mm_per_deg: null
library:
  tolerance_mm: 3.0
  tolerance_deg: 2.0
  candidates: 30
  max_swaps: 60
  max_swing_mm: null
  repertoire: 0
  symmetric_repertoire: false
ga:
  population: 55
  generations: 400
  crossover_probability: 0.8
  mutation_probability: 0.005
  mutation_unit: bit
  resize_probability: 0.005
  fitness_offset: 100.0
  windowing: false
  min_weight: 1.0e-06
  elitism: 0
  search: ga
local_search:
  budget: 3000
  batch: 8
  patience: 32
  max_modules: 4
  max_step: 2
  state_move_probability: 0.1
  starts: 3
  mirror: false
demo:
  chromosome:
  - f00000777777777777777777777777
  directions_deg:
  - 0.0
  - 45.0
  - 90.0
  - 135.0
  - 180.0
  - 225.0
  - 270.0
  - 315.0
map:
  cell_mm: 2.0
  max_move_mm: 40.0
  min_move_mm: 5.0
  max_turn_move_mm: 5.0
  yaw_cell_deg: 2.0
  max_yaw_deg: 20.0
  swing_weight: 0.25
  swing_free_mm: 10.0
  seeds_per_cell: 1
  max_seeds: 0
  batch: 16
  simulations: 3000
  parent_tournament: 2
  crossover_probability: 0.2
  mutation_probability: 0.01
  resize_probability: 0.05
  neighbour_probability: 0.5
  improve_probability: 0.75
  improve_max_fitness_mm: 5.0
  improve_from: 4606
  seed: 1
