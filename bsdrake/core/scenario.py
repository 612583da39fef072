"""The scenario: every setting of the robot, its world, the GA and the library search.

Modelled on Drake's hardware_sim ``Scenario``: plain dataclasses with a
comment on every field, nesting Drake's own ``MultibodyPlantConfig``, read
by the strict loader of ``bsdrake.core.typed_yaml``; range checks that
types cannot express are here, in ``validate_scenario``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path
from typing import Any

from pydrake.multibody.plant import MultibodyPlantConfig

from bsdrake.core.errors import MISSING, UserError
from bsdrake.core.hex_states import hex_state_problem
from bsdrake.core.typed_yaml import check, load_struct, read_yaml_mapping, struct_to_dict

PACKAGE_ROOT = Path(__file__).resolve().parents[2]
MODELS_DIR = PACKAGE_ROOT / "models"
DEFAULT_CONFIG_PATH = MODELS_DIR / "default.yaml"
PROFILES_DIR = PACKAGE_ROOT / "studies" / "profiles"
# ga.search: the GA and the random baseline (the paper's shape), and ours.
SEARCH_STRATEGIES = ("ga", "random", "local", "hybrid")


@dataclasses.dataclass
class RobotConfig:
    """Geometry, inertia and actuation of the brittle-star robot (docs/model.md)."""

    # Number of legs, evenly spaced; leg i points along azimuth 360/legs * i.
    legs: int = 5
    # Servo modules per leg, in series from the body outwards.
    modules_per_leg: int = 6
    # Circumradius of the pentagonal body plate [m].
    body_circumradius: float = 0.10
    # Thickness of the body plate and height of every module [m].
    body_thickness: float = 0.03
    # Body mass [kg].
    body_mass: float = 1.0
    # Length of one module along the leg [m] (6 x 0.09 = the paper's 54 cm leg).
    module_length: float = 0.09
    # Width of one module across the leg [m].
    module_width: float = 0.04
    # Mass of one module [kg].
    module_mass: float = 0.15
    # Radius of the ground-contact spheres under the body and modules [m].
    contact_sphere_radius: float = 0.01
    # Ground-contact spheres under each module, spread along its length
    # (one is enough: the vertical-axis joints carry the leg's weight
    # between modules, and each extra sphere costs ~30% of the step time).
    spheres_per_module: int = 1
    # Thickness of the left/right touch-sensor pads on each module [m].
    touch_pad_thickness: float = 0.004
    # Upright cylinders round every module pivot and each leg's tip, as high
    # and wide as the pads (docs/model.md): without them a leg can slip into
    # the pad-free gap at a neighbour's joint and lock there.
    leg_bumpers: bool = False
    # Hard joint limit beyond the commanded range [rad], so that a command
    # of exactly +-angle_max never presses the servo into its stop.
    joint_limit_margin: float = 0.05
    # Servo effort limit [N m].  1.0 N m stalls every base servo:
    # Coulomb friction on a 0.9 kg, 54 cm leg at mu 0.8 needs ~1.9 N m
    # about its base (measured: base joints stop 0.3-0.8 rad short).
    effort_limit: float = 3.0
    # Reflected rotor inertia of the geared servo [kg m^2].  Real RC servos
    # have a large one; without it the light outer modules chatter at 5 ms
    # and results change by centimetres with the time step (measured).
    servo_reflected_inertia: float = 1e-3
    # Proportional gain of the plant's implicit PD servo [N m / rad].
    servo_kp: float = 100.0
    # Derivative gain of the plant's implicit PD servo [N m s / rad].
    servo_kd: float = 1.0
    # Maximum servo speed [rad/s]; an assumption (about 0.2 s per 60 deg),
    # the paper does not give the Futaba S5301's speed.
    servo_speed: float = 5.2
    # Coulomb friction coefficient of every contact (static = dynamic).
    friction: float = 0.8


@dataclasses.dataclass
class StateSpaceConfig:
    """The discrete state space of one module (paper section 3.1)."""

    # Number of discrete levels a module can be commanded to (4 bits).
    levels: int = 16
    # Half-range of the commanded angle [rad]: levels span [-max, +max].
    angle_max: float = math.pi / 3
    # Angle of the predetermined initial posture HOME [rad].
    home_angle: float = 0.0


@dataclasses.dataclass
class ControllerConfig:
    """Timing and tolerances of the module state machines and the sequencer (docs/state-machines.md)."""

    # Period of the state machines' decision updates [s] (an RC servo frame).
    servo_frame_period: float = 0.02
    # A module is SETTLED when |q - target| is below this [rad] (about a
    # third of a level step; static friction leaves a few hundredths) ...
    settle_angle_tolerance: float = 0.05
    # ... and |v| is below this [rad/s].
    settle_speed_tolerance: float = 0.1
    # A robot state that has not settled after this long is abandoned and
    # recorded as a fault of the evaluation [s].
    step_timeout: float = 0.7
    # After the final HOME the body is at rest when its planar speed is
    # below this [m/s] ...
    rest_linear_speed: float = 0.002
    # ... and its yaw rate below this [rad/s] ...
    rest_angular_speed: float = 0.02
    # ... for this long [s].
    rest_duration: float = 0.06
    # Give up waiting for rest after this long (a fault) [s].
    rest_timeout: float = 1.0
    # How the module state machines are grouped into LeafSystems:
    # "module" (30 systems), "leg" (one per leg) or "robot" (one).
    module_grouping: str = "robot"


@dataclasses.dataclass
class FitnessConfig:
    """The fitness of eq. (4) and its failure value (docs/ga.md)."""

    # Distance from the start to the target [mm] (the paper's 2 cm).
    target_distance_mm: float = 20.0
    # Minimum number of robot states in a chromosome (N_min).
    n_min: int = 1
    # Maximum number of robot states in a chromosome (N_max).
    n_max: int = 6
    # Added to F for each module whose angle is more than
    # controller.settle_angle_tolerance from HOME at the end [mm].  Ours, not
    # the paper's: a primitive must return to the initial posture to be
    # chained.  A limp or locked module (faults:) is not counted: no command
    # brings it HOME.  0 gives eq. (4) exactly.
    off_home_penalty_mm: float = 10.0
    # Fitness given to an evaluation whose simulation failed (large, finite).
    failure_fitness: float = 1000.0
    # Ours: the search minimises F + swing_weight x (d_swing - swing_free_mm,
    # if positive), d_swing being the centre's largest distance from the
    # segment start -> target during the step (a lunge along the line
    # counts).  0: F alone, the paper's.  The record's `fitness` stays F.
    swing_weight: float = 0.0
    # The swing that costs nothing [mm].
    swing_free_mm: float = 0.0
    # Ours: how often a chromosome is played back to back from the initial
    # posture in one evaluation, never resetting, as path following plays
    # it; each play is scored in its own start frame and the record is the
    # worst play's.  A primitive that works only from the pristine posture
    # (the legs' contacts as the settling left them) scores badly.  1: the
    # paper's single play.
    plays: int = 1
    # Ours: chromosomes (each a list of robot-state hex strings, as a
    # library's `chromosome:`), each played once after the `plays` and
    # followed by one more play of the candidate, all back to back; those
    # plays are scored too.  With legs limp, the posture a primitive leaves
    # differs from one primitive to the next, and a primitive searched from
    # HOME alone can move otherwise after another.  `--played-after LIB`
    # fills it with a library's translations.  Empty: none.
    played_after: list[list[str]] = dataclasses.field(default_factory=list)
    # Ours: how the plays (fitness.plays and fitness.played_after) make one
    # record: "worst", the worst play's F, terms and move; "mean", each
    # averaged over the plays (the modules off HOME: the most any play
    # left).  The worst favours a primitive that does little after every
    # other over one that moves well after most.
    plays_score: str = "worst"


@dataclasses.dataclass
class RotationConfig:
    """The fitness of a turn on the spot (`bsdrake evolve --rotation ccw|cw`)."""

    # Yaw the turn should reach [deg], in (0, 90]; ccw turns by +target, cw
    # by -target.  10 deg: the body's corners sweep 17 mm, about one 20 mm
    # translation step, and it takes evolving: of 134k fault-free records of
    # the paper-scale translation runs, 131 turned by more than 10 deg.
    target_deg: float = 10.0
    # How a degree of yaw error is weighed against millimetres [mm/deg].
    # None: the arc swept by the body's corners, robot.body_circumradius x
    # pi/180 (1.745 mm/deg for the 0.10 m body).
    yaw_weight_mm_per_deg: float | None = None


FAULT_MODES = ("limp", "locked", "weak")


@dataclasses.dataclass
class FaultConfig:
    """A broken module (or a whole leg), acting in the plant (docs/model.md, "Faults")."""

    # The leg, 0..legs-1 (leg i along azimuth 360/legs x i; leg 0 along +x).
    leg: int | None = None
    # The module, 0 (next to the body) .. modules_per_leg-1, or "all": the whole leg.
    module: int | str | None = None
    # "limp": no torque, the joint swings free.  "locked": held at HOME (or
    # at `angle`).  "weak": its servo's effort limit times `effort_scale`.
    mode: str | None = None
    # A locked joint's angle [rad]; None: HOME.
    angle: float | None = None
    # A weak servo's share of robot.effort_limit, in (0, 1].
    effort_scale: float | None = None


@dataclasses.dataclass
class SensingConfig:
    """What the robot measures, with seeded noise (docs/path-following.md, "Noisy sensing")."""

    # Gaussian noise (standard deviation) on the x and y the direction selector measures [mm].
    pose_noise_mm: float = 0.0
    # ... and on its heading [deg].
    heading_noise_deg: float = 0.0
    # Probability that a touch sensor's reading is lost (reads no contact).
    touch_dropout: float = 0.0
    # The noise's seed: the same scenario gives the same result.
    seed: int = 0
    # Fuse each measured position with the move the learning rules expected
    # (bsdrake.following.pose_filter); the paper's rule reads the measurement.
    pose_filter: bool = False


@dataclasses.dataclass
class LibraryConfig:
    """How `bsdrake table2` chooses a primitive library that chains
    (bsdrake.library.builder): among each run's simulated records, in order of F."""

    # A pair (i, j) chains when each of j's moves after i is within this of
    # j's library move [mm] ...
    tolerance_mm: float = 3.0
    # ... and its change of heading within this [deg].
    tolerance_deg: float = 2.0
    # Candidates per direction or rotation: the best by F of the run's records.
    candidates: int = 30
    # Candidate swaps before giving up (the set with fewest bad pairs is kept).
    max_swaps: int = 60
    # Leave out candidates whose in-step swing (d_swing_mm) is above this [mm]
    # (and records older than the swing measure), and rank the rest by F;
    # None: keep all, ranked by what their run minimised.
    max_swing_mm: float | None = None
    # Alternatives written beside the library (`repertoire`), for the recovery
    # rule: this many of each translation's best candidates after the chosen one ...
    repertoire: int = 0
    # ... and, when true, every primitive's mirror image and rotations by
    # 360/legs degrees (exact symmetries of the robot: bsdrake.robot.symmetry).
    symmetric_repertoire: bool = False


