"""The trial-and-error rule on the map (--selection trial) and the maps of
damaged robots it walks with: pure logic on made-up cells and maps where
the test says so, the rest on the plant with the committed maps."""

import json
import math
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import yaml

from bsdrake.core.errors import ConfigError
from bsdrake.core.scenario import load_scenario, scenario_to_dict
from bsdrake.following.paths import path_from_data
from bsdrake.following.rules import SAFE, TRIAL, MoveGP, choose_trial, trial_exploring
from bsdrake.library.move_maps import MoveMap, library_move_maps
from bsdrake.library.primitives import Primitive, library_yaml
from bsdrake.mapping.archive import Cell
from bsdrake.mapping.seeding import image_of, seeds_from_elites
from bsdrake.robot.symmetry import symmetric_move
from tests.conftest import run_bsdrake

pytestmark = pytest.mark.xdist_group("trial")

ROOT = Path(__file__).resolve().parents[1]
TRIAL_LIBRARY = ROOT / "studies" / "results" / "robustness" / "trial" / "primitives.yaml"


def ring(angles_deg, length_mm: float = 20.0) -> np.ndarray:
    return np.array([[length_mm * math.cos(math.radians(a)), length_mm * math.sin(math.radians(a)), 0.0]
                     for a in angles_deg])  # fmt: skip


def test_the_shared_error_carries_one_play_to_every_cell():
    """Pure logic (made-up moves): with the trial GP a cell far from the one
    measured takes the share of its error that every cell has in common;
    the map rule's GP (no shared part) leaves it as the map says."""
    moves = ring(range(0, 360, 30))
    played = [(0, (moves[0, 0] - 6.0, moves[0, 1] + 0.0, 0.0))]  # 6 mm short
    local = MoveGP().posterior(moves, played)[0]
    shared = TRIAL.gp(1.0).posterior(moves, played)[0]
    far = 6  # 180 deg away: 40 mm from the cell measured
    assert local[far] == pytest.approx(moves[far], abs=1e-6)
    gp = TRIAL.gp(1.0)
    expected_share = gp.shared_std_mm**2 / (gp.prior_std_mm**2 + gp.noise_std_mm**2)
    assert shared[far, 0] - moves[far, 0] == pytest.approx(-6.0 * expected_share, rel=1e-6)
    # The cell measured learns the most, and its spread falls below every other's.
    spread = gp.posterior(moves, played)[1]
    assert abs(shared[0, 0] - moves[0, 0]) > abs(shared[far, 0] - moves[far, 0])
    assert spread[0] == spread.min() < spread[far] < gp.prior_std_mm


def test_exploring_while_the_last_move_missed():
    """Pure logic: before a move is measured, and once one lands within the
    tolerances, the rule does not explore."""
    assert not trial_exploring(None, (5.0, 3.0))
    assert not trial_exploring((4.9, 2.9), (5.0, 3.0))
    assert trial_exploring((5.1, 0.0), (5.0, 3.0)) and trial_exploring((0.0, 3.5), (5.0, 3.0))


def test_while_exploring_the_rule_tries_the_cell_least_known():
    """Pure logic (made-up cells): on a line at 30 deg, cells at 40 and 20 deg
    land equally far from the path; a cell at 60 deg has been played and
    moved as the map says, so the 40 deg cell, its neighbour, is known
    better than the 20 deg one. Exploiting, the rule takes the first of
    the two (index 0, 40 deg); exploring, the upper confidence bound takes
    the less known 20 deg cell."""
    moves = ring([40.0, 20.0, 60.0])
    turns = np.zeros(3, dtype=bool)
    line = path_from_data({"path": {"type": "line", "length": 0.2, "heading_deg": 30}}, "<test>")
    played = [(2, tuple(moves[2]))]
    args = (np.zeros(2), 0.0, line, 0.0, 0)
    exploit = choose_trial(moves, turns, played, False, *args)
    explore = choose_trial(moves, turns, played, True, *args)
    assert exploit.index == 0 and explore.index == 1
    assert exploit.reason == explore.reason == "advance"


