"""Touch sensors on the real plant: contact against an obstacle, none in free space."""

import numpy as np
import pytest

from bsdrake.evaluation.evaluator import Evaluator
from bsdrake.robot.diagram import Obstacle

# Leg 0 lies along +x from x = 0.10 to 0.64 m; the box stands 5 cm to its
# left (+y), so turning leg 0's base servo to +pi/3 sweeps the leg into it.
OBSTACLE = Obstacle("wall", size=(0.2, 0.05, 0.1), xyz=(0.45, 0.105, 0.05))
SWEEP_LEFT = [tuple([15] + [7] * 29)]  # leg 0 base to +pi/3, the rest near HOME


def touch_after(evaluator, chromosome, seconds):
    evaluator.start_program(chromosome)
    evaluator.simulator.AdvanceTo(seconds)
    return evaluator.robot.diagram.GetOutputPort("touch").Eval(evaluator.context).reshape(30, 2)


@pytest.fixture(scope="module")
def walled(scenario):
    return Evaluator(scenario, obstacles=[OBSTACLE])


def test_pressed_against_an_obstacle_the_left_pads_report_contact(walled):
    touch = touch_after(walled, SWEEP_LEFT, 0.5)
    leg0 = touch[:6]
    assert leg0[:, 0].any(), "no left pad of leg 0 touched the wall"
    assert not leg0[:, 1].any(), "a right pad reported contact though only the left side hit"
    assert not touch[6:].any()


def test_no_contact_in_free_space(scenario, walled):
    free = Evaluator(scenario)
    assert not touch_after(free, SWEEP_LEFT, 0.5).any()
    # At HOME, before anything moves, nothing touches the wall either.
    assert not touch_after(walled, SWEEP_LEFT, 0.0).any()
    assert np.all(touch_after(free, SWEEP_LEFT, 0.0) == 0)
