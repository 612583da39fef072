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

`recovery` (needs a repertoire): the adaptive rule while the library's
moves hold; once one has not, the library and the repertoire's
alternatives compete by predicted landing plus spread, with each
(previous, next) pair's move learned (`choose_recovery`).

`map` (needs a map of moves, `bsdrake map`: its cells are the library's
repertoire): any cell, so any direction and any step length the map holds;
each step the one whose expected end lands nearest a point a little ahead
on the path (`choose_map`), its expected move the map's corrected by a
Gaussian process over the errors of the moves measured so far, nearby
moves counting most (`MoveGP`, `corrected_moves`); turns for the path's
end heading.

`trial` (needs a map of moves, and maps for damaged robots beside it,
`damaged_maps:`): trial and error on the map (Cully et al. 2015). The map
in use is the intact one until the diagnosis of servo timeouts names a
damage, then that damage's map (turned onto the leg diagnosed); its moves
are the prior mean of a Gaussian process over the errors of the moves
measured since (`MoveGP`, with a share of the error common to every cell:
one play tells about all). While the last move missed its expectation by
more than the tolerance, the choice is optimistic (`choose_map`'s
`optimism_mm`: TRIAL_KAPPA GP standard deviations off each cell's cost),
and a new diagnosis may change the map; once a move is back within the
tolerance it stops exploring (`trial_exploring`).

`safe` (needs what `trial` needs): the trial rule, but risk-averse. Its GP
is the one measured across the damages (a first play on a damaged robot
misses by about 16 mm, independently of the cells beside it), and while
exploring it charges each cell SAFE_KAPPA of its standard deviations
instead of the bonus: after a miss it replays the moves it has measured
on this robot rather than try one whose landing it cannot predict.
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
# ... and the recovery rule's once a map of one limp leg is in use: its moves
# were searched on that robot, so a longer step costs little in accuracy and
# saves the steps the damage costs (with two legs limp the maps' moves
# stray, and longer steps stray further).
MAP_GOOD_ADVANCE_M = 0.015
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
    # The move a learning rule expects of it (dx_mm, dy_mm, dyaw_deg; the pose filter's).
    move: tuple[float, float, float] | None = None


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
    """What the adaptive rule has learned so far on this path.

    Beside each primitive's expected move it keeps what only the recovery
    rule reads: the move of each (previous, next) pair, how far a
    primitive's moves scatter round its expectation from one context to the
    next, and how far the moves measured so far lie from the library's."""

    moves: np.ndarray  # (n, 3): expected dx_mm, dy_mm, dyaw_deg of each primitive
    counts: np.ndarray  # (n,): observations behind each expectation (the library's counts as one)
    pair_failed_at: np.ndarray  # (n, n): step at which (previous, next) last failed; -1 never
    pair_moves: np.ndarray  # (n, n, 3): the learned move of next after previous
    pair_counts: np.ndarray  # (n, n): observations behind each pair's move
    scatter: np.ndarray  # (n, 2): sum of squared position errors [mm^2] against the expectation, count
    pair_scatter: np.ndarray  # (n, n, 2): the same against each pair's measured move
    discrepancy: np.ndarray  # (2,): sum of squared position errors [mm^2] against the library's move, count

    @classmethod
    def initial(cls, primitives: Sequence[Primitive]) -> Memory:
        n = len(primitives)
        moves = np.array([[p.dx_mm, p.dy_mm, p.yaw_deg] for p in primitives], dtype=float).reshape(n, 3)
        return cls(
            moves, np.ones(n), np.full((n, n), -1.0), np.zeros((n, n, 3)), np.zeros((n, n)), np.zeros((n, 2)),
            np.zeros((n, n, 2)), np.zeros(2),
        )  # fmt: skip

    def to_vector(self) -> np.ndarray:
        return np.concatenate([np.ravel(getattr(self, f.name)) for f in dataclasses.fields(self)])

    @classmethod
    def from_vector(cls, v: np.ndarray, n: int) -> Memory:
        v, parts, start = np.asarray(v, dtype=float), [], 0
        for shape in cls._shapes(n):
            size = int(np.prod(shape))
            parts.append(v[start : start + size].reshape(shape).copy())
            start += size
        return cls(*parts)

    @staticmethod
    def _shapes(n: int) -> list[tuple[int, ...]]:
        return [(n, 3), (n,), (n, n), (n, n, 3), (n, n), (n, 2), (n, n, 2), (2,)]

    @staticmethod
    def size(n: int) -> int:
        return sum(int(np.prod(shape)) for shape in Memory._shapes(n))


def least_learning_rate(prior_weight: float = 0.0) -> float:
    """The weight a new observation never falls below in `observe`, when
    the library's move is worth `prior_weight` observations besides."""
    return MIN_LEARNING_RATE / (1.0 + prior_weight)


def observe(
    memory: Memory,
    previous: int | None,
    index: int,
    observed: Sequence[float],
    step: int,
    trust_prior: bool = True,
    prior: Sequence[float] | None = None,
    prior_weight: float = 0.0,
    fail_tolerances: tuple[float, float] = (FAIL_TOLERANCE_MM, FAIL_TOLERANCE_DEG),
) -> Memory:
    """Learn from primitive `index` having moved `observed` (robot frame) at
    `step`, after primitive `previous` (None for the first step).  The
    prior counts as one observation, unless not `trust_prior` (the recovery
    rule's: on a changed robot the first measurement replaces it).
    `prior`, the primitive's move on the intact robot (its library move),
    is what the discrepancy is measured against (None: none is kept), and
    `prior_weight` the observations it is worth besides: the recovery rule
    gives it more when the pose it measures is noisy, and widens
    `fail_tolerances` [mm, deg], beyond which the pair (previous, index) is
    marked failed, by the noise of a measured move (`fail_tolerances_for_noise`)."""
    moves, counts, failed = memory.moves.copy(), memory.counts.copy(), memory.pair_failed_at.copy()
    pair_moves, pair_counts = memory.pair_moves.copy(), memory.pair_counts.copy()
    scatter, pair_scatter = memory.scatter.copy(), memory.pair_scatter.copy()
    discrepancy = memory.discrepancy.copy()
    observed = np.asarray(observed, dtype=float)
    error_mm, error_deg = move_error(moves[index], observed)
    if previous is not None and (error_mm > fail_tolerances[0] or error_deg > fail_tolerances[1]):
        failed[previous, index] = step
    measured = counts[index] - 1.0  # observations so far, the prior aside
    if measured >= 1:  # the scatter round an expectation already measured
        scatter[index] += (error_mm**2, 1.0)
    if prior is not None:
        discrepancy += (move_error(prior, observed)[0] ** 2, 1.0)
    weight = 1.0 / (counts[index] + 1.0 if trust_prior else measured + 1.0 + prior_weight)
    rate = max(weight, least_learning_rate(prior_weight))
    moves[index] = moves[index] + rate * (observed - moves[index])
    counts[index] += 1
    if previous is not None:  # a pair's first move starts from the primitive's expectation
        k = pair_counts[previous, index]
        if k == 0:
            pair_moves[previous, index] = memory.moves[index]
        else:
            pair_scatter[previous, index] += (move_error(pair_moves[previous, index], observed)[0] ** 2, 1.0)
        pair_rate = max(1.0 / (k + 1.0 + prior_weight), least_learning_rate(prior_weight))
        pair_moves[previous, index] += pair_rate * (observed - pair_moves[previous, index])
        pair_counts[previous, index] = k + 1
    return Memory(moves, counts, failed, pair_moves, pair_counts, scatter, pair_scatter, discrepancy)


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
    good_advance_m: float = GOOD_ADVANCE_M,
) -> Decision:
    """The adaptive rule: the next primitive, or why the robot stops.

    `recent_s` is the progress at the latest decision points, oldest first,
    ending with the current one (used to notice that the robot is stuck);
    `allowed` restricts the choice to some primitives (default: all);
    `extra_cost_m` adds to some primitives' cost (the recovery rule's spreads and trial costs);
    `good_advance_m` is the advance short of which a step is charged (the recovery rule's under a map)."""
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
                    key=lambda x: (x[3] + max(0.0, good_advance_m - x[2]) + extra.get(x[0], 0.0), x[0]),
                )
                return Decision(i, "advance", (float(p[0]), float(p[1])), deviation, _move(memory, i))
    # Recover: land as close as possible to a point a step ahead on the path,
    # trying something other than the primitive that just failed to progress.
    goal = path.point_at(min(s_now + LOOKAHEAD_M, path.length))
    options = [x for x in predictions if x[0] != previous and not x[4]] or predictions
    i, p, _, deviation, _ = min(
        options, key=lambda x: (portable_math.norm2(x[1] - goal) + extra.get(x[0], 0.0), x[0])
    )
    return Decision(i, "recover", (float(p[0]), float(p[1])), deviation, _move(memory, i))


