"""The command line as a user meets it: one-line errors, exit code 2, no traceback."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

from tests.conftest import DEMO_STATE, run_bsdrake

STUDIES = Path(__file__).resolve().parents[1] / "studies"


def bsdrake(*args, cwd=None):
    return run_bsdrake(*args, cwd=cwd)


def assert_user_error(result, *fragments):
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    lines = result.stderr.strip().splitlines()
    assert len(lines) == 1, result.stderr
    for fragment in fragments:
        assert fragment in lines[0]


@pytest.mark.parametrize(
    "chromosome, fragment",
    [
        ([DEMO_STATE[:-1] + "g"], "'g' at position 29 is not a hex digit"),
        ([DEMO_STATE[:-2]], "has 28 digits, expected 30"),
        ([DEMO_STATE] * 7, "has 7 robot states, expected 1..6"),
    ],
)
def test_bad_chromosomes(chromosome, fragment):
    assert_user_error(bsdrake("simulate", "--direction", "0", "--chromosome", *chromosome), fragment)


def test_bad_config_key_and_value(tmp_path):
    bad_key = tmp_path / "key.yaml"
    bad_key.write_text("robot:\n  mass: 2\n")
    assert_user_error(
        bsdrake("simulate", "--direction", "0", "--chromosome", DEMO_STATE, "--config", str(bad_key)),
        str(bad_key),
        "robot.mass = 2",
        "unknown key",
    )
    bad_value = tmp_path / "value.yaml"
    bad_value.write_text("controller:\n  step_timeout: -1\n")
    assert_user_error(
        bsdrake("diagram", "--out", str(tmp_path), "--config", str(bad_value)),
        "controller.step_timeout = -1.0",
        "must be > 0",
    )


def test_bad_demo_chromosome_in_the_config(tmp_path):
    cfg = tmp_path / "demo.yaml"
    cfg.write_text("demo:\n  chromosome: ['12']\n")
    assert_user_error(
        bsdrake("demo", "--config", str(cfg), "--out", str(tmp_path / "o")), "demo.chromosome", "has 2 digits"
    )


def test_bad_direction_is_a_usage_error():
    assert_user_error(bsdrake("simulate", "--direction", "north", "--chromosome", DEMO_STATE), "not a number")


def test_rotation_and_direction_together_are_refused(tmp_path):
    for command in (
        ["simulate", "--chromosome", DEMO_STATE],
        ["evolve", "--profile", "quick", "--out", str(tmp_path / "run")],
    ):
        assert_user_error(
            bsdrake(*command, "--direction", "90", "--rotation", "ccw"),
            "give --direction or --rotation, not both",
        )
    assert not (tmp_path / "run").exists()


def test_unknown_rotation_and_bad_target_are_one_line_errors(tmp_path):
    assert_user_error(
        bsdrake("simulate", "--rotation", "left", "--chromosome", DEMO_STATE), "--rotation", "'left'"
    )
    for value, problem in (
        ("120", "must be in (0, 90] degrees"),
        ("0", "must be in (0, 90]"),
        ("'ten'", "expected a number"),
    ):
        cfg = tmp_path / "rot.yaml"
        cfg.write_text(f"rotation:\n  target_deg: {value}\n")
        assert_user_error(
            bsdrake("simulate", "--rotation", "cw", "--chromosome", DEMO_STATE, "--config", str(cfg)),
            str(cfg),
            "rotation.target_deg",
            problem,
        )


def test_simulate_scores_a_rotation_as_a_turn():
    result = bsdrake("simulate", "--rotation", "cw", "--chromosome", DEMO_STATE, "--json")
    assert result.returncode == 0, result.stderr
    record = json.loads(result.stdout)
    assert record["rotation"] == "cw" and record["direction_deg"] is None
    # D_target is the distance to the start pose turned by -10 deg (1.745 mm per degree).
    moved = np.hypot(record["dx_mm"], record["dy_mm"])
    yaw_error = record["yaw_deg"] + 10.0
    assert record["d_target_mm"] == pytest.approx(np.hypot(moved, 1.7453292519943295 * yaw_error))
    assert record["d_path_mm"] >= moved


def test_simulate_json_has_the_documented_keys():
    result = bsdrake("simulate", "--direction", "90", "--chromosome", DEMO_STATE, "--json")
    assert result.returncode == 0, result.stderr
    record = json.loads(result.stdout)
    for key in (
        "fitness",
        "d_path_mm",
        "d_target_mm",
        "d_swing_mm",
        "n_excess",
        "n_off_home",
        "dx_mm",
        "dy_mm",
        "yaw_deg",
        "transitions",
        "sim_time_s",
        "faults",
    ):
        assert key in record
    assert record["n_off_home"] == 0
    assert record["fitness"] == pytest.approx(
        record["d_path_mm"] + record["d_target_mm"] + record["n_excess"]
    )


def test_sdf_command_writes_the_default_model(tmp_path):
    from bsdrake.robot.sdf import DEFAULT_SDF_PATH

    result = bsdrake("sdf", "--out", str(tmp_path / "robot.sdf"))
    assert result.returncode == 0, result.stderr
    assert (tmp_path / "robot.sdf").read_text() == DEFAULT_SDF_PATH.read_text()


def test_replay_is_one_self_contained_html_file(tmp_path):
    page = tmp_path / "replay.html"
    result = bsdrake(
        "simulate", "--direction", "0", "--chromosome", DEMO_STATE, "--json", "--replay", str(page)
    )
    assert result.returncode == 0, result.stderr
    html = page.read_text()
    assert html.startswith("<!DOCTYPE html>") or html.lstrip().lower().startswith("<!doctype html")
    assert len(html) > 500_000  # the viewer and the recorded animation are inside the file
    assert "localhost:7" not in html  # no live server needed
    # The replay does not change the physics.
    plain = bsdrake("simulate", "--direction", "0", "--chromosome", DEMO_STATE, "--json")
    assert json.loads(plain.stdout) == json.loads(result.stdout)


@pytest.mark.parametrize("script", ["fig6_line.py", "fig7_path.py"])
def test_study_scripts_report_a_bad_library_in_one_line(tmp_path, script):
    library = tmp_path / "library.yaml"
    library.write_text("primitives: [{direction_deg: 0, chromosome: zz}]\n")
    study = subprocess.run(
        [sys.executable, str(STUDIES / script), "--library", str(library), "--out", str(tmp_path / "out")],
        capture_output=True,
        text=True,
    )
    assert_user_error(study, script, str(library), "primitives[0]")
    assert not (tmp_path / "out").exists()


def test_config_and_profile_combine_in_the_order_given(tmp_path):
    """A robot from one file, the GA from a profile, a last file over both;
    the run folder records the merged scenario."""
    import yaml

    robot, tiny = tmp_path / "slippery.yaml", tmp_path / "tiny.yaml"
    robot.write_text("robot:\n  friction: 0.5\nga:\n  population: 40\n  resize_probability: 0.9\n")
    tiny.write_text("ga:\n  population: 2\n  generations: 1\n")
    out = tmp_path / "run"
    result = bsdrake(
        "evolve", "--config", str(robot), "--profile", "quick", "--config", str(tiny),
        "--direction", "0", "--out", str(out),
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    merged = yaml.safe_load((out / "config.yaml").read_text())
    assert merged["robot"]["friction"] == 0.5  # only the robot file sets it
    assert merged["ga"]["resize_probability"] == 0.05  # the profile, after the robot file
    assert merged["ga"]["elitism"] == 1  # the profile's
    assert (merged["ga"]["population"], merged["ga"]["generations"]) == (2, 1)  # the last file


def test_played_after_takes_a_librarys_translations_and_names_a_bad_file(tmp_path):
    """--played-after LIB plays each of LIB's translations before another
    play of the chromosome (fitness.played_after); a bad LIB is one line."""
    import yaml

    data = yaml.safe_load((STUDIES / "results/table2-quick/primitives.yaml").read_text())
    data["primitives"] = [p for p in data["primitives"] if p["kind"] == "translation"][:2]
    library = tmp_path / "two.yaml"
    library.write_text(yaml.safe_dump(data))
    args = ("simulate", "--direction", "90", "--chromosome", DEMO_STATE, "--json")
    once, after = bsdrake(*args), bsdrake(*args, "--played-after", library)
    assert once.returncode == 0 and after.returncode == 0, after.stderr
    once, after = json.loads(once.stdout), json.loads(after.stdout)
    assert after["sim_time_s"] > 2.5 * once["sim_time_s"]  # 5 plays instead of 1
    assert after["fitness"] >= once["fitness"] - 0.2  # the worst play, the first among them
    data["primitives"][1]["chromosome"] = ["f00"]
    library.write_text(yaml.safe_dump(data))
    bad = bsdrake(*args, "--played-after", library)
    assert bad.returncode == 2 and bad.stderr.count("\n") == 1 and "Traceback" not in bad.stderr
    assert str(library) in bad.stderr and "f00" in bad.stderr
    turns = yaml.safe_load((STUDIES / "results/library-with-turns/primitives.yaml").read_text())
    turns = {"primitives": [p for p in turns["primitives"] if p["kind"] == "rotation"]}
    library.write_text(yaml.safe_dump(turns))
    bad = bsdrake(*args, "--played-after", library)
    assert bad.returncode == 2 and bad.stderr.strip().endswith("the library has no translations")


def test_a_library_made_for_another_robot_is_followed_on_it_and_a_contradiction_refused(tmp_path):
    """A library's `scenario:` is the robot its moves hold on: the commands
    apply it under the given files, and refuse a file that says otherwise."""
    import argparse

    import yaml

    from bsdrake.cli.options import scenario_of
    from bsdrake.core.errors import UserError

    library = tmp_path / "bumpers.yaml"
    data = yaml.safe_load((STUDIES / "results" / "beyond" / "no-lunge" / "primitives.yaml").read_text())
    library.write_text(yaml.safe_dump({"scenario": {"robot": {"leg_bumpers": True}}, **data}))
    slippery, without = tmp_path / "slippery.yaml", tmp_path / "without.yaml"
    slippery.write_text("robot:\n  friction: 0.5\n")
    without.write_text("robot:\n  leg_bumpers: false\n")

    def scenario(*files):
        return scenario_of(argparse.Namespace(scenario_files=[("config", f) for f in files]), [library])

    assert (
        scenario().robot.leg_bumpers
        and not scenario_of(argparse.Namespace(scenario_files=[])).robot.leg_bumpers
    )
    assert scenario(slippery).robot.leg_bumpers and scenario(slippery).robot.friction == 0.5
    with pytest.raises(UserError, match="contradicts"):
        scenario(slippery, without)
    line = STUDIES / "paths" / "line_200mm.yaml"
    refused = bsdrake(
        "follow", "--config", without, "--library", library, "--path", line, "--out", tmp_path / "out"
    )
    assert_user_error(refused, str(without), "robot.leg_bumpers = False", str(library), "leg_bumpers = True")
    library.write_text(yaml.safe_dump({"scenario": {"robot": {"leg_bumperz": True}}, **data}))
    wrong = bsdrake("follow", "--library", library, "--path", line, "--out", tmp_path / "out")
    assert_user_error(wrong, str(library), "leg_bumperz")
    assert not (tmp_path / "out").exists()


def test_an_end_heading_needs_a_rule_that_turns_and_a_library_with_turns(tmp_path):
    """Else the run would end off the heading and say it reached the end."""
    results = STUDIES / "results"
    turning = tmp_path / "turn_end.yaml"
    turning.write_text("path: {type: line, length: 0.06, heading_deg: 20}\nend_heading_deg: 60\n")
    no_turns, with_turns = (
        results / "table2-paper-c30" / "primitives.yaml",
        results / "beyond" / "no-lunge" / "primitives.yaml",
    )
    out = tmp_path / "out"
    adaptive = bsdrake(
        "follow", "--path", turning, "--library", with_turns, "--selection", "adaptive", "--out", out
    )
    assert_user_error(
        adaptive, str(turning), "end_heading_deg = 60", "adaptive rule does not turn", "heading"
    )
    heading = bsdrake(
        "follow", "--path", turning, "--library", no_turns, "--selection", "heading", "--out", out
    )
    assert_user_error(heading, str(no_turns), "no turns", str(turning))
    worlds = tmp_path / "worlds.yaml"
    worlds.write_text("worlds:\n- name: nominal\n")
    robustness = bsdrake(
        "robustness", "--library", with_turns, "--paths", turning, "--worlds", worlds,
        "--selection", "heading", "recovery", "--out", out,
    )  # fmt: skip
    assert_user_error(robustness, str(turning), "recovery rule does not turn")
    assert not out.exists()
