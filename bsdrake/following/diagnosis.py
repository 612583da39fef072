"""Diagnosis of damage from the module state machines, as pure functions.

A module whose servo cannot reach its set point never settles, so every
step that commands it somewhere new ends on the step timeout with it still
MOVING (the sequencer's `unsettled_modules`).  On the intact robot a module
times out now and then, when a leg is held by contact (measured with the
robust library: the +x leg's base module in about half the primitives, no
other module in more than a quarter).  A limp or locked module times out in
nearly every primitive.  So a module is diagnosed broken when it timed out
in at least BROKEN_IN of the last WINDOW primitives (not counting those
that time it out on the intact robot too, when the maps file says which
do: `DamageMaps.intact_timeouts`), and the robot is
diagnosed with the damage map whose broken modules overlap the diagnosed
ones most (their Jaccard index above MIN_OVERLAP), if any.  The diagnosis
is made again after every primitive, so it follows a damage that appears
or spreads on the way.

Timeouts alone mislead where the physics differs from the one the maps and
the intact timeouts were measured in: with more friction or weaker servos
an intact base module is held by contact far more often.  So the timeouts
only nominate a map: the map the timeouts match, the one in use and the
robot-wide maps (a damage of every module, such as servos weak
everywhere, which timeouts cannot locate) compete by how well their
moves explain the moves measured over the same window, and the best is
taken, and kept, only while it explains them better than the intact
robot's moves do (`explaining`).
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from bsdrake.core.planar import move_error
from bsdrake.library.damage_maps import DamageMap

WINDOW = 4
BROKEN_IN = 3
MIN_OVERLAP = 0.5


def pushed(
    window: np.ndarray, unsettled: Sequence[float], expected: Sequence[bool] | None = None
) -> np.ndarray:
    """The window (WINDOW x modules, oldest row first) with one more
    primitive's timeouts: 1 where a module timed out at least once, and
    NaN (no evidence either way) where `expected`: the intact robot's
    same primitive times that module out too."""
    flags = (np.asarray(unsettled, dtype=float) > 0).astype(float)
    if expected is not None:
        flags[np.asarray(expected, dtype=bool)] = np.nan
    return np.vstack([window[1:], flags])


# Measured moves: (candidate played, its move dx_mm, dy_mm, dyaw_deg).
Moves = Sequence[tuple[int, Sequence[float]]]


def squared_error(observed: Moves, priors) -> float:
    """The sum of squared position errors [mm^2] of `priors` (per candidate:
    dx_mm, dy_mm, dyaw_deg) against the measured moves `observed`
    ((candidate played, its move), the window's)."""
    priors = np.asarray(priors, dtype=float)
    return float(sum(move_error(priors[i], move)[0] ** 2 for i, move in observed))


def explaining(observed: Moves, options: Sequence[tuple[int, object]], intact) -> int | None:
    """Of `options` ((key, priors), in order of preference), the key of the
    one that explains the measured moves best (`squared_error`, the first of
    equals) if it explains them better than the `intact` priors do; None
    if none does, or nothing is measured yet."""
    if not observed:
        return None
    best = min(options, key=lambda o: squared_error(observed, o[1]), default=None)
    if best is None or squared_error(observed, best[1]) >= squared_error(observed, intact):
        return None
    return best[0]


def robot_wide(damage: DamageMap, module_count: int) -> bool:
    """Whether a map's damage covers every module (servos weak everywhere,
    say): timeouts cannot locate it, so it is judged by its moves alone."""
    return len(set(damage.modules)) >= module_count


def broken_modules(window: np.ndarray, modules_per_leg: int) -> set[tuple[int, int]]:
    """The (leg, module) of each module that timed out in BROKEN_IN primitives of the window."""
    counts = np.nansum(window, axis=0)
    return {divmod(int(i), modules_per_leg) for i in np.flatnonzero(counts >= BROKEN_IN)}


def diagnose(broken: set[tuple[int, int]], maps: Sequence[DamageMap], module_count: int = 30) -> int | None:
    """The index of the located map (not `robot_wide`) that explains the broken modules best, or None."""
    best, best_overlap = None, MIN_OVERLAP
    for k, damage in enumerate(maps):
        if robot_wide(damage, module_count):
            continue
        mapped = set(damage.modules)
        overlap = len(mapped & broken) / len(mapped | broken) if broken else 0.0
        if overlap > best_overlap:
            best, best_overlap = k, overlap
    return best
