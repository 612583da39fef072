"""The robot model (docs/model.md): the checked-in SDF and the plant built from it."""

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