@dataclasses.dataclass
class DemoConfig:
    """What `bsdrake run` evaluates before the GA exists: one chromosome."""

    # Robot states as 30-hex-digit strings (one digit per module).
    chromosome: list[str] = dataclasses.field(default_factory=lambda: ["f00000777777777777777777777777"])
    # Directions to evaluate it for [deg].
    directions_deg: list[float] = dataclasses.field(
        default_factory=lambda: [0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0]
    )


@dataclasses.dataclass
class GAConfig:
    """The genetic algorithm of paper section 3.3 (docs/ga.md); Table 1 is the paper profile."""

    # Individuals per generation (POP_SIZE).
    population: int = 55
    # Generations to run (MAX_GEN).
    generations: int = 400
    # One-point crossover probability per selected pair (P_C).
    crossover_probability: float = 0.8
    # Bit-flip mutation probability (P_M); what it applies to is mutation_unit.
    mutation_probability: float = 0.005
    # "bit": every bit flips with P_M.  "chromosome": with P_M a chromosome
    # gets one flipped bit.
    mutation_unit: str = "bit"
    # Probability per chromosome of the resizing mutation: delete a state at a
    # random position or insert a random state at a random position, within
    # [N_min, N_max].
    resize_probability: float = 0.005
    # C in F' = C - F, the roulette-wheel weight (paper section 3.3) [mm].
    fitness_offset: float = 100.0
    # Windowing: C is each generation's worst finite F instead of fitness_offset.
    windowing: bool = False
    # Weight given to an individual whose F' is at or below 0.
    min_weight: float = 1e-6
    # Best individuals copied unchanged into the next generation (0 in the paper).
    elitism: int = 0
    # The search strategy.  "ga": selection, crossover and mutation.
    # "random": a baseline that draws every generation afresh from the first
    # generation's distribution (same population, generations, cache and run
    # folders), for equal-cost comparisons.  Ours, beyond the paper (see
    # local_search): "local", a local search from given chromosomes
    # (`bsdrake evolve --from RUN_DIR`); "hybrid", `generations` generations
    # of this GA, then local search from its best.
    search: str = "ga"


