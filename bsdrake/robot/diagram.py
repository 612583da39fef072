"""The factory that wires the robot's Diagram: plant, scene graph, servo
references, module state machines, sequencer and touch sensors.

    sequencer.command -> module_state_machines -> servo_references
        -> plant.desired_state;  plant.state -> machines, sequencer
    plant.contact_results -> touch_sensors

Everything an evaluation or a study needs is reached through the returned
``RobotDiagram``; the ports that matter are exported with clear names.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Callable, Sequence

import numpy as np
from pydrake.geometry import Box, MeshcatVisualizer, MeshcatVisualizerParams, Role, SceneGraph
from pydrake.math import RigidTransform, RotationMatrix
from pydrake.multibody.parsing import Parser
from pydrake.multibody.plant import AddMultibodyPlant, CoulombFriction, MultibodyPlant
from pydrake.systems.framework import Diagram, DiagramBuilder, LeafSystem
from pydrake.systems.primitives import Demultiplexer, LogVectorOutput, Multiplexer, VectorLogSink

from bsdrake.core.scenario import Scenario, faulted_modules
from bsdrake.robot import fsm
from bsdrake.robot.sdf import (
    BODY_LINK,
    MODEL_NAME,
    module_joint_name,
    robot_sdf,
    touch_pad_name,
)
from bsdrake.robot.systems.module_state_machines import ModuleStateMachines
from bsdrake.robot.systems.sequencer import Sequencer
from bsdrake.robot.systems.servo_references import make_servo_references
from bsdrake.robot.systems.touch_sensors import TouchSensors

TOUCH_SIDES = ("left", "right")
GROUND_SIZE = 20.0  # m
GROUND_THICKNESS = 1.0  # m


@dataclasses.dataclass(frozen=True)
class Obstacle:
    """A box welded to the world (for touch-sensor tests and studies)."""

    name: str
    size: tuple[float, float, float]
    xyz: tuple[float, float, float]
    yaw_deg: float = 0.0


@dataclasses.dataclass(frozen=True)
class RobotLayout:
    """What a program source (a LeafSystem that chooses programs, such as the
    direction selector) needs to know of the robot to be built into its diagram."""

    module_count: int
    max_states: int  # N_max: the longest program
    plant_state_size: int
    body_q_start: int  # the body's floating-base positions: q[start:start+4] wxyz, then xyz
    frame_period: float  # the state machines' decision period [s]
    levels: int
    modules_per_leg: int  # module index = leg * modules_per_leg + module


# A program source: built from the robot's layout; it must have input ports
# `sequencer_status`, `unsettled_modules` and `plant_state` and output ports `program_request`
# (the Sequencer's input of that name) and `selector_status`.
ProgramSourceFactory = Callable[[RobotLayout], LeafSystem]


@dataclasses.dataclass
class RobotDiagram:
    """The built diagram and handles to the parts callers need."""

    diagram: Diagram
    plant: MultibodyPlant
    scene_graph: SceneGraph
    sequencer: Sequencer
    module_machines: list[ModuleStateMachines]
    servo_references: Diagram
    touch_sensors: TouchSensors
    # The program source (path following's direction selector), if built with one.
    direction_selector: LeafSystem | None
    state_logger: VectorLogSink | None
    # Per-frame logs of the machines (mode, target, command, sequencer status)
    # when built with log_trace, for checking traces against bsdrake.robot.fsm.
    trace_loggers: dict[str, VectorLogSink]
    # Indices into the plant's [q; v] of module joints, in module order.
    joint_q_indices: np.ndarray
    joint_v_indices: np.ndarray
    # The body's floating-base indices: q[0:4] quaternion (w x y z), q[4:7] xyz.
    body_q_start: int
    body_v_indices: np.ndarray
    home_angles: np.ndarray
    # Each module's angle at the start of an evaluation (a locked one: its lock angle).
    start_angles: np.ndarray


def module_order(scenario: Scenario) -> list[tuple[int, int]]:
    """(leg, module) in encoding order: leg major, module minor (docs/ga.md)."""
    r = scenario.robot
    return [(leg, m) for leg in range(r.legs) for m in range(r.modules_per_leg)]


def _add_ground_and_obstacles(plant: MultibodyPlant, mu: float, obstacles: Sequence[Obstacle]):
    friction = CoulombFriction(mu, mu)
    world = plant.world_body()
    # The ground is a large box with its top face at z = 0 (a HalfSpace
    # works too, but makes Drake warn about deformable contact at start-up).
    ground = RigidTransform([0, 0, -GROUND_THICKNESS / 2])
    ground_box = Box(GROUND_SIZE, GROUND_SIZE, GROUND_THICKNESS)
    plant.RegisterCollisionGeometry(world, ground, ground_box, "ground", friction)
    plant.RegisterVisualGeometry(world, ground, ground_box, "ground_visual", np.array([0.75, 0.75, 0.7, 1.0]))
    for o in obstacles:
        pose = RigidTransform(RotationMatrix.MakeZRotation(math.radians(o.yaw_deg)), o.xyz)
        plant.RegisterCollisionGeometry(world, pose, Box(*o.size), o.name, friction)
        plant.RegisterVisualGeometry(
            world, pose, Box(*o.size), f"{o.name}_visual", np.array([0.6, 0.2, 0.2, 1.0])
        )


def _group_members(scenario: Scenario) -> list:
    """The module machines' grouping as a tree: (name, [children]) or (name, [indices])."""
    r = scenario.robot
    per_leg = r.modules_per_leg
    grouping = scenario.controller.module_grouping
    if grouping == "robot":
        return [("modules", list(range(r.legs * per_leg)))]
    if grouping == "leg":
        return [
            (f"leg{leg}_modules", list(range(leg * per_leg, (leg + 1) * per_leg))) for leg in range(r.legs)
        ]
    return [
        (f"leg{leg}", [(f"leg{leg}_module{m}", [leg * per_leg + m]) for m in range(per_leg)])
        for leg in range(r.legs)
    ]


