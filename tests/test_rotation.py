"""Rotation primitives on the real plant: a short evolution of a turn that
improves, and a path that must end at a heading, reached with the committed
library's real turning primitives."""

import json
import math
from pathlib import Path

import yaml

from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.goals import Rotation
from bsdrake.search.executors import SerialBackend
from bsdrake.search.runs import EvolutionRun
from tests.conftest import run_bsdrake

ROOT = Path(__file__).resolve().parents[1]
LIBRARY_WITH_TURNS = ROOT / "studies" / "results" / "library-with-turns" / "primitives.yaml"


def test_a_short_rotation_evolution_improves(tmp_path):
    """A small GA (6 individuals of 1-2 states, 3 generations, the quick profile's operators)."""
    from bsdrake.core.scenario import profile_path

    overrides = {"ga": {"population": 6, "generations": 3}, "fitness": {"n_max": 2}}
    scenario = load_scenario(profile_path("quick"), overrides=overrides)
    run = EvolutionRun.create(tmp_path / "ccw", scenario, Rotation("ccw"), 3)
    best = run.evolve(SerialBackend(scenario), progress=lambda line: None)
    rows = (tmp_path / "ccw" / "history.csv").read_text().splitlines()[1:]
    first, last = float(rows[0].split(",")[1]), float(rows[-1].split(",")[-1])
    assert last < first, (first, last)
    record = best["record"]
    assert record["rotation"] == "ccw" and record["direction_deg"] is None
    assert json.loads((tmp_path / "ccw" / "run.json").read_text()) == {"rotation": "ccw", "seed": 3}
    # Standing still scores 10 deg x 1.745 mm/deg: a real turn must have been tried.
    assert any(
        abs(json.loads(line)["record"]["yaw_deg"]) > 1.0
        for line in (tmp_path / "ccw" / "evaluations.jsonl").read_text().splitlines()
    )


def test_a_path_with_an_end_heading_ends_within_10_degrees_of_it(tmp_path):
    library = yaml.safe_load(LIBRARY_WITH_TURNS.read_text())
    turns = [p for p in library["primitives"] if p["kind"] == "rotation"]
    assert {p["rotation"] for p in turns} == {"ccw", "cw"}
    assert all(abs(p["yaw_deg"]) > 2.0 for p in turns)  # real turns, measured chained
    path = tmp_path / "turn.yaml"
    path.write_text(
        "path: {type: line, length: 0.05, heading_deg: 0}\n"
        "end_heading_deg: 20\nend_tolerance_mm: 10\nmax_primitives: 30\n"
    )
    result = run_bsdrake(
        "follow",
        "--path",
        str(path),
        "--library",
        str(LIBRARY_WITH_TURNS),
        "--selection",
        "heading",
        "--out",
        str(tmp_path / "out"),
        "--json",
    )
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["reached"] and out["turns"] >= 2
    assert abs(out["final_heading_error_deg"]) <= 10.0
    assert math.isclose(out["final_heading_deg"] - 20.0, out["final_heading_error_deg"], abs_tol=1e-9)
    decisions = json.loads((tmp_path / "out" / "decisions.json").read_text())
    assert any(d["reason"] == "turn" and d["primitive"] == "ccw" for d in decisions)