@dataclasses.dataclass
class LocalSearchConfig:
    """The local search of ga.search "local" and "hybrid" (bsdrake.search.local_search; ours)."""

    # Simulations the whole run may spend: the starting points and the
    # neighbours (local), or the GA's generations and then the neighbours (hybrid).
    budget: int = 3000
    # Neighbours of the incumbent drawn and simulated together each round.
    batch: int = 8
    # Neighbours simulated in a row without improving the walk before it
    # is kicked (also when no near neighbour is left).
    patience: int = 32
    # A kick moves this many modules of one robot state, at most ...
    max_modules: int = 4
    # ... by this many levels up or down, at most ...
    max_step: int = 2
    # ... or, with this probability, inserts a varied copy of a state (within N_max).
    state_move_probability: float = 0.1
    # Starting points of "local": the best records (by what their run
    # minimised) of each `--from` run for the same goal ...
    starts: int = 3
    # ... and, when true, the mirror images (about the x axis) of those of
    # the mirrored goal's runs: 270 deg starts from 90 deg's too, ccw from cw's.
    mirror: bool = False


# A step cell of the map is good when its F toward its own move is at most
# this [mm] (the paper's worst Table 2 row is 3.20).
GOOD_FITNESS_MM = 3.0


@dataclasses.dataclass
class MapConfig:
    """The map of moves (`bsdrake map`, bsdrake.mapping; ours): MAP-Elites
    over the move of one play, HOME to HOME, in the robot's frame."""

    # The cells over the move (dx, dy) [mm] ...
    cell_mm: float = 2.0
    # ... up to this far in x and y [mm] ...
    max_move_mm: float = 40.0
    # ... of which a move this long at least counts as a step [mm]
    # (coverage, and the moves the map rule walks with).
    min_move_mm: float = 5.0
    # A move at most this long is a turn, binned by its yaw in cells of
    # yaw_cell_deg up to max_yaw_deg either way [mm, deg].
    max_turn_move_mm: float = 5.0
    yaw_cell_deg: float = 2.0
    max_yaw_deg: float = 20.0
    # A cell's quality (docs/ga.md): F toward the cell's own move, worst
    # over its plays after other moves, plus swing_weight x the in-step
    # swing beyond swing_free_mm.
    swing_weight: float = 0.25
    swing_free_mm: float = 10.0
    # Seeds: for each cell, the records of the committed runs (and their
    # symmetric images) whose moves land in it, this many best-ranked
    # simulated again.
    seeds_per_cell: int = 1
    # At most this many seeds, spread evenly over the cells in order (0: all).
    max_seeds: int = 0
    # Search: candidates drawn and simulated together each round (the
    # result does not depend on the workers), and simulations in all.
    batch: int = 16
    simulations: int = 2000
    # Parents: the best (by quality) of this many elites drawn uniformly over
    # the filled cells (1: uniform, as Mouret and Clune's MAP-Elites).
    parent_tournament: int = 2
    # Variation: the GA's operators on elites drawn at random (crossover
    # with another elite, bit flips per bit, resizing), else one module of
    # one state moved one level (the local search's nearest neighbour).
    crossover_probability: float = 0.2
    mutation_probability: float = 0.01
    resize_probability: float = 0.05
    neighbour_probability: float = 0.5
    # Improvement (ours, docs/ga.md): from improve_from simulations on, a
    # candidate is with this probability a step elite whose F is above 3 mm
    # and at most improve_max_fitness_mm, moved by one or two nearest
    # neighbours (a local search within the map, where F is still to gain).
    improve_probability: float = 0.0
    improve_max_fitness_mm: float = 5.0
    improve_from: int = 0
    seed: int = 1

    def improves_at(self, simulations: int) -> bool:
        """Whether a round that starts at `simulations` improves."""
        return self.improve_probability > 0 and simulations >= self.improve_from


