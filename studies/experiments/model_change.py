"""How a change to the robot model moves the committed records.

For each run folder, its best N records and N others drawn at random (seed
0) from its evaluations.jsonl are simulated again under the run's own
config.yaml with the --config/--profile files on top, for the run's goal.
Per run it reports how many records come out unchanged (F within 1e-9)
and how far F and the move shift; so a change that leaves the committed
results standing is told from one that needs them evolved again.

Usage: python studies/experiments/model_change.py --runs RUN_DIR ... (--config FILE | --profile NAME) ...
           [--per-run N] [--workers N] [--out DIR]

Writes OUT/model_change.md and .json (default
studies/results/model_change/<the last profile or config's name>/).
"""

from __future__ import annotations

import argparse
import math
import os
import random
import statistics
import sys
from pathlib import Path

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.goals import goal_from_run_info
from bsdrake.evaluation.record import read_log
from bsdrake.robot.encoding import chromosome_from_hex
from bsdrake.search.executors import evaluate_task, make_backend

HERE = Path(__file__).resolve().parents[1]  # studies/
# F within this counts as unchanged.
SAME_F = 1e-9


def sampled_records(run: Path, per_run: int) -> list:
    """The run's best `per_run` records and `per_run` others at random (seed 0)."""
    records = [r for _, r in read_log(run / "evaluations.jsonl") if not r.failed]
    if not records:
        raise UserError(f"{run / 'evaluations.jsonl'}: no simulated records")
    ranked = sorted(records, key=lambda r: r.fitness)
    best, rest = ranked[:per_run], ranked[per_run:]
    return best + random.Random(0).sample(rest, min(per_run, len(rest)))


def run_row(run: Path, files: list[Path], per_run: int, workers: int) -> dict:
    scenario = load_scenario([run / "config.yaml", *files])
    goal = goal_from_run_info(read_json_object(run / "run.json"))
    records = sampled_records(run, per_run)
    s = scenario
    chromosomes = [
        chromosome_from_hex(r.chromosome, s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels)
        for r in records
    ]
    backend = make_backend(scenario, workers)
    try:
        again = backend.map(evaluate_task, [(c, goal) for c in chromosomes])
    finally:
        backend.close()
    pairs = list(zip(again, records, strict=True))
    df = [abs(a["fitness"] - r.fitness) for a, r in pairs]
    dmove = [math.hypot(a["dx_mm"] - r.dx_mm, a["dy_mm"] - r.dy_mm) for a, r in pairs]
    best_before = min(r.fitness for r in records[:per_run])
    best_after = min(a["fitness"] for a in again[:per_run])
    return {
        "run": os.path.relpath(run),
        "records": len(records),
        "unchanged": sum(d <= SAME_F for d in df),
        "median_abs_dF": statistics.median(df),
        "max_abs_dF": max(df),
        "median_move_change_mm": statistics.median(dmove),
        "max_move_change_mm": max(dmove),
        "best_F_before": best_before,
        "best_F_after": best_after,
    }


def markdown(rows: list[dict], files: list[Path], per_run: int) -> str:
    change = ", ".join(f"`{os.path.relpath(p)}`" for p in files)
    lines = [
        "### How the model change moves the committed records",
        "",
        f"Each run's best {per_run} records and {per_run} at random, simulated again with {change} on top "
        f"of the run's config. Unchanged: F within {SAME_F:g}. Best F: the best of the {per_run} best, "
        "before and after.",
        "",
        "| run | records | unchanged | median abs dF | max abs dF | median move change mm "
        "| max move change mm | best F before | best F after |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in rows:
        lines.append(
            f"| {r['run']} | {r['records']} | {r['unchanged']} | {r['median_abs_dF']:.2f} | "
            f"{r['max_abs_dF']:.2f} | {r['median_move_change_mm']:.2f} | {r['max_move_change_mm']:.2f} | "
            f"{r['best_F_before']:.2f} | {r['best_F_after']:.2f} |"
        )
    total, same = sum(r["records"] for r in rows), sum(r["unchanged"] for r in rows)
    lines += ["", f"All runs: {same} of {total} records unchanged."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", nargs="+", type=Path, required=True, metavar="RUN_DIR")
    parser.add_argument("--per-run", type=int, default=10)
    parser.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    parser.add_argument("--out", type=Path)
    options.add_scenario_options(parser)
    args = parser.parse_args(argv)
    files = options.scenario_files(args)
    if not files:
        raise UserError("give the change with --config FILE or --profile NAME")
    if args.per_run < 1:
        raise UserError(f"--per-run must be >= 1, got {args.per_run}")
    for run in args.runs:
        for name in ("run.json", "config.yaml", "evaluations.jsonl"):
            if not (run / name).exists():
                raise UserError(f"{run}: not a run folder (no {name})")
    out = args.out or HERE / "results" / "model_change" / files[-1].stem
    rows = []
    for run in args.runs:
        rows.append(run_row(run, files, args.per_run, args.workers))
        r = rows[-1]
        print(f"{r['run']}: {r['unchanged']} of {r['records']} unchanged", flush=True)
    write_json_atomic(
        out / "model_change.json", {"change": [os.path.relpath(p) for p in files], "runs": rows}
    )
    text = markdown(rows, files, args.per_run)
    write_text_atomic(out / "model_change.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "model_change.py"))
