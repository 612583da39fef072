"""What a library chosen again for the damage does: how far recovery by
diagnosis could go.

The recovery rule does not know how the robot is broken; it learns it step
by step.  This study tells it.  For each damaged world named, the robust
library's translations and its repertoire are played repeated in that world,
and the library is chosen again there: per direction, the translation whose
repeated move advances furthest along it (bsdrake.robustness.reach).  The
paths are then followed in that world with the library chosen again, and
with the robust library, against the robust library on the intact robot
(the recovery rule for all).

A robot that diagnosed its damage (a limp leg's servos never settle) and
carried a library simulated for each damage it can diagnose would walk as
the library chosen again does here.  It is not a controller: the library
is chosen in the very world it walks in.

Usage: python studies/experiments/damage_library.py [--library LIB] [--worlds FILE]
           [--only NAME ...] [--paths FILE ...] [--out DIR] [--workers N]
           [--config FILE | --profile NAME ...] [--resume]

Writes OUT/NAME/primitives.yaml (the library chosen again in world NAME),
each set of runs as `bsdrake robustness` writes them (resumable with
--resume), and OUT/damage_library.md and .csv (default
studies/results/robustness/damage_library/).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_csv_atomic, write_text_atomic
from bsdrake.core.scenario import scenario_to_dict
from bsdrake.library.primitives import library_yaml, load_library, load_repertoire
from bsdrake.robustness.reach import played_moves, rechosen_library
from bsdrake.robustness.runner import run_all
from bsdrake.robustness.worlds import World, load_worlds, picked, scenario_of
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parents[1]  # studies/
RESULTS = HERE / "results"
PATHS = ["corner_90", "s_curve", "zigzag", "u_turn", "random_curve"]
DEFAULT_WORLDS = ["leg3_limp", "leg1_base_limp", "legs_1_and_4_limp"]
RULE = "recovery"
# The library is chosen again within this lateral tolerance [mm] (see rechosen_library).
LATERAL_MM = 5.0
# The limp-leg target: at most this many times the intact robot's steps.
TARGET_RATIO = 1.5


def choose_again(library_file: Path, world, out: Path, workers: int, base) -> Path:
    """World's library chosen again, written to OUT/NAME/primitives.yaml (reused if there)."""
    target = out / world.name / "primitives.yaml"
    if target.exists():
        return target
    shape = (base.module_count, base.fitness.n_max, base.states.levels)
    library, repertoire = load_library(library_file, *shape), load_repertoire(library_file, *shape)
    backend = make_backend(scenario_of(world), workers)
    try:
        _, repeated = played_moves(backend, [p for p in [*library, *repertoire] if not p.rotation])
    finally:
        backend.close()
    chosen, rest = rechosen_library(library, repertoire, repeated, LATERAL_MM)
    header = {
        "source": f"{os.path.relpath(library_file)} chosen again in world {world.name} by the repeated "
        f"moves there (studies/damage_library.py): an upper bound, the robot is told its damage",
    }
    write_text_atomic(target, library_yaml(chosen, header, rest))
    return target


def intact_and_damaged(worlds: Path, base, only: list[str]) -> list[World]:
    """The worlds file's `nominal` world, or the robot of --config/--profile
    for a file without one (the held-out files), then the worlds in `only`."""
    loaded = load_worlds(worlds, base)
    if any(w.name == "nominal" for w in loaded):
        return picked(loaded, ["nominal", *only], worlds)
    return [World("nominal", scenario_to_dict(base), "named"), *picked(loaded, only, worlds)]


def table_rows(intact: list[dict], damaged: list[dict], again: dict[str, list[dict]]) -> list[dict]:
    steps = {r["path"]: r["steps"] for r in intact}
    rows = []
    for r in damaged:
        a = next(x for x in again[r["world"]] if x["path"] == r["path"])
        rows.append(
            {
                "world": r["world"],
                "path": r["path"],
                "intact_steps": steps[r["path"]],
                "robust_steps": r["steps"],
                "robust_reached": r["reached"],
                "robust_ok": r["ok"],
                "robust_ratio": r["steps"] / steps[r["path"]],
                "chosen_again_steps": a["steps"],
                "chosen_again_reached": a["reached"],
                "chosen_again_ok": a["ok"],
                "chosen_again_ratio": a["steps"] / steps[r["path"]],
            }
        )
    return rows


def markdown(rows: list[dict], library: Path, base: list) -> str:
    lines = [
        "### A library chosen again for the damage",
        "",
        f"Robust library `{os.path.relpath(library)}`, chosen again in each damaged world by its "
        f"translations' and repertoire's repeated moves there; the worlds overlay "
        f"{options.scenario_files_label(base)}; the {RULE} rule throughout. Ratio: steps against the "
        f"robust library's on the intact robot. Ok: reached with every step end within 15 mm.",
        "",
        "| world | path | intact steps | robust library: steps (ratio) | ok "
        "| chosen again: steps (ratio) | ok |",
        "| --- | --- | ---: | ---: | --- | ---: | --- |",
    ]
    for r in rows:
        cells = [r["world"], r["path"], str(r["intact_steps"])]
        for k in ("robust", "chosen_again"):
            reached = "" if r[f"{k}_reached"] else ", not reached"
            cells += [f"{r[f'{k}_steps']} ({r[f'{k}_ratio']:.2f}x){reached}", "yes" if r[f"{k}_ok"] else "no"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", f"Paths reached within {TARGET_RATIO:g}x the intact steps, per world:", ""]
    lines += ["| world | robust library | chosen again |", "| --- | ---: | ---: |"]
    for world in dict.fromkeys(r["world"] for r in rows):
        mine = [r for r in rows if r["world"] == world]
        within = [
            sum(r[f"{k}_reached"] and r[f"{k}_ratio"] <= TARGET_RATIO for r in mine)
            for k in ("robust", "chosen_again")
        ]
        lines.append(f"| {world} | {within[0]} of {len(mine)} | {within[1]} of {len(mine)} |")
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_world_study_options(parser, DEFAULT_WORLDS, RESULTS / "robustness" / "damage_library")
    parser.add_argument(
        "--paths", nargs="+", type=Path, default=[HERE / "paths" / f"{p}.yaml" for p in PATHS]
    )
    parser.add_argument("--resume", action="store_true", help="continue the runs in --out")
    args = parser.parse_args(argv)
    base = options.scenario_of(args)
    intact, *damaged = intact_and_damaged(args.worlds, base, args.only)
    libraries = {w.name: choose_again(args.library, w, args.out, args.workers, base) for w in damaged}
    backend = make_backend(base, args.workers)
    try:
        robust = run_all(
            args.out / "robust",
            args.library,
            args.paths,
            [RULE],
            [intact, *damaged],
            backend,
            print,
            args.resume,
        )
        again = {
            w.name: run_all(
                args.out / w.name, libraries[w.name], args.paths, [RULE], [w], backend, print, args.resume
            )
            for w in damaged
        }
    finally:
        backend.close()
    rows = table_rows(
        [r for r in robust if r["world"] == intact.name],
        [r for r in robust if r["world"] != intact.name],
        again,
    )
    text = markdown(rows, args.library, options.scenario_files(args))
    write_csv_atomic(args.out / "damage_library.csv", rows)
    write_text_atomic(args.out / "damage_library.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "damage_library.py"))