def _move(memory: Memory, i: int) -> tuple[float, float, float]:
    return tuple(float(v) for v in memory.moves[i])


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
        if turn is None:
            return Decision(None, "reached")
        return Decision(turn[0], "turn", (float(xy[0]), float(xy[1])), move=_move(memory, turn[0]))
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
            return Decision(turn[0], "turn", (float(xy[0]), float(xy[1])), move=_move(memory, turn[0]))
    return choose_adaptive(
        memory, xy, heading_rad, path, s_now, steps_taken, previous, recent_s, allowed=translations or None
    )


# -- the recovery rule -----------------------------------------------------------

# An untried alternative's predicted move is a guess: it must look this much
# better than what is known to be chosen [m].
TRIAL_COST_M = 0.004
# A move is chosen for where it is predicted to land plus this many times
# the spread of that prediction: a move that lands 5 mm off the path every
# time beats one that lands on it on average, 15 mm either side.
SPREAD_WEIGHT = 1.0
# The least spread of a measured pair's move [mm].
PAIR_SPREAD_MM = 2.0
# The noise of a measured move per unit of pose noise: both its ends are measured.
MOVE_NOISE_PER_POSE_NOISE = math.sqrt(2.0)
# With a noisy pose, the library's move is worth (move noise / this)^2
# observations, so a few noisy measurements do not overturn it.
NOISE_REFERENCE_MM = 3.0


