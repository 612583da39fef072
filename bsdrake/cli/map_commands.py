"""The command that builds the map of moves: map."""

from __future__ import annotations

import shlex
import subprocess
import sys
from pathlib import Path

from bsdrake.cli.options import (
    add_engine,
    add_scenario_options,
    announce,
    progress,
    scenario_files,
    scenario_of,
    written_line,
)


def source_commit() -> str:
    """The commit the code runs at ("unknown" outside a git checkout)."""
    root = Path(__file__).resolve().parents[2]
    try:
        done = subprocess.run(
            ["git", "rev-parse", "--short", "HEAD"], cwd=root, capture_output=True, text=True
        )
    except OSError:
        return "unknown"
    return done.stdout.strip() or "unknown"


def cmd_map(args) -> int:
    from bsdrake.mapping.map_run import MapRun, seeds_for
    from bsdrake.mapping.outputs import write_map_outputs
    from bsdrake.search.executors import make_backend

    out = Path(args.out)
    if args.resume:
        if args.starts_from or args.world:
            from bsdrake.core.errors import UserError

            raise UserError(
                "--resume continues a map as it was made: give only --out (and --simulations, --workers, "
                "and --config/--profile for map.improve_*)"
            )
        run = MapRun.open(out)
        if args.scenario_files:
            from bsdrake.core.scenario import load_scenario

            files = scenario_files(args)
            given = " ".join(str(f) for f in files)
            if run.change_improvement(load_scenario([out / "config.yaml", *files]), given):
                m = run.scenario.map
                progress(
                    f"[map] improvement from simulation {m.improve_from} on "
                    f"(map.improve_probability {m.improve_probability:g}, "
                    f"F up to {m.improve_max_fitness_mm:g} mm); written to {out / 'config.yaml'}"
                )
    else:
        scenario = scenario_of(args)
        seeds, seeded_from = seeds_for(scenario, args.starts_from or [])
        run = MapRun.create(out, scenario, seeds, seeded_from)
        progress(f"[map] {len(seeds)} seeds from {len(seeded_from)} folders (maps and runs)")
    backend = make_backend(run.scenario, args.workers, args.dask_scheduler)
    try:
        announce(backend)
        run.run(backend, progress, args.simulations)
    finally:
        backend.close()
    command = "bsdrake " + " ".join(shlex.quote(a) for a in sys.argv[1:])
    written = write_map_outputs(run, command, source_commit())
    print(run.progress_line(0.0).split(", ETA")[0])
    print(written_line(written))
    return 0


def add_commands(sub) -> None:
    m = sub.add_parser("map", help="MAP-Elites over the moves of one play: a map of moves (resumable)")
    m.add_argument("--out", type=Path, required=True, help="map folder")
    add_scenario_options(m)
    m.add_argument(
        "--from",
        dest="starts_from",
        type=Path,
        nargs="+",
        default=None,
        metavar="RUN_DIR",
        help="seed from the records of every run folder at or under these (with the robot's symmetries), "
        "or from the elites of a map folder (map.max_seeds of them at most, spread over the plane)",
    )
    add_engine(m)
    m.add_argument("--resume", action="store_true", help="continue the map in --out where it stopped")
    m.add_argument(
        "--simulations",
        type=int,
        default=None,
        help="simulations in all (to extend a map; default: its config's)",
    )
    m.set_defaults(func=cmd_map)
