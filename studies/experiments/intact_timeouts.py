"""Which modules time out on the intact robot, primitive by primitive, and
which only on a damaged one: the data a diagnosis of single broken modules
would need.

The diagnosis (bsdrake.following.diagnosis) calls a module broken when it
timed out in 3 of the last 4 primitives.  On the intact robot a base module
held by contact times out too, so maps for a broken base module misled it
(docs/results.md).  Here every translation of the library and its
repertoire is played twice on the intact robot and on each damaged one
(--damages), and the modules that time out on the second play are counted:
per module, the share of primitives in which it times out, and on the
damaged robot the share in which it times out where the intact robot's
same primitive does not (the evidence a per-primitive mask would leave).

Usage: python studies/experiments/intact_timeouts.py [--library LIB] [--damages NAME ...]
           [--out DIR] [--workers N] [--config FILE | --profile NAME ...]
           [--maps FILE ... --library-out DIR]

Writes OUT/timeouts.json (per robot, per chromosome key, the timed-out
steps per module) and OUT/timeouts.md (default
studies/results/robustness/intact_timeouts/); run again, it reads
timeouts.json instead of simulating (and refuses one measured on
another robot).  With --maps and --library-out it
also writes DIR/damage_maps.yaml, the maps of the --maps files (of two
with one name, the first file's) with the intact robot's timeouts
(`intact_timeouts:`, which the diagnosis then discounts), and
DIR/primitives.yaml, the library naming them.
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

import numpy as np
import yaml

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.errors import Interrupted, UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.core.scenario import scenario_to_dict
from bsdrake.core.typed_yaml import read_yaml_mapping
from bsdrake.library.damage_maps import DamageMaps, chromosome_key, damage_maps_yaml, merged_damage_maps
from bsdrake.library.primitives import load_library, load_repertoire
from bsdrake.robustness.damage_mapping import (
    base_module_damages,
    damaged_world,
    limp_leg_damages,
    repeated_timeouts_task,
)
from bsdrake.robustness.worlds import World, scenario_of
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parents[1]  # studies/
RESULTS = HERE / "results" / "robustness"


def share_table(title: str, shares: np.ndarray) -> list[str]:
    """A legs x modules table of shares in percent."""
    legs, modules = shares.shape
    lines = [f"{title}:", "", "| leg | " + " | ".join(f"module {m}" for m in range(modules)) + " |"]
    lines.append("| --- |" + " ---: |" * modules)
    lines += [
        f"| {leg} | " + " | ".join(f"{100 * v:.0f}%" for v in row) + " |" for leg, row in enumerate(shares)
    ]
    return [*lines, ""]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, default=RESULTS / "primitives.yaml", help="primitives.yaml")
    parser.add_argument("--damages", nargs="+", metavar="NAME", default=["leg1_base_limp"])
    parser.add_argument("--out", type=Path, default=RESULTS / "intact_timeouts", help="output folder")
    parser.add_argument(
        "--workers", type=int, default=min(2, os.cpu_count() or 1), help="local worker processes"
    )
    parser.add_argument(
        "--maps", nargs="+", type=Path, default=[], help="maps files to merge (a name's first map wins)"
    )
    parser.add_argument("--library-out", type=Path, help="where the library with the merged maps goes")
    options.add_scenario_options(parser)
    args = parser.parse_args(argv)
    if bool(args.maps) != bool(args.library_out):
        raise UserError("--maps and --library-out go together")
    maps = merged_damage_maps(args.maps)  # checked before anything is simulated
    base = options.scenario_of(args)
    shape = (base.module_count, base.fitness.n_max, base.states.levels)
    library = load_library(args.library, *shape)
    translations = [p for p in [*library, *load_repertoire(args.library, *shape)] if not p.rotation]
    known = {d.name: d for d in limp_leg_damages(base.robot.legs) + base_module_damages(base.robot.legs)}
    for name in args.damages:
        if name not in known:
            raise UserError(f"--damages: no damage named {name!r} (known: {', '.join(known)})")
    intact_world = World("intact", scenario_to_dict(base), "named")
    robots = [intact_world] + [damaged_world(intact_world, known[name]) for name in args.damages]
    keys = [chromosome_key(p) for p in translations]
    # A chromosome can be both a library primitive and a repertoire variant: play each once.
    distinct = {k: p for k, p in zip(keys, translations, strict=True)}
    per_robot: dict[str, dict[str, list[int]]] = {}
    scenarios = {w.name.removeprefix("intact+"): json.loads(json.dumps(w.scenario)) for w in robots}
    saved = args.out / "timeouts.json"
    if saved.exists():  # reuse what was measured on these robots; refuse to mix in another robot
        data = read_json_object(saved)
        if data.get("library") != os.path.relpath(args.library):
            raise UserError(f"{saved}: measured with another library; delete it or choose another --out")
        for name, per_key in data.get("robots", {}).items():
            if name in scenarios and data.get("scenarios", {}).get(name) != scenarios[name]:
                raise UserError(
                    f"{saved}: {name} measured on another robot; delete it or choose another --out"
                )
            if name in scenarios and isinstance(per_key, dict) and sorted(per_key) == sorted(distinct):
                per_robot[name] = per_key
    try:
        for world in robots:
            name = world.name.removeprefix("intact+")
            if name in per_robot:
                continue
            backend = make_backend(scenario_of(world), args.workers)
            try:
                played = backend.map(
                    repeated_timeouts_task, [(list(p.chromosome),) for p in distinct.values()]
                )
            finally:
                backend.close()
            per_robot[name] = dict(zip(distinct, played, strict=True))
            print(f"{name}: {len(distinct)} primitives played", flush=True)
    except KeyboardInterrupt:
        raise Interrupted("interrupted; nothing was written (a run takes minutes: run it again)") from None
    used = {name: scenarios[name] for name in per_robot}
    write_json_atomic(
        saved, {"library": os.path.relpath(args.library), "scenarios": used, "robots": per_robot}
    )
    found = {name: [per_key[k] for k in keys] for name, per_key in per_robot.items()}
    legs, per_leg = base.robot.legs, base.robot.modules_per_leg
    intact = np.array(found["intact"]) > 0
    lines = [
        "# Module timeouts, primitive by primitive",
        "",
        f"Every translation of `{os.path.relpath(args.library)}` and its repertoire "
        f"({len(translations)}, {len(distinct)} distinct chromosomes, each simulated once), played twice "
        "in a row; a module counts when it timed out on the second play.",
        "",
        *share_table(
            "The intact robot: share of primitives in which the module times out",
            intact.mean(0).reshape(legs, per_leg),
        ),
    ]
    for name in args.damages:
        damaged = np.array(found[name]) > 0
        lines += share_table(
            f"{name}: share of primitives in which the module times out",
            damaged.mean(0).reshape(legs, per_leg),
        )
        lines += share_table(
            f"{name}: share in which it times out where the intact robot's same primitive does not",
            (damaged & ~intact).mean(0).reshape(legs, per_leg),
        )
    write_text_atomic(args.out / "timeouts.md", "\n".join(lines))
    print("\n".join(lines))
    if args.library_out:
        write_library_with_maps(args, maps, keys, intact, per_leg)
    return 0


def write_library_with_maps(
    args, maps: DamageMaps, keys: list[str], intact: np.ndarray, per_leg: int
) -> None:
    """LIBRARY_OUT/damage_maps.yaml (the --maps files' maps, and the intact
    robot's timeouts) and LIBRARY_OUT/primitives.yaml (--library naming them)."""
    timeouts = {
        k: [list(divmod(int(i), per_leg)) for i in np.flatnonzero(row)]
        for k, row in zip(keys, intact, strict=True)
    }
    header = {
        "source": f"the maps of {', '.join(map(os.path.relpath, args.maps))}; intact_timeouts from "
        f"{os.path.relpath(args.out / 'timeouts.json')} (studies/intact_timeouts.py)",
        "intact_timeouts": {k: v for k, v in timeouts.items() if v},
    }
    write_text_atomic(args.library_out / "damage_maps.yaml", damage_maps_yaml(maps, header))
    library = read_yaml_mapping(args.library) | {"damage_maps": "damage_maps.yaml"}
    write_text_atomic(args.library_out / "primitives.yaml", yaml.safe_dump(library, sort_keys=False))
    print(f"wrote {args.library_out}/damage_maps.yaml ({len(maps)} maps) and primitives.yaml")


if __name__ == "__main__":
    sys.exit(report_errors(main, "intact_timeouts.py"))
