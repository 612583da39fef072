"""Fitness terms eq. (4)-(7) on synthetic trajectories (pure logic: no plant)."""

import numpy as np
import pytest

from bsdrake.evaluation.fitness import cross_track_mm, fitness_terms, rotation_terms


def test_straight_move_to_the_target_scores_zero():
    xy = np.linspace([0, 0], [0.02, 0], 50)
    t = fitness_terms(xy, 0.0, 20.0, n_states=1, n_min=1)
    assert t.d_path_mm == pytest.approx(0) and t.d_target_mm == pytest.approx(0)
    assert t.fitness == pytest.approx(0)


def test_terms_for_a_detour_in_a_diagonal_direction():
    # Direction 45 deg, target (14.14, 14.14) mm; the path bulges 3 mm off the line.
    d = np.array([1, 1]) / np.sqrt(2)
    n = np.array([-1, 1]) / np.sqrt(2)
    xy = np.array([[0, 0], 0.010 * d + 0.003 * n, 0.018 * d])
    t = fitness_terms(xy, 45.0, 20.0, n_states=3, n_min=1)
    assert t.d_path_mm == pytest.approx(3.0)
    assert t.d_target_mm == pytest.approx(2.0)
    assert t.n_excess == 2
    assert t.fitness == pytest.approx(7.0)


def test_each_module_off_home_adds_the_penalty():
    xy = np.linspace([0, 0], [0.02, 0], 50)
    t = fitness_terms(xy, 0.0, 20.0, n_states=2, n_min=1, n_off_home=3, off_home_penalty_mm=10.0)
    assert t.n_off_home == 3
    assert t.fitness == pytest.approx(1 + 30.0)
    assert fitness_terms(xy, 0.0, 20.0, 2, 1, n_off_home=3).fitness == pytest.approx(1)  # eq. (4)


def test_cross_track_is_unsigned_distance_from_the_line():
    assert cross_track_mm(np.array([[0.0, -0.004], [0.0, 0.002]]), 0.0).tolist() == pytest.approx([4.0, 2.0])


# -- the rotation fitness (turning on the spot), on hand-made trajectories ----

W = 1.7453292519943295  # mm per degree: the 100 mm body's corners


def test_a_turn_on_the_spot_by_the_target_scores_zero():
    xy = np.zeros((40, 2))
    t = rotation_terms(xy, 10.0, 10.0, W, n_states=1, n_min=1)
    assert (t.d_path_mm, t.d_target_mm, t.fitness) == (0.0, 0.0, 0.0)


def test_rotation_terms_weigh_the_yaw_error_and_the_drift():
    # The centre drifts 3 mm out and 4 mm back to (0, -1) mm: D_path is the 3 mm
    # excursion; the turn ends 2 deg short of +10 deg with the centre 1 mm away.
    xy = np.array([[0, 0], [0.003, 0.0], [0.0, -0.001]])
    t = rotation_terms(xy, 8.0, 10.0, W, n_states=2, n_min=1, n_off_home=1, off_home_penalty_mm=10)
    assert t.d_path_mm == pytest.approx(3.0)
    assert t.d_target_mm == pytest.approx(np.hypot(1.0, 2 * W))
    assert t.fitness == pytest.approx(3.0 + np.hypot(1.0, 2 * W) + 1 + 10)


def test_turning_the_wrong_way_costs_twice_the_target():
    xy = np.zeros((5, 2))
    assert rotation_terms(xy, -10.0, 10.0, W, 1, 1).d_target_mm == pytest.approx(20 * W)
    assert rotation_terms(xy, -10.0, -10.0, W, 1, 1).fitness == 0.0  # cw reaches -10
