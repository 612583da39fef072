"""How the map of moves makes new candidates from its elites (pure, seeded).

MAP-Elites' variation with the project's own operators: a parent, the
best of `map.parent_tournament` elites drawn uniformly over the filled
cells (so good cells spread to their neighbours faster; 1 is Mouret and
Clune's uniform choice); with `map.crossover_probability` crossed
with another elite (the GA's one-point crossover, which may change the
length), else with `map.neighbour_probability` one module of one robot
state moved one level up or down (the local search's nearest neighbour);
then the GA's bit flips (`map.mutation_probability` per bit) and resizing
(`map.resize_probability`). A candidate already measured is drawn again.

Improvement (ours): from `map.improve_from` simulations on, with
`map.improve_probability` a candidate is instead an elite that is not good
yet (F above 3 mm, at most `map.improve_max_fitness_mm`), drawn uniformly
among those, moved by one or two nearest neighbours: MAP-Elites spreads
good cells to new cells, this improves the cells it has. Side by side from
one map of 5,230 simulations, 240 candidates each: 17 more good cells this
way, 5 with the plain variation (docs/ga.md).
"""

from __future__ import annotations

from collections.abc import Container, Sequence

import numpy as np

from bsdrake.core.scenario import Scenario
from bsdrake.robot.encoding import (
    BITS_PER_MODULE,
    chromosome_from_bits,
    chromosome_from_hex,
    chromosome_to_bits,
    chromosome_to_hex,
)
from bsdrake.search.ga import flip_bits, one_point_crossover, resize

# Draws per candidate before a round gives up on finding one not measured yet.
MAX_DRAWS = 50


def neighbour(rng: np.random.Generator, bits: np.ndarray, modules: int, levels: int) -> np.ndarray:
    """One module of one robot state moved one level up or down (within the levels)."""
    chromosome = [list(state) for state in chromosome_from_bits(bits, modules)]
    state, module = int(rng.integers(0, len(chromosome))), int(rng.integers(0, modules))
    level = chromosome[state][module]
    step = 1 if level == 0 else -1 if level == levels - 1 else int(rng.choice([-1, 1]))
    chromosome[state][module] = level + step
    return chromosome_to_bits(chromosome)


def bits_of(hex_states: Sequence[str], scenario: Scenario) -> np.ndarray:
    """An elite's chromosome (hex robot states) as the GA's bits."""
    s = scenario
    return chromosome_to_bits(
        chromosome_from_hex(
            list(hex_states), s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels
        )
    )


def improved(rng: np.random.Generator, hex_states: Sequence[str], scenario: Scenario) -> list[str]:
    """An elite moved by one or two nearest neighbours (the local search's step)."""
    modules, levels = scenario.module_count, scenario.states.levels
    bits = bits_of(hex_states, scenario)
    for _ in range(int(rng.integers(1, 3))):
        bits = neighbour(rng, bits, modules, levels)
    return chromosome_to_hex(chromosome_from_bits(bits, modules))


def child(
    rng: np.random.Generator, elites: Sequence[Sequence[str]], qualities: Sequence[float], scenario: Scenario
) -> list[str]:
    """One candidate from the elites (hex robot states each, and their qualities)."""
    s, m = scenario, scenario.map
    modules, levels, n_min, n_max = s.module_count, s.states.levels, s.fitness.n_min, s.fitness.n_max
    state_bits = modules * BITS_PER_MODULE
    drawn = rng.integers(0, len(elites), size=m.parent_tournament)
    bits = bits_of(elites[int(min(drawn, key=lambda k: (qualities[k], k)))], scenario)
    if rng.random() < m.crossover_probability:
        other = bits_of(elites[int(rng.integers(0, len(elites)))], scenario)
        bits, _, _ = one_point_crossover(rng, bits, other, state_bits, n_min, n_max)
    elif rng.random() < m.neighbour_probability:
        bits = neighbour(rng, bits, modules, levels)
    bits = flip_bits(rng, bits, m.mutation_probability, "bit")
    bits = resize(rng, bits, m.resize_probability, state_bits, n_min, n_max, levels)
    chromosome = chromosome_from_bits(bits, modules)
    if levels < 16:  # flipped bits may leave the state space: wrap into it
        chromosome = tuple(tuple(x % levels for x in state) for state in chromosome)
    return chromosome_to_hex(chromosome)


def candidates(
    rng: np.random.Generator,
    elites: Sequence[Sequence[str]],
    qualities: Sequence[float],
    count: int,
    scenario: Scenario,
    measured: Container[tuple[str, ...]],
    improvable: Sequence[Sequence[str]] = (),
) -> list[list[str]]:
    """`count` distinct candidates that are not measured yet (fewer if they
    run out); with `improvable` elites (improvement in force), each is with
    `map.improve_probability` one of those improved."""
    p = scenario.map.improve_probability if improvable else 0.0
    out: list[list[str]] = []
    seen = set()
    for _ in range(count * MAX_DRAWS):
        if len(out) == count:
            break
        if p > 0 and rng.random() < p:
            candidate = improved(rng, improvable[int(rng.integers(0, len(improvable)))], scenario)
        else:
            candidate = child(rng, elites, qualities, scenario)
        key = tuple(candidate)
        if key not in measured and key not in seen:
            seen.add(key)
            out.append(candidate)
    return out
