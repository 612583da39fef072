"""The maps of moves for damaged robots: one `bsdrake map` per class of
damage in studies/worlds/damage_classes.yaml, each seeded with the intact
map's cells (studies/results/map/) simulated again on the damaged robot.

Usage: python studies/damage_classes.py [--out DIR] [--workers N] [--only NAME ...]

Each class is a map folder OUT/NAME/ (default
studies/results/robustness/trial/maps/); a finished one is left as it is,
a cut-short one is resumed, so the study can be run again after Ctrl-C.
Then the trial-and-error controller's library, OUT/../primitives.yaml: the
intact map's library file with the finished maps named in `damaged_maps:`
(`bsdrake follow --selection trial --library` takes it).
"""

from __future__ import annotations

import argparse
import os
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent
CLASSES = HERE / "worlds" / "damage_classes.yaml"
INTACT = HERE / "results" / "map"
OUT = HERE / "results" / "robustness" / "trial" / "maps"


def class_names() -> list[str]:
    import yaml

    return [w["name"] for w in yaml.safe_load(CLASSES.read_text())["worlds"]]


def damaged_maps_entries(out: Path, library: Path) -> list[dict]:
    """The `damaged_maps:` of the controller's library: each finished class,
    its broken modules (a whole leg: every module) and its map, relative to `library`."""
    import yaml

    per_leg = yaml.safe_load((INTACT / "config.yaml").read_text())["robot"]["modules_per_leg"]
    entries = []
    for world in yaml.safe_load(CLASSES.read_text())["worlds"]:
        file = out / world["name"] / "map.yaml"
        if not file.exists():
            continue
        modules = []
        for fault in world["scenario"]["faults"]:
            chosen = range(per_leg) if fault["module"] == "all" else [fault["module"]]
            modules += [[fault["leg"], m] for m in chosen]
        entries.append(
            {"name": world["name"], "modules": modules, "map": os.path.relpath(file, library.parent)}
        )
    return entries


def write_library(out: Path) -> Path:
    """The intact map's library with the damaged maps beside it (written atomically)."""
    import yaml

    from bsdrake.core.atomic import write_text_atomic

    library = out.parent / "primitives.yaml"
    entries = damaged_maps_entries(out, library)
    text = (INTACT / "map.yaml").read_text().rstrip("\n") + "\n"
    text += yaml.safe_dump({"damaged_maps": entries}, sort_keys=False, default_flow_style=None)
    write_text_atomic(library, text)
    return library


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=Path, default=OUT)
    ap.add_argument("--workers", type=int, default=2)
    ap.add_argument("--only", nargs="+", default=None, metavar="NAME")
    args = ap.parse_args(argv)
    names = class_names()
    unknown = sorted(set(args.only or ()) - set(names))
    if unknown:
        print(f"error: --only {unknown[0]}: not a class of {CLASSES}", file=sys.stderr)
        return 2
    for name in args.only or names:
        out = args.out / name
        rel = os.path.relpath
        bsdrake = [sys.executable, "-m", "bsdrake", "map", "--out", rel(out), "--workers", str(args.workers)]
        if (out / "map.yaml").exists():
            print(f"[damage classes] {name}: done ({out})")
            continue
        if (out / "map.json").exists():
            command = [*bsdrake, "--resume"]
        else:
            command = [
                *bsdrake,
                "--profile",
                "map-damaged",
                "--world",
                rel(CLASSES),
                name,
                "--from",
                rel(INTACT),
            ]
        print(f"[damage classes] {name}: {' '.join(command[2:])}", flush=True)
        done = subprocess.run(command)
        if done.returncode != 0:
            return done.returncode
    library = write_library(args.out)
    print(f"[damage classes] wrote {os.path.relpath(library)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