def test_after_a_miss_the_safe_rule_replays_a_move_it_has_measured():
    """Pure logic (made-up cells): on a line at 30 deg, a cell at 30 deg that
    the map says lands on the path, and a cell at 40 deg played once, which
    landed 3 mm short of its map move. Not exploring, both rules take the
    30 deg cell (expected on the path). Exploring, the trial rule's bonus
    keeps the unknown 30 deg cell, while the safe rule's charge of a first
    play's spread (16 mm) takes the 40 deg cell, whose move it has measured."""
    moves = ring([30.0, 40.0])
    turns = np.zeros(2, dtype=bool)
    line = path_from_data({"path": {"type": "line", "length": 0.2, "heading_deg": 30}}, "<test>")
    played = [
        (
            1,
            (
                moves[1, 0] - 3.0 * math.cos(math.radians(40)),
                moves[1, 1] - 3.0 * math.sin(math.radians(40)),
                0.0,
            ),
        )
    ]
    args = (np.zeros(2), 0.0, line, 0.0, 1)
    for settings in (TRIAL, SAFE):
        assert choose_trial(moves, turns, played, False, *args, settings=settings).index == 0
    assert choose_trial(moves, turns, played, True, *args).index == 0
    chosen = choose_trial(moves, turns, played, True, *args, settings=SAFE)
    assert chosen.index == 1 and chosen.reason == "advance"
    # Its expected move is the one measured, not the map's.
    assert math.hypot(chosen.move[0] - played[0][1][0], chosen.move[1] - played[0][1][1]) < 0.1


def made_up_cell(direction: float, chromosome: str, move) -> Primitive:
    return Primitive(direction, (chromosome,), *move, from_initial=tuple(move), swing_mm=3.0)


def test_a_map_turned_onto_another_leg_moves_its_damage_and_its_moves():
    """Pure logic (a made-up map of leg 0 limp): turned by two legs, the damage
    is leg 2's, each chromosome is played by the legs two on, and each move
    is turned by 144 deg."""
    scenario = load_scenario()
    chromosome = "0123456789abcdef0123456789abcd"
    base = MoveMap(
        "leg0_limp", tuple((0, m) for m in range(6)), (made_up_cell(0.0, chromosome, (20.0, 1.0, 2.0)),)
    )
    turned = base.turned(2, scenario)
    assert turned.name == "leg0_limp@leg+2" and turned.modules == tuple((2, m) for m in range(6))
    cell = turned.cells[0]
    assert cell.chromosome == tuple(image_of([chromosome], 2, False, scenario))
    assert (cell.dx_mm, cell.dy_mm, cell.yaw_deg) == pytest.approx(
        symmetric_move((20.0, 1.0, 2.0), 2, False, 5)
    )
    assert cell.direction_deg == pytest.approx(144.0)
    assert base.turned(5, scenario) is base


def test_a_map_seeds_another_with_its_turns_then_its_steps_spread():
    """Pure logic (made-up elites)."""
    elites = [(Cell("step", i, 0), {"chromosome": [f"s{i}"]}) for i in range(10)]
    elites += [(Cell("turn", i, 0), {"chromosome": [f"t{i}"]}) for i in range(2)]
    assert seeds_from_elites(elites, 0) == [["t0"], ["t1"]] + [[f"s{i}"] for i in range(10)]
    assert seeds_from_elites(elites, 6) == [["t0"], ["t1"], ["s0"], ["s2"], ["s5"], ["s7"]]


def test_the_committed_trial_library_names_a_map_for_every_class_turned_onto_every_leg():
    scenario = load_scenario()
    maps = library_move_maps(TRIAL_LIBRARY, scenario)
    names = {m.name.split("@")[0] for m in maps}
    classes = yaml.safe_load((ROOT / "studies" / "worlds" / "damage_classes.yaml").read_text())["worlds"]
    assert names == {w["name"] for w in classes}
    assert len(maps) == 5 * len(names)
    assert all(len(m.cells) >= 100 for m in maps)
    assert {m.modules[0][0] for m in maps if m.name.startswith("leg0_limp")} == set(range(5))