def _default_plant_config() -> MultibodyPlantConfig:
    return MultibodyPlantConfig(
        time_step=0.005,
        discrete_contact_approximation="lagged",
        contact_model="point",
        use_sampled_output_ports=False,
    )


@dataclasses.dataclass
class Scenario:
    """Everything one simulation of the robot needs."""

    # The robot's geometry, inertia and servos.
    robot: RobotConfig = dataclasses.field(default_factory=RobotConfig)
    # Broken modules: none by default.
    faults: list[FaultConfig] = dataclasses.field(default_factory=list)
    # Noise on what the robot measures: none by default.
    sensing: SensingConfig = dataclasses.field(default_factory=SensingConfig)
    # The module's discrete state space.
    states: StateSpaceConfig = dataclasses.field(default_factory=StateSpaceConfig)
    # Drake's plant settings: discrete, lagged contact, 5 ms by default.
    plant: MultibodyPlantConfig = dataclasses.field(default_factory=_default_plant_config)
    # State machines and sequencer timing.
    controller: ControllerConfig = dataclasses.field(default_factory=ControllerConfig)
    # Fitness definition.
    fitness: FitnessConfig = dataclasses.field(default_factory=FitnessConfig)
    # Fitness of the rotation primitives (turning on the spot).
    rotation: RotationConfig = dataclasses.field(default_factory=RotationConfig)
    # Choosing the primitive library that chains.
    library: LibraryConfig = dataclasses.field(default_factory=LibraryConfig)
    # The genetic algorithm (and the search strategy, ga.search).
    ga: GAConfig = dataclasses.field(default_factory=GAConfig)
    # The local search of ga.search "local" and "hybrid".
    local_search: LocalSearchConfig = dataclasses.field(default_factory=LocalSearchConfig)
    # The demo chromosome of `bsdrake run --demo`.
    demo: DemoConfig = dataclasses.field(default_factory=DemoConfig)
    # The map of moves (bsdrake map).
    map: MapConfig = dataclasses.field(default_factory=MapConfig)

    @property
    def module_count(self) -> int:
        return self.robot.legs * self.robot.modules_per_leg

    @property
    def yaw_weight_mm_per_deg(self) -> float:
        """rotation.yaw_weight_mm_per_deg, or the body corners' arc per degree."""
        if self.rotation.yaw_weight_mm_per_deg is not None:
            return self.rotation.yaw_weight_mm_per_deg
        return self.robot.body_circumradius * 1000.0 * math.pi / 180.0


