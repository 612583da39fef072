"""The local search (ga.search local) and the in-step swing.

The first tests are pure logic (the neighbourhoods, d_swing on hand-made
trajectories, the objective): no plant there, by design.  The rest run the
real plant: a short local search from a committed quick run improves it,
gives the same run folder on 1 and 2 workers and after Ctrl-C and resume,
and bad input is one line naming file, key and value."""

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from bsdrake.core.errors import UserError
from bsdrake.core.scenario import LocalSearchConfig, load_scenario
from bsdrake.evaluation.fitness import fitness_terms, rotation_terms, swing_mm
from bsdrake.evaluation.goals import Rotation, Translation
from bsdrake.library.damage_maps import DamageMap
from bsdrake.search import local_search
from bsdrake.search.executors import ProcessPoolBackend, SerialBackend
from bsdrake.search.runs import CHECKPOINT, EvolutionRun
from bsdrake.search.starting_points import starting_points, starting_points_from_map
from tests.conftest import run_bsdrake

# Its tests share the reference search: one test process runs them all.
pytestmark = pytest.mark.xdist_group("local_search")

ROOT = Path(__file__).resolve().parents[1]
QUICK_090 = ROOT / "studies" / "results" / "table2-quick" / "direction_090"
LOCAL = """\
ga: {search: local}
local_search: {budget: 28, batch: 4, starts: 4}
"""
RUN_FILES = ("config.yaml", "run.json", CHECKPOINT, "evaluations.jsonl", "history.csv", "best.json")


# -- pure logic ------------------------------------------------------------------


def test_the_nearest_neighbourhood_is_every_one_level_move_of_one_module():
    incumbent = ((0, 15, 7), (3, 3, 3))
    moves = list(local_search.module_moves(incumbent, 1, 16))
    assert len(moves) == 2 * 3 * 2 - 2  # 0 cannot go down, 15 cannot go up
    for move in moves:
        steps = [abs(a - b) for s, r in zip(move, incumbent, strict=True) for a, b in zip(s, r, strict=True)]
        assert sorted(steps)[-2:] == [0, 1]  # one module, one level


def test_near_moves_are_new_distinct_neighbours_nearest_first_and_seeded():
    point = ((5, 5, 5, 5),)
    near = set(local_search.module_moves(point, 1, 16))  # 8 of them
    first = local_search.near_moves(np.random.default_rng(1), point, 6, set(), 1, 16)
    assert len(first) == len(set(first)) == 6 and set(first) <= near
    assert local_search.near_moves(np.random.default_rng(1), point, 6, set(), 1, 16) == first
    # With every one-level move simulated, the two-level moves come next, then none.
    seen = near | set(first)
    second = local_search.near_moves(np.random.default_rng(2), point, 20, seen, 1, 16)
    assert set(second) == set(local_search.module_moves(point, 2, 16))
    assert local_search.near_moves(np.random.default_rng(3), point, 4, seen | set(second), 1, 16) == []


def test_the_walk_descends_and_is_kicked_from_the_best_when_it_stalls():
    settings = LocalSearchConfig(batch=4, patience=8, max_modules=2, max_step=2)
    rng = np.random.default_rng(5)
    best = (((5,) * 6,), 3.0)
    seen: set = set()

    def step(walk, evaluated, simulated):
        out = local_search.step(rng, walk, evaluated, best, simulated, 4, settings, seen, 1, 2, 16)
        seen.update(out[1])
        return out

    walk, batch = step(None, [(best[0], 3.0)], 1)  # the first local round starts at the best
    assert walk.point == best[0] and not walk.kicked and len(batch) == 4
    assert all(sum(a != b for a, b in zip(c[0], best[0][0], strict=True)) == 1 for c in batch)
    walk, batch = step(walk, [(batch[0], 2.5), (batch[1], 3.5)], 2)  # a better neighbour: the walk moves
    assert walk.point == batch[0] or walk.score == 2.5
    assert walk.stalled == 0
    for _ in range(2):  # 8 neighbours that are no better: stalled ...
        walk, batch = step(walk, [(c, 9.0) for c in batch], 4)
    assert walk.kicked and len(batch) == 4 and not set(batch) & (seen - set(batch))
    for kick in batch:  # random moves of the best: <= 2 modules by <= 2 levels, or a state inserted
        if len(kick) == 1:
            steps = [abs(a - b) for a, b in zip(kick[0], best[0][0], strict=True)]
            assert 1 <= sum(s > 0 for s in steps) <= 2 and max(steps) <= 2
    walk, batch = step(
        walk, [(batch[0], 7.0), (batch[1], 8.0)], 2
    )  # ... kicked: it goes on from the best kick
    assert walk.score == 7.0 and not walk.kicked and walk.stalled == 0


