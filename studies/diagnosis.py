"""Recovery with and without diagnosis of damage: the steps a limp leg costs.

Each damaged world of --worlds is followed on the study's paths by the
recovery rule with the robust library (trial and error alone) and with the
same library carrying damage maps (diagnosis, then the map's library:
studies/damage_maps.py), and compared with the intact robot in the same
physics: a world named `A-DAMAGE` against the world `A`, any other against
`nominal`.

Usage: python studies/diagnosis.py [--robust LIB] [--diagnosis LIB]
           [--worlds FILE] [--paths FILE ...] [--out DIR] [--workers N]
           [--config FILE | --profile NAME ...] [--resume]

Writes each library's runs as `bsdrake robustness` does, in OUT/robust and
OUT/diagnosis (resumable with --resume), and OUT/diagnosis.md and .csv
(default studies/results/robustness/limp_legs_perturbed/).
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_csv_atomic, write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.robustness.runner import run_all
from bsdrake.robustness.worlds import load_worlds
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "robustness"
PATHS = ["corner_90", "s_curve", "zigzag", "u_turn", "random_curve"]
RULE = "recovery"
# The limp-leg target: at most this many times the intact robot's steps.
TARGET_RATIO = 1.5
LIBRARIES = ("robust", "diagnosis")


def intact_world(name: str) -> str:
    """The world a damaged one is compared with: `A` for `A-DAMAGE`, else nominal."""
    return name.split("-", 1)[0] if "-" in name else "nominal"


def table_rows(found: dict[str, list[dict]]) -> list[dict]:
    runs = {k: {(r["world"], r["path"]): r for r in rows} for k, rows in found.items()}
    worlds = list(dict.fromkeys(r["world"] for r in found["robust"]))
    damaged = [w for w in worlds if intact_world(w) in worlds and w not in {intact_world(v) for v in worlds}]
    rows = []
    for world in damaged:
        for path in dict.fromkeys(r["path"] for r in found["robust"]):
            intact = runs["robust"][(intact_world(world), path)]
            row = {"world": world, "path": path, "intact_steps": int(intact["steps"])}
            for k in LIBRARIES:
                r = runs[k][(world, path)]
                row |= {
                    f"{k}_steps": int(r["steps"]),
                    f"{k}_ratio": int(r["steps"]) / int(intact["steps"]),
                    f"{k}_reached": r["reached"],
                    f"{k}_ok": r["ok"],
                }
            row["diagnosis"] = runs["diagnosis"][(world, path)]["diagnosis"]
            rows.append(row)
    return rows


def intact_alike(found: dict[str, list[dict]]) -> tuple[int, int]:
    """(intact runs the maps left unchanged: same steps and step ends, intact runs)."""
    with_maps = {(r["world"], r["path"]): r for r in found["diagnosis"]}
    worlds = {r["world"] for r in found["robust"]}
    references = {intact_world(w) for w in worlds} & worlds
    intact = [r for r in found["robust"] if r["world"] in references]
    keys = ("steps", "max_step_end_cross_track_mm", "diagnosis")
    same = sum(all(r[k] == with_maps[(r["world"], r["path"])][k] for k in keys) for r in intact)
    return same, len(intact)


def markdown(
    rows: list[dict], alike: tuple[int, int], libraries: dict[str, Path], worlds: Path, base: list
) -> str:
    lines = [
        "### Recovery with and without diagnosis",
        "",
        f"The {RULE} rule with the robust library `{os.path.relpath(libraries['robust'])}` (trial and "
        f"error) and with `{os.path.relpath(libraries['diagnosis'])}` (the same library with damage maps), "
        f"in the damaged worlds of `{os.path.relpath(worlds)}` over {options.scenario_files_label(base)}. "
        "Ratio: steps against the intact robot in the same physics (the robust library). "
        "Ok: reached with every step end within 15 mm.",
        "",
        "| world | path | intact steps | robust: steps (ratio) | ok "
        "| with maps: steps (ratio) | ok | diagnosis |",
        "| --- | --- | ---: | ---: | --- | ---: | --- | --- |",
    ]
    for r in rows:
        cells = [r["world"], r["path"], str(r["intact_steps"])]
        for k in LIBRARIES:
            reached = "" if r[f"{k}_reached"] else ", not reached"
            cells += [f"{r[f'{k}_steps']} ({r[f'{k}_ratio']:.2f}x){reached}", "yes" if r[f"{k}_ok"] else "no"]
        lines.append("| " + " | ".join([*cells, r["diagnosis"] or "none"]) + " |")
    lines += ["", f"Paths reached within {TARGET_RATIO:g}x the intact steps, and ok, per world:", ""]
    lines += ["| world | robust: within | with maps: within | robust: ok | with maps: ok |"]
    lines += ["| --- | ---: | ---: | ---: | ---: |"]
    for world in [*dict.fromkeys(r["world"] for r in rows), "all"]:
        mine = [r for r in rows if world in ("all", r["world"])]
        cells = [
            sum(r[f"{k}_reached"] and r[f"{k}_ratio"] <= TARGET_RATIO for r in mine) for k in LIBRARIES
        ] + [sum(bool(r[f"{k}_ok"]) for r in mine) for k in LIBRARIES]
        lines.append(f"| {world} | " + " | ".join(f"{c} of {len(mine)}" for c in cells) + " |")
    lines += ["", f"On the intact robot the maps changed nothing in {alike[0]} of {alike[1]} runs."]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--robust", type=Path, default=options.STUDY_LIBRARY, help="the library without maps")
    parser.add_argument(
        "--diagnosis",
        type=Path,
        default=RESULTS / "diagnosis" / "primitives.yaml",
        help="the library with maps",
    )
    parser.add_argument("--worlds", type=Path, default=HERE / "worlds" / "limp_legs_perturbed.yaml")
    parser.add_argument(
        "--paths", nargs="+", type=Path, default=[HERE / "paths" / f"{p}.yaml" for p in PATHS]
    )
    parser.add_argument("--out", type=Path, default=RESULTS / "limp_legs_perturbed", help="output folder")
    parser.add_argument(
        "--workers", type=int, default=min(2, os.cpu_count() or 1), help="local worker processes"
    )
    parser.add_argument("--resume", action="store_true", help="continue the runs in --out")
    options.add_scenario_options(parser)
    args = parser.parse_args(argv)
    base = options.scenario_of(args)
    worlds = load_worlds(args.worlds, base)
    names = {w.name for w in worlds}
    if not any(intact_world(w.name) in names and intact_world(w.name) != w.name for w in worlds):
        raise UserError(f"{args.worlds}: no damaged world beside its intact one (A-DAMAGE and A, or nominal)")
    libraries = {"robust": args.robust, "diagnosis": args.diagnosis}
    backend = make_backend(base, args.workers)
    try:
        found = {
            k: run_all(args.out / k, lib, args.paths, [RULE], worlds, backend, print, args.resume)
            for k, lib in libraries.items()
        }
    finally:
        backend.close()
    rows = table_rows(found)
    text = markdown(rows, intact_alike(found), libraries, args.worlds, options.scenario_files(args))
    write_csv_atomic(args.out / "diagnosis.csv", rows)
    write_text_atomic(args.out / "diagnosis.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "diagnosis.py"))