def validate_scenario(s: Scenario, source: str, sources: dict[str, str] | None = None) -> None:
    """Range checks that types alone cannot express; an error names the file
    that set the key (`sources`: dotted key -> file), else `source`."""

    def ok(condition: bool, key: str, value: Any, requirement: str) -> None:
        # faults[0].leg was set with the list `faults`
        setter = (sources or {}).get(key) or (sources or {}).get(key.split("[")[0], source)
        check(condition, setter, key, value, requirement)

    r = s.robot
    positive = {
        "robot.body_circumradius": r.body_circumradius,
        "robot.body_thickness": r.body_thickness,
        "robot.body_mass": r.body_mass,
        "robot.module_length": r.module_length,
        "robot.module_width": r.module_width,
        "robot.module_mass": r.module_mass,
        "robot.contact_sphere_radius": r.contact_sphere_radius,
        "robot.touch_pad_thickness": r.touch_pad_thickness,
        "robot.effort_limit": r.effort_limit,
        "robot.servo_kp": r.servo_kp,
        "robot.servo_speed": r.servo_speed,
        "plant.time_step": s.plant.time_step,
        "controller.servo_frame_period": s.controller.servo_frame_period,
        "controller.settle_angle_tolerance": s.controller.settle_angle_tolerance,
        "controller.settle_speed_tolerance": s.controller.settle_speed_tolerance,
        "controller.step_timeout": s.controller.step_timeout,
        "controller.rest_linear_speed": s.controller.rest_linear_speed,
        "controller.rest_angular_speed": s.controller.rest_angular_speed,
        "controller.rest_timeout": s.controller.rest_timeout,
        "fitness.target_distance_mm": s.fitness.target_distance_mm,
        "fitness.failure_fitness": s.fitness.failure_fitness,
    }
    for key, value in positive.items():
        ok(value > 0, key, value, "must be > 0")
    ok(r.legs >= 1, "robot.legs", r.legs, "must be >= 1")
    ok(r.modules_per_leg >= 1, "robot.modules_per_leg", r.modules_per_leg, "must be >= 1")
    ok(r.spheres_per_module >= 1, "robot.spheres_per_module", r.spheres_per_module, "must be >= 1")
    ok(
        r.servo_reflected_inertia >= 0,
        "robot.servo_reflected_inertia",
        r.servo_reflected_inertia,
        "must be >= 0",
    )
    ok(r.servo_kd >= 0, "robot.servo_kd", r.servo_kd, "must be >= 0")
    ok(r.friction >= 0, "robot.friction", r.friction, "must be >= 0")
    ok(r.joint_limit_margin >= 0, "robot.joint_limit_margin", r.joint_limit_margin, "must be >= 0")
    ok(
        2 * r.contact_sphere_radius <= r.body_thickness,
        "robot.contact_sphere_radius",
        r.contact_sphere_radius,
        "must be at most half of robot.body_thickness",
    )
    validate_faults(s, ok)
    se = s.sensing
    ok(se.pose_noise_mm >= 0, "sensing.pose_noise_mm", se.pose_noise_mm, "must be >= 0")
    ok(se.heading_noise_deg >= 0, "sensing.heading_noise_deg", se.heading_noise_deg, "must be >= 0")
    ok(0 <= se.touch_dropout <= 1, "sensing.touch_dropout", se.touch_dropout, "must be in [0, 1]")
    st = s.states
    ok(
        2 <= st.levels <= 16,
        "states.levels",
        st.levels,
        "must be in 2..16 (one hex digit per module)",
    )
    ok(0 < st.angle_max < math.pi, "states.angle_max", st.angle_max, "must be in (0, pi)")
    ok(
        abs(st.home_angle) <= st.angle_max,
        "states.home_angle",
        st.home_angle,
        "must lie within [-angle_max, angle_max]",
    )
    ok(
        s.plant.discrete_contact_approximation in ("lagged", "sap", "similar", "tamsi"),
        "plant.discrete_contact_approximation",
        s.plant.discrete_contact_approximation,
        "must be lagged, similar, sap or tamsi",
    )
    ok(
        s.plant.contact_model in ("point", "hydroelastic_with_fallback", "hydroelastic"),
        "plant.contact_model",
        s.plant.contact_model,
        "must be point, hydroelastic or hydroelastic_with_fallback",
    )
    c = s.controller
    ok(
        c.module_grouping in ("module", "leg", "robot"),
        "controller.module_grouping",
        c.module_grouping,
        "must be module, leg or robot",
    )
    ok(c.rest_duration >= 0, "controller.rest_duration", c.rest_duration, "must be >= 0")
    ok(
        c.servo_frame_period >= s.plant.time_step,
        "controller.servo_frame_period",
        c.servo_frame_period,
        "must be at least plant.time_step",
    )
    g = s.ga
    ok(g.population >= 2, "ga.population", g.population, "must be >= 2")
    ok(g.generations >= 1, "ga.generations", g.generations, "must be >= 1")
    for key in ("crossover_probability", "mutation_probability", "resize_probability"):
        value = getattr(g, key)
        ok(0.0 <= value <= 1.0, f"ga.{key}", value, "must be in [0, 1]")
    ok(
        g.mutation_unit in ("bit", "chromosome"),
        "ga.mutation_unit",
        g.mutation_unit,
        "must be bit or chromosome",
    )
    ok(g.search in SEARCH_STRATEGIES, "ga.search", g.search, "must be ga, random, local or hybrid")
    ls = s.local_search
    ok(ls.budget >= 1, "local_search.budget", ls.budget, "must be >= 1 (simulations)")
    ok(ls.batch >= 1, "local_search.batch", ls.batch, "must be >= 1")
    ok(ls.patience >= 1, "local_search.patience", ls.patience, "must be >= 1")
    ok(ls.max_modules >= 1, "local_search.max_modules", ls.max_modules, "must be >= 1")
    ok(ls.max_step >= 1, "local_search.max_step", ls.max_step, "must be >= 1")
    ok(ls.starts >= 1, "local_search.starts", ls.starts, "must be >= 1")
    p_state = ls.state_move_probability
    ok(0 <= p_state <= 1, "local_search.state_move_probability", p_state, "must be in [0, 1]")
    ok(g.fitness_offset > 0, "ga.fitness_offset", g.fitness_offset, "must be > 0")
    ok(g.min_weight > 0, "ga.min_weight", g.min_weight, "must be > 0")
    ok(
        0 <= g.elitism < g.population,
        "ga.elitism",
        g.elitism,
        f"must be in 0..ga.population - 1 ({g.population - 1})",
    )
    f = s.fitness
    ok(
        f.off_home_penalty_mm >= 0,
        "fitness.off_home_penalty_mm",
        f.off_home_penalty_mm,
        "must be >= 0",
    )
    ok(f.swing_weight >= 0, "fitness.swing_weight", f.swing_weight, "must be >= 0")
    ok(f.swing_free_mm >= 0, "fitness.swing_free_mm", f.swing_free_mm, "must be >= 0")
    ok(1 <= f.plays <= 5, "fitness.plays", f.plays, "must be 1 to 5")
    ok(f.plays_score in ("worst", "mean"), "fitness.plays_score", f.plays_score, "must be worst or mean")
    leads = len(f.played_after)
    ok(leads <= 8, "fitness.played_after", leads, "must list at most 8 chromosomes")
    for i, chromosome in enumerate(f.played_after):
        key = f"fitness.played_after[{i}]"
        ok(1 <= len(chromosome) <= f.n_max, key, chromosome, f"must have 1..fitness.n_max ({f.n_max}) states")
        for state in chromosome:
            ok(
                hex_state_problem(state, s.module_count, s.states.levels) is None,
                key,
                state,
                f"each state must be {s.module_count} hex digits, one per module, below states.levels",
            )
    ok(f.n_min >= 1, "fitness.n_min", f.n_min, "must be >= 1")
    ok(f.n_max >= f.n_min, "fitness.n_max", f.n_max, f"must be >= fitness.n_min ({f.n_min})")
    lib = s.library
    ok(lib.tolerance_mm > 0, "library.tolerance_mm", lib.tolerance_mm, "must be > 0")
    ok(lib.tolerance_deg > 0, "library.tolerance_deg", lib.tolerance_deg, "must be > 0")
    ok(lib.candidates >= 1, "library.candidates", lib.candidates, "must be >= 1")
    ok(lib.max_swaps >= 0, "library.max_swaps", lib.max_swaps, "must be >= 0")
    ok(lib.repertoire >= 0, "library.repertoire", lib.repertoire, "must be >= 0")
    if lib.max_swing_mm is not None:
        ok(lib.max_swing_mm > 0, "library.max_swing_mm", lib.max_swing_mm, "must be > 0")
    validate_map(s.map, ok)
    rot = s.rotation
    ok(0 < rot.target_deg <= 90, "rotation.target_deg", rot.target_deg, "must be in (0, 90] degrees")
    if rot.yaw_weight_mm_per_deg is not None:
        ok(
            rot.yaw_weight_mm_per_deg > 0,
            "rotation.yaw_weight_mm_per_deg",
            rot.yaw_weight_mm_per_deg,
            "must be > 0",
        )


