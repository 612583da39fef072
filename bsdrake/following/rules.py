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

`heading` (needs rotation primitives; without them it is `adaptive`): the
adaptive rule for the translations, plus heading control with the
rotations.  Where the path runs straight ahead, before each step it finds
the translation whose direction is closest to the path's direction; if the
robot would have to turn by more than HEADING_DEADBAND_DEG (and more than
TURN_FRACTION of a rotation's expected yaw) to align it, it turns (the rotation that leaves the smallest
error) instead of stepping.  On a bend it does not turn: that would only
chase the path's own curvature.  So the drift of the translations is corrected as it builds up,
and a path between the 8 directions is walked straight instead of in a
zig-zag.  At the end, if the path sets `end_heading_deg`, it turns until
the heading is within half a turn of it.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from bsdrake.core import portable_math
from bsdrake.core.planar import move_error, predicted_pose
from bsdrake.following.paths import PathSpec
from bsdrake.library.primitives import Primitive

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


STOP_REASONS = ("advance", "reached", "no_primitive_advances", "max_primitives", "recover", "turn")
# The heading rule turns when the heading error exceeds this fraction of a turn,
# and only where the path runs straight: its direction STRAIGHT_AHEAD_M ahead
# within STRAIGHT_TOLERANCE_DEG of its direction here.
TURN_FRACTION = 0.6
# ... and never for less than this: smaller errors cost fewer steps to walk
# with than to turn away (each turn also moves the robot a little).
HEADING_DEADBAND_DEG = 8.0
STRAIGHT_AHEAD_M = 0.06
STRAIGHT_TOLERANCE_DEG = 15.0


def predicted_position(xy, heading_rad: float, primitive: Primitive) -> np.ndarray:
    return predicted_pose(xy, heading_rad, (primitive.dx_mm, primitive.dy_mm, primitive.yaw_deg))[0]


def _progress(xy, path: PathSpec, s_now: float | None) -> float:
    return path.project(xy)[0] if s_now is None else s_now


def choose_primitive(
    xy,
    heading_rad: float,
    path: PathSpec,
    primitives: Sequence[Primitive],
    steps_taken: int = 0,
    s_now: float | None = None,
) -> Decision:
    """The paper's rule (Fig. 5): the next primitive, or why the robot stops.

    `s_now` is the robot's progress along the path [m] (default: the
    closest point of the whole path, as for an open path at the start).
    Only translations are candidates: the paper's rule chooses among its 8
    directions (a turn's small drift would otherwise "advance" with almost
    no deviation)."""
    s_now = _progress(xy, path, s_now)
    if path.is_reached(xy, s_now):
        return Decision(None, "reached")
    if steps_taken >= path.max_primitives:
        return Decision(None, "max_primitives")
    best: Decision | None = None
    for i, primitive in enumerate(primitives):
        if primitive.rotation:
            continue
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
        return cls(
            v[: 3 * n].reshape(n, 3).copy(),
            v[3 * n : 4 * n].copy(),
            v[4 * n : 4 * n + n * n].reshape(n, n).copy(),
        )

    @staticmethod
    def size(n: int) -> int:
        return 4 * n + n * n


def observe(
    memory: Memory,
    previous: int | None,
    index: int,
    observed: Sequence[float],
    step: int,
    trust_prior: bool = True,
) -> Memory:
    """Learn from primitive `index` having moved `observed` (robot frame) at
    `step`, after primitive `previous` (None for the first step).  The
    prior counts as one observation, unless not `trust_prior` (the recovery
    rule's: on a changed robot the first measurement replaces it)."""
    moves, counts, failed = memory.moves.copy(), memory.counts.copy(), memory.pair_failed_at.copy()
    error_mm, error_deg = move_error(moves[index], observed)
    if previous is not None and (error_mm > FAIL_TOLERANCE_MM or error_deg > FAIL_TOLERANCE_DEG):
        failed[previous, index] = step
    measured = counts[index] - 1.0  # observations so far, the prior aside
    rate = max(1.0 / (counts[index] + 1.0 if trust_prior else measured + 1.0), MIN_LEARNING_RATE)
    moves[index] = moves[index] + rate * (np.asarray(observed, dtype=float) - moves[index])
    counts[index] += 1
    return Memory(moves, counts, failed)


