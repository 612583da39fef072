"""A real quick Table 2 (8 directions, Drake plant): the GA improves every
direction, and the table, plots and primitive library say what they claim."""

import csv
import json

import pytest
import yaml

from bsdrake.robot.encoding import chromosome_from_hex
from bsdrake.search.table2 import DIRECTIONS_DEG, PAPER_TABLE2, direction_dir
from tests.conftest import run_bsdrake


@pytest.fixture(scope="module")
def quick_table(tmp_path_factory):
    out = tmp_path_factory.mktemp("table2")
    result = run_bsdrake("table2", "--profile", "quick", "--seed", "1", "--out", str(out), "--workers", "2")
    assert result.returncode == 0, result.stderr
    return out, result.stdout


def test_every_direction_improves_over_the_generations(quick_table):
    out, stdout = quick_table
    for d in DIRECTIONS_DEG:
        with open(direction_dir(out, d) / "history.csv") as f:
            rows = list(csv.DictReader(f))
        assert len(rows) == 6
        first, last = float(rows[0]["best_fitness"]), float(rows[-1]["best_so_far"])
        assert last < first, f"direction {d}: no improvement ({first} -> {last})"
        mean_first, mean_last = float(rows[0]["mean_fitness"]), float(rows[-1]["mean_fitness"])
        assert mean_last < mean_first
    assert "gen 6/6" in stdout and "eval/s" in stdout and "cache" in stdout and "ETA" in stdout


def test_table_and_library_match_the_runs(quick_table, scenario):
    out, _ = quick_table
    with open(out / "table2.csv") as f:
        rows = list(csv.DictReader(f))
    assert [float(r["direction_deg"]) for r in rows] == list(DIRECTIONS_DEG)
    for r in rows:
        best = json.loads((direction_dir(out, float(r["direction_deg"])) / "best.json").read_text())
        assert float(r["fitness"]) == best["record"]["fitness"]
        assert float(r["paper_fitness"]) == PAPER_TABLE2[float(r["direction_deg"])][0]
    md = (out / "table2.md").read_text()
    assert md.count("\n| ") == 10 and "F (paper)" in md  # header, rule, 8 rows
    library = yaml.safe_load((out / "primitives.yaml").read_text())["primitives"]
    assert [p["direction_deg"] for p in library] == list(DIRECTIONS_DEG)
    for p in library:
        chromosome_from_hex(p["chromosome"], 30, 1, 6)
        assert {"dx_mm", "dy_mm", "yaw_deg"} <= set(p)


def test_best_records_are_reproduced_by_a_fresh_simulation(quick_table, traced_evaluator):
    out, _ = quick_table
    for d in (0.0, 225.0):
        record = json.loads((direction_dir(out, d) / "best.json").read_text())["record"]
        chromosome = chromosome_from_hex(record["chromosome"], 30, 1, 6)
        assert traced_evaluator.evaluate(chromosome, d).to_json() == record


def test_plots_exist_for_every_direction_and_the_overview(quick_table):
    out, _ = quick_table
    for stem in [f"convergence_{int(d):03d}" for d in DIRECTIONS_DEG] + ["convergence_overview"]:
        for suffix in ("png", "svg"):
            path = out / "plots" / f"{stem}.{suffix}"
            assert path.stat().st_size > 5000, path


def test_finished_runs_are_reused_and_assembly_is_reproducible(quick_table):
    out, _ = quick_table
    outputs = [
        out / "table2.csv",
        out / "plots" / "convergence_000.svg",
        out / "plots" / "convergence_overview.svg",
    ]
    before = [path.read_bytes() for path in outputs]
    again = run_bsdrake("table2", "--profile", "quick", "--seed", "1", "--out", str(out))
    assert again.returncode == 0, again.stderr
    assert again.stdout.count("reused") == 8
    assert [path.read_bytes() for path in outputs] == before


