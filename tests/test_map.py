"""The map of moves (bsdrake map, bsdrake.mapping) and the map rule
(--selection map): pure logic on made-up records and cells where the test
says so, the rest on the plant."""

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.record import EvaluationRecord
from bsdrake.following.paths import path_from_data
from bsdrake.following.rules import MoveGP, choose_map, corrected_moves
from bsdrake.mapping.archive import MoveArchive
from bsdrake.mapping.seeding import image_of, seeds_from_records
from bsdrake.robot.symmetry import symmetric_move
from tests.conftest import run_bsdrake

pytestmark = pytest.mark.xdist_group("map")

ROOT = Path(__file__).resolve().parents[1]
RUNS = ROOT / "studies" / "results" / "table2-quick" / "direction_000"


def made_up_record(digits: str, move, n_states: int = 1, swing: float = 5.0) -> EvaluationRecord:
    """A record no simulation made (pure logic): `digits` for each state, and its move."""
    return EvaluationRecord(
        0.0, [digits] * n_states, n_states, 1.0, 1.0, 0.0, n_states - 1, 0, move[0], move[1], move[2],
        2, 1.0, [], False, d_swing_mm=swing,
    )  # fmt: skip


def test_seeds_from_made_up_records_fill_each_symmetric_images_cell():
    """Pure logic (a made-up log): a record's ten images (five turns, each
    mirrored too) land in the cells of its move turned and mirrored, and per
    cell the best-ranked record is the seed."""
    scenario = load_scenario()
    archive = MoveArchive(scenario.map)
    across = made_up_record("0123456789abcdef0123456789abcd", (10.0, 5.0, 1.0))
    worse = made_up_record("fedcba9876543210fedcba98765432", (10.0, 5.0, 1.0), n_states=2)
    seeds = seeds_from_records([worse, across], scenario, archive)
    images = [(turned, mirrored) for mirrored in (False, True) for turned in range(5)]
    expected = {archive.cell_of(symmetric_move((10.0, 5.0, 1.0), t, m, 5)) for t, m in images}
    assert len(expected) == 10 and len(seeds) == 10  # the worse record is nobody's seed
    assert {tuple(image_of(across.chromosome, t, m, scenario)) for t, m in images} == set(map(tuple, seeds))
    # Each seed's own move, measured, would land in the cell it was chosen for.
    along = made_up_record("00000000000000000000000000000f", (20.0, 0.0, 0.0))
    cells = {archive.cell_of(symmetric_move((20.0, 0.0, 0.0), t, m, 5)) for t, m in images}
    assert len(seeds_from_records([along], scenario, archive)) == len(cells) == 5  # its mirror is itself
    off_home = made_up_record("11111111111111111111111111111f", (20.0, 0.0, 0.0))
    off_home.n_off_home = 2
    assert seeds_from_records([off_home], scenario, archive) == []


def test_the_archive_keeps_each_cells_best_and_counts_what_the_map_is_judged_by():
    """Pure logic (made-up measurements)."""
    archive = MoveArchive(load_scenario().map)

    def measurement(move, fitness, quality=None):
        return {"chromosome": ["0" * 30], "move": list(move), "fitness": fitness,
                "quality": fitness if quality is None else quality, "n_off_home": 0}  # fmt: skip

    assert archive.add(measurement((20.1, 0.1, 0.0), 4.0))
    assert not archive.add(measurement((20.3, 0.3, 0.0), 5.0))  # the same cell, worse
    assert archive.add(measurement((20.3, 0.3, 0.0), 2.0))
    assert archive.add(measurement((0.5, 0.2, 10.5), 7.0))  # a turn
    assert not archive.add(measurement((60.0, 0.0, 0.0), 1.0))  # off the map
    assert not archive.add({**measurement((10.0, 0.0, 0.0), 1.0), "n_off_home": 1})
    st = archive.stats()
    assert (st["step_cells"], st["good_step_cells"], st["turn_cells"]) == (1, 1, 1)
    assert st["qd_score"] == pytest.approx((30 - 2.0) + (30 - 7.0))
    assert st["largest_turns_deg"] == [10.5, 10.5]