def choose_adaptive(
    memory: Memory,
    xy,
    heading_rad: float,
    path: PathSpec,
    s_now: float,
    steps_taken: int,
    previous: int | None = None,
    recent_s: Sequence[float] = (),
    allowed: Sequence[int] | None = None,
    extra_cost_m: dict[int, float] | None = None,
) -> Decision:
    """The adaptive rule: the next primitive, or why the robot stops.

    `recent_s` is the progress at the latest decision points, oldest first,
    ending with the current one (used to notice that the robot is stuck);
    `allowed` restricts the choice to some primitives (default: all);
    `extra_cost_m` adds to some primitives' cost (the recovery rule's untried ones)."""
    extra = extra_cost_m or {}
    if path.is_reached(xy, s_now):
        return Decision(None, "reached")
    if steps_taken >= path.max_primitives:
        return Decision(None, "max_primitives")
    predictions = []
    for i in range(len(memory.moves)) if allowed is None else allowed:
        p, _ = predicted_pose(xy, heading_rad, memory.moves[i])
        s_next, deviation = path.project(p, near_s=s_now)
        avoided = (
            previous is not None
            and memory.pair_failed_at[previous, i] >= 0
            and (steps_taken - memory.pair_failed_at[previous, i] <= AVOID_STEPS)
        )
        predictions.append((i, p, s_next - s_now, deviation, avoided))
    stuck = len(recent_s) > STUCK_STEPS and (recent_s[-1] - recent_s[-1 - STUCK_STEPS] < STUCK_PROGRESS_M)
    if not stuck:
        for allow_avoided in (False, True):
            advancing = [x for x in predictions if x[2] >= MIN_ADVANCE_M and (allow_avoided or not x[4])]
            if advancing:
                i, p, _, deviation, _ = min(
                    advancing,
                    key=lambda x: (x[3] + max(0.0, GOOD_ADVANCE_M - x[2]) + extra.get(x[0], 0.0), x[0]),
                )
                return Decision(i, "advance", (float(p[0]), float(p[1])), deviation)
    # Recover: land as close as possible to a point a step ahead on the path,
    # trying something other than the primitive that just failed to progress.
    goal = path.point_at(min(s_now + LOOKAHEAD_M, path.length))
    options = [x for x in predictions if x[0] != previous and not x[4]] or predictions
    i, p, _, deviation, _ = min(
        options, key=lambda x: (portable_math.norm2(x[1] - goal) + extra.get(x[0], 0.0), x[0])
    )
    return Decision(i, "recover", (float(p[0]), float(p[1])), deviation)


def _wrap(angle_rad: float) -> float:
    return math.remainder(angle_rad, 2 * math.pi)


def path_direction(path: PathSpec, s: float) -> float:
    """The direction [rad] of the path around arc length s, looking ahead."""
    a = path.point_at(min(s, path.length - 1e-6))
    b = path.point_at(min(s + LOOKAHEAD_M, path.length))
    if portable_math.norm2(b - a) < 1e-9:
        b, a = path.point_at(path.length), path.point_at(max(path.length - LOOKAHEAD_M, 0.0))
    return math.atan2(b[1] - a[1], b[0] - a[0])


def _best_turn(memory: Memory, rotations: Sequence[int], error_rad: float) -> tuple[int, float] | None:
    """The rotation that leaves the smallest heading error, if one reduces it
    by more than (1 - TURN_FRACTION) of its own yaw; (index, error after)."""
    best = None
    for i in rotations:
        yaw = math.radians(memory.moves[i][2])
        after = abs(_wrap(error_rad - yaw))
        if abs(error_rad) - after > (1.0 - TURN_FRACTION) * abs(yaw) and (best is None or after < best[1]):
            best = (i, after)
    return best


