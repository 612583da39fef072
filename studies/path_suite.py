"""The path suite: every path in studies/paths/ followed with a primitive
library, under each selection rule, in one table and one grid figure.

Usage: python studies/path_suite.py --library PRIMITIVES.yaml --out DIR
           [--rules paper adaptive] [--paths FILE ...] [--workers N]
           [--config FILE | --profile NAME ...]

The robot is the library's (its `scenario:`), under the --config and
--profile files; --rules defaults to every rule but `map`, which needs a
map of moves (bsdrake map) as the library.

Writes suite.md, suite.csv, suite.json (every result and decision) and
suite.png/svg (one panel per path, the rules' centre paths over the path).
"""

from __future__ import annotations

import argparse
import dataclasses
import os
import sys
from pathlib import Path

import numpy as np

from bsdrake.cli.main import report_errors
from bsdrake.cli.options import add_scenario_options, scenario_of
from bsdrake.core.atomic import write_csv_atomic, write_json_atomic, write_text_atomic
from bsdrake.following.follower import check_end_heading, follow_task
from bsdrake.following.paths import RULES, load_path
from bsdrake.library.primitives import load_library
from bsdrake.output.plots import path_suite_grid
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parent
COLUMNS = [
    "path",
    "rule",
    "reached",
    "stop_reason",
    "steps",
    "transitions",
    "recoveries",
    "turns",
    "final_error_mm",
    "max_step_end_cross_track_mm",
    "max_cross_track_mm",
    "rms_cross_track_mm",
    "faults",
    "path_length_mm",
    "final_heading_deg",
]


def suite_table(rows: list[dict]) -> str:
    lines = [
        "| path | rule | reached | steps | transitions | final error mm | max dev at step "
        "ends mm | max dev mm | RMS dev mm | faults |",
        "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in rows:
        reached = "yes" if r["reached"] else f"no ({r['stop_reason']})"
        if r["recoveries"]:
            reached += f", {r['recoveries']} recoveries"
        if r["turns"]:
            reached += f", {r['turns']} turns"
        lines.append(
            f"| {r['path']} ({r['path_length_mm']:.0f} mm) | {r['rule']} | {reached} | {r['steps']} | "
            f"{r['transitions']} | {r['final_error_mm']:.1f} | "
            f"{r['max_step_end_cross_track_mm']:.1f} | {r['max_cross_track_mm']:.1f} | "
            f"{r['rms_cross_track_mm']:.1f} | {r['faults']} |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--rules", nargs="+", choices=RULES, default=[r for r in RULES if r != "map"])
    parser.add_argument(
        "--paths", nargs="+", type=Path, default=None, help="path files (default: every studies/paths/*.yaml)"
    )
    parser.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    add_scenario_options(parser)
    args = parser.parse_args(argv)
    files = args.paths or sorted((HERE / "paths").glob("*.yaml"))
    paths = [load_path(f) for f in files]  # bad files stop us before any simulation
    scenario = scenario_of(args, [args.library])  # on the library's robot
    library = load_library(
        args.library, scenario.module_count, scenario.fitness.n_max, scenario.states.levels
    )
    for f, path in zip(files, paths, strict=True):
        for rule in args.rules:
            check_end_heading(dataclasses.replace(path, selection=rule), library, f, args.library)
    tasks = [(str(f), str(args.library), rule) for f in files for rule in args.rules]
    backend = make_backend(scenario, args.workers)
    try:
        outcomes = backend.map(follow_task, tasks)
    finally:
        backend.close()
    rows, runs = [], {}
    for (_, _, rule), outcome, path in zip(
        tasks, outcomes, [p for p in paths for _ in args.rules], strict=True
    ):
        rows.append({"path": path.name, "rule": rule, **{k: outcome["result"][k] for k in COLUMNS[2:]}})
        runs.setdefault(path.name, (path, {}))[1][rule] = (np.array(outcome["xy"]), outcome["decisions"])
    table = suite_table(rows)
    write_csv_atomic(args.out / "suite.csv", rows, COLUMNS)
    write_text_atomic(args.out / "suite.md", table)
    write_json_atomic(
        args.out / "suite.json",
        {
            "library": os.path.relpath(args.library),
            "rules": args.rules,
            "runs": [
                {"path": os.path.relpath(f), "rule": rule, **{k: o[k] for k in ("result", "decisions")}}
                for (f, _, rule), o in zip(tasks, outcomes, strict=True)
            ],
        },
    )
    path_suite_grid(runs, library, args.out / "suite", f"Path suite with {os.path.relpath(args.library)}")
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "path_suite.py"))
