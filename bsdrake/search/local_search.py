"""Local search on module levels (ours, not the paper's; docs/ga.md), pure and seeded.

An iterated local search, `batch` candidates a round.  A walk descends
from its current point: each round draws neighbours of it that the run has
never simulated, evaluates them together (on every worker at once), and
moves to the best of them if it is better.  Neighbours come from the nearest
neighbourhood that still has unsimulated members:
  1. one module of one robot state moved one level up or down (about 60 a state);
  2. one module moved two levels;
  3. one robot state deleted (within N_min).
When `patience` neighbours in a row have not improved the walk (or none is
left), it is kicked: a round of random moves from the best point found so
far (1..max_modules modules moved by 1..max_step levels, or, with
`state_move_probability`, a varied copy of a state inserted), and the walk
goes on from the best of them, better or not.  The best point ever found is
the run's best record.

Measured on the committed 90 deg primitive (F 2.24): 4 of its 58 one-level
neighbours are better, the best 1.74, while random moves of 1-3 modules by
1-2 levels are a median 15 mm worse; and a descent of near moves alone
stops at a local optimum within a few hundred simulations (at 90 deg: 1.60
in 300), hence the kicks.

Why batches and not a first-improvement climb: a batch drawn before it is
evaluated uses every worker, and its result does not depend on which worker
finishes first, so the search is deterministic for a seed whatever the
number of workers.  The walk's state (its point, score and stall count) is
in the run's checkpoint, so a resumed run continues exactly.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Container, Iterator

import numpy as np

from bsdrake.core.scenario import LocalSearchConfig

Chromosome = tuple[tuple[int, ...], ...]

# Draws per wanted kick before giving up (every nearby move simulated already).
DRAWS_PER_KICK = 50


@dataclasses.dataclass(frozen=True)
class Walk:
    """Where the descent is: its point and score, the neighbours simulated
    since it last improved, and whether the last round was a kick."""

    point: Chromosome
    score: float
    stalled: int = 0
    kicked: bool = False


def module_moves(incumbent: Chromosome, step: int, levels: int) -> Iterator[Chromosome]:
    """Every chromosome with one module of one state moved `step` levels up or down."""
    for k, state in enumerate(incumbent):
        for module, level in enumerate(state):
            for moved in (level - step, level + step):
                if 0 <= moved < levels:
                    changed = state[:module] + (moved,) + state[module + 1 :]
                    yield incumbent[:k] + (changed,) + incumbent[k + 1 :]


def deletions(incumbent: Chromosome, n_min: int) -> Iterator[Chromosome]:
    if len(incumbent) > n_min:
        for k in range(len(incumbent)):
            yield incumbent[:k] + incumbent[k + 1 :]


def near_moves(
    rng: np.random.Generator,
    point: Chromosome,
    size: int,
    seen: Container[Chromosome],
    n_min: int,
    levels: int,
) -> list[Chromosome]:
    """Up to `size` distinct unsimulated neighbours of `point`, nearest first,
    in a random order within each neighbourhood."""
    batch: list[Chromosome] = []
    nearest = (module_moves(point, 1, levels), module_moves(point, 2, levels), deletions(point, n_min))
    for near in nearest:
        fresh = [c for c in dict.fromkeys(near) if c not in seen and c not in batch]
        for i in rng.permutation(len(fresh))[: size - len(batch)]:
            batch.append(fresh[int(i)])
        if len(batch) == size:
            break
    return batch


def _vary_state(
    rng: np.random.Generator, state: tuple[int, ...], settings: LocalSearchConfig, levels: int
) -> tuple[int, ...]:
    """The state with 1..max_modules modules moved by 1..max_step levels, up or down."""
    changed = list(state)
    count = int(rng.integers(1, min(settings.max_modules, len(state)) + 1))
    for module in rng.choice(len(state), size=count, replace=False):
        step = int(rng.integers(1, settings.max_step + 1)) * (1 if rng.random() < 0.5 else -1)
        moved = changed[module] + step
        if not 0 <= moved < levels:  # off the range: the other way
            moved = changed[module] - step
        changed[module] = int(min(max(moved, 0), levels - 1))
    return tuple(changed)


def random_move(
    rng: np.random.Generator, point: Chromosome, settings: LocalSearchConfig, n_max: int, levels: int
) -> Chromosome:
    """A kick: some modules of one state moved, or a varied copy of a state inserted."""
    states = list(point)
    k = int(rng.integers(0, len(states)))
    if len(states) < n_max and rng.random() < settings.state_move_probability:
        states.insert(k + int(rng.integers(0, 2)), _vary_state(rng, states[k], settings, levels))
    else:
        states[k] = _vary_state(rng, states[k], settings, levels)
    return tuple(states)


def kicks(
    rng: np.random.Generator,
    best: Chromosome,
    size: int,
    settings: LocalSearchConfig,
    seen: Container[Chromosome],
    n_max: int,
    levels: int,
) -> list[Chromosome]:
    """Up to `size` distinct unsimulated random moves from the best point."""
    batch: list[Chromosome] = []
    for _ in range(size * DRAWS_PER_KICK):
        if len(batch) == size:
            break
        candidate = random_move(rng, best, settings, n_max, levels)
        if candidate != best and candidate not in seen and candidate not in batch:
            batch.append(candidate)
    return batch


def step(
    rng: np.random.Generator,
    walk: Walk | None,
    evaluated: list[tuple[Chromosome, float]],
    best: tuple[Chromosome, float],
    simulated: int,
    size: int,
    settings: LocalSearchConfig,
    seen: Container[Chromosome],
    n_min: int,
    n_max: int,
    levels: int,
) -> tuple[Walk, list[Chromosome]]:
    """The walk after a round (its `evaluated` candidates and scores, of which
    `simulated` were new), and the next round's candidates.  No walk yet: it
    starts at the `best` (point, score) found so far."""
    top_point, top_score = min(evaluated, key=lambda pair: pair[1])
    if walk is None:
        walk = Walk(*best)
    elif walk.kicked or top_score < walk.score:
        walk = Walk(top_point, top_score)
    else:
        walk = dataclasses.replace(walk, stalled=walk.stalled + simulated)
    batch = (
        [] if walk.stalled >= settings.patience else near_moves(rng, walk.point, size, seen, n_min, levels)
    )
    if batch:
        return walk, batch
    return dataclasses.replace(walk, kicked=True), kicks(rng, best[0], size, settings, seen, n_max, levels)
