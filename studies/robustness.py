"""The robustness study: paths of the suite followed across many worlds
(studies/worlds/study.yaml) by five controllers: the nominal library with
the paper's rule, the nominal library with the adaptive rule, the robust
library with the recovery rule, and the map of moves with its maps of
damaged robots under the trial-and-error rule and under the safe rule
(trial and error that, after a miss, prefers the moves it has measured).

Usage: python studies/robustness.py [--nominal LIB] [--robust LIB] [--trial LIB]
           [--worlds FILE] [--paths FILE ...] [--out DIR] [--workers N] [--resume]
           [--config FILE | --profile NAME ...] [--controllers NAME ...]
           [--beside CSV ...]

--beside adds the rows of another run of the same worlds and paths (its
robustness.csv, or FILE.csv:CONTROLLER for one of its controllers) to the
tables, so a controller run alone is read beside those already measured.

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
from bsdrake.following.paths import TRIAL_RULES, load_path
from bsdrake.library.primitives import load_library
from bsdrake.output.plots import robustness_grid
from bsdrake.robustness.adaptation import adaptation
from bsdrake.robustness.runner import (
    COLUMNS,
    STEP_END_TOLERANCE_MM,
    limp_leg_steps,
    read_rows,
    run_all,
    run_file,
    run_name,
    summary_rows,
)
from bsdrake.robustness.worlds import damage_kind, limp_leg_worlds, load_worlds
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
        ("map+safe", trial, "safe"),
    ]


def study_markdown(
    rows: list[dict],
    nominal: Path,
    robust: Path,
    base: Sequence[Path] = (),
    limp_worlds: Sequence[str] = (),
    intact_rows: Sequence[dict] = (),
    trial: Path | None = None,
) -> str:
    """The study's tables; `limp_worlds` (one whole leg limp, nothing else
    changed) have their steps compared with the `nominal` world's, from
    `rows` or, where they hold none, from `intact_rows` (another run's)."""
    robot = scenario_files_label(list(base))
    lines = [
        "### Robustness study",
        "",
        f"Nominal library `{os.path.relpath(nominal)}`, robust library `{os.path.relpath(robust)}`"
        + ("" if trial is None else f", trial library `{os.path.relpath(trial)}`")
        + "; "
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


KINDS = ("intact", "physics", "sensing", "module", "limp leg", "several")


def kind_markdown(
    rows: list[dict], kinds: dict[str, str], adapted: dict[tuple[str, str], tuple]
) -> list[str]:
    """Per kind of world (`kinds`: world -> worlds.damage_kind) and controller:
    runs, reached, ok, median steps; and, where the controller's log has
    move errors (`adapted`: (rule, world) -> adaptation of each of its runs),
    the median plays and simulated seconds from the first wrong move to one
    within tolerance again."""
    names = list(dict.fromkeys(r["rule"] for r in rows))
    lines = [
        "Per kind of world (one thing wrong: physics, sensing, one broken module, one leg limp; or several):",
        "",
        "| kind | worlds | " + " | ".join(names) + " |",
        "| --- | ---: |" + " ---: |" * len(names),
    ]
    for kind in KINDS:
        worlds = [w for w, k in kinds.items() if k == kind]
        if not worlds:
            continue
        cells = []
        for rule in names:
            runs = [r for r in rows if r["rule"] == rule and r["world"] in worlds]
            if not runs:
                cells.append("")
                continue
            ok, reached = sum(r["ok"] for r in runs), sum(r["reached"] for r in runs)
            median = statistics.median(r["steps"] for r in runs)
            cells.append(
                f"{ok}/{len(runs)} ok ({100 * ok / len(runs):.0f}%), {reached} reached, {median:g} steps"
            )
        lines.append(f"| {kind} | {len(worlds)} | " + " | ".join(cells) + " |")
    measured = sorted({rule for rule, _ in adapted})
    for rule in measured:
        lines += [
            "",
            f"Adaptation under {rule}: from the first move that missed what the rule expected by more than",
            "the tolerance to the next one within it (runs with a wrong move; median, worst):",
            "",
            "| kind | runs | with a wrong move | plays | simulated s |",
            "| --- | ---: | ---: | ---: | ---: |",
        ]
        for kind in KINDS:
            found = [
                a for (r, w), runs in adapted.items() if r == rule and kinds.get(w) == kind for a in runs
            ]
            if not found:
                continue
            wrong = [a for a in found if a is not None]
            if wrong:
                plays = f"{statistics.median(a[0] for a in wrong):g} ({max(a[0] for a in wrong)})"
                seconds = f"{statistics.median(a[1] for a in wrong):.1f} ({max(a[1] for a in wrong):.1f})"
            else:
                plays = seconds = "-"
            lines.append(f"| {kind} | {len(found)} | {len(wrong)} | {plays} | {seconds} |")
    return lines


def adaptations(out: Path, rule_name: str, rule: str, worlds, paths) -> dict[tuple[str, str], list]:
    """(controller, world) -> the adaptation of each of its runs, from their run files."""
    import json

    from bsdrake.core.scenario import scenario_from_dict
    from bsdrake.following.rules import fail_tolerances_for_noise

    found: dict[tuple[str, str], list] = {}
    names = [load_path(p).name for p in paths]
    for w in worlds:
        sensing = scenario_from_dict(w.scenario, w.name).sensing
        tolerances = fail_tolerances_for_noise(sensing.pose_noise_mm, sensing.heading_noise_deg)
        for name in names:
            file = run_file(out / rule_name, run_name(w.name, name, rule))
            if file.exists():
                decisions = json.loads(file.read_text())["decisions"]
                found.setdefault((rule_name, w.name), []).append(adaptation(decisions, tolerances))
    return found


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
    parser.add_argument("--beside", nargs="+", default=[], metavar="CSV[:CONTROLLER]")
    add_scenario_options(parser)
    args = parser.parse_args(argv)
    chosen = [c for c in controllers(args.nominal, args.robust, args.trial) if c[0] in args.controllers]
    scenario = scenario_of(args, list(dict.fromkeys(library for _, library, _ in chosen)))
    for path in args.paths:
        load_path(path)
    for _, library, _ in chosen:
        load_library(library, scenario.module_count, scenario.fitness.n_max, scenario.states.levels)
    beside, taken_from = [], []
    for entry in args.beside:  # a robustness.csv, or one of its controllers: FILE:NAME
        file, _, only = entry.partition(".csv:")
        file = Path(file if not only else file + ".csv")
        found = [r for r in read_rows(file) if not only or r["rule"] == only]
        if not found:
            parser.error(f"--beside {entry}: no rows of {only} in {file}")
        beside += found
        taken_from.append((sorted({r["rule"] for r in found}), file))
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
    trial = args.trial if {"map+trial", "map+safe"} & {r["rule"] for r in rows} else None
    text = study_markdown(rows, args.nominal, args.robust, scenario_files(args), limp, intact_rows, trial)
    adapted = {}
    for name, _, rule in chosen:
        if rule in TRIAL_RULES:
            adapted |= adaptations(args.out, name, rule, worlds, args.paths)
    for taken, file in taken_from:
        text += f"\nBeside: {', '.join(taken)} from `{os.path.relpath(file)}` (the same worlds and paths).\n"
    kinds = {w.name: damage_kind(w, scenario) for w in worlds}
    text += "\n" + "\n".join(kind_markdown(rows, kinds, adapted)) + "\n"
    write_text_atomic(args.out / "robustness.md", text)
    n = len({r["rule"] for r in rows})
    shape = f"{len(args.paths)} paths x {len(worlds)} worlds x {n} controller{'s' if n > 1 else ''}"
    title = f"Robustness: {shape}"
    robustness_grid(rows, args.out / "robustness", title, STEP_END_TOLERANCE_MM)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "robustness.py"))