def test_improvement_moves_only_elites_not_yet_good_by_one_or_two_neighbours():
    """Pure logic (made-up elites, no plant): the improvable elites are the
    counted steps with F above 3 mm up to map.improve_max_fitness_mm, and an
    improved candidate is one of them with one or two module levels moved by
    one; at probability 0 the candidates are those of plain MAP-Elites."""
    from bsdrake.mapping import variation
    from bsdrake.robot.encoding import chromosome_from_hex

    scenario = load_scenario(overrides={"map": {"improve_probability": 1.0}})
    archive = MoveArchive(scenario.map)
    for digits, move, fitness in (
        ("1", (20.1, 0.1, 0.0), 2.0),  # good already
        ("7", (0.1, 20.1, 0.0), 4.0),  # to improve
        ("9", (-20.1, 0.1, 0.0), 7.0),  # too poor to improve
        ("5", (3.0, 0.1, 0.0), 4.0),  # too short to count
    ):
        archive.add({"chromosome": [digits * 30], "move": list(move), "fitness": fitness,
                     "quality": fitness, "n_off_home": 0})  # fmt: skip
    assert [m["chromosome"] for m in archive.improvable(5.0)] == [["7" * 30]]
    elites = [m["chromosome"] for _, m in archive.elites()]
    qualities = [m["quality"] for _, m in archive.elites()]
    improvable = [m["chromosome"] for m in archive.improvable(5.0)]
    made = variation.candidates(np.random.default_rng(3), elites, qualities, 12, scenario, set(), improvable)
    s = scenario
    for candidate in made:
        (state,) = chromosome_from_hex(candidate, s.module_count, s.fitness.n_min, s.fitness.n_max, 16)
        moved = [level - 7 for level in state if level != 7]
        assert 1 <= len(moved) <= 2 and all(abs(d) == 1 for d in moved), candidate
    plain = load_scenario()
    assert variation.candidates(np.random.default_rng(3), elites, qualities, 6, plain, set(), improvable) == (
        variation.candidates(np.random.default_rng(3), elites, qualities, 6, plain, set())
    )


def test_cells_are_binned_as_pyribs_bins_them():
    """Pure logic: the archive's own binning (fast, for the seeding) is pyribs'."""
    import random

    archive = MoveArchive(load_scenario().map)
    rng = random.Random(7)
    for _ in range(2000):
        move = (rng.uniform(-39.9, 39.9), rng.uniform(-39.9, 39.9), rng.uniform(-19, 19))
        cell = archive.cell_of(move)
        if cell.kind == "step":
            index = int(archive.steps.index_of_single(list(move[:2])))
            assert (cell.i, cell.j) == tuple(int(v) for v in np.unravel_index(index, archive.steps.dims))
        else:
            assert cell.i == int(archive.turns.index_of_single([move[2]]))