def fail_tolerances_for_noise(pose_noise_mm: float, heading_noise_deg: float) -> tuple[float, float]:
    """A move's tolerances [mm, deg] when the pose is measured with this
    noise: FAIL_TOLERANCE_MM and _DEG widened by twice a measured move's
    noise (both of its ends are measured)."""
    return (
        FAIL_TOLERANCE_MM + 2.0 * MOVE_NOISE_PER_POSE_NOISE * pose_noise_mm,
        FAIL_TOLERANCE_DEG + 2.0 * MOVE_NOISE_PER_POSE_NOISE * heading_noise_deg,
    )


def prior_weight_for_noise(pose_noise_mm: float) -> float:
    """The observations the library's move is worth when the pose is measured with this noise."""
    return (MOVE_NOISE_PER_POSE_NOISE * pose_noise_mm / NOISE_REFERENCE_MM) ** 2


def _rms(sum_and_count: np.ndarray) -> float | None:
    return math.sqrt(sum_and_count[0] / sum_and_count[1]) if sum_and_count[1] > 0 else None


def predictions(memory: Memory, previous: int | None, tried_floor_mm: float) -> tuple[np.ndarray, np.ndarray]:
    """Each primitive's predicted move after `previous` and its spread [mm].

    A measured primitive predicts with its expectation, spread as its moves
    have scattered between contexts (shrunk toward the discrepancy below
    by one observation's worth); a measured pair with its own move, spread
    as its own moves have scattered (shrunk toward the primitive's spread,
    never under PAIR_SPREAD_MM).  An untried one predicts with its library
    move, spread as far as the moves measured so far lie from the library's:
    the evidence of every trial is shared, so on a robot that walks as it
    was made every alternative is trusted, and on one that does not, none
    is trusted before it is tried."""
    discrepancy = max(_rms(memory.discrepancy) or 0.0, tried_floor_mm)
    moves, spreads = memory.moves.copy(), np.empty(len(memory.moves))
    for i in range(len(moves)):
        if memory.counts[i] > 1:
            total, n = memory.scatter[i]
            spreads[i] = max(math.sqrt((total + discrepancy**2) / (n + 1.0)), tried_floor_mm)
        else:
            spreads[i] = discrepancy
        if previous is not None and memory.pair_counts[previous, i] > 0:
            total, n = memory.pair_scatter[previous, i]
            moves[i] = memory.pair_moves[previous, i]
            spreads[i] = max(math.sqrt((total + spreads[i] ** 2) / (n + 1.0)), PAIR_SPREAD_MM, tried_floor_mm)
    return moves, spreads


