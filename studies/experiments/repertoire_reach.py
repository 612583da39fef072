"""How far a library, and its repertoire beside it, can step in each
direction in other worlds: what a recovery rule has to choose from.

For every world named, each translation of the library and of its
repertoire is played three times in a row from the initial posture: its
first move, and its repeated move (the mean of the next two, each from the
posture it left itself).  For every direction of
travel (every 15 degrees) its *reach* is the longest mean advance per step
along that direction of one primitive repeated or two played in turn,
whose mean move ends within --lateral-mm of it (and each single move
within 15 mm), with the library alone and with the repertoire too.  A direction whose reach is
short with the repertoire too cannot be walked fast by any choice among
these primitives (a move after another primitive differs again, see
world_chaining.py), so the steps a damaged robot needs there are bounded
below by the path's length over that reach.

Usage: python studies/experiments/repertoire_reach.py [--library LIB] [--worlds FILE]
           [--only NAME ...] [--lateral-mm MM] [--out DIR] [--workers N]
           [--config FILE | --profile NAME ...]

Writes OUT/reach.md, reach.json and reach.png/svg (default
studies/results/robustness/reach/).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
from pathlib import Path

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.library.primitives import load_library, load_repertoire
from bsdrake.robustness.reach import PLAYS, STEP_LATERAL_MM, played_moves, reach
from bsdrake.robustness.worlds import named_worlds, scenario_of
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parents[1]  # studies/
RESULTS = HERE / "results"
DIRECTIONS_DEG = list(range(0, 360, 15))
DEFAULT_WORLDS = ["nominal", "leg3_limp", "leg1_base_limp", "legs_1_and_4_limp", "servo_effort_minus_40pc"]
# A direction is "short" when its reach is under this [mm] (half the 20 mm step).
SHORT_MM = 10.0


def world_row(name: str, first: list, repeated: list, library_size: int, lateral_mm: float) -> dict:
    """A world's reach per direction: the library's and with the repertoire,
    by the repeated moves, and with the repertoire by the first moves."""
    library = [reach(repeated[:library_size], d, lateral_mm) for d in DIRECTIONS_DEG]
    both = [reach(repeated, d, lateral_mm) for d in DIRECTIONS_DEG]
    both_first = [reach(first, d, lateral_mm) for d in DIRECTIONS_DEG]
    return {
        "world": name,
        "library_reach_mm": library,
        "with_repertoire_reach_mm": both,
        "with_repertoire_first_move_reach_mm": both_first,
        "short_directions_deg": [d for d, r in zip(DIRECTIONS_DEG, both, strict=True) if r < SHORT_MM],
    }


def _median_least(values: list[float]) -> str:
    return f"{statistics.median(values):.1f} / {min(values):.1f}"


def markdown(rows: list[dict], library: Path, lateral_mm: float, base: list) -> str:
    robot = options.scenario_files_label(base)
    lines = [
        "### Reach of a library and its repertoire",
        "",
        f"Library `{os.path.relpath(library)}`; the worlds overlay {robot}. Reach: per direction of "
        f"travel (every 15°), the longest mean advance per step of one primitive repeated or two played "
        f"in turn, whose mean move ends within {lateral_mm:g} mm of the direction and each move within "
        f"{STEP_LATERAL_MM:g} mm. Repeated: each primitive played {PLAYS} times from the initial "
        f"posture, the mean of its moves after the first; first move: the first alone. "
        f"Short: a reach under {SHORT_MM:g} mm with the repertoire (repeated).",
        "",
        "| world | library, repeated: median / least mm | with repertoire, first move | "
        "with repertoire, repeated | short directions |",
        "| --- | ---: | ---: | ---: | --- |",
    ]
    for r in rows:
        short = ", ".join(f"{d}°" for d in r["short_directions_deg"]) or "none"
        lines.append(
            f"| {r['world']} | {_median_least(r['library_reach_mm'])} | "
            f"{_median_least(r['with_repertoire_first_move_reach_mm'])} | "
            f"{_median_least(r['with_repertoire_reach_mm'])} | {short} |"
        )
    return "\n".join(lines) + "\n"


def figure(rows: list[dict], out: Path) -> list[Path]:
    """One polar panel per world: the reach in every direction, library alone and with the repertoire."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bsdrake.output.plots import save_figure

    fig, axes = plt.subplots(
        1, len(rows), subplot_kw={"projection": "polar"}, figsize=(3.2 * len(rows), 4.0), squeeze=False
    )
    angles = [math.radians(d) for d in DIRECTIONS_DEG + DIRECTIONS_DEG[:1]]
    top = max(max(r["with_repertoire_first_move_reach_mm"] + r["with_repertoire_reach_mm"]) for r in rows)
    for ax, r in zip(axes[0], rows, strict=True):
        for key, label, style in (
            ("library_reach_mm", "library, repeated", "--"),
            ("with_repertoire_first_move_reach_mm", "with repertoire, first move", ":"),
            ("with_repertoire_reach_mm", "with repertoire, repeated", "-"),
        ):
            ax.plot(angles, r[key] + r[key][:1], style, label=label)
        ax.set_ylim(0, top * 1.05)
        ax.set_rticks([10, 20])
        ax.set_rlabel_position(112.5)
        ax.set_title(r["world"], fontsize=9, pad=14)
        ax.tick_params(labelsize=7)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="lower center", ncol=3, fontsize=8)
    fig.suptitle("Reach per direction of travel [mm]: the mean advance per step", fontsize=10)
    fig.subplots_adjust(bottom=0.16, top=0.80, wspace=0.45)
    return save_figure(fig, out / "reach")


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    options.add_world_study_options(parser, DEFAULT_WORLDS, RESULTS / "robustness" / "reach")
    parser.add_argument("--lateral-mm", type=options.positive_float, default=5.0)
    args = parser.parse_args(argv)
    base = options.scenario_of(args)
    shape = (base.module_count, base.fitness.n_max, base.states.levels)
    library = [p for p in load_library(args.library, *shape) if not p.rotation]
    repertoire = [p for p in load_repertoire(args.library, *shape) if not p.rotation]
    if not repertoire:
        raise UserError(f"{args.library}: repertoire = none: nothing to compare the library with")
    rows = []
    for world in named_worlds(args.worlds, base, args.only):
        name = world.name
        backend = make_backend(scenario_of(world), args.workers)
        try:
            first, repeated = played_moves(backend, library + repertoire)
        finally:
            backend.close()
        rows.append(world_row(name, first, repeated, len(library), args.lateral_mm))
        r = rows[-1]
        print(f"{name}: reach (median / least mm) library {_median_least(r['library_reach_mm'])}, "
              f"with repertoire {_median_least(r['with_repertoire_reach_mm'])}", flush=True)  # fmt: skip
    text = markdown(rows, args.library, args.lateral_mm, options.scenario_files(args))
    write_json_atomic(
        args.out / "reach.json",
        {"library": os.path.relpath(args.library), "lateral_mm": args.lateral_mm, "worlds": rows},
    )
    write_text_atomic(args.out / "reach.md", text)
    figure(rows, args.out)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "repertoire_reach.py"))