def test_the_map_rule_takes_the_cell_that_aims_at_the_path():
    """Pure logic (made-up cells): a line at 30 deg, no Table 2 direction,
    and a ring of 20 mm moves every 10 deg: the rule takes the 30 deg one,
    and once the 30 deg move is measured 4 mm short to the left, it takes
    the neighbour that the correction says now lands nearest."""
    moves = np.array(
        [[20 * math.cos(math.radians(a)), 20 * math.sin(math.radians(a)), 0.0] for a in range(0, 360, 10)]
    )
    turns = np.zeros(len(moves), dtype=bool)
    line = path_from_data({"path": {"type": "line", "length": 0.2, "heading_deg": 30}}, "<test>")
    decision = choose_map(moves, turns, np.zeros(2), 0.0, line, 0.0, 0)
    assert decision.index == 3 and decision.reason == "advance"
    # A heading of 20 deg: the 10 deg move (robot frame) aims along 30 deg.
    assert choose_map(moves, turns, np.zeros(2), math.radians(20), line, 0.0, 0).index == 1
    drifted = [(3, (moves[3, 0] - 2.0, moves[3, 1] + 3.5, 0.0))]  # 30 deg lands left of the line
    expected = corrected_moves(moves, drifted)
    assert np.allclose(expected[18], moves[18], atol=1e-6)  # a move far away keeps its map move
    # One measurement at the cell itself: the GP's weight s^2 / (s^2 + noise^2).
    gp = MoveGP()
    weight = gp.error_std_mm**2 / (gp.error_std_mm**2 + gp.noise_std_mm**2)
    assert np.allclose(expected[3] - moves[3], weight * np.array([-2.0, 3.5, 0.0]))
    # The measured cell's spread falls most, its neighbour's less, a far cell's not at all.
    _, spread = gp.posterior(moves, drifted)
    assert spread[3] < spread[2] < spread[18] == pytest.approx(gp.error_std_mm)
    assert choose_map(expected, turns, np.zeros(2), 0.0, line, 0.0, 0).index == 2
    # Of two cells that land alike, the one that swings less inside its step.
    twins = np.array([moves[3], moves[3] + [0.3, 0.0, 0.0]])
    assert choose_map(twins, turns[:2], np.zeros(2), 0.0, line, 0.0, 0).index == 0
    assert (
        choose_map(twins, turns[:2], np.zeros(2), 0.0, line, 0.0, 0, swings_mm=np.array([20.0, 4.0])).index
        == 1
    )
    # A map whose only move goes backwards: nothing advances.
    stuck = choose_map(moves[21:22], turns[:1], np.zeros(2), 0.0, line, 0.0, 0)
    assert stuck.index is None and stuck.reason == "no_primitive_advances"


def test_the_map_rule_turns_to_the_end_heading_at_the_end_and_stops_there():
    """Pure logic (made-up cells): two turns of +-10 deg and a step."""
    moves = np.array([[20.0, 0.0, 0.0], [0.5, 0.0, 10.0], [0.5, 0.0, -10.0]])
    turns = np.array([False, True, True])
    line = path_from_data(
        {"path": {"type": "line", "length": 0.05, "heading_deg": 0}, "end_heading_deg": 25}, "<test>"
    )
    at_end = np.array([0.05, 0.0])
    assert choose_map(moves, turns, at_end, 0.0, line, 0.05, 3).index == 1
    assert choose_map(moves, turns, at_end, math.radians(40), line, 0.05, 3).index == 2
    assert choose_map(moves, turns, at_end, math.radians(22), line, 0.05, 3).reason == "reached"


def write_profile(tmp_path: Path) -> Path:
    profile = tmp_path / "tiny.yaml"
    profile.write_text("map: {cell_mm: 8.0, max_seeds: 3, batch: 3, simulations: 3}\n")
    return profile


def map_files(out: Path) -> dict:
    """Every file of a map folder, but the command and commit its map.yaml records."""
    import yaml

    names = (
        "config.yaml",
        "seeds.json",
        "moves.jsonl",
        "map.json",
        "cells.csv",
        "map.md",
        "heatmap.svg",
        "qd.svg",
    )
    files = {n: (out / n).read_bytes() for n in names}
    library = yaml.safe_load((out / "map.yaml").read_text())
    assert library["map"].pop("command").startswith("bsdrake map") and library["map"].pop("commit")
    return {**files, "map.yaml": library}


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """A tiny map on 1 worker (the real plant): 3 seeds from a committed run, 3 searched."""
    tmp = tmp_path_factory.mktemp("map")
    out = tmp / "one"
    result = run_bsdrake(
        "map", "--config", write_profile(tmp), "--from", RUNS, "--out", out, "--workers", "1"
    )
    assert result.returncode == 0, result.stderr
    return tmp, out


def test_a_map_on_1_and_2_workers_is_the_same_byte_for_byte(reference, tmp_path):
    tmp, one = reference
    two = tmp_path / "two"
    result = run_bsdrake(
        "map", "--config", write_profile(tmp), "--from", RUNS, "--out", two, "--workers", "2"
    )
    assert result.returncode == 0, result.stderr
    assert map_files(two) == map_files(one)
    lines = (one / "moves.jsonl").read_text().splitlines()
    assert len(lines) == 6 and [json.loads(x)["origin"] for x in lines] == ["seed"] * 3 + ["search"] * 3
    assert (one / "heatmap.png").stat().st_size > 10_000 and (one / "qd.png").stat().st_size > 10_000