def test_deleting_a_state_is_a_near_move_within_n_min():
    incumbent = ((1,), (2,), (3,))
    assert list(local_search.deletions(incumbent, 1)) == [((2,), (3,)), ((1,), (3,)), ((1,), (2,))]
    assert list(local_search.deletions(((1,),), 1)) == []


def line(points_mm):
    return np.array(points_mm, dtype=float) / 1000.0


def test_swing_counts_a_backward_lunge_and_an_overshoot_but_not_a_clean_step():
    target = np.array([0.02, 0.0])
    clean = line([[0, 0], [5, 0.5], [12, -0.8], [20, 0.2]])
    assert math.isclose(swing_mm(clean, target), 0.8, abs_tol=1e-9)  # only across the line
    lunge = line([[0, 0], [-30, 1], [-12, 0], [20, 0]])
    assert math.isclose(swing_mm(lunge, target), math.hypot(30, 1), rel_tol=1e-12)
    overshoot = line([[0, 0], [10, 0], [28, 0], [20, 0]])
    assert math.isclose(swing_mm(overshoot, target), 8.0, rel_tol=1e-12)
    # D_path sees none of the two lunges along the line.
    for xy in (lunge, overshoot):
        terms = fitness_terms(xy, 0.0, 20.0, 1, 1)
        assert terms.d_path_mm <= 1.0 < terms.d_swing_mm
    # A turn's segment is its start point: its swing is its largest excursion.
    turn = rotation_terms(line([[0, 0], [3, 4], [1, 0]]), 10.0, 10.0, 1.745, 1, 1)
    assert math.isclose(turn.d_swing_mm, 5.0, rel_tol=1e-12) and turn.d_swing_mm == turn.d_path_mm


def test_the_swing_term_leaves_f_unchanged_at_weight_zero():
    lunge = line([[0, 0], [-30, 1], [-12, 0], [19, 0.5]])
    plain = fitness_terms(lunge, 0.0, 20.0, 2, 1, 1, 10.0)
    assert plain.objective == plain.fitness  # the same float, not a near one
    weighted = fitness_terms(lunge, 0.0, 20.0, 2, 1, 1, 10.0, swing_weight=0.25, swing_free_mm=10.0)
    assert weighted.fitness == plain.fitness
    assert math.isclose(weighted.objective, plain.fitness + 0.25 * (plain.d_swing_mm - 10.0))
    within = fitness_terms(line([[0, 0], [20, 3]]), 0.0, 20.0, 1, 1, swing_weight=0.25, swing_free_mm=10.0)
    assert within.objective == within.fitness  # a swing under the free 10 mm costs nothing


def test_a_map_start_is_the_translation_landing_nearest_the_target():
    """Pure logic: ranked by where each move lands against the 20 mm target,
    whatever it was evolved for (a hand-made map)."""
    moves = {"a0-b1": (19.0, 1.0, 0.0), "c2": (0.5, 14.0, 0.0), "d3": (2.0, 21.0, 3.0)}
    moves["e4"] = (-20.0, 0.0, 0.0)
    damage = DamageMap("leg0_limp", ((0, 0),), ("a0-b1",), moves)
    assert starting_points_from_map(damage, Translation(90.0), 2, 20.0) == [["d3"], ["c2"]]
    assert starting_points_from_map(damage, Translation(0.0), 1, 20.0) == [["a0", "b1"]]
    assert starting_points_from_map(damage, Translation(180.0), 9, 20.0)[0] == ["e4"]
    with pytest.raises(UserError, match="translations"):
        starting_points_from_map(damage, Rotation("ccw"), 1, 20.0)


