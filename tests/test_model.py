"""The robot model (docs/model.md): the checked-in SDF and the plant built from it."""

import dataclasses
import math

import numpy as np
import pytest

from bsdrake.core.scenario import Scenario
from bsdrake.robot.diagram import build_robot_diagram
from bsdrake.robot.sdf import DEFAULT_SDF_PATH, robot_sdf


def test_checked_in_sdf_is_the_generator_output_for_the_default_config():
    s = Scenario()
    assert DEFAULT_SDF_PATH.read_text() == robot_sdf(s.robot, s.states), (
        "models/brittle_star.sdf is stale: regenerate it with `bsdrake sdf`"
    )


def test_plant_has_the_papers_robot():
    s = Scenario()
    robot = build_robot_diagram(s, sdf_text=DEFAULT_SDF_PATH.read_text())
    plant = robot.plant
    assert plant.num_actuated_dofs() == 30
    assert plant.num_positions() == 7 + 30  # floating body + 30 servos
    assert plant.time_step() == 0.005  # discrete plant
    context = plant.CreateDefaultContext()
    total = plant.CalcTotalMass(context)
    assert math.isclose(total, 1.0 + 30 * 0.15)
    lower = plant.GetPositionLowerLimits()[robot.joint_q_indices]
    upper = plant.GetPositionUpperLimits()[robot.joint_q_indices]
    # Hard limits a little beyond the commanded +-pi/3.
    assert np.all(upper > math.pi / 3) and np.all(upper < math.pi / 3 + 0.1)
    assert np.all(lower < -math.pi / 3)
    for i in plant.GetJointActuatorIndices():
        actuator = plant.get_joint_actuator(i)
        assert actuator.effort_limit() == s.robot.effort_limit
        assert actuator.has_controller()  # the plant's implicit PD


def test_legs_point_along_72_degree_azimuths():
    s = Scenario()
    robot = build_robot_diagram(s)
    plant = robot.plant
    context = plant.CreateDefaultContext()
    for leg in range(5):
        tip = plant.GetBodyByName(f"leg{leg}_module5")
        p = plant.EvalBodyPoseInWorld(context, tip).translation()
        assert math.degrees(math.atan2(p[1], p[0])) % 360 == pytest.approx(72 * leg, abs=1e-6)


# Two primitives of the committed robust library (0 and 270 deg): in friction
# 0.4 the second swings leg 0's tip in between two pads of leg 1.
LEG_CATCHING_CHAIN = ["7d126fc334cd3a0899c96c87b90823", "9d8d5bd143d6139f5192d4441ec51e"]


def chain_end_posture(bumpers: bool) -> tuple[float, int]:
    from bsdrake.core.scenario import load_scenario
    from bsdrake.evaluation.evaluator import Evaluator
    from bsdrake.robot.encoding import chromosome_from_hex

    s = load_scenario(overrides={"robot": {"friction": 0.4, "leg_bumpers": bumpers}})
    programs = [
        chromosome_from_hex([h], s.module_count, 1, s.fitness.n_max, s.states.levels)
        for h in LEG_CATCHING_CHAIN
    ]
    _, faults, postures = Evaluator(s).play_chain_with_postures(programs)
    assert len(postures) == 2, faults
    return postures[-1]


def test_leg_bumpers_keep_a_leg_from_locking_in_its_neighbour():
    """Without bumpers the leg is caught: a joint stays near its limit after
    the final HOME, pads pressed together (the defect docs/model.md records);
    with them every joint is back at HOME and no pad is touched."""
    off, touching = chain_end_posture(bumpers=False)
    assert off > 0.5 and touching >= 2
    off, touching = chain_end_posture(bumpers=True)
    assert off < 0.05 and touching == 0


def test_leg_bumpers_are_a_cylinder_at_every_pivot_and_tip():
    s = Scenario()
    text = robot_sdf(s.robot, s.states)
    assert "_bumper" not in text  # off by default: the committed results' robot
    bumpered = robot_sdf(dataclasses.replace(s.robot, leg_bumpers=True), s.states)
    assert bumpered.count("_bumper") == 5 * 6 + 5
    assert bumpered.count("<cylinder>") == text.count("<cylinder>") + 5 * 6 + 5
