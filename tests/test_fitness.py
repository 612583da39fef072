"""Fitness terms eq. (4)-(7) on synthetic trajectories (pure logic: no plant)."""

import numpy as np
import pytest

from bsdrake.fitness import cross_track_mm, fitness_terms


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
    assert cross_track_mm(np.array([[0.0, -0.004], [0.0, 0.002]]), 0.0).tolist() == pytest.approx(
        [4.0, 2.0])