def _build_machines(name: str, members: list, make_machine, created: list):
    """A system with ports command, plant_state -> servo_setpoint, mode, target
    over the modules under `members`: a LeafSystem for a list of module
    indices, otherwise a Diagram of its children (so the diagram nests
    body -> legs -> modules)."""
    if all(isinstance(m, int) for m in members):
        system = make_machine(members)
        system.set_name(name)
        created.append(system)
        return system, len(members)
    builder = DiagramBuilder()
    children = [_build_machines(child_name, sub, make_machine, created) for child_name, sub in members]
    sizes = [size for _, size in children]
    split = builder.AddNamedSystem("split_command", Demultiplexer(sizes))
    joins = {
        port: builder.AddNamedSystem(f"join_{port}", Multiplexer(sizes))
        for port in ("servo_setpoint", "mode", "target")
    }
    builder.ExportInput(split.get_input_port(), "command")
    for i, (child, _) in enumerate(children):
        builder.AddSystem(child)
        builder.Connect(split.get_output_port(i), child.GetInputPort("command"))
        if i == 0:
            builder.ExportInput(child.GetInputPort("plant_state"), "plant_state")
        else:
            builder.ConnectInput("plant_state", child.GetInputPort("plant_state"))
        for port, join in joins.items():
            builder.Connect(child.GetOutputPort(port), join.get_input_port(i))
    for port, join in joins.items():
        builder.ExportOutput(join.get_output_port(), port)
    diagram = builder.Build()
    diagram.set_name(name)
    return diagram, sum(sizes)


def add_robot_plant(
    builder: DiagramBuilder,
    scenario: Scenario,
    obstacles: Sequence[Obstacle] = (),
    sdf_text: str | None = None,
) -> tuple[MultibodyPlant, SceneGraph]:
    """Add the finalized robot plant (from SDF, with the scenario's faults),
    ground and obstacles to `builder`."""
    plant, scene_graph = AddMultibodyPlant(scenario.plant, builder)
    Parser(plant).AddModelsFromString(sdf_text or robot_sdf(scenario.robot, scenario.states), "sdf")
    apply_faults(plant, scenario)
    _add_ground_and_obstacles(plant, scenario.robot.friction, obstacles)
    plant.Finalize()
    return plant, scene_graph


# A limp servo's effort limit [N m]: Drake needs one above 0; this is no torque.
LIMP_EFFORT_LIMIT = 1e-9


