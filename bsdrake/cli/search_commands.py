"""Commands that search for primitives: evolve, extend, table2, campaign, and the main job `run`."""

from __future__ import annotations

import os
import sys
from pathlib import Path

from bsdrake.cli.options import (
    add_engine,
    add_goal_options,
    add_scenario_options,
    announce,
    finite_float,
    goal_of_args,
    listed,
    progress,
    scenario_name,
    scenario_of,
    written_line,
)
from bsdrake.core.errors import UserError
from bsdrake.core.scenario import PROFILES_DIR
from bsdrake.evaluation.goals import ROTATIONS

MAIN_JOB_PATH = PROFILES_DIR.parent / "paths" / "s_curve.yaml"
# The best committed library: primitives that do not lunge, with both turns (docs/results.md).
MAIN_JOB_LIBRARY = PROFILES_DIR.parent / "results" / "beyond" / "no-lunge" / "primitives.yaml"


def cmd_evolve(args) -> int:
    from bsdrake.search.executors import make_backend
    from bsdrake.search.runs import EvolutionRun

    goal = goal_of_args(args, required=False)
    if args.resume:
        run = EvolutionRun.open(args.resume)
        run.load_state()  # a corrupt checkpoint stops us before any worker starts
    else:
        if goal is None or args.out is None:
            raise UserError(
                "evolve needs --direction DEG or --rotation ccw|cw, and --out (or --resume RUN_DIR)"
            )
        scenario = scenario_of(args)
        starts, origins = None, None
        if args.starts_from:
            from bsdrake.search.starting_points import run_goal, starting_points, with_mirrored

            origins = [str(f) for f in args.starts_from]
            mirror = scenario.local_search.mirror
            # With mirror on, runs of the mirrored goal give mirrored starts
            # (0 and 180 deg mirror onto themselves).
            own = [f for f in args.starts_from if not (mirror and run_goal(f) == goal.mirrored() != goal)]
            starts = starting_points(own, goal, scenario.local_search.starts)
            if mirror:
                starts = with_mirrored(starts, args.starts_from, goal, scenario.local_search.starts, scenario)
        run = EvolutionRun.create(args.out, scenario, goal, args.seed, starts, origins)
    backend = make_backend(run.scenario, args.workers, args.dask_scheduler)
    try:
        announce(backend)
        r = run.evolve(backend, resume=bool(args.resume))["record"]
    finally:
        backend.close()
    print(
        f"best for {run.goal.name}: F = {r['fitness']:.3f} (D_path {r['d_path_mm']:.3f} mm, "
        f"D_target {r['d_target_mm']:.3f} mm, q = {r['n_states']}) -> {run.dir}/best.json"
    )
    write_run_diagrams(run.scenario, run.dir)
    return 0


def cmd_extend(args) -> int:
    """More generations for run folders, finished or not; nothing is simulated."""
    from bsdrake.search.runs import EvolutionRun

    if args.generations < 1:
        raise UserError(f"--generations {args.generations}: must be >= 1")
    runs = [EvolutionRun.open(folder) for folder in args.runs]
    # Every folder is checked, and its extension planned, before any is changed.
    plans = [(run, run.plan_extension(args.generations)) for run in runs]
    for run, state in plans:
        before = run.scenario.ga.generations
        if state is not None:
            run.extend(args.generations, state)
        print(f"{run.dir}: {before} -> {args.generations} generations; continue with --resume")
    return 0


def write_run_diagrams(scenario, out: Path) -> None:
    """Every run folder carries the diagrams of the scenario it ran."""
    from bsdrake.output.diagram_svg import write_diagrams

    if not (out / "diagrams" / "systems.svg").exists():
        write_diagrams(scenario, out / "diagrams")