def validate_map(m: MapConfig, ok) -> None:
    for key in ("cell_mm", "max_move_mm", "max_turn_move_mm", "yaw_cell_deg", "max_yaw_deg"):
        ok(getattr(m, key) > 0, f"map.{key}", getattr(m, key), "must be > 0")
    ok(
        m.cell_mm <= m.max_move_mm,
        "map.cell_mm",
        m.cell_mm,
        f"must be at most map.max_move_mm ({m.max_move_mm:g})",
    )
    ok(
        0 <= m.min_move_mm < m.max_move_mm,
        "map.min_move_mm",
        m.min_move_mm,
        "must be in [0, map.max_move_mm)",
    )
    ok(m.yaw_cell_deg <= m.max_yaw_deg, "map.yaw_cell_deg", m.yaw_cell_deg, "must be at most map.max_yaw_deg")
    for key in ("swing_weight", "swing_free_mm"):
        ok(getattr(m, key) >= 0, f"map.{key}", getattr(m, key), "must be >= 0")
    ok(
        m.improve_max_fitness_mm > GOOD_FITNESS_MM,
        "map.improve_max_fitness_mm",
        m.improve_max_fitness_mm,
        f"must be > {GOOD_FITNESS_MM:g} (a good cell's F)",
    )
    for key in ("seeds_per_cell", "max_seeds", "simulations", "improve_from"):
        ok(getattr(m, key) >= 0, f"map.{key}", getattr(m, key), "must be >= 0")
    ok(m.batch >= 1, "map.batch", m.batch, "must be >= 1")
    ok(m.parent_tournament >= 1, "map.parent_tournament", m.parent_tournament, "must be >= 1")
    for key in (
        "crossover_probability",
        "mutation_probability",
        "resize_probability",
        "neighbour_probability",
        "improve_probability",
    ):
        ok(0 <= getattr(m, key) <= 1, f"map.{key}", getattr(m, key), "must be in [0, 1]")