def choose_heading(
    memory: Memory,
    primitives: Sequence[Primitive],
    xy,
    heading_rad: float,
    path: PathSpec,
    s_now: float,
    steps_taken: int,
    previous: int | None = None,
    recent_s: Sequence[float] = (),
) -> Decision:
    """The heading rule: turn when that aligns a translation with the path
    (or, at the end, the robot with `path.end_heading_deg`); else adapt."""
    rotations = [i for i, p in enumerate(primitives) if p.rotation]
    translations = [i for i, p in enumerate(primitives) if not p.rotation]
    if not rotations:
        return choose_adaptive(memory, xy, heading_rad, path, s_now, steps_taken, previous, recent_s)
    if path.is_reached(xy, s_now):
        if path.end_heading_deg is None or steps_taken >= path.max_primitives:
            return Decision(None, "reached")
        turn = _best_turn(memory, rotations, _wrap(math.radians(path.end_heading_deg) - heading_rad))
        return Decision(None, "reached") if turn is None else Decision(turn[0], "turn", tuple(xy))
    if steps_taken >= path.max_primitives:
        return Decision(None, "max_primitives")
    direction = path_direction(path, s_now)
    ahead = path_direction(path, s_now + STRAIGHT_AHEAD_M)
    if abs(_wrap(ahead - direction)) > math.radians(STRAIGHT_TOLERANCE_DEG):
        # On a bend turning would chase the path's own curvature: walk it.
        return choose_adaptive(
            memory,
            xy,
            heading_rad,
            path,
            s_now,
            steps_taken,
            previous,
            recent_s,
            allowed=translations or None,
        )
    errors = [
        _wrap(direction - heading_rad - math.atan2(memory.moves[i][1], memory.moves[i][0]))
        for i in translations
    ]
    if errors:
        error = min(errors, key=abs)
        limit = max(
            math.radians(HEADING_DEADBAND_DEG),
            TURN_FRACTION * min(abs(math.radians(memory.moves[i][2])) for i in rotations),
        )
        turn = _best_turn(memory, rotations, error) if abs(error) > limit else None
        if turn is not None:
            return Decision(turn[0], "turn", (float(xy[0]), float(xy[1])))
    return choose_adaptive(
        memory, xy, heading_rad, path, s_now, steps_taken, previous, recent_s, allowed=translations or None
    )


# -- the recovery rule -----------------------------------------------------------

# An untried alternative's predicted move is a guess: it must look this much
# better than what is known to be chosen [m].
TRIAL_COST_M = 0.004


def choose_recovery(
    memory: Memory,
    primitives: Sequence[Primitive],
    library_size: int,
    xy,
    heading_rad: float,
    path: PathSpec,
    s_now: float,
    steps_taken: int,
    previous: int | None = None,
    recent_s: Sequence[float] = (),
) -> Decision:
    """The recovery rule: the adaptive rule over the library's translations
    and, once the robot has shown it is not the robot the library was made
    on, the repertoire's alternatives too (`primitives` after the first
    `library_size`: the library's mirror images and rotations, and other
    records).

    In the spirit of Intelligent Trial and Error: while every library move
    holds (each learned move within FAIL_TOLERANCE_MM and FAIL_TOLERANCE_DEG
    of the move it had on the intact robot), only the library is used, so an
    intact robot walks as under `adaptive`.  Once one has not held, every
    alternative competes: a tried one with the move it was measured to make,
    an untried one with its move on the intact robot and TRIAL_COST_M added.
    So alternatives are tried, measured and re-ranked as the walk goes on,
    and those the damage spares take over."""
    priors = np.array([[p.dx_mm, p.dy_mm, p.yaw_deg] for p in primitives], dtype=float)
    translations = [i for i, p in enumerate(primitives) if not p.rotation]
    tolerances = (FAIL_TOLERANCE_MM, FAIL_TOLERANCE_DEG)

    def held(i: int) -> bool:
        errors = move_error(priors[i], memory.moves[i])
        return all(e <= tol for e, tol in zip(errors, tolerances, strict=True))

    damaged = any(memory.counts[i] > 1 and not held(i) for i in translations if i < library_size)
    if not damaged:
        allowed = [i for i in translations if i < library_size]
        return choose_adaptive(memory, xy, heading_rad, path, s_now, steps_taken, previous, recent_s, allowed)
    extra = {i: TRIAL_COST_M for i in translations if memory.counts[i] <= 1 and i >= library_size}
    return choose_adaptive(
        memory, xy, heading_rad, path, s_now, steps_taken, previous, recent_s, translations, extra
    )
