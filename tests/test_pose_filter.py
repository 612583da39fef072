"""The pose filter (bsdrake.following.pose_filter): pure logic, no plant.

A synthetic walk stands in for the robot here: known moves with a known
scatter, measured with Gaussian noise."""

import numpy as np
import pytest

from bsdrake.following.pose_filter import PoseEstimate, corrected, move_variance_mm2, predicting
from bsdrake.following.rules import MOVE_NOISE_PER_POSE_NOISE, PAIR_SPREAD_MM


def test_without_noise_the_estimate_is_the_measurement_bit_for_bit():
    first = corrected(None, [0.0, 0.0], pose_noise_mm=0.0)
    guessed = predicting(first, 0.3, (20.0, -3.0, 1.0), move_variance=9.0)
    measured = np.array([0.0171234567, -0.0011111])
    estimate = corrected(guessed, measured, pose_noise_mm=0.0)
    assert np.array_equal(estimate.xy, measured) and estimate.variance_mm2 == 0.0


def test_a_correction_lies_between_prediction_and_measurement_and_is_surer_than_either():
    start = corrected(None, [0.0, 0.0], pose_noise_mm=4.0)
    assert start.variance_mm2 == 16.0
    guessed = predicting(start, 0.0, (20.0, 0.0, 0.0), move_variance=4.0)
    assert np.allclose(guessed.predicted_xy, [0.020, 0.0]) and guessed.predicted_variance_mm2 == 20.0
    estimate = corrected(guessed, [0.026, 0.0], pose_noise_mm=4.0)
    gain = 20.0 / 36.0
    assert estimate.xy == pytest.approx([0.020 + gain * 0.006, 0.0])
    assert estimate.variance_mm2 < min(20.0, 16.0)


def test_the_state_vector_round_trips():
    assert PoseEstimate.from_vector(np.full(PoseEstimate.SIZE, np.nan)) is None
    e = predicting(corrected(None, [0.01, 0.02], 3.0), 1.0, (10.0, 5.0, 0.0), 5.0)
    back = PoseEstimate.from_vector(e.to_vector())
    assert np.array_equal(back.xy, e.xy) and np.array_equal(back.predicted_xy, e.predicted_xy)
    assert (back.variance_mm2, back.predicted_variance_mm2) == (e.variance_mm2, e.predicted_variance_mm2)
    bare = PoseEstimate.from_vector(corrected(None, [0.01, 0.02], 3.0).to_vector())
    assert bare.predicted_xy is None and bare.predicted_variance_mm2 is None


def test_a_moves_variance_has_the_measurement_noise_taken_out():
    noise = 4.0
    move_noise = MOVE_NOISE_PER_POSE_NOISE * noise
    # A spread no wider than the noise of measuring a move: the floor, plus the learned mean's noise.
    floor = PAIR_SPREAD_MM**2 + move_noise**2 / 7.0
    assert move_variance_mm2(move_noise, noise, 0.25) == pytest.approx(floor)
    wide = move_variance_mm2(12.0, noise, 0.25)
    assert wide == pytest.approx(144.0 - move_noise**2 + move_noise**2 / 7.0)
    assert move_variance_mm2(5.0, 0.0, 0.25) == 25.0


def test_on_a_synthetic_walk_the_estimate_is_nearer_the_truth_than_the_measurement():
    rng = np.random.default_rng(7)
    noise_mm, scatter_mm, steps = 4.5, 2.0, 3000
    move = (20.0, 0.0, 0.0)
    truth = np.zeros(2)
    estimate = corrected(None, truth + rng.normal(size=2) * noise_mm / 1000, noise_mm)
    errors_measured, errors_estimated = [], []
    for _ in range(steps):
        heading = rng.uniform(-np.pi, np.pi)
        estimate = predicting(estimate, heading, move, move_variance_mm2(scatter_mm, 0.0, 0.0))
        step = np.array([np.cos(heading), np.sin(heading)]) * move[0] / 1000
        truth = truth + step + rng.normal(size=2) * scatter_mm / 1000
        measured = truth + rng.normal(size=2) * noise_mm / 1000
        estimate = corrected(estimate, measured, noise_mm)
        errors_measured.append(np.linalg.norm(measured - truth))
        errors_estimated.append(np.linalg.norm(estimate.xy - truth))
    rms = [float(np.sqrt(np.mean(np.square(e)))) * 1000 for e in (errors_measured, errors_estimated)]
    assert rms[0] == pytest.approx(noise_mm * np.sqrt(2), rel=0.05)
    assert rms[1] < 0.75 * rms[0]
    # The variance it carries is the error it makes (per axis, isotropic).
    assert estimate.variance_mm2 == pytest.approx((rms[1] / np.sqrt(2)) ** 2, rel=0.15)