def cmd_table2(args) -> int:
    """Table 2: the 8 directions (and, with --rotations, the turns) of one
    seed, plus any trial seeds of some directions, as one campaign; then the
    tables, plots and libraries."""
    from bsdrake.search.campaign import goals_of, prepare_runs, table2_layout, write_trials
    from bsdrake.search.executors import make_backend
    from bsdrake.search.table2 import DIRECTIONS_DEG, assemble, build_library

    out = Path(args.out)
    scenario = scenario_of(args)
    directions = [float(d) for d in args.directions] if args.directions else list(DIRECTIONS_DEG)
    rotations = list(ROTATIONS) if args.rotations else []
    goals = goals_of(directions, rotations)
    trial_seeds, trial_goals = table2_trials(args, directions)
    layout = table2_layout(args.seed)
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        if not args.assemble_only:
            announce(backend)
            starts = table2_starts(args, scenario, goals + trial_goals)
            runs = prepare_runs(out, scenario, goals, [args.seed], layout, True, starts)
            runs += prepare_runs(out, scenario, trial_goals, trial_seeds, layout, True, starts)
            for goal in goals:
                if all(run.goal != goal for run, _ in runs):
                    print(f"{goal.name}: finished run in {out / goal.folder}, reused")
            run_campaign(runs, backend, f"bsdrake table2 {' '.join(sys.argv[2:])}", bool(trial_seeds))
        write_run_diagrams(scenario, out)
        name = scenario_name(args)
        title = f"Table 2 ({name} profile, seed {args.seed})"
        written = assemble(out, title, directions, rotations, scenario.rotation.target_deg, args.compare)
        trial_folders = [layout(out, g, s) for s in trial_seeds for g in trial_goals]
        if trial_seeds:
            seeds = [args.seed, *trial_seeds]
            trials_title = f"Trials ({name} profile, seeds {listed(seeds)})"
            written += write_trials(out, trial_goals, seeds, trials_title, layout)
        written += build_library(
            out, directions, rotations, backend, scenario.library, trial_folders, scenario
        )
    finally:
        backend.close()
    for name, shown in (("table2.md", True), ("rotations.md", rotations), ("trials.md", trial_seeds)):
        if shown:
            print((out / name).read_text())
    print(written_line(written))
    return 0


def table2_starts(args, scenario, goals) -> dict | None:
    """--from DIR ... and --from-map MAPS NAME: each goal's starting points,
    for a local search (the runs' first, then the map's not among them)."""
    if not args.starts_from and not args.from_map:
        return None
    from bsdrake.library.damage_maps import load_damage_maps
    from bsdrake.search.starting_points import starting_points_by_goal, starting_points_from_map

    goals = list(dict.fromkeys(goals))
    count = scenario.local_search.starts
    out = {g: ([], []) for g in goals}
    if args.starts_from:
        out = starting_points_by_goal(args.starts_from, goals, count, scenario)
    if args.from_map:
        path, name = args.from_map
        robot = scenario.robot
        maps = {m.name: m for m in load_damage_maps(path, robot.legs, robot.modules_per_leg)}
        if name not in maps:
            raise UserError(f"--from-map {path}: no map named {name!r} (known: {', '.join(maps)})")
        for goal in goals:
            starts, origins = out[goal]
            found = starting_points_from_map(maps[name], goal, count, scenario.fitness.target_distance_mm)
            out[goal] = (starts + [c for c in found if c not in starts], [*origins, f"map {name}: {path}"])
    return out


def run_campaign(runs, backend, resume_command: str, label_seed: bool) -> None:
    """Evolve runs concurrently; Ctrl-C says how to resume them all."""
    from bsdrake.search.campaign import CampaignInterrupted, run_all

    try:
        run_all(runs, backend, progress, label_seed=label_seed)
    except KeyboardInterrupt:
        raise CampaignInterrupted(resume_command) from None


def table2_trials(args, directions: list[float]) -> tuple[list[int], list]:
    """--trial-seeds and --trial-directions, checked against the table's seed and directions."""
    from bsdrake.search.campaign import check_unique, goals_of

    seeds = list(args.trial_seeds or [])
    check_unique(seeds, "--trial-seeds: seed")
    if args.seed in seeds:
        raise UserError(f"--trial-seeds: {args.seed} is the table's own --seed")
    if not seeds:
        if args.trial_directions:
            raise UserError("--trial-directions: needs --trial-seeds")
        return [], []
    trial_directions = [float(d) for d in (args.trial_directions or [90.0])]
    for d in trial_directions:
        if d not in directions:
            raise UserError(f"--trial-directions: {d:g} is not one of the table's directions")
    return seeds, goals_of(trial_directions, [])