@dataclasses.dataclass(frozen=True)
class Candidates:
    """What the recovery rule chooses among: each candidate's prior move
    (the move it is made to do: its library move, or a damage map's), which
    candidates are translations, and which of them make the library."""

    priors: np.ndarray  # (n, 3): dx_mm, dy_mm, dyaw_deg
    translations: tuple[int, ...]
    library: tuple[int, ...]

    @classmethod
    def of(cls, primitives: Sequence[Primitive], library_size: int) -> Candidates:
        """The library (the first `library_size` primitives) and, after it, its repertoire."""
        priors = np.array([[p.dx_mm, p.dy_mm, p.yaw_deg] for p in primitives], dtype=float).reshape(-1, 3)
        translations = tuple(i for i, p in enumerate(primitives) if not p.rotation)
        return cls(priors, translations, tuple(range(library_size)))

    def with_priors(self, priors: Sequence[Sequence[float]], library: Sequence[int]) -> Candidates:
        return Candidates(np.asarray(priors, dtype=float).reshape(-1, 3), self.translations, tuple(library))


def rebased(memory: Memory, priors: np.ndarray) -> Memory:
    """The memory once the prior moves change (a damage diagnosed): what was
    measured on this robot stays, what was not is expected as the new
    priors say, and the discrepancy is measured against them from now on."""
    unmeasured = memory.counts <= 1
    moves = np.where(unmeasured[:, None], np.asarray(priors, dtype=float), memory.moves)
    return dataclasses.replace(memory, moves=moves, discrepancy=np.zeros(2))


def choose_recovery(
    memory: Memory,
    candidates: Candidates,
    xy,
    heading_rad: float,
    path: PathSpec,
    s_now: float,
    steps_taken: int,
    previous: int | None = None,
    recent_s: Sequence[float] = (),
    pose_noise_mm: float = 0.0,
    heading_noise_deg: float = 0.0,
    good_advance_m: float = GOOD_ADVANCE_M,
) -> Decision:
    """The recovery rule: the adaptive rule over the library's translations
    and, once the robot has shown it is not the robot the library was made
    on, the repertoire's alternatives too (the candidates outside
    `candidates.library`: the library's mirror images and rotations, and
    other records).  `candidates.priors` are the moves they are made to do:
    the library's, or a damage map's once a damage is diagnosed.

    In the spirit of Intelligent Trial and Error: while every library move
    holds (each learned move within FAIL_TOLERANCE_MM and FAIL_TOLERANCE_DEG
    of the move it had on the intact robot, both widened by the move noise
    that `pose_noise_mm` and `heading_noise_deg` bring), only the library is used, so an intact
    robot walks as under `adaptive`.  Once one has not held, every
    translation competes with its predicted landing plus SPREAD_WEIGHT
    times its spread (`predictions`), and an untried one pays TRIAL_COST_M
    besides.  On a damaged robot a primitive's move depends on the one
    before it far more than on the intact one (the posture it leaves), so
    the rule learns pairs, prefers what it has measured, and tries an
    alternative only where what it knows is poor."""
    priors, translations = candidates.priors, list(candidates.translations)
    library = set(candidates.library)
    noise_mm = MOVE_NOISE_PER_POSE_NOISE * pose_noise_mm
    tolerances = fail_tolerances_for_noise(pose_noise_mm, heading_noise_deg)

    def held(i: int) -> bool:
        errors = move_error(priors[i], memory.moves[i])
        return all(e <= tol for e, tol in zip(errors, tolerances, strict=True))

    damaged = any(memory.counts[i] > 1 and not held(i) for i in translations if i in library)
    if not damaged:
        allowed = [i for i in translations if i in library]
        return choose_adaptive(memory, xy, heading_rad, path, s_now, steps_taken, previous, recent_s, allowed)
    moves, spreads = predictions(memory, previous, tried_floor_mm=noise_mm)
    extra = {i: SPREAD_WEIGHT * spreads[i] / 1000.0 for i in translations}
    for i in translations:
        if memory.counts[i] <= 1 and i not in library:
            extra[i] += TRIAL_COST_M
    predicted = dataclasses.replace(memory, moves=moves)
    # No stuck test: a primitive that fails to advance is learned (its pair's
    # move) and so not predicted to advance again.
    return choose_adaptive(
        predicted, xy, heading_rad, path, s_now, steps_taken, previous, (), translations, extra,
        good_advance_m,
    )  # fmt: skip


