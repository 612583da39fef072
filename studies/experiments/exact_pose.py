"""How much of what the recovery rule loses in noisy worlds is the noise? The same worlds, sensed exactly.

Usage: python studies/experiments/exact_pose.py --out DIR [--folders DIR ...] [--workers N] [--resume]

For each robustness folder (default: the seven held-out files' runs, as
`first_plays.py` reads them) it takes the worlds of its robust+recovery
runs whose pose or heading is measured with noise, as they were drawn (a
sample's friction, masses and servos, a fault), and writes them to
DIR/NAME/worlds.yaml with `sensing.pose_noise_mm` and `heading_noise_deg`
set to 0 (a touch dropout stays). Then `bsdrake robustness` follows the
folder's paths there with its library and the recovery rule
(DIR/NAME/robustness.*; resumable with --resume), and DIR/exact_pose.md
sets each run beside the same world with its noise: how many are ok
either way, and which change.

What is left failing with an exact pose is what no estimate of the pose
can win back.
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from collections.abc import Sequence
from pathlib import Path

import yaml

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.robustness.runner import STEP_END_TOLERANCE_MM, read_rows

HERE = Path(__file__).resolve().parents[1]  # studies/
ROOT = HERE.parent
sys.path.insert(0, str(Path(__file__).resolve().parent))
from first_plays import CONTROLLER, HELD_OUT, NOISE_KEYS, RESULTS, is_noisy  # noqa: E402


def exact_pose_worlds(manifest: dict) -> list[dict]:
    """The manifest's noisy worlds as named worlds, each as it was drawn, with the pose sensed exactly."""
    worlds = []
    for world in manifest["worlds"]:
        if is_noisy(world["scenario"]):
            scenario = {**world["scenario"]}
            scenario["sensing"] = {**scenario["sensing"], **{k: 0.0 for k in NOISE_KEYS}}
            worlds.append({"name": world["name"], "scenario": scenario})
    return worlds


def ok(row: dict) -> bool:
    """The verdict the runner wrote in a robustness.csv row (runner.is_ok)."""
    return row["ok"] == "True"


def run_folder(folder: Path, out: Path, workers: int, resume: bool) -> None:
    """The folder's noisy worlds sensed exactly, followed as its runs were."""
    manifest = read_json_object(folder / CONTROLLER / "robustness.json")
    worlds = exact_pose_worlds(manifest)
    if not worlds:
        return
    out.mkdir(parents=True, exist_ok=True)
    worlds_file = out / "worlds.yaml"
    text = f"# {folder.name}'s noisy worlds as drawn, the pose sensed exactly (studies/exact_pose.py)\n"
    text += yaml.safe_dump({"worlds": worlds}, sort_keys=False)
    if not (resume and worlds_file.is_file()):
        write_text_atomic(worlds_file, text)
    elif worlds_file.read_text() != text:
        raise UserError(f"{worlds_file}: not the worlds of {folder} (delete it, or run without --resume)")
    command = [
        sys.executable, "-m", "bsdrake", "robustness", "--library", manifest["library"],
        "--paths", *manifest["paths"], "--worlds", str(worlds_file), "--selection", *manifest["rules"],
        "--out", str(out / "runs"), "--workers", str(workers),
        *(["--resume"] if resume and (out / "runs").exists() else []),
    ]  # fmt: skip
    print(f"{folder.name}: {len(worlds)} worlds x {len(manifest['paths'])} paths", flush=True)
    result = subprocess.run(command, cwd=ROOT)
    if result.returncode != 0:
        raise SystemExit(result.returncode)


def report(folders: Sequence[Path], out: Path) -> str:
    lines = [
        "### The noisy held-out worlds, sensed exactly",
        "",
        f"The {CONTROLLER} runs in the worlds whose pose or heading is measured with noise, "
        "and the same worlds (as drawn) with the pose and heading measured exactly. "
        f"Ok: reached, every step end within {STEP_END_TOLERANCE_MM:g} mm.",
        "",
        "| held-out file | runs | ok with noise | ok sensed exactly | lost to noise | won by noise |",
        "| --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    changed, totals, every, every_ok = [], [0, 0, 0, 0, 0], 0, 0
    for folder in folders:
        exact_csv = out / folder.name / "runs" / "robustness.csv"
        if not exact_csv.is_file():
            continue
        noisy = {
            (r["world"], r["path"]): r
            for r in read_rows(folder / "robustness.csv")
            if r["rule"] == CONTROLLER
        }
        exact = {(r["world"], r["path"]): r for r in read_rows(exact_csv)}
        keys = [k for k in exact if k in noisy]
        every += len(noisy)
        every_ok += sum(ok(r) for k, r in noisy.items() if k not in exact)
        with_noise = sum(ok(noisy[k]) for k in keys)
        exactly = sum(ok(exact[k]) for k in keys)
        lost = [k for k in keys if ok(exact[k]) and not ok(noisy[k])]
        won = [k for k in keys if ok(noisy[k]) and not ok(exact[k])]
        counts = [len(keys), with_noise, exactly, len(lost), len(won)]
        totals = [a + b for a, b in zip(totals, counts, strict=True)]
        lines.append(f"| {folder.name} | " + " | ".join(map(str, counts)) + " |")
        for k in lost + won:
            a, b = noisy[k], exact[k]
            changed.append(
                f"| {folder.name} | {k[0]} | {k[1]} | {float(a['max_step_end_cross_track_mm']):.1f} | "
                f"{float(b['max_step_end_cross_track_mm']):.1f} | {'ok' if ok(b) else 'not ok'} |"
            )
    lines.append("| all | " + " | ".join(map(str, totals)) + " |")
    lines += [
        "",
        f"Over all {every} runs of these files (their worlds without noise as they were): "
        f"{every_ok + totals[1]} ok, and {every_ok + totals[2]} "
        f"({(every_ok + totals[2]) / max(every, 1):.0%}) with the noisy worlds sensed exactly.",
    ]
    if changed:
        lines += [
            "",
            "The runs that change (worst step end, mm):",
            "",
            "| held-out file | world | path | with noise | sensed exactly | now |",
            "| --- | --- | --- | ---: | ---: | --- |",
            *changed,
        ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", type=Path, required=True, help="where the runs and exact_pose.md go")
    parser.add_argument("--folders", nargs="+", type=Path, help="robustness folders (default: the held-out)")
    parser.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    parser.add_argument("--resume", action="store_true", help="continue the runs in --out")
    args = parser.parse_args(argv)
    folders = [f.resolve() for f in args.folders] if args.folders else [RESULTS / name for name in HELD_OUT]
    out = args.out.resolve()
    for f in folders:
        if not (f / CONTROLLER / "robustness.json").is_file():
            raise UserError(f"{f}: no {CONTROLLER}/robustness.json (not a robustness study's folder)")
    if out.exists() and any(out.iterdir()) and not args.resume:
        raise UserError(f"{args.out}: not empty; continue it with --resume")
    for f in folders:
        run_folder(f, out / f.name, args.workers, args.resume)
    text = report(folders, out)
    print(text, end="")
    write_text_atomic(out / "exact_pose.md", text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(lambda: main(), prog="exact_pose.py"))
