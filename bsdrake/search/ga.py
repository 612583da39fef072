"""The genetic algorithm of paper section 3.3 (docs/ga.md): operators and one
generation step.  Pure and seeded: one numpy Generator drives every random
choice, and evaluation consumes none, so the same seed gives bit-identical
runs whatever evaluates the fitness (serial, a process pool, Dask).

A chromosome is a tuple of robot states; the operators work on its bit
string (bsdrake.robot.encoding), whose length is always a whole number of
robot states.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from bsdrake.core.scenario import GAConfig
from bsdrake.robot.encoding import BITS_PER_MODULE, chromosome_from_bits, chromosome_to_bits

Chromosome = tuple[tuple[int, ...], ...]


def random_chromosome(
    rng: np.random.Generator, modules: int, n_min: int, n_max: int, levels: int = 16
) -> Chromosome:
    """A chromosome of a uniformly random length in [n_min, n_max] and random levels."""
    q = int(rng.integers(n_min, n_max + 1))
    return tuple(tuple(int(x) for x in rng.integers(0, levels, modules)) for _ in range(q))


def initial_population(
    rng: np.random.Generator, size: int, modules: int, n_min: int, n_max: int, levels: int = 16
) -> list[Chromosome]:
    return [random_chromosome(rng, modules, n_min, n_max, levels) for _ in range(size)]


def roulette_weights(
    fitness: Sequence[float], offset: float, min_weight: float, windowing: bool = False
) -> np.ndarray:
    """F' = C - F (roulette wheel wants a maximisation); F' <= 0 gets min_weight.

    With `windowing`, C is the generation's worst finite F instead of the
    constant `offset` (the textbook remedy for weak selection pressure when
    F is small against C): the worst individual gets min_weight and the
    others their distance from it.  Non-finite F (a failed simulation) gets
    min_weight either way; when every finite F is equal, all weights are equal.
    """
    values = np.asarray(fitness, dtype=float)
    finite = np.isfinite(values)
    if windowing:
        offset = float(values[finite].max()) if finite.any() else 0.0
    weights = offset - values
    weights[~finite] = min_weight
    return np.maximum(weights, min_weight)


def roulette_select(
    rng: np.random.Generator,
    fitness: Sequence[float],
    count: int,
    offset: float,
    min_weight: float,
    windowing: bool = False,
) -> np.ndarray:
    """Indices of `count` individuals drawn with probability proportional to F'."""
    weights = roulette_weights(fitness, offset, min_weight, windowing)
    return rng.choice(len(weights), size=count, replace=True, p=weights / math.fsum(weights))


def one_point_crossover(
    rng: np.random.Generator, a: np.ndarray, b: np.ndarray, state_bits: int, n_min: int, n_max: int
) -> tuple[np.ndarray, np.ndarray, bool]:
    """One-point crossover at a random locus.

    The locus is one bit offset o in 0..state_bits-1 and a state index in
    each parent (i in a, j in b).  The children are a's head up to bit
    i*state_bits + o followed by b's tail from j*state_bits + o, and the
    other way round, so they stay whole robot states but may change length:
    q1 = i + q_b - j and q2 = j + q_a - i.  If either child would leave
    [n_min, n_max] the pair is left as it is (returns crossed=False).
    """
    qa, qb = len(a) // state_bits, len(b) // state_bits
    offset = int(rng.integers(0, state_bits))
    i, j = int(rng.integers(0, qa)), int(rng.integers(0, qb))
    q1, q2 = i + qb - j, j + qa - i
    if not (n_min <= q1 <= n_max and n_min <= q2 <= n_max):
        return a, b, False
    la, lb = i * state_bits + offset, j * state_bits + offset
    return np.concatenate([a[:la], b[lb:]]), np.concatenate([b[:lb], a[la:]]), True


def flip_bits(rng: np.random.Generator, bits: np.ndarray, probability: float, unit: str) -> np.ndarray:
    """Bit-flip mutation: each bit with P_M ("bit"), or one bit with P_M ("chromosome")."""
    if unit == "bit":
        mask = rng.random(bits.size) < probability
        return np.where(mask, 1 - bits, bits).astype(np.uint8)
    out = bits.copy()
    if rng.random() < probability:
        k = int(rng.integers(0, bits.size))
        out[k] = 1 - out[k]
    return out


def resize(
    rng: np.random.Generator,
    bits: np.ndarray,
    probability: float,
    state_bits: int,
    n_min: int,
    n_max: int,
    levels: int,
) -> np.ndarray:
    """Resizing mutation: with `probability`, delete a state at a random
    position or insert a random state at a random position (each half the
    time when both keep the length in [n_min, n_max])."""
    if rng.random() >= probability:
        return bits
    q = bits.size // state_bits
    can_delete, can_insert = q > n_min, q < n_max
    if not (can_delete or can_insert):
        return bits
    delete = can_delete and (not can_insert or rng.random() < 0.5)
    states = bits.reshape(q, state_bits)
    if delete:
        k = int(rng.integers(0, q))
        return np.delete(states, k, axis=0).reshape(-1)
    k = int(rng.integers(0, q + 1))
    new_levels = rng.integers(0, levels, state_bits // BITS_PER_MODULE)
    new_state = chromosome_to_bits([tuple(int(x) for x in new_levels)])
    return np.insert(states, k, new_state, axis=0).reshape(-1)


def next_generation(
    rng: np.random.Generator,
    population: Sequence[Chromosome],
    fitness: Sequence[float],
    ga: GAConfig,
    modules: int,
    n_min: int,
    n_max: int,
    levels: int = 16,
) -> list[Chromosome]:
    """Selection, crossover and two-fold mutation applied to the whole population.

    `fitness` gives a failed simulation inf (or its large failure value).
    With `ga.search` "random" it is a fresh draw from the first generation's
    distribution instead (the random-search baseline)."""
    size = len(population)
    if ga.search == "random":
        return initial_population(rng, size, modules, n_min, n_max, levels)
    state_bits = modules * BITS_PER_MODULE
    elite = [population[k] for k in np.argsort(np.asarray(fitness), kind="stable")[: ga.elitism]]
    chosen = roulette_select(rng, fitness, size - len(elite), ga.fitness_offset, ga.min_weight, ga.windowing)
    parents = [chromosome_to_bits(population[k]) for k in chosen]
    children: list[np.ndarray] = []
    for k in range(0, len(parents) - 1, 2):
        a, b = parents[k], parents[k + 1]
        if rng.random() < ga.crossover_probability:
            a, b, _ = one_point_crossover(rng, a, b, state_bits, n_min, n_max)
        children += [a, b]
    if len(parents) % 2:
        children.append(parents[-1])
    mutated = []
    for bits in children:
        bits = flip_bits(rng, bits, ga.mutation_probability, ga.mutation_unit)
        bits = resize(rng, bits, ga.resize_probability, state_bits, n_min, n_max, levels)
        mutated.append(chromosome_from_bits(bits, modules))
    if levels < 16:  # flipped bits may leave the state space: wrap into it
        mutated = [tuple(tuple(x % levels for x in s) for s in c) for c in mutated]
    return elite + mutated
