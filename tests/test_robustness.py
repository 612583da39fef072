"""A library across worlds on the real plant: the robustness command gives
the same files on 1 and 2 workers and after Ctrl-C and --resume; the
recovery rule walks an intact robot as the adaptive rule does and tries its
repertoire when a leg is limp; worlds files with mistakes are one line."""

import hashlib
import json
import math
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bsdrake.core.errors import UserError
from bsdrake.core.scenario import load_scenario
from bsdrake.library.builder import symmetric_variants
from bsdrake.library.primitives import library_yaml, load_library
from tests.conftest import run_bsdrake

# Its tests share the reference run: one test process runs them all.
pytestmark = pytest.mark.xdist_group("robustness")

ROOT = Path(__file__).resolve().parents[1]
C30 = ROOT / "studies" / "results" / "table2-paper-c30" / "primitives.yaml"


def _study(name: str):
    """A script of studies/ (or of studies/experiments/) as a module."""
    import importlib.util

    file = ROOT / "studies" / f"{name}.py"
    file = file if file.exists() else ROOT / "studies" / "experiments" / f"{name}.py"
    spec = importlib.util.spec_from_file_location(f"{name}_study", file)
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # a dataclass of the script looks its module up
    spec.loader.exec_module(module)
    return module


WORLDS = """\
worlds:
  - name: nominal
  - name: leg2_limp
    scenario: {faults: [{leg: 2, module: all, mode: limp}]}
"""


@pytest.fixture(scope="module")
def inputs(tmp_path_factory) -> dict[str, Path]:
    """The C = 30 library with its symmetric repertoire, a 60 mm line, the worlds."""
    folder = tmp_path_factory.mktemp("inputs")
    scenario = load_scenario()
    library = load_library(C30)
    (folder / "lib.yaml").write_text(library_yaml(library, {}, symmetric_variants(library, scenario)))
    (folder / "line.yaml").write_text(
        "path: {type: line, length: 0.06, heading_deg: 90}\nmax_primitives: 20\n"
    )
    (folder / "worlds.yaml").write_text(WORLDS)
    return {name: folder / f"{name}.yaml" for name in ("lib", "line", "worlds")}


def command(inputs, out: Path, *extra) -> list[str]:
    return [
        "robustness", "--library", str(inputs["lib"]), "--paths", str(inputs["line"]),
        "--worlds", str(inputs["worlds"]), "--out", str(out), "--selection", "adaptive", "recovery", *extra,
    ]  # fmt: skip


def outputs(out: Path) -> dict[str, bytes]:
    files = {"robustness.csv": (out / "robustness.csv").read_bytes()}
    return files | {p.name: p.read_bytes() for p in sorted((out / "runs").glob("*.json"))}


