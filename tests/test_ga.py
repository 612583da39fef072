"""GA operators against their definitions in paper section 3.3 (docs/ga.md)
(pure logic on synthetic fitness values: no plant)."""

import numpy as np
import pytest

from bsdrake.core.scenario import GAConfig
from bsdrake.robot.encoding import chromosome_to_bits
from bsdrake.search import ga

MODULES = 30
STATE_BITS = 120


def random_bits(rng, q):
    return rng.integers(0, 2, q * STATE_BITS).astype(np.uint8)


def test_roulette_weights_are_c_minus_f_with_a_floor():
    w = ga.roulette_weights([10.0, 60.0, 150.0, float("nan")], offset=100.0, min_weight=1e-6)
    assert w.tolist() == pytest.approx([90.0, 40.0, 1e-6, 1e-6])


def test_windowed_weights_measure_from_the_generations_worst_finite_f():
    inf = float("inf")
    # C = 40 (the worst finite F); the failed individual is ignored for C and floored.
    w = ga.roulette_weights([10.0, 25.0, 40.0, inf], offset=100.0, min_weight=1e-6, windowing=True)
    assert w.tolist() == pytest.approx([30.0, 15.0, 1e-6, 1e-6])
    # Ties share a weight; the best two get twice the middle one's.
    w = ga.roulette_weights([5.0, 5.0, 10.0, 15.0], 100.0, 1e-6, windowing=True)
    assert w.tolist() == pytest.approx([10.0, 10.0, 5.0, 1e-6])
    # All equal (or all failed): every weight is the floor, so the wheel is uniform.
    assert ga.roulette_weights([7.0] * 4, 100.0, 1e-6, windowing=True).tolist() == [1e-6] * 4
    assert ga.roulette_weights([inf] * 3, 100.0, 1e-6, windowing=True).tolist() == [1e-6] * 3
    # Without windowing the same list keeps the paper's C - F.
    assert ga.roulette_weights([5.0, 10.0], 100.0, 1e-6).tolist() == [95.0, 90.0]


def test_windowing_raises_the_selection_pressure_over_c_100():
    fitness = [5.0, 20.0, 35.0, 50.0]
    paper = ga.roulette_weights(fitness, 100.0, 1e-6)
    window = ga.roulette_weights(fitness, 100.0, 1e-6, windowing=True)
    share = lambda w: w[0] / w.sum()  # noqa: E731
    assert share(paper) == pytest.approx(95 / 290)
    assert share(window) == pytest.approx(45 / 90)


def test_selection_frequency_is_proportional_to_f_prime():
    rng = np.random.default_rng(0)
    fitness = [10.0, 40.0, 70.0, 95.0]
    draws = 200_000
    picks = ga.roulette_select(rng, fitness, draws, offset=100.0, min_weight=1e-6)
    observed = np.bincount(picks, minlength=4) / draws
    expected = np.array([90, 60, 30, 5]) / 185
    assert observed == pytest.approx(expected, abs=0.005)


def test_individuals_at_or_above_c_are_almost_never_selected():
    rng = np.random.default_rng(1)
    picks = ga.roulette_select(rng, [20.0, 100.0, 500.0], 100_000, 100.0, 1e-6)
    assert np.count_nonzero(picks != 0) < 5


def test_crossover_children_are_head_plus_tail_at_one_locus():
    rng = np.random.default_rng(2)
    a, b = random_bits(rng, 3), random_bits(rng, 2)
    for _ in range(200):
        state = rng.bit_generator.state
        c1, c2, crossed = ga.one_point_crossover(rng, a, b, STATE_BITS, 1, 6)
        replay = np.random.default_rng()
        replay.bit_generator.state = state
        offset = int(replay.integers(0, STATE_BITS))
        i, j = int(replay.integers(0, 3)), int(replay.integers(0, 2))
        assert crossed
        la, lb = i * STATE_BITS + offset, j * STATE_BITS + offset
        assert np.array_equal(c1, np.concatenate([a[:la], b[lb:]]))
        assert np.array_equal(c2, np.concatenate([b[:lb], a[la:]]))
        assert len(c1) % STATE_BITS == 0 and len(c2) % STATE_BITS == 0
        assert len(c1) + len(c2) == len(a) + len(b)  # no bit lost or made up


def test_crossover_is_skipped_when_a_child_would_leave_the_bounds():
    rng = np.random.default_rng(3)
    a, b = random_bits(rng, 6), random_bits(rng, 6)
    skipped = crossed = 0
    for _ in range(500):
        c1, c2, did = ga.one_point_crossover(rng, a, b, STATE_BITS, 1, 6)
        if did:
            crossed += 1
            assert 1 <= len(c1) // STATE_BITS <= 6 and 1 <= len(c2) // STATE_BITS <= 6
        else:
            skipped += 1
            assert c1 is a and c2 is b  # the pair is left as it is
    # With two 6-state parents q1 = i + 6 - j and q2 = j + 6 - i, so only
    # i == j keeps both children within 6 states: 1 pair in 6 crosses.
    assert crossed / 500 == pytest.approx(1 / 6, abs=0.05) and skipped + crossed == 500


def test_bit_flip_rate_per_bit():
    rng = np.random.default_rng(4)
    bits = np.zeros(1_000_000, dtype=np.uint8)
    flipped = ga.flip_bits(rng, bits, 0.005, "bit")
    assert flipped.mean() == pytest.approx(0.005, rel=0.05)