@pytest.mark.parametrize(
    "entry, key, message",
    [
        ("[{name: a, modules: [[0, 0]], map: nowhere.yaml}]", "damaged_maps[0].map", "no such map file"),
        ("[{name: a, modules: [[7, 0]], map: x.yaml}]", "damaged_maps[0].modules[0]", "expected [leg 0..4"),
        ("[{name: a, modules: [[0, 0]], map: x.yaml, legs: 2}]", "damaged_maps[0].legs", "unknown key"),
        ("[{modules: [[0, 0]], map: x.yaml}]", "damaged_maps[0].name", "missing"),
        ("{a: 1}", "damaged_maps", "expected a non-empty list"),
    ],
)
def test_bad_damaged_maps_are_named(tmp_path, entry, key, message):
    library = tmp_path / "lib.yaml"
    cell = made_up_cell(0.0, "0" * 30, (20.0, 0.0, 0.0))
    (tmp_path / "x.yaml").write_text(library_yaml([cell], {}, [cell]))
    library.write_text(library_yaml([cell], {}, [cell]) + f"damaged_maps: {entry}\n")
    with pytest.raises(ConfigError) as error:
        library_move_maps(library, load_scenario())
    assert error.value.key == key and message in str(error.value)
    # On the command line: one line naming the file and key, exit 2, before any simulation.
    path = tmp_path / "line.yaml"
    path.write_text("path: {type: line, length: 0.04, heading_deg: 0}\n")
    done = run_bsdrake("follow", "--path", str(path), "--library", str(library), "--selection", "trial",
                       "--out", str(tmp_path / "out"))  # fmt: skip
    assert done.returncode == 2 and "Traceback" not in done.stderr
    assert done.stderr.strip().count("\n") == 0 and str(library) in done.stderr and key in done.stderr


WORLDS = """\
worlds:
  - name: nominal
  - name: leg2_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}]}
"""


def test_a_trial_run_is_the_same_on_1_and_2_workers_and_after_ctrl_c_and_resume(tmp_path):
    """On the plant, with the committed maps: 2 worlds x 1 path. A run on 2
    workers stopped by Ctrl-C after its first run file, then resumed on 1
    worker, ends with the files of a run on 2 workers uninterrupted; with
    leg 2 limp the diagnosis picks the leg-0 map turned onto leg 2."""
    (tmp_path / "worlds.yaml").write_text(WORLDS)
    (tmp_path / "line.yaml").write_text(
        "path: {type: line, length: 0.04, heading_deg: 90}\nmax_primitives: 10\n"
    )

    def command(out, *extra):
        return ["robustness", "--library", str(TRIAL_LIBRARY), "--paths", str(tmp_path / "line.yaml"),
                "--worlds", str(tmp_path / "worlds.yaml"), "--out", str(out), "--selection", "trial",
                *extra]  # fmt: skip

    def outputs(out):
        files = {"robustness.csv": (out / "robustness.csv").read_bytes()}
        return files | {p.name: p.read_bytes() for p in sorted((out / "runs").glob("*.json"))}

    whole = run_bsdrake(*command(tmp_path / "whole", "--workers", "2"))
    assert whole.returncode == 0, whole.stderr
    cut = tmp_path / "cut"
    process = subprocess.Popen([sys.executable, "-m", "bsdrake", *command(cut, "--workers", "2")],
                               stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)  # fmt: skip
    deadline = time.monotonic() + 120
    while not list((cut / "runs").glob("*.json")) and time.monotonic() < deadline:
        time.sleep(0.05)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode in (0, 130) and "Traceback" not in stderr, stderr
    resumed = run_bsdrake(*command(cut, "--workers", "1", "--resume"))
    assert resumed.returncode == 0, resumed.stderr
    assert outputs(cut) == outputs(tmp_path / "whole")
    limp = json.loads((cut / "runs" / "leg2_limp__line__trial.json").read_text())
    assert limp["result"]["diagnosis"] == "leg0_limp@leg+2" and limp["result"]["reached"]
    assert any(row["move_error_mm"] is not None for row in limp["decisions"])


