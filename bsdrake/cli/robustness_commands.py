"""Commands that run a library across worlds: robustness."""

from __future__ import annotations

from pathlib import Path

from bsdrake.cli.options import (
    add_engine,
    add_intact_option,
    add_scenario_options,
    announce,
    progress,
    scenario_of,
    written_line,
)
from bsdrake.following.paths import RULES


def cmd_robustness(args) -> int:
    """Every (world, path, rule) follow at once; the tables and the grid."""
    from bsdrake.following.paths import load_path
    from bsdrake.library.primitives import load_library
    from bsdrake.output.plots import robustness_grid
    from bsdrake.robustness.runner import STEP_END_TOLERANCE_MM, read_rows, run_all, write_tables
    from bsdrake.robustness.worlds import limp_leg_worlds, load_worlds
    from bsdrake.search.executors import make_backend

    scenario = scenario_of(args, [args.library])
    for path in args.paths:
        load_path(path)  # a bad file stops us before any simulation
    load_library(args.library, scenario.module_count, scenario.fitness.n_max, scenario.states.levels)
    worlds = load_worlds(args.worlds, scenario)
    intact_rows = read_rows(args.intact) if args.intact else []
    out = Path(args.out)
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        announce(backend)
        print(
            f"robustness: {len(worlds)} worlds x {len(args.paths)} paths x {len(args.selection)} rules",
            flush=True,
        )
        rows = run_all(out, args.library, args.paths, args.selection, worlds, backend, progress, args.resume)
    finally:
        backend.close()
    title = f"{args.library} across {len(worlds)} worlds"
    written = write_tables(out, rows, title, limp_leg_worlds(worlds, scenario), intact_rows)
    written += robustness_grid(rows, out / "robustness", title, STEP_END_TOLERANCE_MM)
    print((out / "robustness.md").read_text().split("\n\n")[2])
    print(written_line(written))
    return 0


def add_commands(sub) -> None:
    rob = sub.add_parser("robustness", help="follow paths with a library across many worlds (resumable)")
    rob.add_argument("--library", type=Path, required=True, help="primitives.yaml")
    rob.add_argument("--paths", nargs="+", type=Path, required=True, metavar="PATH", help="path YAML files")
    rob.add_argument("--worlds", type=Path, required=True, metavar="WORLDS.yaml", help="the worlds file")
    rob.add_argument("--out", type=Path, required=True, help="output folder")
    rob.add_argument("--selection", nargs="+", choices=RULES, default=["adaptive"], metavar="RULE")
    rob.add_argument("--resume", action="store_true", help="continue the run in --out")
    add_intact_option(rob)
    add_scenario_options(rob)
    add_engine(rob)
    rob.set_defaults(func=cmd_robustness)
