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
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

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


# The trial rule diagnoses only while its moves miss, so it may take fewer timeouts as evidence.
TRIAL_BROKEN_IN = 2


def broken_modules(
    window: np.ndarray, modules_per_leg: int, broken_in: int = BROKEN_IN
) -> set[tuple[int, int]]:
    """The (leg, module) of each module that timed out in `broken_in` primitives of the window."""
    counts = np.nansum(window, axis=0)
    return {divmod(int(i), modules_per_leg) for i in np.flatnonzero(counts >= broken_in)}


def overlap(broken: set[tuple[int, int]], damage: DamageMap) -> float:
    mapped = set(damage.modules)
    return len(mapped & broken) / len(mapped | broken) if broken else 0.0


def best_explained(broken: set[tuple[int, int]], maps: Sequence[DamageMap]) -> list[int]:
    """The indices of every map that explains the broken modules best (their
    overlap above MIN_OVERLAP and equal: a limp, a locked and a weak base
    module time out alike, so timeouts cannot tell their maps apart)."""
    overlaps = [overlap(broken, damage) for damage in maps]
    best = max(overlaps, default=0.0)
    return [k for k, o in enumerate(overlaps) if o == best] if best > MIN_OVERLAP else []


def diagnose(broken: set[tuple[int, int]], maps: Sequence[DamageMap]) -> int | None:
    """The index of the map that explains the broken modules best, or None."""
    best, best_overlap = None, MIN_OVERLAP
    for k, damage in enumerate(maps):
        mapped = set(damage.modules)
        overlap = len(mapped & broken) / len(mapped | broken) if broken else 0.0
        if overlap > best_overlap:
            best, best_overlap = k, overlap
    return best