def cmd_campaign(args) -> int:
    """Every (goal, seed) run of a study concurrently over one executor."""
    from bsdrake.library.builder import write_library
    from bsdrake.search.campaign import (
        goals_of,
        open_campaign,
        prepare_runs,
        seed_layout,
        start_campaign,
        write_trials,
    )
    from bsdrake.search.executors import make_backend

    out = Path(args.out)
    if args.resume:
        info, scenario = open_campaign(out)
    else:
        if not args.seeds:
            raise UserError("campaign needs --seeds (or --resume)")
        scenario = scenario_of(args)
        info = start_campaign(out, scenario, args.directions or [], args.rotations or [], args.seeds)
    goals = goals_of(info["directions_deg"], info["rotations"])
    runs = prepare_runs(out, scenario, goals, info["seeds"], seed_layout, resume=True)
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        announce(backend)
        print(
            f"campaign: {len(goals)} goals x {len(info['seeds'])} seeds, {len(runs)} runs to go", flush=True
        )
        run_campaign(runs, backend, f"bsdrake campaign --resume --out {out}", len(info["seeds"]) > 1)
        written = write_trials(out, goals, info["seeds"], f"Trials ({len(info['seeds'])} seeds)")
        folders = [seed_layout(out, g, s) for s in info["seeds"] for g in goals]
        written += write_library(out, folders, backend, scenario.library, scenario=scenario)
    finally:
        backend.close()
    print((out / "trials.md").read_text())
    print(written_line(written))
    return 0


def cmd_run(args) -> int:
    """The main job: the quick Table 2 (all 8 directions) on all cores, then
    the robot walking a curved path with the best committed library (the
    one that does not lunge), saved as a Meshcat replay."""
    import dataclasses

    from bsdrake.cli.follow_commands import follow_path, follow_summary
    from bsdrake.cli.options import library_requirements
    from bsdrake.core.scenario import load_scenario_for
    from bsdrake.following.paths import load_path
    from bsdrake.library.primitives import load_library

    configs = [("config", path) for path in args.config]
    args.scenario_files = [("profile", args.profile), *configs]
    args.workers = args.workers or min(2, os.cpu_count() or 1)
    args.dask_scheduler, args.directions, args.assemble_only = None, None, False
    args.rotations, args.trial_seeds, args.trial_directions = False, None, None
    args.starts_from, args.from_map, args.compare = None, None, None
    cmd_table2(args)
    path = dataclasses.replace(load_path(MAIN_JOB_PATH), selection="adaptive")
    scenario = load_scenario_for(args.config, *library_requirements([MAIN_JOB_LIBRARY]))
    library = load_library(
        MAIN_JOB_LIBRARY, scenario.module_count, scenario.fitness.n_max, scenario.states.levels
    )
    out = Path(args.out) / "follow"
    print(
        f"following {os.path.relpath(MAIN_JOB_PATH)} with {os.path.relpath(MAIN_JOB_LIBRARY)} ...", flush=True
    )
    result, _ = follow_path(scenario, path, library, out, out / "replay.html")
    print(follow_summary(path, result))
    print(
        f"wrote {out}/ (result.json, trajectory.csv, decisions.json, follow.png/svg) and "
        f"{out / 'replay.html'}: open it in a browser to see the robot walk"
    )
    return 0