def test_adaptation_counts_the_plays_from_the_first_wrong_move_to_one_within_tolerance():
    """Pure logic (a made-up decision log)."""
    from bsdrake.robustness.adaptation import adaptation

    def log(errors):
        return [{"move_error_mm": e, "move_error_deg": 0.0 if e is not None else None, "t_s": 1.5 * k}
                for k, e in enumerate(errors)]  # fmt: skip

    assert adaptation(log([None, 2.0, 3.0]), (5.0, 3.0)) is None
    assert adaptation(log([None, 2.0, 12.0, 9.0, 4.0, 20.0]), (5.0, 3.0)) == (2, 3.0)
    assert adaptation(log([None, 12.0, 9.0]), (5.0, 3.0)) == (1, 1.5)  # never back: to the end


def test_worlds_are_told_apart_by_what_is_wrong_in_them():
    from bsdrake.robustness.worlds import World, damage_kind

    base = load_scenario()
    intact = scenario_to_dict(base)

    def world(**changes):
        return World("w", {**intact, **changes}, "named")

    limp = {"leg": 2, "module": "all", "mode": "limp"}
    assert damage_kind(world(), base) == "intact"
    assert damage_kind(world(robot={**intact["robot"], "friction": 0.4}), base) == "physics"
    assert damage_kind(world(sensing={**intact["sensing"], "pose_noise_mm": 3.0}), base) == "sensing"
    assert damage_kind(world(faults=[limp]), base) == "limp leg"
    assert damage_kind(world(faults=[{"leg": 1, "module": 0, "mode": "locked"}]), base) == "module"
    assert damage_kind(world(faults=[limp, {**limp, "leg": 4}]), base) == "several"
    noisy = world(faults=[limp], sensing={**intact["sensing"], "pose_noise_mm": 3.0})
    assert damage_kind(noisy, base) == "several"


def test_maps_the_timeouts_cannot_tell_apart_are_all_candidates():
    """Pure logic (made-up maps): a limp, a locked and a weak base module
    time out alike, so all three explain a timing-out base module equally;
    a whole leg limp is explained by its own map alone."""
    from bsdrake.following.diagnosis import best_explained
    from bsdrake.library.damage_maps import DamageMap

    maps = [DamageMap(name, modules, (), {}) for name, modules in (
        ("leg0_limp", tuple((0, m) for m in range(6))),
        ("leg0_base_limp", ((0, 0),)), ("leg0_base_locked", ((0, 0),)), ("leg0_base_weak", ((0, 0),)),
        ("legs_0_and_1_limp", tuple((leg, m) for leg in (0, 1) for m in range(6))),
    )]  # fmt: skip
    assert best_explained({(0, 0)}, maps) == [1, 2, 3]
    assert best_explained({(0, m) for m in range(6)}, maps) == [0]
    assert best_explained({(3, 2)}, maps) == []


def test_the_map_walked_with_is_the_one_whose_moves_missed_least():
    """Pure logic (made-up errors): a map whose moves hold on average stays in
    use after one miss; one that misses goes for an untried map the diagnosis
    names, and once all are tried, for the one that missed least, the
    intact map among them."""
    from bsdrake.following.rules import trial_map

    errors = np.zeros((4, 2))
    errors[0] = (2.0 * 5 + 9.0, 6)  # the intact map: five good moves and one miss
    assert trial_map(0, errors, [2], 5.0) == 0
    errors[0] = (20.0 + 25.0, 2)  # the intact map misses by 20-25 mm
    assert trial_map(0, errors, [], 5.0) == 0  # nothing else to try
    assert trial_map(0, errors, [2, 3], 5.0) == 2
    errors[2] = (30.0, 2)  # map 2 misses by 15 mm: its twin 3 is untried
    assert trial_map(2, errors, [2, 3], 5.0) == 3
    errors[3] = (50.0, 2)
    assert trial_map(3, errors, [2, 3], 5.0) == 2  # 15 mm against 25 and 22.5
    errors[0] = (12.0, 4)  # the intact map, judged afresh
    assert trial_map(3, errors, [2, 3], 5.0) == 0
