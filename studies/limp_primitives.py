"""Primitives evolved on a robot with a limp leg, turned into every leg's:
alternatives a damage map can walk with that no intact-robot record gives.

The local search in --runs (the `limp-leg0-search` profile) found, on the
robot with leg 0 limp, one primitive for each of 0, 45, 90, 135 and 180
deg.  Leg 0 limp is its own mirror image, and the robot turned by k legs
has leg k limp, so each primitive's mirror image and rotations
(bsdrake.robot.symmetry: measured exact to the printed digit) are
primitives for every leg limp.  Each is played once on the intact robot of
the scenario given, for its move there (what the recovery rule expects of
it before any diagnosis), and all are appended to --library's repertoire.
studies/damage_maps.py then measures them on each damaged robot like
every other translation.

Usage: python studies/limp_primitives.py [--library LIB] [--runs DIR]
           [--out FILE] [--workers N] [--config FILE | --profile NAME ...]

Writes OUT (default studies/results/robustness/evolved/library.yaml).
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import os
import sys
from pathlib import Path

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.library.builder import symmetric_variants
from bsdrake.library.chaining import chain_task
from bsdrake.library.primitives import (
    Primitive,
    library_yaml,
    load_library,
    load_repertoire,
    primitive_from_record,
)
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "robustness" / "evolved"


def evolved(runs: Path) -> list[Primitive]:
    """The best record of each direction's run in `runs`, as primitives."""
    found = []
    for best in sorted(runs.glob("direction_*/best.json")):
        record = read_json_object(best).get("record")
        if not isinstance(record, dict) or "chromosome" not in record:
            raise UserError(f"{best}: record = {record!r:.40}: expected an evaluation record")
        found.append(primitive_from_record(record))
    if not found:
        raise UserError(f"--runs: {runs} holds no direction_*/best.json")
    return found


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, default=options.STUDY_LIBRARY, help="primitives.yaml")
    parser.add_argument("--runs", type=Path, default=RESULTS / "leg0_limp", help="the search's folder")
    parser.add_argument("--out", type=Path, default=RESULTS / "library.yaml", help="the library written")
    parser.add_argument(
        "--workers", type=int, default=min(2, os.cpu_count() or 1), help="local worker processes"
    )
    options.add_scenario_options(parser)
    args = parser.parse_args(argv)
    scenario = options.scenario_of(args)
    if scenario.faults:
        raise UserError(
            f"{options.scenario_files_label(options.scenario_files(args))}: faults = "
            f"{len(scenario.faults)} fault(s): must be none (the moves wanted are the intact robot's)"
        )
    shape = (scenario.module_count, scenario.fitness.n_max, scenario.states.levels)
    library, repertoire = load_library(args.library, *shape), load_repertoire(args.library, *shape)
    found = evolved(args.runs)
    # Those already in the library (one that holds an earlier search's
    # variants) are not added again.
    known = {p.chromosome for p in [*library, *repertoire]}
    variants, skipped = [], 0
    for p in [*found, *symmetric_variants(found, scenario)]:
        if p.chromosome in known:
            skipped += 1
        else:
            known.add(p.chromosome)
            variants.append(p)
    backend = make_backend(scenario, args.workers)
    try:
        plays = backend.map(chain_task, [([list(p.chromosome)],) for p in variants])
    finally:
        backend.close()
    added = []
    for p, play in zip(variants, plays, strict=True):
        dx, dy, yaw = play["moves"][0]
        added.append(
            dataclasses.replace(
                p, direction_deg=round(math.degrees(math.atan2(dy, dx)) % 360.0, 2), dx_mm=dx, dy_mm=dy,
                yaw_deg=yaw, fitness=None, rank=None, run=f"evolved with leg 0 limp: {p.run or p.name}",
            )
        )  # fmt: skip
    header = {
        "source": f"{os.path.relpath(args.library)} with, in its repertoire, the {len(found)} primitives "
        f"of {os.path.relpath(args.runs)} mirrored and turned to every leg ({len(added)}"
        f"{f'; {skipped} already there' if skipped else ''}), "
        f"moves on the intact robot of {options.scenario_files_label(options.scenario_files(args))} "
        "(studies/limp_primitives.py)",
    }
    write_text_atomic(args.out, library_yaml(library, header, [*repertoire, *added]))
    print(f"wrote {args.out}: {len(library)} primitives, repertoire {len(repertoire)} + {len(added)}")
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "limp_primitives.py"))
