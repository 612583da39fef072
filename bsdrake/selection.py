"""The rules that choose the next primitive on a path, as pure functions.

At a decision point the robot is back at HOME and at rest.  Progress is
measured along the path (arc length s, tracked from the start), so a closed
path is walked round and a spiral is followed turn by turn.

`paper` (section 4, Fig. 5): for each primitive, predict the next centre
position (its library move, turned into the robot's current heading); keep
those that advance along the path; pick the one whose predicted position
deviates least from the path.  Stop at the path's end, or when nothing
advances.

`adaptive`: the paper's rule, plus what the selector learns on the way.
  - After every step it compares the move the primitive actually made (in
    the robot's frame at the step's start) with the move it expected, and
    updates the expectation (a running mean that keeps tracking, `observe`).
  - A pair (previous, next) whose move just failed (off by more than
    FAIL_TOLERANCE_MM or FAIL_TOLERANCE_DEG) is avoided for AVOID_STEPS steps.
  - Among advancing primitives it prefers those that advance a useful
    distance: the cost is the deviation plus the shortfall from
    GOOD_ADVANCE_M, so a 2 mm creep on the line does not beat a 15 mm step
    2 mm off it.
  - When nothing advances, or the last STUCK_STEPS steps gained less than
    STUCK_PROGRESS_M, it recovers instead of stopping: it plays the
    primitive that lands closest to the point LOOKAHEAD_M ahead on the path,
    not the one that just failed to make progress.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from bsdrake import portable_math
from bsdrake.library import Primitive
from bsdrake.paths import PathSpec

RULES = ("paper", "adaptive")
# A primitive must advance at least this far along the path to count [m].
MIN_ADVANCE_M = 1e-4
# The adaptive rule's settings.
GOOD_ADVANCE_M = 0.010
FAIL_TOLERANCE_MM = 5.0
FAIL_TOLERANCE_DEG = 3.0
AVOID_STEPS = 3
STUCK_STEPS = 3
STUCK_PROGRESS_M = 0.006
LOOKAHEAD_M = 0.020
# The weight of a new observation never falls below this (the running mean keeps tracking).
MIN_LEARNING_RATE = 0.25


@dataclasses.dataclass(frozen=True)
class Decision:
    """The outcome of one decision point."""

    index: int | None  # chosen primitive, or None to stop
    reason: str  # "advance", "recover", "reached", "no_primitive_advances", "max_primitives"
    predicted_xy: tuple[float, float] | None = None
    deviation_m: float | None = None


STOP_REASONS = ("advance", "reached", "no_primitive_advances", "max_primitives", "recover")


def predicted_pose(xy, heading_rad: float, move: Sequence[float]) -> tuple[np.ndarray, float]:
    """Where a move (dx_mm, dy_mm, dyaw_deg in the robot's frame) takes the robot."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    dx, dy = move[0] / 1000.0, move[1] / 1000.0
    xy_next = np.asarray(xy, dtype=float) + np.array([c * dx - s * dy, s * dx + c * dy])
    return xy_next, heading_rad + math.radians(move[2])


def move_in_frame(start: Sequence[float], end: Sequence[float]) -> tuple[float, float, float]:
    """The move from pose `start` to pose `end` (x [m], y [m], yaw [rad]) in
    the frame of `start`: (dx [mm], dy [mm], dyaw [deg]); the inverse of predicted_pose."""
    c, s = math.cos(start[2]), math.sin(start[2])
    dx, dy = end[0] - start[0], end[1] - start[1]
    dyaw = math.remainder(end[2] - start[2], 2 * math.pi)
    return (c * dx + s * dy) * 1000.0, (-s * dx + c * dy) * 1000.0, math.degrees(dyaw)


def predicted_position(xy, heading_rad: float, primitive: Primitive) -> np.ndarray:
    return predicted_pose(xy, heading_rad, (primitive.dx_mm, primitive.dy_mm, primitive.yaw_deg))[0]


def _progress(xy, path: PathSpec, s_now: float | None) -> float:
    return path.project(xy)[0] if s_now is None else s_now


def choose_primitive(
    xy, heading_rad: float, path: PathSpec, primitives: Sequence[Primitive], steps_taken: int = 0,
    s_now: float | None = None,
) -> Decision:
    """The paper's rule (Fig. 5): the next primitive, or why the robot stops.

    `s_now` is the robot's progress along the path [m] (default: the
    closest point of the whole path, as for an open path at the start)."""
    s_now = _progress(xy, path, s_now)
    if path.is_reached(xy, s_now):
        return Decision(None, "reached")
    if steps_taken >= path.max_primitives:
        return Decision(None, "max_primitives")
    best: Decision | None = None
    for i, primitive in enumerate(primitives):
        p = predicted_position(xy, heading_rad, primitive)
        s_next, deviation = path.project(p, near_s=s_now)
        if s_next - s_now < MIN_ADVANCE_M:
            continue  # does not advance in the direction of travel
        if best is None or deviation < best.deviation_m:
            best = Decision(i, "advance", (float(p[0]), float(p[1])), deviation)
    return best or Decision(None, "no_primitive_advances")


# -- the adaptive rule ---------------------------------------------------------


@dataclasses.dataclass(frozen=True)
class Memory:
    """What the adaptive rule has learned so far on this path."""

    moves: np.ndarray  # (n, 3): expected dx_mm, dy_mm, dyaw_deg of each primitive
    counts: np.ndarray  # (n,): observations behind each expectation (the library's counts as one)
    pair_failed_at: np.ndarray  # (n, n): step at which (previous, next) last failed; -1 never

    @classmethod
    def initial(cls, primitives: Sequence[Primitive]) -> Memory:
        n = len(primitives)
        moves = np.array([[p.dx_mm, p.dy_mm, p.yaw_deg] for p in primitives], dtype=float)
        return cls(moves.reshape(n, 3), np.ones(n), np.full((n, n), -1.0))

    def to_vector(self) -> np.ndarray:
        return np.concatenate([self.moves.ravel(), self.counts, self.pair_failed_at.ravel()])

    @classmethod
    def from_vector(cls, v: np.ndarray, n: int) -> Memory:
        v = np.asarray(v, dtype=float)
        return cls(v[: 3 * n].reshape(n, 3).copy(), v[3 * n : 4 * n].copy(),
                   v[4 * n : 4 * n + n * n].reshape(n, n).copy())

    @staticmethod
    def size(n: int) -> int:
        return 4 * n + n * n


def move_error(expected: Sequence[float], observed: Sequence[float]) -> tuple[float, float]:
    """(position error [mm], heading error [deg]) of an observed move."""
    return math.hypot(observed[0] - expected[0], observed[1] - expected[1]), abs(
        observed[2] - expected[2])


def observe(memory: Memory, previous: int | None, index: int, observed: Sequence[float],
            step: int) -> Memory:
    """Learn from primitive `index` having moved `observed` (robot frame) at
    `step`, after primitive `previous` (None for the first step)."""
    moves, counts, failed = memory.moves.copy(), memory.counts.copy(), memory.pair_failed_at.copy()
    error_mm, error_deg = move_error(moves[index], observed)
    if previous is not None and (error_mm > FAIL_TOLERANCE_MM or error_deg > FAIL_TOLERANCE_DEG):
        failed[previous, index] = step
    rate = max(1.0 / (counts[index] + 1.0), MIN_LEARNING_RATE)
    moves[index] = moves[index] + rate * (np.asarray(observed, dtype=float) - moves[index])
    counts[index] += 1
    return Memory(moves, counts, failed)


def choose_adaptive(
    memory: Memory, xy, heading_rad: float, path: PathSpec, s_now: float, steps_taken: int,
    previous: int | None = None, recent_s: Sequence[float] = (),
) -> Decision:
    """The adaptive rule: the next primitive, or why the robot stops.

    `recent_s` is the progress at the latest decision points, oldest first,
    ending with the current one (used to notice that the robot is stuck)."""
    if path.is_reached(xy, s_now):
        return Decision(None, "reached")
    if steps_taken >= path.max_primitives:
        return Decision(None, "max_primitives")
    n = len(memory.moves)
    predictions = []
    for i in range(n):
        p, _ = predicted_pose(xy, heading_rad, memory.moves[i])
        s_next, deviation = path.project(p, near_s=s_now)
        avoided = previous is not None and memory.pair_failed_at[previous, i] >= 0 and (
            steps_taken - memory.pair_failed_at[previous, i] <= AVOID_STEPS)
        predictions.append((i, p, s_next - s_now, deviation, avoided))
    stuck = len(recent_s) > STUCK_STEPS and (
        recent_s[-1] - recent_s[-1 - STUCK_STEPS] < STUCK_PROGRESS_M)
    if not stuck:
        for allow_avoided in (False, True):
            advancing = [x for x in predictions if x[2] >= MIN_ADVANCE_M and (allow_avoided or not x[4])]
            if advancing:
                i, p, _, deviation, _ = min(
                    advancing, key=lambda x: (x[3] + max(0.0, GOOD_ADVANCE_M - x[2]), x[0]))
                return Decision(i, "advance", (float(p[0]), float(p[1])), deviation)
    # Recover: land as close as possible to a point a step ahead on the path,
    # trying something other than the primitive that just failed to progress.
    goal = path.point_at(min(s_now + LOOKAHEAD_M, path.length))
    options = [x for x in predictions if x[0] != previous and not x[4]] or predictions
    i, p, _, deviation, _ = min(options, key=lambda x: (portable_math.norm2(x[1] - goal), x[0]))
    return Decision(i, "recover", (float(p[0]), float(p[1])), deviation)