def test_committed_quick_results_are_what_this_code_produces(quick_table):
    """studies/results/table2-quick was made by `bsdrake run` (quick, seed 1):
    regenerated here, it must match byte for byte."""
    from pathlib import Path

    committed = Path(__file__).resolve().parent.parent / "studies" / "results" / "table2-quick"
    out, _ = quick_table
    names = [
        "table2.csv",
        "table2.md",
        "primitives.yaml",
        "primitives_best_f.yaml",
        "chain/chain.json",
        "chain/search.json",
        "chain_best_f/chain.json",
    ]
    for folder in sorted(committed.glob("direction_*")):
        names += [
            f"{folder.name}/{f}"
            for f in (
                "config.yaml",
                "run.json",
                "checkpoint.json",
                "evaluations.jsonl",
                "history.csv",
                "best.json",
            )
        ]
    for name in names:
        assert (out / name).read_bytes() == (committed / name).read_bytes(), name


def test_table2_with_rotations_adds_their_own_table(tmp_path):
    """A tiny run (1 direction and both turns, real plant): the rotation rows
    get their own table and the library says which entries turn."""
    profile = tmp_path / "tiny.yaml"
    profile.write_text(
        "ga: {population: 4, generations: 2, fitness_offset: 60.0}\nlibrary: {candidates: 2, max_swaps: 1}\n"
    )
    result = run_bsdrake(
        "table2",
        "--config",
        profile,
        "--directions",
        "0",
        "--rotations",
        "--out",
        tmp_path / "t",
        "--workers",
        "2",
    )
    assert result.returncode == 0, result.stderr
    table = (tmp_path / "t" / "rotations.md").read_text()
    assert "| ccw |" in table and "| cw |" in table and "+10°" in table and "-10°" in table
    rows = (tmp_path / "t" / "rotations.csv").read_text().splitlines()
    assert rows[0].startswith("rotation,fitness,yaw_deg,target_yaw_deg,displacement_mm")
    library = yaml.safe_load((tmp_path / "t" / "primitives.yaml").read_text())["primitives"]
    assert [p["kind"] for p in library] == ["translation", "rotation", "rotation"]
    assert [p.get("rotation") for p in library] == [None, "ccw", "cw"]
    assert (tmp_path / "t" / "plots" / "convergence_ccw.png").exists()


def test_the_selection_comparison_reads_what_the_runs_hold(quick_table, tmp_path):
    """studies/table2_selection.py on a folder against itself: at the same
    generation the two agree, and each row ends at the Table 2 F."""
    import subprocess
    import sys
    from pathlib import Path

    script = Path(__file__).resolve().parent.parent / "studies" / "table2_selection.py"
    out, _ = quick_table
    args = [sys.executable, str(script), "--c100", str(out), "--c30", str(out), "--out", str(tmp_path)]
    result = subprocess.run(args, capture_output=True, text=True)
    assert result.returncode == 0, result.stderr
    with open(out / "table2.csv") as f:
        table = {float(r["direction_deg"]): float(r["fitness"]) for r in csv.DictReader(f)}
    rows = [
        line.split("|")[1:-1] for line in (tmp_path / "table2_selection.md").read_text().splitlines()[2:10]
    ]
    for d, row in zip(DIRECTIONS_DEG, rows, strict=True):
        label, generations, same, own, end, paper = (cell.strip() for cell in row)
        assert label == f"{d:.0f}°" and generations == "6 / 6"
        assert same == own == end == f"{table[d]:.2f}"
        assert paper == f"{PAPER_TABLE2[d][0]:.2f}"
    assert "median over 8 directions: 1.00 (range 1.00-1.00)" in result.stdout
    assert (tmp_path / "table2_selection.png").stat().st_size > 0
    empty = subprocess.run(args[:3] + [str(tmp_path)] + args[4:], capture_output=True, text=True)
    assert empty.returncode == 2 and "no run folder with a history.csv" in empty.stderr
    assert "Traceback" not in empty.stderr