def test_ctrl_c_then_resume_gives_the_same_map(reference, tmp_path):
    tmp, one = reference
    out = tmp_path / "cut"
    profile = str(write_profile(tmp))
    command = [sys.executable, "-m", "bsdrake", "map", "--config", profile, "--from", str(RUNS),
               "--out", str(out), "--workers", "1"]  # fmt: skip
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and not (
        (out / "moves.jsonl").exists() and (out / "moves.jsonl").read_text().count("\n") >= 3
    ):
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130 and "Traceback" not in stderr and "--resume" in stderr, stderr
    again = run_bsdrake("map", "--config", write_profile(tmp), "--from", RUNS, "--out", out)
    assert again.returncode == 2 and "--resume" in again.stderr
    resumed = run_bsdrake("map", "--resume", "--out", out, "--workers", "1")
    assert resumed.returncode == 0, resumed.stderr
    assert map_files(out) == map_files(one)


def test_a_killed_worker_is_replaced_and_the_map_does_not_change(reference, tmp_path):
    import os

    tmp, one = reference
    out, profile = tmp_path / "killed", str(write_profile(tmp))
    command = [sys.executable, "-m", "bsdrake", "map", "--config", profile, "--from", str(RUNS),
               "--out", str(out), "--workers", "2"]  # fmt: skip
    process = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)

    def workers() -> list[int]:
        try:
            children = Path(f"/proc/{process.pid}/task/{process.pid}/children").read_text().split()
        except OSError:
            return []
        lines = {pid: Path(f"/proc/{pid}/cmdline").read_text(errors="ignore") for pid in children}
        return [
            int(p)
            for p, line in lines.items()
            if "multiprocessing" in line and "resource_tracker" not in line
        ]

    deadline = time.monotonic() + 120
    while time.monotonic() < deadline and len(workers()) < 2:
        time.sleep(0.05)
    time.sleep(1.0)  # into the first round
    os.kill(workers()[0], signal.SIGKILL)
    _, stderr = process.communicate(timeout=300)
    assert process.returncode == 0, stderr
    assert map_files(out) == map_files(one)


