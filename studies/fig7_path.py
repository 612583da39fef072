"""Fig. 7: an arbitrary curved path followed with the chained primitives.
Writes fig7.json, fig7.md and the plot fig7.png/svg.

Usage: python studies/fig7_path.py --library PRIMITIVES.yaml --out DIR [--path FILE]
"""

from __future__ import annotations

import argparse
import os
import sys
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.scenario import load_scenario
from bsdrake.following.follower import PathFollower, plot_decisions
from bsdrake.following.paths import load_path
from bsdrake.library.primitives import load_library
from bsdrake.output.plots import follow_plot

HERE = Path(__file__).resolve().parent


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--path", type=Path, default=HERE / "paths" / "s_curve.yaml")
    args = parser.parse_args(argv)
    path, library = load_path(args.path), load_library(args.library)
    result, trajectory, decisions = PathFollower(load_scenario(), path, library).run()
    r = result.to_json()
    write_json_atomic(
        args.out / "fig7.json", {**r, "library": str(args.library), "path": os.path.relpath(args.path)}
    )
    used = ", ".join(f"{k}°: {v}" for k, v in r["primitives_used"].items() if v)
    table = (
        "\n".join(
            [
                "| path | reached | steps | transitions | final error mm | max dev mm | RMS dev mm "
                "| max dev at step ends mm | sim s |",
                "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
                f"| {path.name} ({path.length * 1000:.0f} mm) | {r['reached']} ({r['stop_reason']}) | "
                f"{r['steps']} | {r['transitions']} | {r['final_error_mm']:.1f} | "
                f"{r['max_cross_track_mm']:.1f} | {r['rms_cross_track_mm']:.1f} | "
                f"{r['max_step_end_cross_track_mm']:.1f} | {r['sim_time_s']:.1f} |",
                "",
                f"Primitives used: {used}.",
            ]
        )
        + "\n"
    )
    write_text_atomic(args.out / "fig7.md", table)
    follow_plot(
        {"chained primitives": (trajectory.xy, plot_decisions(decisions))},
        path,
        library,
        args.out / "fig7",
        f"Fig. 7: centre of the robot, {path.name}",
    )
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "fig7_path.py"))
