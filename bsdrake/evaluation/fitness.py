"""The fitness of paper eq. (4)-(7) from a logged trajectory (docs/ga.md), pure.

Distances are in millimetres, as in the paper's Table 2.  One term is ours:
a penalty per module that is not back at HOME at the end.  The paper's
primitives move the robot "from and back to a fixed initial posture", and
chaining them needs that; eq. (4) alone rewards legs that hook into each
other and stay there (docs/model.md, "The one fitness term we add").

Beside F every evaluation measures the in-step swing, d_swing: the centre's
largest distance from the straight segment start -> target, along the line
as well as across it, so a lunge backwards or past the target counts where
D_path sees nothing.  `objective` is what a search minimises: F, plus
`swing_weight` x (d_swing - `swing_free_mm`, if positive) when that weight
is above 0 (ours, docs/ga.md).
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
    fitness: float  # F of eq. (4), with the off-HOME term
    d_swing_mm: float
    objective: float  # F, plus the swing term when its weight is above 0


def with_swing(fitness: float, d_swing_mm: float, swing_weight: float, swing_free_mm: float = 0.0) -> float:
    """The objective: F itself at weight 0 (bit for bit), else F plus weight
    x the swing beyond `swing_free_mm`."""
    return fitness + swing_weight * max(0.0, d_swing_mm - swing_free_mm) if swing_weight > 0 else fitness


def swing_mm(xy_m: np.ndarray, target_m: np.ndarray) -> float:
    """The largest distance [mm] of a centre trajectory from the segment
    between its start (the origin) and `target_m` (a point: a turn's is the
    origin itself): behind the start, past the target and across the line."""
    xy_m = np.asarray(xy_m, dtype=float)
    target = np.asarray(target_m, dtype=float)
    length2 = float(portable_math.row_dot2(target, target))
    if length2 == 0.0:
        return float(portable_math.row_norm2(xy_m).max()) * 1000.0
    t = np.clip(portable_math.row_dot2(xy_m, target) / length2, 0.0, 1.0)
    return float(portable_math.row_norm2(xy_m - t[:, None] * target).max()) * 1000.0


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
    swing_weight: float = 0.0,
    swing_free_mm: float = 0.0,
) -> FitnessTerms:
    """F = D_path + D_target + N (+ off_home_penalty_mm per module off HOME)
    for a centre trajectory starting at the origin, and the swing.

    `xy_m` is (samples, 2), the body centre every plant step; its last row
    is the final position, taken after the robot has come to rest.
    """
    xy_m = np.asarray(xy_m, dtype=float)
    d_path = float(cross_track_mm(xy_m, direction_deg).max())
    target = target_point_m(direction_deg, distance_mm)
    d_target = portable_math.norm2(xy_m[-1] - target) * 1000.0
    n_excess = int(n_states - n_min)
    fitness = d_path + d_target + n_excess + off_home_penalty_mm * n_off_home
    d_swing = swing_mm(xy_m, target)
    objective = with_swing(fitness, d_swing, swing_weight, swing_free_mm)
    return FitnessTerms(d_path, d_target, n_excess, int(n_off_home), fitness, d_swing, objective)


def rotation_terms(
    xy_m: np.ndarray,
    yaw_change_deg: float,
    target_yaw_deg: float,
    yaw_weight_mm_per_deg: float,
    n_states: int,
    n_min: int,
    n_off_home: int = 0,
    off_home_penalty_mm: float = 0.0,
    swing_weight: float = 0.0,
    swing_free_mm: float = 0.0,
) -> FitnessTerms:
    """The fitness of a turn on the spot, in the shape of eq. (4).

    The "path" of a turn is the start point itself, so D_path is the largest
    distance of the centre from where it started; the target is the start
    pose turned by `target_yaw_deg`, so D_target is the distance to that
    pose, the yaw error weighed as `yaw_weight_mm_per_deg` millimetres per
    degree (by default the arc the body's corners sweep):

        D_path   = max_t |p(t)|
        D_target = sqrt(|p(T)|^2 + (w (yaw_T - target))^2)

    N, the off-HOME penalty and the swing term are those of a translation;
    a turn's segment is its start point, so its d_swing is its D_path.
    """
    xy_m = np.asarray(xy_m, dtype=float)
    d_path = float(portable_math.row_norm2(xy_m).max()) * 1000.0
    yaw_error_mm = yaw_weight_mm_per_deg * (yaw_change_deg - target_yaw_deg)
    d_target = math.hypot(portable_math.norm2(xy_m[-1]) * 1000.0, yaw_error_mm)
    n_excess = int(n_states - n_min)
    fitness = d_path + d_target + n_excess + off_home_penalty_mm * n_off_home
    objective = with_swing(fitness, d_path, swing_weight, swing_free_mm)
    return FitnessTerms(d_path, d_target, n_excess, int(n_off_home), fitness, d_path, objective)


def move_terms(
    xy_m: np.ndarray,
    yaw_change_deg: float,
    move: tuple[float, float, float],
    max_turn_move_mm: float,
    yaw_weight_mm_per_deg: float,
    n_states: int,
    n_min: int,
    n_off_home: int = 0,
    off_home_penalty_mm: float = 0.0,
    swing_weight: float = 0.0,
    swing_free_mm: float = 0.0,
) -> FitnessTerms:
    """Eq. (4) toward a move of the map of moves (ours): a step's target is
    its own move (dx, dy) [mm], so F is how straight and how repeatably it
    goes there; a move no longer than `max_turn_move_mm` is a turn, scored
    as one toward its own yaw (rotation_terms)."""
    dx, dy, yaw = move
    if math.hypot(dx, dy) <= max_turn_move_mm:
        return rotation_terms(
            xy_m, yaw_change_deg, yaw, yaw_weight_mm_per_deg, n_states, n_min,
            n_off_home, off_home_penalty_mm, swing_weight, swing_free_mm,
        )  # fmt: skip
    return fitness_terms(
        xy_m, math.degrees(math.atan2(dy, dx)), math.hypot(dx, dy), n_states, n_min,
        n_off_home, off_home_penalty_mm, swing_weight, swing_free_mm,
    )  # fmt: skip
