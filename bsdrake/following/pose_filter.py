"""Where the robot is, from a noisy measured position and the move it expected (pure).

With `sensing.pose_noise_mm` > 0 every decision point measures the body's
x, y with Gaussian noise, and a rule that steers by the measurement alone
lands its steps as far off the path as the noise is wide.  But a learning
rule also predicts each move (and knows how far its moves scatter), so
the position is known twice: dead-reckoned from the last estimate with
the move it expected, and measured.  `sensing.pose_filter: true` fuses
the two, each weighted by its variance (a Kalman filter with one
isotropic variance for x and y):

    predicted = last estimate + expected move (turned by the measured heading)
    P_pred    = P + move variance
    estimate  = predicted + K (measured - predicted),   K = P_pred / (P_pred + noise^2)
    P         = (1 - K) P_pred

A move's variance is the spread the rule learned for it with the
measurement noise taken out (a measured move carries the noise of both
its ends), never under PAIR_SPREAD_MM, plus what that noise leaves in a
learned mean (`move_variance_mm2`).  A measurement more than GATE_SIGMAS
from the prediction (in the spread the two give together) says the move
went otherwise than the rule knew; the estimate is then the measurement
alone.  The heading is not filtered: the rules do not learn how a move's
yaw scatters.  With no noise the estimate is the measurement, bit for bit.
"""

from __future__ import annotations

import dataclasses

import numpy as np

from bsdrake.core.planar import predicted_pose
from bsdrake.following.rules import MOVE_NOISE_PER_POSE_NOISE, PAIR_SPREAD_MM

# A measurement this many standard deviations from the prediction overrules it.
GATE_SIGMAS = 3.0


@dataclasses.dataclass(frozen=True)
class PoseEstimate:
    """The estimated body position [m] and its variance [mm^2] at a decision
    point, and the prediction made there for the next one."""

    xy: np.ndarray
    variance_mm2: float
    predicted_xy: np.ndarray | None = None
    predicted_variance_mm2: float | None = None

    SIZE = 6  # to_vector's length

    def to_vector(self) -> np.ndarray:
        predicted = np.full(2, np.nan) if self.predicted_xy is None else self.predicted_xy
        variance = np.nan if self.predicted_variance_mm2 is None else self.predicted_variance_mm2
        return np.concatenate([self.xy, [self.variance_mm2], predicted, [variance]])

    @classmethod
    def from_vector(cls, v: np.ndarray) -> PoseEstimate | None:
        """The estimate a vector holds (None before the first decision: all NaN)."""
        if np.isnan(v[0]):
            return None
        predicted = None if np.isnan(v[3]) else np.array(v[3:5], dtype=float)
        variance = None if np.isnan(v[5]) else float(v[5])
        return cls(np.array(v[:2], dtype=float), float(v[2]), predicted, variance)


def move_variance_mm2(spread_mm: float, pose_noise_mm: float, learning_rate: float) -> float:
    """The variance of a predicted move's error [mm^2]: its learned `spread_mm`
    with the noise of measuring it removed (never under PAIR_SPREAD_MM, the
    least spread the recovery rule gives a measured move), plus the noise
    that a running mean with `learning_rate` keeps (rate / (2 - rate) of a
    measured move's noise variance)."""
    move_noise2 = (MOVE_NOISE_PER_POSE_NOISE * pose_noise_mm) ** 2
    scatter2 = max(spread_mm**2 - move_noise2, PAIR_SPREAD_MM**2)
    return float(scatter2 + learning_rate / (2.0 - learning_rate) * move_noise2)


def corrected(previous: PoseEstimate | None, measured_xy, pose_noise_mm: float) -> PoseEstimate:
    """The estimate at a decision point: `previous`'s prediction corrected by
    the measured position (the measurement alone at the first decision,
    with nothing predicted, with no noise, or past the gate)."""
    measured_xy = np.asarray(measured_xy, dtype=float)
    noise2 = pose_noise_mm**2
    if previous is None or previous.predicted_xy is None or noise2 == 0.0:
        return PoseEstimate(measured_xy.copy(), noise2)
    p = previous.predicted_variance_mm2
    # Per axis the innovation's variance is p + noise2, so its squared length is chi-square with 2 dof.
    innovation2 = float(np.sum(np.square((measured_xy - previous.predicted_xy) * 1000.0)))
    if innovation2 > GATE_SIGMAS**2 * (p + noise2):
        return PoseEstimate(measured_xy.copy(), noise2)
    gain = p / (p + noise2)
    xy = previous.predicted_xy + gain * (measured_xy - previous.predicted_xy)
    return PoseEstimate(xy, (1.0 - gain) * p)


def predicting(estimate: PoseEstimate, heading_rad: float, move, move_variance: float) -> PoseEstimate:
    """`estimate` with the prediction for the next decision point: `move`
    (dx_mm, dy_mm, dyaw_deg in the robot's frame) played from it at `heading_rad`."""
    xy = np.asarray(predicted_pose(estimate.xy, heading_rad, move)[0], dtype=float)
    variance = estimate.variance_mm2 + move_variance
    return dataclasses.replace(estimate, predicted_xy=xy, predicted_variance_mm2=variance)