def validate_faults(s: Scenario, ok) -> None:
    """Each fault names a module of the robot and a mode, with what that mode needs."""
    r = s.robot
    limit = s.states.angle_max + r.joint_limit_margin
    for i, fault in enumerate(s.faults):
        key = f"faults[{i}]"
        for name in ("leg", "module", "mode"):
            ok(getattr(fault, name) is not None, f"{key}.{name}", MISSING, "missing")
        ok(
            isinstance(fault.leg, int) and 0 <= fault.leg < r.legs,
            f"{key}.leg",
            fault.leg,
            f"must be in 0..{r.legs - 1} (robot.legs)",
        )
        module_ok = fault.module == "all" or (
            isinstance(fault.module, int) and 0 <= fault.module < r.modules_per_leg
        )
        ok(module_ok, f"{key}.module", fault.module, f"must be all or in 0..{r.modules_per_leg - 1}")
        ok(fault.mode in FAULT_MODES, f"{key}.mode", fault.mode, "must be limp, locked or weak")
        if fault.mode == "weak":
            scale = fault.effort_scale
            ok(scale is not None, f"{key}.effort_scale", MISSING, "missing (mode weak needs it)")
            ok(0 < scale <= 1, f"{key}.effort_scale", scale, "must be in (0, 1]")
        else:
            ok(fault.effort_scale is None, f"{key}.effort_scale", fault.effort_scale, "only for mode weak")
        if fault.mode == "locked" and fault.angle is not None:
            ok(abs(fault.angle) <= limit, f"{key}.angle", fault.angle, f"must be within +-{limit:.4g} rad")
        else:
            ok(fault.angle is None, f"{key}.angle", fault.angle, "only for mode locked")


def faulted_modules(s: Scenario) -> dict[tuple[int, int], FaultConfig]:
    """(leg, module) -> its fault; a later fault of a module overrides an earlier one."""
    out = {}
    for fault in s.faults:
        modules = range(s.robot.modules_per_leg) if fault.module == "all" else [fault.module]
        out |= {(fault.leg, m): fault for m in modules}
    return out


def commanded_modules(s: Scenario) -> tuple[bool, ...]:
    """Per module (leg-major, as the joints), False for a limp or locked one:
    no command moves it, so the off-HOME term of F leaves it out."""
    stuck = {k for k, fault in faulted_modules(s).items() if fault.mode in ("limp", "locked")}
    return tuple(divmod(i, s.robot.modules_per_leg) not in stuck for i in range(s.module_count))


