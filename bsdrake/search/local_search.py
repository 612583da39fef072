"""Local search on module levels (ours, not the paper's; docs/ga.md), pure and seeded.

A (1 + lambda) search with nested neighbourhoods.  The incumbent is the
best chromosome found so far; each round draws `batch` distinct neighbours
of it that the run has never simulated, evaluates them together (on every
worker at once), and the best of them replaces the incumbent if it is better.

The neighbours are drawn from the nearest neighbourhood that still has
unsimulated members, in this order:
  1. one module of one robot state moved one level up or down (about 60 a state);
  2. one module moved two levels;
  3. one robot state deleted (within N_min);
  4. random moves: 1..max_modules modules moved 1..max_step levels, or (with
     `state_move_probability`) a varied copy of a state inserted next to it.
Measured on the committed 90 deg primitive (F 2.24), 4 of its 58 one-level
neighbours are better and the best is 1.74, while random 1-3 module moves
of 1-2 levels are a median 15 mm worse: near moves first, wider ones only
once every near one is simulated.  Which neighbourhood is current follows
from what the run has simulated (its cache), so a resumed run continues
exactly.

Why (1 + lambda) and not steepest descent or a first-improvement climb:
steepest descent simulates a whole neighbourhood before each step; a
first-improvement climb is sequential, one simulation at a time.  A batch
drawn before it is evaluated uses every worker, and its result does not
depend on which worker finishes first, so the search is deterministic for a
seed whatever the number of workers.
"""

from __future__ import annotations

from collections.abc import Container, Iterator

import numpy as np

from bsdrake.core.scenario import LocalSearchConfig

Chromosome = tuple[tuple[int, ...], ...]

# Draws per wanted neighbour from the random neighbourhood before giving up.
DRAWS_PER_NEIGHBOUR = 50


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
    rng: np.random.Generator, incumbent: Chromosome, settings: LocalSearchConfig, n_max: int, levels: int
) -> Chromosome:
    """A neighbour from the random neighbourhood (4 above)."""
    states = list(incumbent)
    k = int(rng.integers(0, len(states)))
    if len(states) < n_max and rng.random() < settings.state_move_probability:
        states.insert(k + int(rng.integers(0, 2)), _vary_state(rng, states[k], settings, levels))
    else:
        states[k] = _vary_state(rng, states[k], settings, levels)
    return tuple(states)


def next_batch(
    rng: np.random.Generator,
    incumbent: Chromosome,
    size: int,
    settings: LocalSearchConfig,
    seen: Container[Chromosome],
    n_min: int,
    n_max: int,
    levels: int,
) -> list[Chromosome]:
    """`size` distinct neighbours of the incumbent that are not in `seen`,
    from the nearest neighbourhoods first (fewer only if even the random
    neighbourhood yields no new one in many draws)."""
    batch: list[Chromosome] = []
    for near in (
        module_moves(incumbent, 1, levels),
        module_moves(incumbent, 2, levels),
        deletions(incumbent, n_min),
    ):
        fresh = [c for c in dict.fromkeys(near) if c not in seen and c not in batch]
        for i in rng.permutation(len(fresh))[: size - len(batch)]:
            batch.append(fresh[int(i)])
        if len(batch) == size:
            return batch
    for _ in range((size - len(batch)) * DRAWS_PER_NEIGHBOUR):
        if len(batch) == size:
            break
        candidate = random_move(rng, incumbent, settings, n_max, levels)
        if candidate != incumbent and candidate not in seen and candidate not in batch:
            batch.append(candidate)
    return batch