# -- the map rule ----------------------------------------------------------------

# The map rule aims at the point this far ahead along the path [m] ...
MAP_LOOKAHEAD_M = 0.020
# ... and charges a landing's distance from the path this many times more
# than its distance from that point (a step that ends on the path is what
# keeps the centre on it).
MAP_CROSS_TRACK_WEIGHT = 1.0
# ... and charges a cell's in-step swing beyond MAP_SWING_FREE_MM this much:
# the centre strays from the path within the step by about that much (0.5
# since the map of 12,000 simulations: at 0.25 one path of 28 strayed 9.5 mm
# inside a step, 4.0 at 0.5; the trial rule keeps the 0.25 it was measured with).
MAP_SWING_WEIGHT = 0.5
MAP_SWING_FREE_MM = 5.0
# What the map rule expects of a cell: its map move plus a Gaussian process
# over the errors of the moves measured so far (Cully et al.'s Intelligent
# Trial and Error: the map is the GP's prior mean). The kernel is squared
# exponential over the distance between the cells' map moves, of this
# length scale [mm] (moves alike err alike: the same legs, the same
# contacts) ...
MAP_LENGTH_SCALE_MM = 6.0
# ... the errors' prior spread [mm] (a cell played after others lands
# this far from its map move, roughly, on the intact robot) ...
MAP_ERROR_STD_MM = 3.0
# ... and a measured move's own noise [mm] (the play-to-play scatter; the
# pose noise of sensing is added to it).
MAP_MOVE_NOISE_MM = 1.0


@dataclasses.dataclass(frozen=True)
class MoveGP:
    """The Gaussian process over move errors (pure numpy: a few hundred
    cells and tens of measured moves, fixed hyperparameters, and a result
    that must not depend on an optimiser's random restarts)."""

    length_scale_mm: float = MAP_LENGTH_SCALE_MM
    error_std_mm: float = MAP_ERROR_STD_MM
    noise_std_mm: float = MAP_MOVE_NOISE_MM
    # The spread of an error every cell shares (a constant kernel beside the
    # squared exponential; the trial rule's): a damage shifts every move alike.
    shared_std_mm: float = 0.0

    @property
    def prior_std_mm(self) -> float:
        return math.hypot(self.error_std_mm, self.shared_std_mm)

    def kernel(self, a: np.ndarray, b: np.ndarray) -> np.ndarray:
        """The covariance of the errors of moves `a` (n, 2+) and `b` (k, 2+) [mm^2]."""
        d2 = ((a[:, None, :2] - b[None, :, :2]) ** 2).sum(axis=2)
        return self.error_std_mm**2 * np.exp(-0.5 * d2 / self.length_scale_mm**2) + self.shared_std_mm**2

    def log_likelihood(self, moves: np.ndarray, errors: np.ndarray) -> float:
        """The log marginal likelihood of position errors (k, 2) measured at
        moves (k, 2+), the x and y errors independent under this kernel (how
        the trial rule's hyperparameters are measured, studies/trial_gp.py)."""
        moves, errors = np.asarray(moves, dtype=float), np.asarray(errors, dtype=float)[:, :2]
        gram = self.kernel(moves, moves) + self.noise_std_mm**2 * np.eye(len(moves))
        chol = np.linalg.cholesky(gram)
        alpha = np.linalg.solve(chol.T, np.linalg.solve(chol, errors))
        fit = -0.5 * float((errors * alpha).sum())
        return fit - errors.shape[1] * (
            float(np.log(np.diag(chol)).sum()) + 0.5 * len(moves) * math.log(2 * math.pi)
        )

    def posterior(
        self, prior: np.ndarray, observed: Sequence[tuple[int, Sequence[float]]]
    ) -> tuple[np.ndarray, np.ndarray]:
        """Every cell's expected move (n, 3) and the standard deviation of
        its position [mm] (n,), given (cell, measured move) pairs."""
        prior = np.asarray(prior, dtype=float).reshape(-1, 3)
        if not observed:
            return prior.copy(), np.full(len(prior), self.prior_std_mm)
        played = np.array([i for i, _ in observed], dtype=int)
        errors = np.array([m for _, m in observed], dtype=float) - prior[played]
        kernel = self.kernel
        gram = kernel(prior[played], prior[played]) + self.noise_std_mm**2 * np.eye(len(played))
        cross = kernel(prior, prior[played])  # (n, k)
        weights = np.linalg.solve(gram, cross.T).T  # (n, k)
        variance = np.maximum(self.prior_std_mm**2 - (weights * cross).sum(axis=1), 0.0)
        return prior + weights @ errors, np.sqrt(variance)