def apply_faults(plant: MultibodyPlant, scenario: Scenario) -> None:
    """The scenario's broken modules, in the plant before it is finalized: a
    limp joint's actuator gets no effort, a weak one `effort_scale` of it,
    and a locked joint's limits close on its angle (its servo still pulls,
    against the stop).  The state machines are not told: they see what they
    would see, a module that does not reach its command."""
    instance = plant.GetModelInstanceByName(MODEL_NAME)
    for (leg, module), fault in faulted_modules(scenario).items():
        name = module_joint_name(leg, module)
        actuator = plant.GetJointActuatorByName(name, instance)
        if fault.mode == "limp":
            actuator.set_effort_limit(LIMP_EFFORT_LIMIT)
        elif fault.mode == "weak":
            actuator.set_effort_limit(scenario.robot.effort_limit * fault.effort_scale)
        else:
            angle = locked_angle(scenario, fault)
            joint = plant.GetJointByName(name, instance)
            joint.set_position_limits([angle], [angle])
            joint.set_default_angle(angle)


def locked_angle(scenario: Scenario, fault) -> float:
    return scenario.states.home_angle if fault.angle is None else fault.angle


def initial_angles(scenario: Scenario) -> np.ndarray:
    """Every module's angle at the start: HOME, a locked one its lock angle."""
    faults = faulted_modules(scenario)
    return np.array(
        [
            locked_angle(scenario, faults[key])
            if faults.get(key) and faults[key].mode == "locked"
            else scenario.states.home_angle
            for key in module_order(scenario)
        ]
    )


