"""The robustness study: paths of the suite followed across many worlds
(studies/worlds/study.yaml) by four controllers: the nominal library with
the paper's rule, the nominal library with the adaptive rule, the robust
library with the recovery rule, and the map of moves with its maps of
damaged robots under the trial-and-error rule.

Usage: python studies/robustness.py [--nominal LIB] [--robust LIB] [--trial LIB]
           [--worlds FILE] [--paths FILE ...] [--out DIR] [--workers N] [--resume]
           [--config FILE | --profile NAME ...] [--controllers NAME ...]
           [--beside CSV ...]

--beside adds the rows of another run of the same worlds and paths (its
robustness.csv) to the tables, so a controller run alone is read beside
those already measured.

--config/--profile give the base scenario every world overlays (the default
robot without), e.g. `--profile leg_bumpers`; --controllers runs only those
named (the tables then cover only them; a later run of all with --resume
reuses what they wrote).

Each controller is one `bsdrake robustness` run in OUT/CONTROLLER/ (resumable
with --resume); OUT/robustness.md and .csv put them side by side, with the
steps a limp leg costs against the intact robot, and OUT/robustness.png/svg
draws every run.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
from collections.abc import Sequence
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.cli.options import (
    add_intact_option,
    add_scenario_options,
    scenario_files,
    scenario_files_label,
    scenario_of,
)
from bsdrake.core.atomic import write_csv_atomic, write_text_atomic
from bsdrake.following.paths import load_path
from bsdrake.library.primitives import load_library
from bsdrake.output.plots import robustness_grid
from bsdrake.robustness.runner import (
    COLUMNS,
    STEP_END_TOLERANCE_MM,
    limp_leg_steps,
    read_rows,
    run_all,
    summary_rows,
)
from bsdrake.robustness.worlds import limp_leg_worlds, load_worlds
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
PATHS = ["corner_90", "s_curve", "zigzag", "u_turn", "random_curve"]


def controllers(nominal: Path, robust: Path, trial: Path) -> list[tuple[str, Path, str]]:
    return [
        ("nominal+paper", nominal, "paper"),
        ("nominal+adaptive", nominal, "adaptive"),
        ("robust+recovery", robust, "recovery"),
        ("map+trial", trial, "trial"),
    ]


def study_markdown(
    rows: list[dict],
    nominal: Path,
    robust: Path,
    base: Sequence[Path] = (),
    limp_worlds: Sequence[str] = (),
    intact_rows: Sequence[dict] = (),
) -> str:
    """The study's tables; `limp_worlds` (one whole leg limp, nothing else
    changed) have their steps compared with the `nominal` world's, from
    `rows` or, where they hold none, from `intact_rows` (another run's)."""
    robot = scenario_files_label(list(base))
    lines = [
        "### Robustness study",
        "",
        f"Nominal library `{os.path.relpath(nominal)}`, robust library `{os.path.relpath(robust)}`; "
        f"the worlds overlay {robot}. "
        f"A run is ok when it reaches the end with every step end within {STEP_END_TOLERANCE_MM:g} mm.",
        "",
        "| controller | runs | reached | ok | median steps | worst step end mm | worst deviation mm |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for rule, _, s in summary_rows(rows, "rule"):
        lines.append(
            f"| {rule} | {s['runs']} | {s['reached']} | {s['ok']} ({100 * s['ok'] / s['runs']:.0f}%) | "
            f"{s['median_steps']:g} | {s['worst_step_end_mm']:.1f} | {s['worst_deviation_mm']:.1f} |"
        )
    lines += ["", *limp_leg_steps(rows, limp_worlds, intact_rows)]
    lines += ["", "Per world (ok runs of the paths):", ""]
    worlds = list(dict.fromkeys(r["world"] for r in rows))
    names = list(dict.fromkeys(r["rule"] for r in rows))
    lines += ["| world | " + " | ".join(names) + " |", "| --- |" + " ---: |" * len(names)]
    for world in worlds:
        cells = []
        for rule in names:
            runs = [r for r in rows if r["world"] == world and r["rule"] == rule]
            median = statistics.median(r["steps"] for r in runs)
            cells.append(f"{sum(r['ok'] for r in runs)}/{len(runs)} ok, {median:g} steps")
        lines.append(f"| {world} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--nominal", type=Path, default=RESULTS / "beyond" / "primitives.yaml")
    parser.add_argument("--robust", type=Path, default=RESULTS / "robustness" / "primitives.yaml")
    parser.add_argument("--trial", type=Path, default=RESULTS / "robustness" / "trial" / "primitives.yaml")
    parser.add_argument("--worlds", type=Path, default=HERE / "worlds" / "study.yaml")
    default_paths = [HERE / "paths" / f"{p}.yaml" for p in PATHS]
    parser.add_argument("--paths", nargs="+", type=Path, default=default_paths)
    parser.add_argument("--out", type=Path, default=RESULTS / "robustness" / "study")
    parser.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    parser.add_argument("--resume", action="store_true")
    add_intact_option(parser)
    names = [name for name, _, _ in controllers(Path(), Path(), Path())]
    parser.add_argument("--controllers", nargs="+", choices=names, default=names)
    parser.add_argument("--beside", nargs="+", type=Path, default=[], metavar="CSV")
    add_scenario_options(parser)
    args = parser.parse_args(argv)
    chosen = [c for c in controllers(args.nominal, args.robust, args.trial) if c[0] in args.controllers]
    scenario = scenario_of(args, list(dict.fromkeys(library for _, library, _ in chosen)))
    for path in args.paths:
        load_path(path)
    for _, library, _ in chosen:
        load_library(library, scenario.module_count, scenario.fitness.n_max, scenario.states.levels)
    beside = [row for csv in args.beside for row in read_rows(csv)]
    worlds = load_worlds(args.worlds, scenario)
    intact_rows = read_rows(args.intact) if args.intact else []
    rows = []
    backend = make_backend(scenario, args.workers)
    try:
        for name, library, rule in chosen:
            print(f"{name}: {len(worlds)} worlds x {len(args.paths)} paths", flush=True)
            found = run_all(args.out / name, library, args.paths, [rule], worlds, backend, print, args.resume)
            rows += [{**r, "rule": name} for r in found]
    finally:
        backend.close()
    rows = [r for r in beside if r["rule"] not in {name for name, _, _ in chosen}] + rows
    write_csv_atomic(args.out / "robustness.csv", rows, COLUMNS)
    limp = limp_leg_worlds(worlds, scenario)
    text = study_markdown(rows, args.nominal, args.robust, scenario_files(args), limp, intact_rows)
    write_text_atomic(args.out / "robustness.md", text)
    n = len({r["rule"] for r in rows})
    shape = f"{len(args.paths)} paths x {len(worlds)} worlds x {n} controller{'s' if n > 1 else ''}"
    title = f"Robustness: {shape}"
    robustness_grid(rows, args.out / "robustness", title, STEP_END_TOLERANCE_MM)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "robustness.py"))