def corrected_moves(
    prior: np.ndarray,
    observed: Sequence[tuple[int, Sequence[float]]],
    noise_std_mm: float = MAP_MOVE_NOISE_MM,
) -> np.ndarray:
    """Every cell's expected move (n, 3): the map's, corrected by the GP
    over the errors of the moves measured so far (MoveGP)."""
    return MoveGP(noise_std_mm=noise_std_mm).posterior(prior, observed)[0]


def _ends(moves: np.ndarray, xy, heading_rad: float) -> np.ndarray:
    """Where each move (n, 3+; robot frame, mm) ends from `xy` at `heading_rad` [m]."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    world = np.column_stack([c * moves[:, 0] - s * moves[:, 1], s * moves[:, 0] + c * moves[:, 1]]) / 1000.0
    return np.asarray(xy, dtype=float) + world


def choose_map(
    moves: np.ndarray,
    turns: np.ndarray,
    xy,
    heading_rad: float,
    path: PathSpec,
    s_now: float,
    steps_taken: int,
    min_move_mm: float = 5.0,
    swings_mm: np.ndarray | None = None,
    optimism_mm: np.ndarray | None = None,
    lookahead_m: float = MAP_LOOKAHEAD_M,
    swing_weight: float = MAP_SWING_WEIGHT,
) -> Decision:
    """The map rule: the step whose expected end lands nearest the point
    `lookahead_m` (MAP_LOOKAHEAD_M) ahead on the path (any direction, any length the map
    holds), charged MAP_CROSS_TRACK_WEIGHT x its distance from the path and
    `swing_weight` x its swing beyond MAP_SWING_FREE_MM (`swings_mm`,
    where the map measured them), less `optimism_mm` (the trial rule's
    upper-confidence bonus, per cell); it must advance along the path. At the end, with `end_heading_deg`, the
    turn that leaves the smallest heading error, while one improves it by
    more than half its own yaw. `moves` are the expected moves (n, 3)
    (corrected_moves), `turns` which cells are turns."""
    moves, turns = np.asarray(moves, dtype=float).reshape(-1, 3), np.asarray(turns, dtype=bool)
    if path.is_reached(xy, s_now):
        if path.end_heading_deg is None or steps_taken >= path.max_primitives or not turns.any():
            return Decision(None, "reached")
        error = _wrap(math.radians(path.end_heading_deg) - heading_rad)
        left = np.abs([_wrap(error - math.radians(m[2])) for m in moves])
        left[~turns] = np.inf
        best = int(np.argmin(left))
        if abs(error) - left[best] <= 0.5 * abs(math.radians(moves[best, 2])):
            return Decision(None, "reached")
        return Decision(best, "turn", (float(xy[0]), float(xy[1])), move=tuple(moves[best]))
    if steps_taken >= path.max_primitives:
        return Decision(None, "max_primitives")
    ends = _ends(moves, xy, heading_rad)
    target = path.point_at(min(s_now + lookahead_m, path.length))
    swing = np.zeros(len(moves)) if swings_mm is None else np.nan_to_num(np.asarray(swings_mm, dtype=float))
    cell_cost = swing_weight * np.maximum(0.0, swing - MAP_SWING_FREE_MM) / 1000.0
    if optimism_mm is not None:
        cell_cost = cell_cost - np.asarray(optimism_mm, dtype=float) / 1000.0
    best, best_cost = None, math.inf
    for i in np.flatnonzero(~turns & (np.hypot(moves[:, 0], moves[:, 1]) >= min_move_mm)):
        s_end, d_end = path.project(ends[i], near_s=s_now)
        if s_end - s_now < MIN_ADVANCE_M:
            continue
        cost = portable_math.norm2(ends[i] - target) + MAP_CROSS_TRACK_WEIGHT * d_end + cell_cost[i]
        if cost < best_cost:
            best, best_cost = int(i), cost
    if best is None:
        return Decision(None, "no_primitive_advances")
    return Decision(
        best, "advance", (float(ends[best, 0]), float(ends[best, 1])), best_cost, move=tuple(moves[best])
    )


# -- the trial-and-error rule ------------------------------------------------------

# The trial rule's GP (MoveGP): its squared-exponential length scale [mm],
# the spread of the errors local to a cell's neighbourhood and of the
# error all cells share [mm]: set for correcting a map made on the robot it
# walks on, not fitted (what the GP could learn across a damage is measured
# in studies/trial_gp.py; docs/path-following.md) ...
TRIAL_LENGTH_SCALE_MM = 6.0
TRIAL_ERROR_STD_MM = 3.0
TRIAL_SHARED_STD_MM = 3.0
# ... and while exploring, each cell's cost is lowered by this many of its
# GP standard deviations (the upper confidence bound) ...
TRIAL_KAPPA = 1.0
# The map rule's swing charge as the trial rule was measured with it.
TRIAL_SWING_WEIGHT = 0.25
# ... and, exploring with the intact map (before a damage is named), the
# rule aims this far ahead [m], half the map rule's: on a damaged robot the
# intact map's moves err in proportion to their length (measured
# with leg 0 limp: a median 7 mm for moves of 5-10 mm, 13 mm for 20-30 mm,
# 23 mm beyond), so while the evidence is thin it tries short steps.
TRIAL_EXPLORING_LOOKAHEAD_M = 0.010


# The safe rule: trial and error that, after a move missed, prefers the
# moves it has measured to the ones it has not. Its GP is the one measured
# across the damages (trial/gp.md, "all together": a cell's first play on a
# damaged robot misses its map move by 16 mm or so, nearly independently of
# the cells beside it, 3 mm of length scale, 1 mm shared) ...
SAFE_LENGTH_SCALE_MM = 3.0
SAFE_ERROR_STD_MM = 16.0
SAFE_SHARED_STD_MM = 1.0
# ... and while exploring each cell's cost is raised by this many of its
# GP standard deviations (a lower confidence bound: within a 15 mm corridor
# a first play that may miss by 16 mm is the risk, not the chance).
SAFE_KAPPA = 1.0


@dataclasses.dataclass(frozen=True)
class TrialSettings:
    """What a trial-and-error rule expects of a cell and how it weighs its
    doubt: its GP's kernel, and, while exploring, how many GP standard
    deviations come off each cell's cost (`kappa`; negative: they are added,
    a lower confidence bound)."""

    length_scale_mm: float
    error_std_mm: float
    shared_std_mm: float
    kappa: float

    def gp(self, noise_std_mm: float) -> MoveGP:
        return MoveGP(self.length_scale_mm, self.error_std_mm, noise_std_mm, self.shared_std_mm)


TRIAL = TrialSettings(TRIAL_LENGTH_SCALE_MM, TRIAL_ERROR_STD_MM, TRIAL_SHARED_STD_MM, TRIAL_KAPPA)
SAFE = TrialSettings(SAFE_LENGTH_SCALE_MM, SAFE_ERROR_STD_MM, SAFE_SHARED_STD_MM, -SAFE_KAPPA)


def trial_exploring(last_error: tuple[float, float] | None, tolerances: tuple[float, float]) -> bool:
    """Whether the trial rule explores: the last move (its (mm, deg) error
    against what was expected of it; None before one is measured) missed
    by more than `tolerances`."""
    return last_error is not None and any(e > t for e, t in zip(last_error, tolerances, strict=True))


# The trial rule leaves the map in use only once the moves made with it have
# missed by more than this many times the tolerance on average: a limp leg
# or a broken base module makes the intact map's moves miss by 15-26 mm rms
# (trial/gp.md), perturbed physics by 5-10 mm, and trying a wrong damage's
# map costs a play that misses by 15-30 mm.
TRIAL_SWITCH_FACTOR = 2.0


def trial_map(in_use: int, errors: np.ndarray, explained: Sequence[int], tolerance_mm: float) -> int:
    """The map the trial rule walks with after a move missed: `in_use` (0:
    the intact map) while the moves made with it hold on average (mean
    position error within TRIAL_SWITCH_FACTOR x `tolerance_mm`; `errors`
    (maps, 2): each map's sum of errors [mm] and count of moves made with it); otherwise the
    first of the maps the diagnosis `explained` not yet tried, or else the
    one whose moves have missed least, the intact map among them."""
    errors = np.asarray(errors, dtype=float)

    def mean(k: int) -> float:
        return errors[k, 0] / errors[k, 1] if errors[k, 1] > 0 else math.inf

    if errors[in_use, 1] > 0 and mean(in_use) <= TRIAL_SWITCH_FACTOR * tolerance_mm:
        return in_use
    untried = [k for k in explained if errors[k, 1] == 0]
    if untried:
        return int(untried[0])
    tried = [k for k in dict.fromkeys([in_use, 0, *explained]) if errors[k, 1] > 0]
    return int(min(tried, key=lambda k: (mean(k), k))) if tried else in_use


def choose_trial(
    prior: np.ndarray,
    turns: np.ndarray,
    observed: Sequence[tuple[int, Sequence[float]]],
    exploring: bool,
    xy,
    heading_rad: float,
    path: PathSpec,
    s_now: float,
    steps_taken: int,
    noise_std_mm: float = MAP_MOVE_NOISE_MM,
    swings_mm: np.ndarray | None = None,
    cautious: bool = False,
    settings: TrialSettings = TRIAL,
) -> Decision:
    """The trial rule's choice among the cells of the map in use: `prior`
    their map moves (n, 3), `observed` the (cell, measured move) pairs
    since that map came into use; the map rule's choice with the trial
    GP's expected moves and, while `exploring`, its upper-confidence bonus;
    `cautious` (exploring with the intact map, no damage named yet), a
    shorter aim besides (TRIAL_EXPLORING_LOOKAHEAD_M). `settings`: the
    trial rule's (TRIAL), or the safe rule's (SAFE: its GP, and a charge of
    SAFE_KAPPA standard deviations instead of the bonus). Where no step
    advances, the one that lands nearest the point aimed at ("recover")."""
    expected, std = settings.gp(noise_std_mm).posterior(prior, observed)
    optimism = settings.kappa * std if exploring else None
    lookahead = TRIAL_EXPLORING_LOOKAHEAD_M if exploring and cautious else MAP_LOOKAHEAD_M
    decision = choose_map(
        expected, turns, xy, heading_rad, path, s_now, steps_taken,
        swings_mm=swings_mm, optimism_mm=optimism, lookahead_m=lookahead, swing_weight=TRIAL_SWING_WEIGHT,
    )  # fmt: skip
    if decision.reason != "no_primitive_advances":
        return decision
    # Nothing advances (off the end, or turned away): recover, with the step
    # whose expected end lands nearest the point ahead, if it lands nearer than here.
    target = path.point_at(min(s_now + lookahead, path.length))
    ends = _ends(expected, xy, heading_rad)
    distance = np.array([portable_math.norm2(e - target) for e in ends])
    distance[np.asarray(turns, dtype=bool)] = np.inf
    best = int(np.argmin(distance))
    if not distance[best] < portable_math.norm2(np.asarray(xy, dtype=float) - target):
        return decision
    return Decision(best, "recover", (float(ends[best, 0]), float(ends[best, 1])), move=tuple(expected[best]))
