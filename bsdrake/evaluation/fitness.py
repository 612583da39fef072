"""The fitness of paper eq. (4)-(7) from a logged trajectory (docs/ga.md), pure.

Distances are in millimetres, as in the paper's Table 2.  One term is ours:
a penalty per module that is not back at HOME at the end.  The paper's
primitives move the robot "from and back to a fixed initial posture", and
chaining them needs that; eq. (4) alone rewards legs that hook into each
other and stay there (README, "Fitness, and the one term we add").
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from bsdrake.core import portable_math


@dataclasses.dataclass(frozen=True)
class FitnessTerms:
    d_path_mm: float
    d_target_mm: float
    n_excess: int
    n_off_home: int
    fitness: float


def cross_track_mm(xy_m: np.ndarray, direction_deg: float) -> np.ndarray:
    """|l sin(phi - theta)|: distance of each point from the line through the
    start (the origin) in direction theta, in mm."""
    theta = math.radians(direction_deg)
    normal = np.array([-math.sin(theta), math.cos(theta)])
    return np.abs(portable_math.row_dot2(xy_m, normal)) * 1000.0


def target_point_m(direction_deg: float, distance_mm: float) -> np.ndarray:
    theta = math.radians(direction_deg)
    return np.array([math.cos(theta), math.sin(theta)]) * distance_mm / 1000.0


def fitness_terms(
    xy_m: np.ndarray,
    direction_deg: float,
    distance_mm: float,
    n_states: int,
    n_min: int,
    n_off_home: int = 0,
    off_home_penalty_mm: float = 0.0,
) -> FitnessTerms:
    """F = D_path + D_target + N (+ off_home_penalty_mm per module off HOME)
    for a centre trajectory starting at the origin.

    `xy_m` is (samples, 2), the body centre every plant step; its last row
    is the final position, taken after the robot has come to rest.
    """
    xy_m = np.asarray(xy_m, dtype=float)
    d_path = float(cross_track_mm(xy_m, direction_deg).max())
    d_target = portable_math.norm2(xy_m[-1] - target_point_m(direction_deg, distance_mm)) * 1000.0
    n_excess = int(n_states - n_min)
    fitness = d_path + d_target + n_excess + off_home_penalty_mm * n_off_home
    return FitnessTerms(d_path, d_target, n_excess, int(n_off_home), fitness)


def rotation_terms(
    xy_m: np.ndarray,
    yaw_change_deg: float,
    target_yaw_deg: float,
    yaw_weight_mm_per_deg: float,
    n_states: int,
    n_min: int,
    n_off_home: int = 0,
    off_home_penalty_mm: float = 0.0,
) -> FitnessTerms:
    """The fitness of a turn on the spot, in the shape of eq. (4).

    The "path" of a turn is the start point itself, so D_path is the largest
    distance of the centre from where it started; the target is the start
    pose turned by `target_yaw_deg`, so D_target is the distance to that
    pose, the yaw error weighed as `yaw_weight_mm_per_deg` millimetres per
    degree (by default the arc the body's corners sweep):

        D_path   = max_t |p(t)|
        D_target = sqrt(|p(T)|^2 + (w (yaw_T - target))^2)

    N and the off-HOME penalty are those of a translation.
    """
    xy_m = np.asarray(xy_m, dtype=float)
    d_path = float(portable_math.row_norm2(xy_m).max()) * 1000.0
    yaw_error_mm = yaw_weight_mm_per_deg * (yaw_change_deg - target_yaw_deg)
    d_target = math.hypot(portable_math.norm2(xy_m[-1]) * 1000.0, yaw_error_mm)
    n_excess = int(n_states - n_min)
    fitness = d_path + d_target + n_excess + off_home_penalty_mm * n_off_home
    return FitnessTerms(d_path, d_target, n_excess, int(n_off_home), fitness)
