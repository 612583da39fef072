"""Turning on the spot: the rotation primitives and heading control.

From the committed results: the rotation runs' tables (each source of
rotation primitives), the path suite under the paper, adaptive and heading
rules with the library that has turns, and two follows made here with that
library: a 60 cm line with and without heading control (the figure: the
heading over the line) and a line that must end facing 30 degrees.

Usage: python studies/rotation.py [--library LIB] [--out DIR]
Writes rotation.md, rotation.json and heading.png/svg.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import math
import sys
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.scenario import load_scenario
from bsdrake.following.follower import PathFollower
from bsdrake.following.paths import load_path
from bsdrake.library.primitives import load_library
from bsdrake.output.plots import heading_plot
from bsdrake.search.table2 import read_best

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results"
SOURCES = {  # where rotation primitives come from, and how they were made
    "paper profile (C = 100, no elitism), 400 generations": RESULTS / "table2-paper",
    "paper profile with windowed selection, 400 generations": RESULTS / "rotations-window",
    "rescored from the 8 translation runs' records (top 150)": RESULTS / "rotations-rescored",
}


def rotation_rows() -> list[dict]:
    rows = []
    for source, folder in SOURCES.items():
        for sense in ("ccw", "cw"):
            run = folder / f"rotation_{sense}"
            if not (run / "best.json").exists():
                continue
            best = read_best(run)
            r = best["record"]
            complete = "generations" not in best or best["generations"] in (0, 400)
            rows.append(
                {
                    "source": source,
                    "rotation": sense,
                    "fitness": r["fitness"],
                    "yaw_deg": r["yaw_deg"],
                    "moved_mm": math.hypot(r["dx_mm"], r["dy_mm"]),
                    "d_path_mm": r["d_path_mm"],
                    "d_target_mm": r["d_target_mm"],
                    "q": r["n_states"],
                    "faults": ";".join(r["faults"]) or "none",
                    "generations": best.get("generations"),
                    "complete": complete,
                }
            )
    return rows


def follow(path_file: Path, library, selection: str):
    path = dataclasses.replace(load_path(path_file), selection=selection)
    result, trajectory, log = PathFollower(load_scenario(), path, library).run()
    return path, result, trajectory, log


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, default=RESULTS / "library-with-turns" / "primitives.yaml")
    parser.add_argument("--out", type=Path, default=RESULTS / "rotation")
    args = parser.parse_args(argv)
    library = load_library(args.library)
    turns = [p for p in library if p.rotation]
    lines = [
        "## Rotation primitives",
        "",
        "| source | rotation | F | yaw | moved mm | D_path mm | D_target mm | q | faults |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | --- |",
    ]
    rows = rotation_rows()
    for r in rows:
        note = "" if r["complete"] else f" (generation {r['generations']} of 400, paused)"
        lines.append(
            f"| {r['source']}{note} | {r['rotation']} | {r['fitness']:.2f} | "
            f"{r['yaw_deg']:+.2f}° | {r['moved_mm']:.2f} | {r['d_path_mm']:.2f} | "
            f"{r['d_target_mm']:.2f} | {r['q']} | {r['faults']} |"
        )
    shown = args.library.relative_to(HERE.parent) if args.library.is_absolute() else args.library
    lines += [
        "",
        f"Library `{shown}`: "
        + ", ".join(f"{p.name} {p.yaw_deg:+.2f}° per turn (F {p.fitness:.2f}, {p.run})" for p in turns)
        + ".",
        "",
    ]

    runs, outcomes = {}, {}
    for selection in ("adaptive", "heading"):
        path, result, trajectory, log = follow(
            HERE / "paths" / "long" / "line_600mm.yaml", library, selection
        )
        runs[selection] = (trajectory, log)
        outcomes[f"line_600mm/{selection}"] = result.to_json()
    path_end, end_result, _, _ = follow(HERE / "paths" / "long" / "line_turn_end.yaml", library, "heading")
    outcomes["line_turn_end/heading"] = end_result.to_json()
    lines += [
        "## A 60 cm line, with and without heading control",
        "",
        "| rule | reached | steps | turns | final error mm | max dev at step ends mm | final heading |",
        "| --- | --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    for selection in ("adaptive", "heading"):
        r = outcomes[f"line_600mm/{selection}"]
        lines.append(
            f"| {selection} | {r['reached']} | {r['steps']} | {r['turns']} | "
            f"{r['final_error_mm']:.1f} | {r['max_step_end_cross_track_mm']:.1f} | "
            f"{r['final_heading_deg']:+.1f}° |"
        )
    r = end_result.to_json()
    lines += [
        "",
        f"A 20 cm line that must end facing {path_end.end_heading_deg:g}°, heading rule: "
        f"reached {r['reached']}, {r['steps']} steps ({r['turns']} turns), final heading "
        f"{r['final_heading_deg']:+.1f}° (error {r['final_heading_error_deg']:+.1f}°), "
        f"final error {r['final_error_mm']:.1f} mm.",
        "",
    ]

    suite = RESULTS / "path-suite-turns" / "suite.csv"
    if suite.exists():
        with open(suite) as f:
            table = list(csv.DictReader(f))
        lines += [
            "## The path suite with the library that has turns",
            "",
            "| path | rule | reached | steps | turns | transitions | final error mm | "
            "max dev at step ends mm | RMS dev mm | final heading |",
            "| --- | --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
        ]
        for t in table:
            lines.append(
                f"| {t['path']} | {t['rule']} | {t['reached']} | {t['steps']} | "
                f"{t.get('turns', '')} | {t['transitions']} | "
                f"{float(t['final_error_mm']):.1f} | "
                f"{float(t['max_step_end_cross_track_mm']):.1f} | "
                f"{float(t['rms_cross_track_mm']):.1f} | "
                f"{float(t.get('final_heading_deg', 'nan')):+.1f}° |"
            )
    text = "\n".join(lines) + "\n"
    write_text_atomic(args.out / "rotation.md", text)
    write_json_atomic(
        args.out / "rotation.json", {"rotations": rows, "follows": outcomes, "library": str(args.library)}
    )
    heading_plot(
        runs,
        args.out / "heading",
        "Heading along a 60 cm line: adaptive rule (8 directions) against heading control with turns",
    )
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "rotation.py"))