def add_commands(sub) -> None:
    run = sub.add_parser("run", help="the main job: the quick Table 2 on the default robot")
    run.add_argument("--profile", default="quick", help="GA profile (default: quick)")
    run.add_argument(
        "--config",
        type=Path,
        action="append",
        default=[],
        metavar="FILE",
        help="scenario YAML over the profile (a robot, faults, sensing); may repeat",
    )
    run.add_argument("--seed", type=int, default=1)
    run.add_argument("--workers", type=int, default=None, help="default: 2 (or the cores)")
    run.add_argument("--out", type=Path, default=Path("runs/table2-quick"), help="run folder")
    run.set_defaults(func=cmd_run)

    evo = sub.add_parser("evolve", help="evolve one direction or rotation (resumable)")
    add_goal_options(evo, "evolve a turn on the spot instead of a direction")
    add_scenario_options(evo, fitness=True)
    evo.add_argument("--seed", type=int, default=1)
    evo.add_argument("--out", type=Path, default=None, help="run folder")
    evo.add_argument("--resume", type=Path, default=None, metavar="RUN_DIR")
    add_from_option(
        evo,
        "RUN_DIR",
        "start from these runs' best records (runs of the goal; with local_search.mirror, "
        "of the mirrored goal too)",
    )
    add_engine(evo)
    evo.set_defaults(func=cmd_evolve)

    ext = sub.add_parser(
        "extend", help="give run folders more generations (they then continue like longer runs)"
    )
    ext.add_argument("runs", nargs="+", type=Path, metavar="RUN_DIR")
    ext.add_argument("--generations", type=int, required=True, help="generations in all")
    ext.set_defaults(func=cmd_extend)

    add_table2_parser(sub)

    camp = sub.add_parser("campaign", help="many (direction, seed) runs at once over one executor")
    add_scenario_options(camp, fitness=True)
    camp.add_argument("--directions", nargs="+", type=finite_float, default=None, metavar="DEG")
    camp.add_argument("--rotations", nargs="+", choices=ROTATIONS, default=None)
    camp.add_argument("--seeds", nargs="+", type=int, default=None, metavar="N")
    camp.add_argument("--out", type=Path, required=True, help="campaign folder")
    camp.add_argument("--resume", action="store_true", help="continue the campaign in --out")
    add_engine(camp)
    camp.set_defaults(func=cmd_campaign)


def add_from_option(p, metavar: str, what: str) -> None:
    """--from: where a local search (ga.search local) starts."""
    p.add_argument(
        "--from",
        dest="starts_from",
        nargs="+",
        type=Path,
        default=None,
        metavar=metavar,
        help=f"ga.search local: {what}",
    )


def add_table2_parser(sub) -> None:
    t2 = sub.add_parser("table2", help="evolve all 8 directions and write Table 2")
    add_scenario_options(t2, fitness=True)
    t2.add_argument("--seed", type=int, default=1)
    t2.add_argument("--out", type=Path, required=True, help="study folder")
    t2.add_argument(
        "--directions",
        nargs="+",
        type=finite_float,
        default=None,
        help="a subset of the 8 directions (default: all)",
    )
    t2.add_argument(
        "--rotations",
        action="store_true",
        help="also evolve the ccw and cw turns (rotation_ccw/, rotation_cw/)",
    )
    t2.add_argument(
        "--assemble-only",
        action="store_true",
        help="only assemble the tables and libraries from finished runs",
    )
    t2.add_argument(
        "--trial-seeds",
        nargs="+",
        type=int,
        default=None,
        metavar="N",
        help="further seeds of --trial-directions, in seed_N/, with a trials table",
    )
    t2.add_argument(
        "--trial-directions",
        nargs="+",
        type=finite_float,
        default=None,
        metavar="DEG",
        help="the directions the trial seeds run (default: 90)",
    )
    t2.add_argument(
        "--compare",
        type=Path,
        default=None,
        metavar="DIR",
        help="another Table 2 folder whose F goes beside this one's in table2.md/.csv",
    )
    add_from_option(t2, "DIR", "start each goal from its runs' best records, found in these folders")
    t2.add_argument(
        "--from-map",
        nargs=2,
        metavar=("MAPS", "NAME"),
        default=None,
        help="ga.search local: also start each direction from the translations whose move on "
        "the damaged robot of map NAME in MAPS (a damage_maps.yaml) lands nearest its target",
    )
    add_engine(t2)
    t2.set_defaults(func=cmd_table2)