def build_robot_diagram(
    scenario: Scenario,
    obstacles: Sequence[Obstacle] = (),
    log_state: bool = True,
    log_trace: bool = False,
    log_setpoints: bool = False,
    sdf_text: str | None = None,
    program_source: ProgramSourceFactory | None = None,
    meshcat=None,
) -> RobotDiagram:
    """Build the robot's Diagram for a scenario (once per worker; reset per run).

    With a `program_source` (path following's DirectionSelector) that system
    asks the sequencer for program after program, and the sequencer no longer
    ends the simulation when a program is done (the source does, at the path's end).
    With `meshcat`, a MeshcatVisualizer draws the robot (for replays).
    """
    r, st, c = scenario.robot, scenario.states, scenario.controller
    builder = DiagramBuilder()
    plant, scene_graph = add_robot_plant(builder, scenario, obstacles, sdf_text)
    instance = plant.GetModelInstanceByName(MODEL_NAME)

    order = module_order(scenario)
    nq = plant.num_positions()
    joints = [plant.GetJointByName(module_joint_name(leg, m), instance) for leg, m in order]
    joint_q = np.array([j.position_start() for j in joints])
    joint_v = np.array([nq + j.velocity_start() for j in joints])
    # The plant's desired-state input orders joints by actuator index.
    actuated = [plant.get_joint_actuator(i).joint().index() for i in plant.GetJointActuatorIndices(instance)]
    if actuated != [j.index() for j in joints]:
        raise RuntimeError("actuator order differs from module order")
    body = plant.GetBodyByName(BODY_LINK, instance)
    body_v = nq + body.floating_velocities_start_in_v() + np.arange(6)
    state_size = plant.num_multibody_states()
    count = len(order)
    home = np.full(count, st.home_angle)

    timing = fsm.SequencerTiming(c.step_timeout, c.rest_duration, c.rest_timeout)
    sequencer = builder.AddNamedSystem(
        "sequencer",
        Sequencer(
            count,
            scenario.fitness.n_max,
            state_size,
            body_v,
            c.servo_frame_period,
            timing,
            c.rest_linear_speed,
            c.rest_angular_speed,
            stop_when_done=program_source is None,
        ),
    )

    def make_machine(indices: list[int]) -> ModuleStateMachines:
        return ModuleStateMachines(
            joint_q[indices],
            joint_v[indices],
            state_size,
            st.levels,
            st.angle_max,
            st.home_angle,
            c.servo_frame_period,
            c.settle_angle_tolerance,
            c.settle_speed_tolerance,
        )

    created: list[ModuleStateMachines] = []
    machines, _ = _build_machines("module_state_machines", _group_members(scenario), make_machine, created)
    builder.AddSystem(machines)
    servo = builder.AddSystem(
        make_servo_references(count, scenario.plant.time_step, r.servo_speed, "servo_references")
    )
    pads = [touch_pad_name(leg, m, side) for leg, m in order for side in TOUCH_SIDES]
    sensing = scenario.sensing
    touch = builder.AddNamedSystem(
        "touch_sensors",
        TouchSensors(scene_graph.model_inspector(), pads, sensing.touch_dropout, sensing.seed),
    )

    builder.Connect(sequencer.GetOutputPort("command"), machines.GetInputPort("command"))
    builder.Connect(plant.get_state_output_port(), machines.GetInputPort("plant_state"))
    builder.Connect(plant.get_state_output_port(), sequencer.GetInputPort("plant_state"))
    builder.Connect(machines.GetOutputPort("mode"), sequencer.GetInputPort("module_modes"))
    builder.Connect(machines.GetOutputPort("target"), sequencer.GetInputPort("module_targets"))
    builder.Connect(machines.GetOutputPort("servo_setpoint"), servo.GetInputPort("setpoint"))
    builder.Connect(servo.GetOutputPort("desired_state"), plant.get_desired_state_input_port(instance))
    builder.Connect(plant.get_contact_results_output_port(), touch.GetInputPort("contact_results"))
    selector = None
    if program_source is not None:
        layout = RobotLayout(
            count,
            scenario.fitness.n_max,
            state_size,
            body.floating_positions_start(),
            c.servo_frame_period,
            st.levels,
            scenario.robot.modules_per_leg,
        )
        selector = builder.AddNamedSystem("direction_selector", program_source(layout))
        builder.Connect(selector.GetOutputPort("program_request"), sequencer.GetInputPort("program_request"))
        builder.Connect(sequencer.GetOutputPort("status"), selector.GetInputPort("sequencer_status"))
        builder.Connect(
            sequencer.GetOutputPort("unsettled_modules"), selector.GetInputPort("unsettled_modules")
        )
        builder.Connect(plant.get_state_output_port(), selector.GetInputPort("plant_state"))
        builder.ExportOutput(selector.GetOutputPort("selector_status"), "selector_status")

    builder.ExportOutput(plant.get_state_output_port(), "plant_state")
    builder.ExportOutput(sequencer.GetOutputPort("command"), "command")
    builder.ExportOutput(sequencer.GetOutputPort("status"), "sequencer_status")
    builder.ExportOutput(machines.GetOutputPort("mode"), "module_modes")
    builder.ExportOutput(touch.GetOutputPort("touch"), "touch")
    builder.ExportOutput(plant.get_body_poses_output_port(), "body_poses")
    if meshcat is not None:
        MeshcatVisualizer.AddToBuilder(
            builder, scene_graph, meshcat, MeshcatVisualizerParams(role=Role.kIllustration)
        )
    logger = None
    if log_state:
        logger = LogVectorOutput(plant.get_state_output_port(), builder, scenario.plant.time_step)
        logger.set_name("state_logger")
    trace_loggers = {}
    if log_trace:
        for name, port in (
            ("mode", machines.GetOutputPort("mode")),
            ("target", machines.GetOutputPort("target")),
            ("command", sequencer.GetOutputPort("command")),
            ("sequencer_status", sequencer.GetOutputPort("status")),
        ):
            trace_loggers[name] = LogVectorOutput(port, builder, c.servo_frame_period)
            trace_loggers[name].set_name(f"{name}_trace")
    if log_setpoints:  # the machines' servo set points at every plant step (benchmarks)
        trace_loggers["servo_setpoint"] = LogVectorOutput(
            machines.GetOutputPort("servo_setpoint"), builder, scenario.plant.time_step
        )
        trace_loggers["servo_setpoint"].set_name("servo_setpoint_trace")
    diagram = builder.Build()
    diagram.set_name("brittle_star_robot")
    return RobotDiagram(
        diagram=diagram,
        plant=plant,
        scene_graph=scene_graph,
        sequencer=sequencer,
        module_machines=created,
        servo_references=servo,
        touch_sensors=touch,
        direction_selector=selector,
        state_logger=logger,
        trace_loggers=trace_loggers,
        joint_q_indices=joint_q,
        joint_v_indices=joint_v,
        body_q_start=body.floating_positions_start(),
        body_v_indices=body_v,
        home_angles=home,
        start_angles=initial_angles(scenario),
    )