@pytest.fixture(scope="module")
def reference(inputs, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("serial") / "rob"
    result = run_bsdrake(*command(inputs, out))
    assert result.returncode == 0, result.stderr
    return out


def test_two_workers_give_the_one_worker_files(inputs, reference, tmp_path):
    result = run_bsdrake(*command(inputs, tmp_path / "rob", "--workers", "2"))
    assert result.returncode == 0, result.stderr
    assert outputs(tmp_path / "rob") == outputs(reference)
    assert len(outputs(reference)) == 1 + 4  # 2 worlds x 1 path x 2 rules
    assert (reference / "robustness.png").stat().st_size > 5000


@pytest.mark.parametrize("stop", [signal.SIGINT, signal.SIGTERM], ids=["ctrl-c", "sigterm"])
def test_ctrl_c_or_sigterm_then_resume_gives_the_same_files(inputs, reference, tmp_path, stop):
    out = tmp_path / "rob"
    process = subprocess.Popen(
        [sys.executable, "-m", "bsdrake", *command(inputs, out)],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )
    deadline = time.monotonic() + 120
    while not list((out / "runs").glob("*.json")) and time.monotonic() < deadline:
        time.sleep(0.05)
    process.send_signal(stop)
    _, stderr = process.communicate(timeout=60)
    assert process.returncode == 130 and "Traceback" not in stderr, stderr
    assert "--resume" in stderr
    assert 1 <= len(list((out / "runs").glob("*.json"))) < 4
    again = run_bsdrake(*command(inputs, out))  # without --resume: refused, nothing changed
    assert again.returncode == 2 and "continue it with --resume" in again.stderr
    resumed = run_bsdrake(*command(inputs, out, "--resume"))
    assert resumed.returncode == 0, resumed.stderr
    assert outputs(out) == outputs(reference)


def test_the_reproduce_study_remakes_stored_runs_and_names_one_that_changed(reference, tmp_path):
    # studies/reproduce.py re-runs each stored run from its folder's manifest
    # (runner.stored_runs) and compares what it keeps (runner.kept) with the
    # run file or, where the file is not kept (not committed), its digest.
    out = tmp_path / "rob"
    shutil.copytree(reference, out)
    edited = out / "runs" / "leg2_limp__line__recovery.json"
    run = json.loads(edited.read_text())
    run["result"]["steps"] += 1
    edited.write_text(json.dumps(run))
    gone = out / "runs" / "nominal__line__recovery.json"
    original = gone.read_bytes()
    gone.unlink()
    script = [sys.executable, str(ROOT / "studies" / "reproduce.py"), "--folders", str(out), "--sample", "0"]
    study = subprocess.run([*script, "--workers", "1"], capture_output=True, text=True)
    assert study.returncode == 1, study.stderr
    assert f"changed: {edited}" in study.stdout and "3 of 4 reproduce" in study.stdout
    assert json.loads(edited.read_text()) == run  # without --rewrite nothing is written
    assert not gone.exists()  # ... nor without --write
    # A digest that no longer matches: the run is judged by its table row.
    digests = (out / "runs.sha256").read_text().replace(hashlib.sha256(original).hexdigest(), "0" * 64)
    (out / "runs.sha256").write_text(digests)
    again = subprocess.run([*script, "--workers", "1", "--write"], capture_output=True, text=True)
    assert "| 4 | 2 | 0 | 1 | 1 |" in again.stdout, again.stdout
    assert gone.read_bytes() == original  # --write keeps the run made again


def test_recovery_walks_an_intact_robot_as_adaptive_and_tries_alternatives_when_damaged(reference):
    def run(world, rule):
        return json.loads((reference / "runs" / f"{world}__line__{rule}.json").read_text())

    intact_adaptive, intact_recovery = run("nominal", "adaptive"), run("nominal", "recovery")
    assert intact_recovery["decisions"] == intact_adaptive["decisions"]
    assert intact_recovery["result"]["trials"] == 0
    damaged = run("leg2_limp", "recovery")["result"]
    assert damaged["reached"] and damaged["trials"] >= 1
    assert run("leg2_limp", "adaptive")["result"]["trials"] == 0
    # The tables compare the limp leg's steps with the intact robot's.
    intact, limp = intact_recovery["result"]["steps"], damaged["steps"]
    row = f"| recovery | leg2_limp | line | {intact} | {limp} | {limp / intact:.2f} |"
    assert row in (reference / "robustness.md").read_text()


@pytest.mark.parametrize(
    "worlds, fragment",
    [
        (
            "worlds: [{name: w, scenario: {faults: [{leg: 0, module: 1, mode: snapped}]}}]",
            "worlds[0].scenario.faults[0].mode = 'snapped': must be limp, locked or weak",
        ),
        (
            "worlds: [{name: w, scenario: {faults: [{leg: 5, module: 1, mode: limp}]}}]",
            "worlds[0].scenario.faults[0].leg = 5: must be in 0..4",
        ),
        (
            "worlds: [{name: w, scenario: {faults: [{leg: 1, module: 9, mode: limp}]}}]",
            "worlds[0].scenario.faults[0].module = 9",
        ),
        (
            "worlds: [{name: w, scenario: {faults: [{leg: 1, module: 2, mode: weak, effort_scale: 2}]}}]",
            "worlds[0].scenario.faults[0].effort_scale = 2.0: must be in (0, 1]",
        ),
        ("worlds: [{name: w, scenario: {sensing: {heading_noise_deg: -1}}}]", "heading_noise_deg = -1.0"),
        ("worlds: [{name: w, scenario: {robot: {fricton: 0.5}}}]", "worlds[0].scenario.robot.fricton = 0.5"),
        ("worlds: [{name: w, gravity: 3}]", "worlds[0].gravity = 3: unknown key"),
        ("samples: {count: 3, friction: [0.9, 0.2]}", "samples.friction = [0.9, 0.2]"),
    ],
)
def test_bad_worlds_files_are_one_line_errors_with_nothing_written(inputs, tmp_path, worlds, fragment):
    bad = tmp_path / "bad_worlds.yaml"
    bad.write_text(worlds + "\n")
    out = tmp_path / "rob"
    args = [
        "robustness",
        "--library",
        inputs["lib"],
        "--paths",
        inputs["line"],
        "--worlds",
        bad,
        "--out",
        out,
    ]
    result = run_bsdrake(*args)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert result.stderr.count("\n") == 1 and str(bad) in result.stderr and fragment in result.stderr
    assert not out.exists()


def test_the_studies_worlds_files_draw_their_samples_from_different_seeds():
    """The tuning, robust-library, study and fresh worlds must not share
    samples: a sample's values depend only on (seed, index), so two files
    with one seed and the same ranges would hold the same worlds."""
    import yaml

    seeds = {}
    for path in sorted((Path(__file__).resolve().parents[1] / "studies" / "worlds").glob("*.yaml")):
        samples = (yaml.safe_load(path.read_text()) or {}).get("samples")
        if samples:
            seeds.setdefault(samples["seed"], []).append(path.name)
    assert len(seeds) >= 4
    assert all(len(files) == 1 for files in seeds.values()), seeds


def test_reach_counts_a_zig_zag_of_two_moves_but_not_a_move_too_far_off():
    """Pure logic (made-up moves): two moves 10 mm either side of 0° walk it
    at 20 mm a step in turn, though neither alone ends within 5 mm of it; a
    pair 20 mm either side does not count, each step end being too far off."""
    from bsdrake.robustness.reach import reach

    assert reach([[20.0, 10.0, 0.0], [20.0, -10.0, 0.0]], 0.0, 5.0) == pytest.approx(20.0)
    assert reach([[20.0, 10.0, 0.0]], 0.0, 5.0) == 0.0
    assert reach([[30.0, 20.0, 0.0], [30.0, -20.0, 0.0], [8.0, 1.0, 0.0]], 0.0, 5.0) == pytest.approx(8.0)
    assert reach([[0.0, 15.0, 0.0]], 90.0, 5.0) == pytest.approx(15.0)


def test_a_library_chosen_again_takes_per_direction_the_furthest_repeated_move():
    """Pure logic (made-up moves): the repertoire's alternative that moves 18 mm
    along 90° on the damaged robot replaces the library's 90° primitive that
    creeps 3 mm there; every move becomes the repeated one; the turn is kept."""
    from bsdrake.library.primitives import Primitive
    from bsdrake.robustness.reach import rechosen_library

    east = Primitive(0.0, ("a" * 30,), 20.0, 0.0, 0.0)
    north = Primitive(90.0, ("b" * 30,), 0.0, 20.0, 0.0)
    turn = Primitive(None, ("c" * 30,), 0.0, 0.0, 10.0, rotation="ccw")
    alternative = Primitive(72.0, ("d" * 30,), 6.0, 19.0, 1.0)
    repeated = [[19.0, 1.0, 0.5], [0.5, 3.0, 0.0], [2.0, 18.0, 2.0]]
    chosen, rest = rechosen_library([east, north, turn], [alternative], repeated, 5.0)
    assert [p.chromosome[0][0] for p in chosen] == ["a", "d", "c"]
    assert [p.direction_deg for p in chosen[:2]] == [0.0, 90.0]
    assert (chosen[1].dx_mm, chosen[1].dy_mm, chosen[1].yaw_deg) == (2.0, 18.0, 2.0)
    assert [(p.chromosome[0][0], p.dy_mm) for p in rest] == [("b", 3.0)]


# The best controller's library: its damage maps name every limp leg and pair.
DIAGNOSIS_LIBRARY = ROOT / "studies" / "results" / "robustness" / "primitives.yaml"


def diagnosed_walk(faults: list, maps: bool = True) -> dict:
    """A 100 mm line at 45 deg on the robot with leg bumpers, under the
    recovery rule with the committed damage maps (or without any)."""
    from bsdrake.cli.options import profile_path
    from bsdrake.following.follower import PathFollower, load_primitives
    from bsdrake.following.paths import path_from_data

    scenario = load_scenario([profile_path("leg_bumpers")], overrides={"faults": faults})
    library, repertoire, damage_maps = load_primitives(DIAGNOSIS_LIBRARY, scenario)
    line = {"path": {"type": "line", "length": 0.1, "heading_deg": 45}, "max_primitives": 30}
    path = path_from_data(line | {"selection": "recovery"}, "<test>")
    follower = PathFollower(
        scenario, path, library, repertoire=repertoire, damage_maps=damage_maps if maps else ()
    )
    result, _, log = follower.run()
    return {"result": result, "decisions": log}


def test_a_limp_leg_is_diagnosed_from_its_timeouts_and_walked_with_its_map():
    """The real plant: with leg 2 limp the module machines' timeouts name it
    within the first primitives and the rule walks with its map to the end;
    on the intact robot nothing is diagnosed and the maps change no decision."""
    limp = diagnosed_walk([{"leg": 2, "module": "all", "mode": "limp"}])["result"]
    assert limp.diagnosis == "leg2_limp" and 3 <= limp.diagnosed_at_step <= 5
    assert limp.reached and limp.max_step_end_cross_track_mm < 15.0
    intact = diagnosed_walk([])
    assert intact["result"].diagnosis == "" and intact["result"].reached
    assert intact["decisions"] == diagnosed_walk([], maps=False)["decisions"]


def test_world_option_runs_a_command_in_one_world_of_a_worlds_file(inputs, tmp_path):
    """--world FILE NAME gives a command the scenario `bsdrake robustness`
    runs world NAME in (a sample as drawn), over --config/--profile; an
    unknown name is a one-line error.  Pure logic: no simulation."""
    from bsdrake.cli import options
    from bsdrake.cli.main import build_parser
    from bsdrake.core.scenario import scenario_to_dict
    from bsdrake.robustness.worlds import load_worlds

    worlds = tmp_path / "worlds.yaml"
    worlds.write_text(WORLDS + "samples: {count: 1, seed: 3, friction: [0.4, 0.5], fault_probability: 0}\n")
    parse = build_parser().parse_args
    base = options.scenario_of(parse(["simulate", "--chromosome", "0" * 30, "--profile", "leg_bumpers"]))
    expected = {w.name: w.scenario for w in load_worlds(worlds, base)}
    for name in ("leg2_limp", "sample_00"):
        args = parse(
            ["simulate", "--chromosome", "0" * 30, "--profile", "leg_bumpers", "--world", str(worlds), name]
        )
        assert scenario_to_dict(options.scenario_of(args)) == expected[name]
    assert expected["sample_00"]["robot"]["friction"] < 0.5 and expected["leg2_limp"]["faults"]
    assert base.robot.leg_bumpers and expected["sample_00"]["robot"]["leg_bumpers"]
    result = run_bsdrake("simulate", "--chromosome", "0" * 30, "--direction", "0", "--world", worlds, "leg_9")
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert result.stderr.count("\n") == 1 and f"{worlds}: no world named 'leg_9' (--world)" in result.stderr


def test_the_limp_leg_worlds_are_those_with_one_whole_leg_limp_and_nothing_else_changed(tmp_path):
    """Pure logic on scenarios (no plant): which worlds the study compares
    with the intact robot's steps."""
    from bsdrake.robustness.worlds import limp_leg, load_worlds

    worlds_file = tmp_path / "worlds.yaml"
    worlds_file.write_text(
        "worlds:\n"
        "  - {name: nominal, scenario: {}}\n"
        "  - {name: leg1_limp, scenario: {faults: [{leg: 1, module: all, mode: limp}]}}\n"
        "  - {name: leg1_base_limp, scenario: {faults: [{leg: 1, module: 0, mode: limp}]}}\n"
        "  - {name: leg2_locked, scenario: {faults: [{leg: 2, module: all, mode: locked}]}}\n"
        "  - {name: leg3_limp_icy, scenario: {faults: [{leg: 3, module: all, mode: limp}],"
        " robot: {friction: 0.4}}}\n"
        "  - {name: legs_limp, scenario: {faults: [{leg: 0, module: all, mode: limp},"
        " {leg: 1, module: all, mode: limp}]}}\n"
    )
    base = load_scenario()
    found = {w.name: limp_leg(w, base) for w in load_worlds(worlds_file, base)}
    assert found == {
        "nominal": None, "leg1_limp": 1, "leg1_base_limp": None, "leg2_locked": None,
        "leg3_limp_icy": None, "legs_limp": None,
    }  # fmt: skip


def test_the_limp_leg_steps_are_compared_with_another_runs_intact_robot(tmp_path):
    """The study's ratio table takes the intact steps from --intact when its worlds have no nominal."""
    from bsdrake.robustness.runner import limp_leg_steps

    study = _study("robustness")
    rule = "robust+recovery"
    rows = [{"world": "leg0_limp", "path": "sine", "rule": rule, "reached": True, "steps": 30, "ok": True,
             "max_step_end_cross_track_mm": 9.0, "max_cross_track_mm": 12.0}]  # fmt: skip
    csv_file = tmp_path / "robustness.csv"
    csv_file.write_text(f"world,kind,path,rule,reached,steps\nnominal,named,sine,{rule},True,20\n")
    intact = study.read_rows(csv_file)
    text = study.study_markdown(rows, Path("a.yaml"), Path("b.yaml"), (), ["leg0_limp"], intact)
    assert f"| {rule} | leg0_limp | sine | 20 | 30 | 1.50 | yes |" in text
    assert "(none:" in study.study_markdown(rows, Path("a.yaml"), Path("b.yaml"), (), ["leg0_limp"], [])
    # From `bsdrake robustness`, whose rows name the rule alone, and the other way round.
    by_rule = [{**intact[0], "rule": "recovery"}]
    text = study.study_markdown(rows, Path("a.yaml"), Path("b.yaml"), (), ["leg0_limp"], by_rule)
    assert f"| {rule} | leg0_limp | sine | 20 | 30 | 1.50 | yes |" in text
    command_rows = [{**rows[0], "rule": "recovery"}]
    lines = limp_leg_steps(command_rows, ["leg0_limp"], intact)
    assert "| recovery | leg0_limp | sine | 20 | 30 | 1.50 | yes |" in lines
    paper = [{**intact[0], "rule": "nominal+paper", "steps": 10}]
    assert "| recovery | leg0_limp | sine | 20 | 30 | 1.50 | yes |" in limp_leg_steps(
        command_rows, ["leg0_limp"], intact + paper
    )
    bad = tmp_path / "bad.csv"
    bad.write_text("a,b\n1,2\n")
    with pytest.raises(Exception, match="bad.csv: not a robustness.csv"):
        study.read_rows(bad)


def test_a_step_is_a_first_play_a_new_pair_or_a_known_pair():
    """Pure logic (made-up steps): what the rule knew of each step, and how
    far each landed from it."""
    study = _study("first_plays")
    kinds = study.classified([3, 3, 5, 3, 5])
    assert kinds == ["first play", "new pair", "first play", "new pair", "known pair"]
    moves = [(20.0, 0.0), (18.0, 0.0), (0.0, 9.0), (16.0, 0.0), (0.0, 10.0)]
    previous = [None, 3, 3, 5, 3]
    ends = [2.0, 4.0, 16.0, 9.0, 17.0]
    steps = [
        study.Step(i, p, k, (20.0, 0.0) if i == 3 else (0.0, 20.0), m, e)
        for i, p, k, m, e in zip([3, 3, 5, 3, 5], previous, kinds, moves, ends, strict=True)
    ]
    # 3 first from its prior; then from its mean move (20, 0), then (19, 0); 5 from (0, 9).
    assert [round(e, 6) for _, e in study.surprises(steps)] == [0.0, 2.0, 11.0, 3.0, 1.0]
    assert study.first_breach(steps) is steps[2]
    assert study.first_breach(steps[:2]) is None
    # The kernel carries 3's error (-1, 0) to 5 in proportion to how close their directions are.
    ((prior, carried),) = study.kernel_errors(steps, [0.0] * 5 + [90.0], 30.0)
    assert prior == pytest.approx(11.0) and carried == pytest.approx(11.0, abs=0.01)
    ((prior, carried),) = study.kernel_errors(steps, [0.0] * 6, 30.0)
    assert carried == pytest.approx(math.hypot(0.5, 11.0))
    # 3 went all of its prior move, then 0.9 of it: 5 is expected to go (1 + 0.9 + 1) / 3 of its 20 mm.
    ((prior, strided, along, across),) = study.stride_errors(steps)
    assert (prior, along, across) == pytest.approx((11.0, -11.0, 0.0))
    assert strided == pytest.approx(20.0 * 2.9 / 3.0 - 9.0)


def test_the_first_plays_study_classes_every_failed_run_that_left_the_corridor(capsys, tmp_path):
    """Pure logic on made-up runs (no simulation): a folder of two runs of the
    best controller's library on the 200 mm line, one that keeps to it and
    one whose first play of the 45 deg primitive lands 20 mm off, then goes
    on; the failed run is classed once, at that first play. A committed
    folder, whose runs are not committed, is one line naming reproduce.py."""
    study = _study("first_plays")
    library = ROOT / "studies" / "results" / "robustness" / "primitives.yaml"
    entries = load_library(library)
    east = next(i for i, p in enumerate(entries) if p.direction_deg == 0.0 and not p.rotation)
    diagonal = next(i for i, p in enumerate(entries) if p.direction_deg == 45.0)
    folder = tmp_path / "made_up" / "robust+recovery"
    (folder / "runs").mkdir(parents=True)
    worlds = [
        {"name": "nominal", "scenario": {}},
        {"name": "friction_0.4", "scenario": {"robot": {"friction": 0.4}}},
    ]
    manifest = {
        "library": str(library.relative_to(ROOT)),
        "paths": ["studies/paths/line_200mm.yaml"],
        "rules": ["recovery"],
        "worlds": worlds,
    }
    (folder / "robustness.json").write_text(json.dumps(manifest))

    def decision(x_mm, y_mm, index, reason="advance"):
        return {"x_m": x_mm / 1000, "y_m": y_mm / 1000, "heading_rad": 0.0, "index": index,
                "reason": reason, "damage_map": None, "progress_m": x_mm / 1000}  # fmt: skip

    good = [decision(20.0 * k, 0.0, east) for k in range(10)] + [decision(200.0, 0.0, None, "reached")]
    strayed = [decision(0.0, 0.0, east), decision(20.0, 0.0, diagonal), decision(34.0, 20.0, east)]
    strayed += [decision(34.0 + 20.0 * k, 20.0 - 2.0 * k, east) for k in range(1, 9)]
    strayed += [decision(200.0, 2.0, None, "reached")]
    for world, decisions, step_end in (("nominal", good, 0.0), ("friction_0.4", strayed, 20.0)):
        result = {"reached": True, "max_step_end_cross_track_mm": step_end}
        run = {"result": result, "decisions": decisions, "xy": []}
        (folder / "runs" / f"{world}__line_200mm__recovery.json").write_text(json.dumps(run))
    assert study.main(["--folders", str(folder.parent)]) == 0
    text = capsys.readouterr().out
    assert "2 runs, 1 not ok" in text
    table = [
        line
        for line in text.splitlines()
        if line.startswith(("| first play |", "| new pair |", "| known pair |"))
    ]
    counts = {
        line.split("|")[1].strip(): sum(int(c) for c in line.strip("|").split("|")[1:]) for line in table[:3]
    }
    assert counts == {"first play": 1, "new pair": 0, "known pair": 0}
    # What git holds of a held-out folder: its manifest and its runs' digests.
    committed = tmp_path / "holdout4"
    (committed / "robust+recovery").mkdir(parents=True)
    for name in ("robustness.json", "runs.sha256"):
        shutil.copy(
            ROOT / "studies/results/robustness/holdout4/robust+recovery" / name, committed / "robust+recovery"
        )
    with pytest.raises(UserError, match="not committed; make them with .*reproduce.py --folders"):
        study.main(["--folders", str(committed)])
    with pytest.raises(UserError, match="not a robustness study's folder"):
        study.main(["--folders", str(ROOT / "studies")])


def test_half_steps_join_a_librarys_repertoire_and_keep_its_damage_maps(tmp_path):
    """studies/experiments/half_steps.py: the library and its maps as they were, the half
    steps after its repertoire; a half step already there is an error."""
    from bsdrake.library.damage_maps import library_damage_maps
    from bsdrake.library.primitives import load_repertoire

    best = ROOT / "studies" / "results" / "robustness" / "primitives.yaml"
    half = (
        ROOT / "studies" / "results" / "robustness" / "tuning" / "half_steps" / "library" / "primitives.yaml"
    )
    out = tmp_path / "lib" / "primitives.yaml"
    script = [sys.executable, str(ROOT / "studies" / "experiments" / "half_steps.py"), "--library", str(best)]
    made = subprocess.run([*script, "--half", str(half), "--out", str(out)], capture_output=True, text=True)
    assert made.returncode == 0, made.stderr
    assert load_library(out) == load_library(best)
    assert load_repertoire(out) == load_repertoire(best) + load_library(half)
    assert [m.name for m in library_damage_maps(out)] == [m.name for m in library_damage_maps(best)]
    twice = subprocess.run(
        [*script, "--half", str(best), "--out", str(tmp_path / "x.yaml")], capture_output=True, text=True
    )
    assert twice.returncode == 2 and len(twice.stderr.strip().splitlines()) == 1
    assert "already in" in twice.stderr and not (tmp_path / "x.yaml").exists()


def test_exact_pose_worlds_are_the_noisy_worlds_as_drawn_without_their_noise(tmp_path):
    """studies/experiments/exact_pose.py, pure logic (a made-up manifest): only the
    noisy worlds, each as drawn, with pose and heading exact and the touch
    dropout kept; bad folders and a used --out are one-line errors."""
    study = _study("exact_pose")
    sensing = {"pose_noise_mm": 0.0, "heading_noise_deg": 0.0, "touch_dropout": 0.1, "seed": 3}
    manifest = {
        "worlds": [
            {"kind": "named", "name": "quiet", "scenario": {"sensing": sensing}},
            {
                "kind": "sample",
                "name": "sample_00",
                "scenario": {"robot": {"friction": 0.7}, "sensing": {**sensing, "pose_noise_mm": 4.0}},
            },
            {
                "kind": "named",
                "name": "turned",
                "scenario": {"sensing": {**sensing, "heading_noise_deg": 2.0}},
            },
        ]
    }
    worlds = study.exact_pose_worlds(manifest)
    assert [w["name"] for w in worlds] == ["sample_00", "turned"]
    assert worlds[0]["scenario"] == {"robot": {"friction": 0.7}, "sensing": sensing}
    assert worlds[1]["scenario"]["sensing"] == sensing
    assert manifest["worlds"][1]["scenario"]["sensing"]["pose_noise_mm"] == 4.0  # not changed in place
    with pytest.raises(UserError, match="not a robustness study's folder"):
        study.main(["--out", str(tmp_path / "o"), "--folders", str(ROOT / "studies")])
    (tmp_path / "used").mkdir()
    (tmp_path / "used" / "x").write_text("")
    folder = ROOT / "studies" / "results" / "robustness" / "holdout4"
    with pytest.raises(UserError, match="not empty; continue it with --resume"):
        study.main(["--out", str(tmp_path / "used"), "--folders", str(folder)])
