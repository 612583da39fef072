"""How a library's moves change in other worlds: from the initial posture,
and after each other primitive.

For every world of a worlds file (or the ones named), each translation of
the library is simulated from the initial posture (its *first move* there)
and after every translation, itself included (the chaining matrix of
bsdrake.library.chaining, in that world).  Per world it reports:

- shift: how far the first moves lie from the library's moves (the world
  changes what a primitive does);
- repeat: how far a primitive's second move after itself lies from its
  first (a steady repeat is predictable);
- context spread: how far a primitive's moves after each translation
  scatter round their mean, which is what a rule that learns one move per
  primitive cannot predict;
- caught: the share of the chain's plays that end with touch pads pressed
  together (a leg caught in its neighbour), and off HOME: that end with a
  joint more than OFF_HOME_RAD from HOME.

Usage: python studies/experiments/world_chaining.py [--library LIB] [--worlds FILE]
           [--only NAME ...] [--out DIR] [--workers N]
           [--config FILE | --profile NAME ...]

--config/--profile give the base scenario the worlds overlay (e.g.
`--profile leg_bumpers`).

Writes OUT/world_chaining.md and .json (default
studies/results/robustness/world_chaining/).
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
from pathlib import Path

import numpy as np

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.planar import move_error
from bsdrake.library.chaining import chain_matrix, chain_task
from bsdrake.library.primitives import load_library
from bsdrake.robustness.worlds import named_worlds, scenario_of
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parents[1]  # studies/
RESULTS = HERE / "results"
# A play ends "off HOME" when a joint is further than this from HOME [rad]
# (twice the settle tolerance).
OFF_HOME_RAD = 0.1
DEFAULT_WORLDS = [
    "nominal",
    "friction_0.4",
    "masses_minus_30pc",
    "servo_effort_minus_40pc",
    "leg1_base_limp",
    "leg3_limp",
]


def world_row(name: str, library, first: list, matrix) -> dict:
    """The figures of one world (see the module docstring)."""
    shift = [move_error((p.dx_mm, p.dy_mm, p.yaw_deg), f)[0] for p, f in zip(library, first, strict=True)]
    repeat, spread = [], []
    for b in library:
        after = [matrix.pairs[(a.name, b.name)].moves for a in library]
        again = matrix.pairs[(b.name, b.name)].moves
        if len(again) >= 2:
            repeat.append(move_error(again[0], again[1])[0])
        moves = np.array([m[0][:2] for m in after if m])
        if len(moves) >= 2:
            spread.append(float(np.sqrt(np.mean(np.sum((moves - moves.mean(axis=0)) ** 2, axis=1)))))
    postures = [p for pair in matrix.pairs.values() for p in pair.postures]
    return {
        "world": name,
        "shift_median_mm": statistics.median(shift),
        "shift_max_mm": max(shift),
        "repeat_median_mm": statistics.median(repeat),
        "context_spread_median_mm": statistics.median(spread),
        "context_spread_max_mm": max(spread),
        "plays": len(postures),
        "caught_pc": 100.0 * sum(touching > 0 for _, touching in postures) / len(postures),
        "off_home_pc": 100.0 * sum(off > OFF_HOME_RAD for off, _ in postures) / len(postures),
        "first_moves": first,
    }


def markdown(rows: list[dict], library: Path, base: list[Path]) -> str:
    robot = options.scenario_files_label(base)
    lines = [
        "### How the library's moves change from world to world",
        "",
        f"Library `{os.path.relpath(library)}`, its translations. Shift: the first move (from the "
        "initial posture) against the library's move. Repeat: a primitive played twice after "
        "itself, the second move against the first. Context spread: a primitive's moves after each "
        "translation (itself included), RMS distance from their mean; a rule that learns one move "
        "per primitive cannot predict this part. Caught: the plays of the chains (every primitive "
        "after every translation, then again) that end with touch pads pressed together; off HOME: "
        f"that end with a joint more than {OFF_HOME_RAD:g} rad from HOME. The worlds overlay {robot}.",
        "",
        "| world | shift median mm | shift max mm | repeat median mm | context spread median mm "
        "| context spread max mm | caught | off HOME |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in rows:
        lines.append(
            f"| {r['world']} | {r['shift_median_mm']:.1f} | {r['shift_max_mm']:.1f} | "
            f"{r['repeat_median_mm']:.1f} | {r['context_spread_median_mm']:.1f} | "
            f"{r['context_spread_max_mm']:.1f} | {r['caught_pc']:.0f}% | {r['off_home_pc']:.0f}% |"
        )
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_world_study_options(parser, DEFAULT_WORLDS, RESULTS / "robustness" / "world_chaining")
    args = parser.parse_args(argv)
    base = options.scenario_of(args)
    library = [
        p
        for p in load_library(args.library, base.module_count, base.fitness.n_max, base.states.levels)
        if not p.rotation
    ]
    rows = []
    for world in named_worlds(args.worlds, base, args.only):
        name = world.name
        backend = make_backend(scenario_of(world), args.workers)
        try:
            first = [
                m["moves"][0] for m in backend.map(chain_task, [([list(p.chromosome)],) for p in library])
            ]
            matrix = chain_matrix(backend, library, with_postures=True)
        finally:
            backend.close()
        rows.append(world_row(name, library, first, matrix))
        print(f"{name}: shift {rows[-1]['shift_median_mm']:.1f} mm, context spread "
              f"{rows[-1]['context_spread_median_mm']:.1f} mm, caught {rows[-1]['caught_pc']:.0f}%",
              flush=True)  # fmt: skip
    text = markdown(rows, args.library, options.scenario_files(args))
    write_json_atomic(
        args.out / "world_chaining.json", {"library": os.path.relpath(args.library), "worlds": rows}
    )
    write_text_atomic(args.out / "world_chaining.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "world_chaining.py"))