def test_improvement_taken_on_resume_gives_the_map_made_with_it_from_the_start(reference, tmp_path):
    """On the plant: the tiny map resumed with map.improve_* from its 6th
    simulation on is byte for byte the map made with them from the start;
    a resume that changes anything else, or reaches back into rounds
    already simulated, is one line, exit 2, and leaves the map as it was."""
    import shutil

    tmp, one = reference
    improve = tmp_path / "improve.yaml"
    improve.write_text("map: {improve_probability: 1.0, improve_max_fitness_mm: 1000.0, improve_from: 6}\n")
    resumed = tmp_path / "resumed"
    shutil.copytree(one, resumed)
    for text, fragment in (
        ("map: {cell_mm: 4.0}\n", "changes map.cell_mm: 8.0 -> 4.0"),
        ("map: {improve_probability: 1.0, improve_from: 5}\n", "map.improve_from = 5: the map holds 6"),
    ):
        bad = tmp_path / "bad.yaml"
        bad.write_text(text)
        result = run_bsdrake("map", "--resume", "--out", resumed, "--config", bad, "--simulations", "9")
        assert result.returncode == 2 and "Traceback" not in result.stderr, result.stderr
        (line,) = result.stderr.strip().splitlines()
        assert str(bad) in line and fragment in line
        assert map_files(resumed) == map_files(one)
    result = run_bsdrake(
        "map", "--resume", "--out", resumed, "--config", improve, "--simulations", "9", "--workers", "1"
    )
    assert result.returncode == 0, result.stderr
    assert "improvement from simulation 6 on" in result.stdout + result.stderr
    whole = tmp_path / "whole"
    result = run_bsdrake(
        "map", "--config", write_profile(tmp), "--config", improve, "--from", RUNS, "--out", whole,
        "--simulations", "9", "--workers", "1",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    assert map_files(resumed) == map_files(whole) != map_files(one)
    lines = (whole / "moves.jsonl").read_text().splitlines()
    improved = [json.loads(x)["chromosome"] for x in lines[6:]]
    elites = {tuple(json.loads(x)["chromosome"]) for x in lines[:6]}
    assert len(improved) == 3 and not elites & {tuple(c) for c in improved}


def test_the_map_file_is_a_library_that_follow_takes(reference, tmp_path):
    """On the plant: the tiny map's file is read as a library (its robot
    applied) and walked with the map rule, which stops once nothing advances."""
    from bsdrake.library.primitives import library_scenario, load_library, load_repertoire

    _, one = reference
    library = one / "map.yaml"
    assert load_library(library) and len(load_repertoire(library)) >= 1
    assert library_scenario(library) == {}  # made on the default robot
    line = tmp_path / "line.yaml"
    line.write_text("path: {type: line, length: 0.04, heading_deg: 0}\nmax_primitives: 4\n")
    result = run_bsdrake(
        "follow",
        "--path",
        line,
        "--library",
        library,
        "--selection",
        "map",
        "--out",
        tmp_path / "f",
        "--json",
    )
    assert result.returncode == 0, result.stderr
    outcome = json.loads(result.stdout)
    assert outcome["selection"] == "map" and outcome["steps"] >= 1


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("map: {cell_mm: 0}\n", "map.cell_mm = 0"),
        ("map: {max_move_mm: -5}\n", "map.max_move_mm = -5"),
        ("map: {cel_mm: 2}\n", "map.cel_mm = 2: unknown key"),
        ("map: {batch: 0}\n", "map.batch = 0"),
        ("map: {neighbour_probability: 1.5}\n", "map.neighbour_probability = 1.5"),
        ("map: {improve_probability: -0.1}\n", "map.improve_probability = -0.1"),
        ("map: {improve_max_fitness_mm: 2.0}\n", "map.improve_max_fitness_mm = 2.0: must be > 3"),
        ("map: {improve_from: -1}\n", "map.improve_from = -1"),
    ],
)
def test_bad_map_keys_are_one_line_errors(tmp_path, text, fragment):
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    result = run_bsdrake("map", "--config", bad, "--out", tmp_path / "m")
    assert result.returncode == 2 and "Traceback" not in result.stderr, result.stderr
    (line,) = result.stderr.strip().splitlines()
    assert str(bad) in line and fragment in line
    assert not (tmp_path / "m").exists()


def test_a_corrupt_map_folder_is_one_line_naming_the_file(reference, tmp_path):
    import shutil

    _, one = reference
    for name, text in (("map.json", "{not json"), ("moves.jsonl", "garbage\n" * 6)):
        out = tmp_path / name
        shutil.copytree(one, out)
        (out / name).write_text(text)
        result = run_bsdrake("map", "--resume", "--out", out)
        assert result.returncode == 2 and "Traceback" not in result.stderr, result.stderr
        assert str(out / name) in result.stderr and len(result.stderr.strip().splitlines()) == 1


def test_cells_of_the_committed_map_repeat_their_moves_on_its_robot():
    """On the plant: three cells of studies/results/map (drawn with a fixed
    seed), measured again on the map's own robot, move as the map says
    within 1 mm and end at HOME; the file's fitness is their F."""
    import random

    import yaml

    from bsdrake.evaluation.evaluator import Evaluator
    from bsdrake.mapping.map_run import measure_task

    folder = ROOT / "studies" / "results" / "map"
    library = yaml.safe_load((folder / "map.yaml").read_text())
    cells = random.Random(3).sample(library["repertoire"], 3)
    evaluator = Evaluator(load_scenario(folder / "config.yaml"))
    for cell in cells:
        again = measure_task(evaluator, cell["chromosome"])
        assert math.dist(again["move"][:2], (cell["dx_mm"], cell["dy_mm"])) <= 1.0, cell
        assert again["n_off_home"] == 0 and again["fitness"] == pytest.approx(cell["fitness"], abs=1e-3)
