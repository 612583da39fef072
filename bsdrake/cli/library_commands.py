"""Commands on primitive libraries: library (choose one that chains), rescore, chain."""

from __future__ import annotations

import json
from pathlib import Path

from bsdrake.cli.options import (
    add_engine,
    add_goal_options,
    add_scenario_options,
    format_record,
    goal_of_args,
    positive_float,
    scenario_of,
    written_line,
)
from bsdrake.core.errors import UserError
from bsdrake.evaluation.record import LOG_FILE, has_log


def cmd_chain(args) -> int:
    """The chaining matrix of a library: every ordered pair, played i, j, j."""
    from bsdrake.library.chaining import chain_matrix, write_chain
    from bsdrake.library.primitives import load_library
    from bsdrake.search.executors import make_backend

    scenario = scenario_of(args, [args.library])
    library = load_library(
        args.library, scenario.module_count, scenario.fitness.n_max, scenario.states.levels
    )
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        matrix = chain_matrix(backend, library)
    finally:
        backend.close()
    tolerances = (args.tolerance_mm, args.tolerance_deg)
    written = write_chain(Path(args.out), matrix, f"chaining matrix of {args.library}", *tolerances)
    summary = matrix.summary(*tolerances)
    if args.json:
        print(json.dumps(summary, sort_keys=True))
    else:
        bad = ", ".join(summary["bad_pairs"]) or "none"
        print(
            f"{summary['pairs']} pairs: max error {summary['max_error_mm']:.2f} mm / "
            f"{summary['max_error_deg']:.2f} deg, median {summary['median_error_mm']:.2f} mm; "
            f"over {args.tolerance_mm:g} mm or {args.tolerance_deg:g} deg: {bad}"
        )
        print(f"wrote {', '.join(str(p) for p in written)}")
    return 0


def cmd_library(args) -> int:
    """A chaining library from any run folders (seeds of one goal pool their candidates)."""
    from bsdrake.library.builder import write_library
    from bsdrake.search.executors import make_backend

    scenario = scenario_of(args)
    for folder in args.runs:
        if not (folder / "run.json").exists():
            raise UserError(f"{folder}: not a run folder (no run.json)")
    worlds = None
    if args.worlds:
        from bsdrake.robustness.worlds import load_worlds

        worlds = load_worlds(args.worlds, scenario)
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        if worlds is None:
            written = write_library(Path(args.out), args.runs, backend, scenario.library, scenario=scenario)
        else:
            from bsdrake.robustness.robust_library import write_robust_library

            written = write_robust_library(
                Path(args.out), args.runs, worlds, backend, scenario, args.criterion
            )
    finally:
        backend.close()
    print(written_line(written))
    return 0


def cmd_rescore(args) -> int:
    """Other runs' most promising records, simulated again for a new goal."""
    from bsdrake.library.rescore import rescore
    from bsdrake.search.executors import make_backend

    goal = goal_of_args(args)
    scenario = scenario_of(args)
    for folder in args.runs:
        if not has_log(folder):
            raise UserError(f"{folder}: not a run folder (no {LOG_FILE})")
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        records = rescore(args.runs, goal, scenario, backend, args.top, Path(args.out))
    finally:
        backend.close()
    best = min(records, key=lambda r: r.fitness)
    print(f"rescored {len(records)} records for {goal.name}; best: {format_record(best)}")
    print(f"wrote {args.out}/ (run.json, config.yaml, {LOG_FILE}, best.json)")
    return 0


def add_commands(sub) -> None:
    chain = sub.add_parser("chain", help="the chaining matrix: every ordered pair of a library")
    chain.add_argument("--library", type=Path, required=True, help="primitives.yaml")
    chain.add_argument("--out", type=Path, required=True, help="output folder")
    add_scenario_options(chain)
    chain.add_argument(
        "--tolerance-mm",
        type=positive_float,
        default=3.0,
        help="a pair is bad when a move is off by more than this (default 3)",
    )
    chain.add_argument(
        "--tolerance-deg",
        type=positive_float,
        default=2.0,
        help="... or its heading by more than this (default 2)",
    )
    chain.add_argument("--json", action="store_true", help="print the summary as one JSON object")
    add_engine(chain)
    chain.set_defaults(func=cmd_chain)

    lib = sub.add_parser("library", help="choose a chaining library from run folders' records")
    lib.add_argument("--runs", nargs="+", type=Path, required=True, metavar="RUN_DIR")
    lib.add_argument("--out", type=Path, required=True, help="library folder")
    lib.add_argument(
        "--worlds",
        type=Path,
        default=None,
        metavar="WORLDS.yaml",
        help="a robust library: rank candidates by how their move holds across these worlds",
    )
    lib.add_argument("--criterion", choices=("mean", "worst"), default="mean", help="with --worlds")
    add_scenario_options(lib)
    add_engine(lib)
    lib.set_defaults(func=cmd_library)

    res = sub.add_parser("rescore", help="simulate other runs' most promising records for a new goal")
    res.add_argument("--runs", nargs="+", type=Path, required=True, metavar="RUN_DIR")
    add_goal_options(res, "rescore them as a turn")
    res.add_argument("--top", type=int, default=200, help="records to simulate (default 200)")
    res.add_argument("--out", type=Path, required=True, help="candidate folder")
    add_scenario_options(res)
    add_engine(res)
    res.set_defaults(func=cmd_rescore)