def test_bit_flip_rate_per_chromosome():
    rng = np.random.default_rng(5)
    changed = [
        int(ga.flip_bits(rng, np.zeros(240, dtype=np.uint8), 0.3, "chromosome").sum()) for _ in range(20_000)
    ]
    assert set(changed) <= {0, 1}
    assert np.mean(changed) == pytest.approx(0.3, abs=0.01)


def test_resize_keeps_whole_states_and_bounds():
    rng = np.random.default_rng(6)
    lengths = []
    for q in (1, 3, 6):
        for _ in range(2000):
            bits = random_bits(rng, q)
            out = ga.resize(rng, bits, 1.0, STATE_BITS, 1, 6, 16)
            assert out.size % STATE_BITS == 0
            q2 = out.size // STATE_BITS
            assert 1 <= q2 <= 6 and abs(q2 - q) == 1
            lengths.append((q, q2))
    assert {(1, 2), (3, 2), (3, 4), (6, 5)} <= set(lengths)
    assert (1, 0) not in lengths and (6, 7) not in lengths


def test_resize_deletes_a_state_or_inserts_one_without_touching_the_rest():
    rng = np.random.default_rng(7)
    bits = random_bits(rng, 3)
    states = bits.reshape(3, STATE_BITS)
    for _ in range(200):
        out = ga.resize(rng, bits, 1.0, STATE_BITS, 1, 6, 16).reshape(-1, STATE_BITS)
        rows = [tuple(r) for r in out]
        originals = [tuple(r) for r in states]
        if len(rows) == 2:
            assert any(rows == originals[:k] + originals[k + 1 :] for k in range(3))
        else:
            assert any(rows[:k] + rows[k + 1 :] == originals for k in range(4))


def test_resize_rate():
    rng = np.random.default_rng(8)
    bits = random_bits(rng, 3)
    changed = sum(ga.resize(rng, bits, 0.2, STATE_BITS, 1, 6, 16).size != bits.size for _ in range(20_000))
    assert changed / 20_000 == pytest.approx(0.2, abs=0.01)


def test_next_generation_keeps_size_and_bounds_and_is_seeded():
    cfg = GAConfig(
        population=11, crossover_probability=0.8, mutation_probability=0.02, resize_probability=0.3
    )
    pop = ga.initial_population(np.random.default_rng(9), 11, MODULES, 1, 6)
    fitness = list(np.linspace(5, 80, 11))
    runs = []
    for _ in range(2):
        rng = np.random.default_rng(10)
        p = pop
        for _ in range(30):
            p = ga.next_generation(rng, p, fitness, cfg, MODULES, 1, 6)
            assert len(p) == 11
            assert all(1 <= len(c) <= 6 and all(len(s) == MODULES for s in c) for c in p)
            assert all(0 <= x < 16 for c in p for s in c for x in s)
        runs.append(p)
    assert runs[0] == runs[1]


def test_elitism_copies_the_best_and_none_by_default():
    pop = ga.initial_population(np.random.default_rng(11), 8, MODULES, 1, 6)
    fitness = [50, 40, 3, 60, 70, 80, 90, 99]
    elite = ga.next_generation(np.random.default_rng(12), pop, fitness, GAConfig(elitism=2), MODULES, 1, 6)
    assert elite[0] == pop[2] and elite[1] == pop[1]
    paper = GAConfig()
    assert paper.elitism == 0


def test_selection_drives_the_population_toward_low_fitness():
    """A toy objective (number of set bits) minimised by the real operators."""
    cfg = GAConfig(population=30, mutation_probability=0.002, resize_probability=0.0, fitness_offset=75.0)
    rng = np.random.default_rng(13)
    pop = ga.initial_population(rng, 30, MODULES, 1, 1)

    def score(p):
        return [float(chromosome_to_bits(c).sum()) for c in p]

    start = np.mean(score(pop))
    for _ in range(40):
        pop = ga.next_generation(rng, pop, score(pop), cfg, MODULES, 1, 1)
    assert np.mean(score(pop)) < start - 10


def test_random_search_draws_every_generation_from_the_first_generations_distribution():
    """Pure logic: the `random` baseline's samples, with a fixed seed, pass a
    chi-square test for uniform lengths in [N_min, N_max] and uniform levels,
    and ignore the fitness (no selection)."""
    config = GAConfig(population=55, search="random")
    rng = np.random.default_rng(12)
    population = ga.initial_population(rng, 55, MODULES, 1, 6)
    lengths, levels = [], []
    for _ in range(200):
        population = ga.next_generation(rng, population, [1.0] + [500.0] * 54, config, MODULES, 1, 6)
        lengths += [len(c) for c in population]
        levels += [x for c in population[:5] for s in c for x in s]

    def chi_square(values, categories):
        counts = np.bincount(values, minlength=categories + 1)[-categories:]
        expected = len(values) / categories
        return float(((counts - expected) ** 2 / expected).sum())

    assert chi_square(lengths, 6) < 20.5  # df 5, p = 0.001
    assert chi_square(np.array(levels) + 1, 16) < 37.7  # df 15, p = 0.001
    assert 3.3 < np.mean(lengths) < 3.7  # the mean of uniform 1..6 is 3.5, however good F = 1 was
