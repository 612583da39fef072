"""Damage maps for diagnosis: what the library's translations do on a robot
with a limp leg, or two (or, named with --damages, a limp base module),
simulated in advance.

For each damage, every translation of the library and its repertoire is
played repeated in each world of --worlds with that damage
(bsdrake.robustness.damage_mapping); the map keeps their mean moves and a
library chosen by them.  The recovery rule reads the maps a library names:
once the module state machines' timeouts show which modules are broken
(bsdrake.following.diagnosis), it walks with that damage's map.

Usage: python studies/damage_maps.py [--library LIB] [--worlds FILE]
           [--damages NAME ...] [--with-maps FILE ...] [--out DIR] [--workers N]
           [--config FILE | --profile NAME ...]

Writes OUT/moves/DAMAGE/WORLD.json (each world's moves, reused when run
again, per translation: a stopped run goes on where it stopped, and a
library with more translations simulates only those), OUT/damage_maps.yaml
(with the maps of --with-maps after its own) and OUT/primitives.yaml: the
library and its repertoire, naming the maps (default
studies/results/robustness/diagnosis/).
"""

from __future__ import annotations

import argparse
import json
import os
import sys
from pathlib import Path

from bsdrake.cli import options
from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.errors import Interrupted, UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.library.damage_maps import chromosome_key, damage_maps_yaml, merged_damage_maps
from bsdrake.library.primitives import library_yaml, load_library, load_repertoire
from bsdrake.robustness.damage_mapping import (
    base_module_damages,
    damage_map,
    damaged_world,
    limp_leg_damages,
)
from bsdrake.robustness.reach import played_moves
from bsdrake.robustness.worlds import load_worlds, scenario_of
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parent
RESULTS = HERE / "results" / "robustness" / "diagnosis"
WORLDS = HERE / "worlds" / "damage_maps.yaml"


def world_moves(path: Path, world, translations, workers: int) -> list[list[float]]:
    """The translations' repeated moves in `world`: read from `path` for those
    measured there already (in this world), simulated for the rest, and all
    written back in the translations' order, so a run with more translations
    simulates only the new ones and ends as a fresh run would."""
    keys = [chromosome_key(p) for p in translations]
    known: dict[str, tuple[list[float], list[float]]] = {}
    if path.exists():
        data = read_json_object(path)
        if data.get("scenario") != json.loads(json.dumps(world.scenario)):
            raise UserError(f"{path}: measured on another robot or world; delete it or choose another --out")
        chromosomes, first, repeated = data.get("chromosomes"), data.get("first"), data.get("repeated")
        if not all(isinstance(v, list) for v in (chromosomes, first, repeated)) or not (
            len(chromosomes) == len(first) == len(repeated)
        ):
            raise UserError(f"{path}: repeated = {repeated!r:.40}: expected one move per chromosome")
        known = {k: (f, r) for k, f, r in zip(chromosomes, first, repeated, strict=True)}
    missing = [p for p, k in zip(translations, keys, strict=True) if k not in known]
    if missing or list(known) != keys:
        if missing:
            backend = make_backend(scenario_of(world), workers)
            try:
                first, repeated = played_moves(backend, missing)
            finally:
                backend.close()
            known |= {chromosome_key(p): m for p, *m in zip(missing, first, repeated, strict=True)}
        write_json_atomic(
            path,
            {
                "scenario": world.scenario,
                "chromosomes": keys,
                "first": [known[k][0] for k in keys],
                "repeated": [known[k][1] for k in keys],
            },
        )
    return [known[k][1] for k in keys]


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, default=options.STUDY_LIBRARY, help="primitives.yaml")
    parser.add_argument("--worlds", type=Path, default=WORLDS, help="the worlds the maps are simulated in")
    parser.add_argument(
        "--damages", nargs="+", metavar="NAME", help="the damages to map (default: every limp leg and pair)"
    )
    parser.add_argument(
        "--with-maps",
        nargs="+",
        type=Path,
        default=[],
        metavar="FILE",
        help="maps files whose maps join the ones made here (a name made here wins)",
    )
    parser.add_argument("--out", type=Path, default=RESULTS, help="output folder")
    parser.add_argument(
        "--workers", type=int, default=min(2, os.cpu_count() or 1), help="local worker processes"
    )
    options.add_scenario_options(parser)
    args = parser.parse_args(argv)
    base = options.scenario_of(args)
    shape = (base.module_count, base.fitness.n_max, base.states.levels)
    library, repertoire = load_library(args.library, *shape), load_repertoire(args.library, *shape)
    translations = [p for p in [*library, *repertoire] if not p.rotation]
    # The limp legs by default; a base module limp only when named (its maps
    # mislead the diagnosis: docs/results.md).
    damages = limp_leg_damages(base.robot.legs)
    known = damages + base_module_damages(base.robot.legs)
    names = [d.name for d in known]
    for name in args.damages or []:
        if name not in names:
            raise UserError(f"--damages: no damage named {name!r} (known: {', '.join(names)})")
    damages = [d for d in known if d.name in args.damages] if args.damages else damages
    worlds = load_worlds(args.worlds, base)
    joining = merged_damage_maps(args.with_maps, base.robot.legs, base.robot.modules_per_leg)
    maps = []
    try:
        for damage in damages:
            moves = []
            for world in worlds:
                path = args.out / "moves" / damage.name / f"{world.name}.json"
                moves.append(world_moves(path, damaged_world(world, damage), translations, args.workers))
                print(f"{damage.name}: {world.name} done", flush=True)
            maps.append(damage_map(damage, base.robot.modules_per_leg, library, translations, moves))
    except KeyboardInterrupt:
        raise Interrupted(
            f"interrupted; the worlds done are kept in {args.out / 'moves'}: run the same command to go on"
        ) from None
    made = {m.name for m in maps}
    maps += [m for m in joining if m.name not in made]
    timeouts = {k: [list(m) for m in v] for k, v in joining.intact_timeouts.items()}
    worlds_label = ", ".join(w.name for w in worlds)
    header = {
        "source": f"{os.path.relpath(args.library)}'s translations and repertoire played repeated "
        f"(studies/damage_maps.py) in {os.path.relpath(args.worlds)} ({worlds_label}) over "
        f"{options.scenario_files_label(options.scenario_files(args))}, with each damage"
        + (f"; and the maps of {', '.join(map(os.path.relpath, args.with_maps))}" if args.with_maps else ""),
    } | ({"intact_timeouts": timeouts} if timeouts else {})
    write_text_atomic(args.out / "damage_maps.yaml", damage_maps_yaml(maps, header))
    library_header = {
        "source": f"{os.path.relpath(args.library)}, naming its damage maps (studies/damage_maps.py)",
        "damage_maps": "damage_maps.yaml",
    }
    write_text_atomic(args.out / "primitives.yaml", library_yaml(library, library_header, repertoire))
    print(f"wrote {args.out / 'damage_maps.yaml'} ({len(maps)} maps) and {args.out / 'primitives.yaml'}")
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "damage_maps.py"))