def test_from_an_unknown_map_is_one_line_with_nothing_written(profile, tmp_path):
    maps = ROOT / "studies" / "results" / "robustness" / "damage_maps.yaml"
    out = tmp_path / "t"
    result = run_bsdrake(
        "table2", "--config", profile, "--directions", "90", "--from-map", maps, "leg9_limp", "--out", out
    )
    assert result.returncode == 2 and result.stderr.count("\n") == 1, result.stderr
    assert "no map named 'leg9_limp' (known: leg0_limp, " in result.stderr and not out.exists()


# -- on the plant ------------------------------------------------------------------


@pytest.fixture(scope="module")
def profile(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("profile") / "local.yaml"
    path.write_text(LOCAL)
    return path


def local_run(profile: Path, out: Path, backend_for) -> Path:
    scenario = load_scenario(profile)
    starts = starting_points([QUICK_090], EvolutionRun.open(QUICK_090).goal, 4)
    run = EvolutionRun.create(out, scenario, 90.0, 7, starts, [str(QUICK_090)])
    backend = backend_for(scenario)
    try:
        run.evolve(backend, progress=lambda line: None)
    finally:
        backend.close()
    return out


def every_file(run_dir: Path) -> dict[str, bytes]:
    return {name: (run_dir / name).read_bytes() for name in RUN_FILES}


@pytest.fixture(scope="module")
def reference(profile, tmp_path_factory) -> Path:
    """The search on one worker, uninterrupted."""
    return local_run(profile, tmp_path_factory.mktemp("serial") / "run", SerialBackend)


def test_a_short_local_search_improves_the_quick_run(reference):
    best_before = json.loads((QUICK_090 / "best.json").read_text())["record"]["fitness"]
    history = (reference / "history.csv").read_text().splitlines()[1:]
    logged = (reference / "evaluations.jsonl").read_text().splitlines()
    assert len(logged) == 28  # the budget: 4 starting points, then 6 rounds of 4
    first_round = float(history[0].split(",")[1])
    best = json.loads((reference / "best.json").read_text())["record"]
    assert math.isclose(first_round, best_before)  # the quick run's best, simulated again
    assert best["fitness"] < best_before, (best["fitness"], best_before)
    assert best["d_swing_mm"] >= best["d_path_mm"]
    info = json.loads((reference / "run.json").read_text())
    assert len(info["starts"]) == 4 and info["started_from"] == [str(QUICK_090)]


def test_two_workers_give_the_one_worker_search(profile, reference, tmp_path):
    pooled = local_run(profile, tmp_path / "run", lambda s: ProcessPoolBackend(s, 2))
    assert every_file(pooled) == every_file(reference)


def test_ctrl_c_then_resume_gives_the_uninterrupted_search(profile, reference, tmp_path):
    out = tmp_path / "run"
    command = [sys.executable, "-m", "bsdrake", "evolve", "--config", str(profile), "--direction", "90"]
    command += ["--seed", "7", "--from", str(QUICK_090), "--out", str(out), "--workers", "2"]
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def rounds() -> int:
        try:
            return json.loads((out / CHECKPOINT).read_text())["completed_generations"]
        except (OSError, ValueError):
            return 0

    deadline = time.monotonic() + 120
    while rounds() < 2 and time.monotonic() < deadline:
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130 and "Traceback" not in stderr, stderr
    assert 2 <= rounds() < 7
    resumed = run_bsdrake("evolve", "--resume", out, "--workers", "2")
    assert resumed.returncode == 0, resumed.stderr
    assert every_file(out) == every_file(reference)


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("ga: {search: annealing}\n", "ga.search = 'annealing': must be ga, random, local or hybrid"),
        ("fitness: {swing_weight: -0.5}\n", "fitness.swing_weight = -0.5: must be >= 0"),
        ("fitness: {plays: 0}\n", "fitness.plays = 0: must be 1 to 5"),
        ("fitness: {plays_score: best}\n", "fitness.plays_score = 'best': must be worst or mean"),
        (
            "fitness: {played_after: [[f0000077777777777777777777777]]}\n",
            "fitness.played_after[0] = 'f0000077777777777777777777777': each state must be 30 hex digits",
        ),
        (
            "fitness: {played_after: [[]]}\n",
            "fitness.played_after[0] = []: must have 1..fitness.n_max (6) states",
        ),
        (
            "states: {levels: 8}\nfitness: {played_after: [[f00000333333333333333333333333]]}\n",
            "fitness.played_after[0] = 'f00000333333333333333333333333': each state must be 30 hex digits, "
            "one per module, below states.levels",
        ),
        ("ga: {search: local}\nlocal_search: {budget: -10}\n", "local_search.budget = -10: must be >= 1"),
    ],
)
def test_bad_search_settings_are_one_line_errors(tmp_path, text, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    out = tmp_path / "out"
    result = run_bsdrake("evolve", "--config", path, "--direction", "90", "--from", QUICK_090, "--out", out)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert result.stderr.count("\n") == 1 and str(path) in result.stderr and fragment in result.stderr
    assert not out.exists()


def test_from_a_folder_without_records_or_of_another_goal_is_refused(profile, tmp_path):
    empty = tmp_path / "empty"
    empty.mkdir()
    (empty / "run.json").write_text('{"direction_deg": 90.0, "seed": 1}')
    cases = [
        (empty, f"{empty / 'evaluations.jsonl'}: missing; no records to start from"),
        (
            QUICK_090.parent / "direction_045",
            "run.json: direction_deg = 45.0: another goal than the search's (90 deg)",
        ),
        (tmp_path, f"{tmp_path}: not a run folder (no run.json)"),
    ]
    for folder, fragment in cases:
        out = tmp_path / "out"
        result = run_bsdrake(
            "evolve", "--config", profile, "--direction", "90", "--from", folder, "--out", out
        )
        assert result.returncode == 2 and "Traceback" not in result.stderr, result.stderr
        assert result.stderr.count("\n") == 1 and fragment in result.stderr, result.stderr
        assert not out.exists()
    ga = run_bsdrake(
        "evolve", "--profile", "quick", "--direction", "90", "--from", QUICK_090, "--out", tmp_path / "o"
    )
    assert ga.returncode == 2 and "--from: starting points are for ga.search local, not ga" in ga.stderr
    missing = run_bsdrake("evolve", "--config", profile, "--direction", "90", "--out", tmp_path / "o")
    assert missing.returncode == 2 and "give --from RUN_DIR" in missing.stderr


def test_evolve_starts_from_the_mirrored_goals_run(tmp_path):
    """With local_search.mirror a 270 deg search starts from a 90 deg run's
    best records, mirrored; the mirror image of a real primitive goes the
    mirrored way on the plant."""
    from bsdrake.robot.encoding import chromosome_from_hex, chromosome_to_hex
    from bsdrake.robot.symmetry import mirror_chromosome

    profile = tmp_path / "mirror.yaml"
    profile.write_text("ga: {search: local}\nlocal_search: {budget: 2, batch: 2, starts: 2, mirror: true}\n")
    out = tmp_path / "out"
    result = run_bsdrake(
        "evolve", "--config", profile, "--direction", "270", "--from", QUICK_090, "--out", out
    )
    assert result.returncode == 0, result.stderr
    scenario = load_scenario(profile)
    expected = [
        chromosome_to_hex(mirror_chromosome(chromosome_from_hex(c, 30, 1, 6), scenario))
        for c in starting_points([QUICK_090], EvolutionRun.open(QUICK_090).goal, 2)
    ]
    records = [json.loads(line)["record"] for line in (out / "evaluations.jsonl").read_text().splitlines()]
    assert [r["chromosome"] for r in records] == expected
    source = json.loads((QUICK_090 / "best.json").read_text())["record"]
    assert records[0]["chromosome"] == chromosome_to_hex(
        mirror_chromosome(chromosome_from_hex(source["chromosome"], 30, 1, 6), scenario)
    )
    assert source["dy_mm"] > 5.0 and records[0]["dy_mm"] < -0.5 * source["dy_mm"]  # +y mirrored is -y