def load_scenario(
    path: Path | str | Sequence[Path | str] | None = None,
    overrides: dict | None = None,
    overrides_source: str = "<overrides>",
) -> Scenario:
    """Load scenario YAML files over the defaults and validate the result.

    `path` is one file or several: each overlays the ones before it key by
    key (a robot file, then a GA profile, say), and keys absent from all
    keep the dataclass defaults.  None or an empty list: models/default.yaml.
    `overrides`, a nested mapping, goes on top (used by tests and benchmarks).
    A range error names the last file that set the key.
    """
    if path is None or (not isinstance(path, str | Path) and not path):
        paths = [DEFAULT_CONFIG_PATH]
    elif isinstance(path, str | Path):
        paths = [Path(path)]
    else:
        paths = [Path(p) for p in path]
    scenario = Scenario()
    sources: dict[str, str] = {}
    for file in paths:
        data = read_yaml_mapping(file)
        scenario = load_struct(Scenario, data, str(file), base=scenario)
        sources |= dict.fromkeys(_leaf_keys(data), str(file))
    if overrides:
        scenario = load_struct(Scenario, overrides, overrides_source, base=scenario)
        sources |= dict.fromkeys(_leaf_keys(overrides), overrides_source)
    validate_scenario(scenario, " + ".join(str(p) for p in paths), sources)
    return scenario


def load_scenario_for(
    files: Sequence[Path | str], required: dict, required_by: str, overrides: dict | None = None
) -> Scenario:
    """The scenario of `files` (none: models/default.yaml) for something made
    on a particular robot: `required` (a library's `scenario:`, from
    `required_by`) fills every key the files leave at its default, and a key
    a given file sets to another value is refused in one line naming the
    file, the key and both values."""
    scenario = load_scenario(list(files), overrides)
    if not required:
        return scenario
    set_by = {key: str(file) for file in files for key in _leaf_keys(read_yaml_mapping(Path(file)))}
    resolved = scenario_to_dict(scenario)
    missing = {}
    for key in _leaf_keys(required):
        want, have = _at(required, key), _at(resolved, key)
        if have == want:
            continue
        if key in set_by:
            raise UserError(
                f"{set_by[key]}: {key} = {have!r}: contradicts {required_by}, made for {key} = {want!r}; "
                "leave the key out or choose another library"
            )
        _put(missing, key, want)
    if not missing:
        return scenario
    return load_scenario(list(files), _merged(overrides or {}, missing), f"{required_by}: scenario")


def robot_overlay(scenario: Scenario) -> dict:
    """What a library made on `scenario` records of its robot (`scenario:` in
    primitives.yaml): the robot keys that differ from models/default.yaml's,
    {} for the default robot."""
    ours, default = struct_to_dict(scenario.robot), struct_to_dict(load_scenario().robot)
    changed = {key: value for key, value in ours.items() if default.get(key) != value}
    return {"robot": changed} if changed else {}


def _at(data: dict, key: str) -> Any:
    for name in key.split("."):
        if not isinstance(data, dict) or name not in data:
            return MISSING
        data = data[name]
    return data


def _put(data: dict, key: str, value: Any) -> None:
    *parents, last = key.split(".")
    for name in parents:
        data = data.setdefault(name, {})
    data[last] = value


def _merged(base: dict, over: dict) -> dict:
    out = dict(base)
    for key, value in over.items():
        out[key] = (
            _merged(out[key], value) if isinstance(value, dict) and isinstance(out.get(key), dict) else value
        )
    return out


def profile_path(name: str) -> Path:
    """The file of a named profile: studies/profiles/NAME.yaml."""
    path = PROFILES_DIR / f"{name}.yaml"
    if not path.is_file():
        known = ", ".join(sorted(p.stem for p in PROFILES_DIR.glob("*.yaml")))
        raise UserError(f"unknown profile {name!r} (available: {known})")
    return path


def _leaf_keys(data: dict, prefix: str = "") -> list[str]:
    """The dotted keys a parsed YAML mapping sets (a list counts as a leaf)."""
    keys = []
    for name, value in data.items():
        key = f"{prefix}{name}"
        keys += _leaf_keys(value, f"{key}.") if isinstance(value, dict) else [key]
    return keys


def scenario_from_dict(data: dict, source: str = "<scenario>") -> Scenario:
    """Inverse of scenario_to_dict (used to ship a scenario to worker processes)."""
    scenario = load_struct(Scenario, data, source)
    validate_scenario(scenario, source)
    return scenario


def scenario_to_dict(scenario: Scenario) -> dict:
    """The resolved config as plain data, for writing into a run folder."""
    return struct_to_dict(scenario)


def scenario_differences(ours: Any, given: Any, prefix: str = "") -> list[str]:
    """`key: ours -> given` for every leaf where two resolved scenarios differ
    (dotted keys; lists compared whole)."""
    a, b = struct_to_dict(ours), struct_to_dict(given)
    if isinstance(a, dict) and isinstance(b, dict):
        return [line for name in a for line in scenario_differences(a[name], b.get(name), f"{prefix}{name}.")]
    return [] if a == b else [f"{prefix.rstrip('.')}: {a!r} -> {b!r}"]
