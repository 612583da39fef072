"""The `bsdrake` command line: run, evolve, table2, simulate, demo, diagram, sdf.

User mistakes (bad YAML, a malformed chromosome) print one line and exit 2;
Ctrl-C exits 130 without a traceback.
"""

from __future__ import annotations

import argparse
import csv
import dataclasses
import io
import json
import math
import sys
from collections.abc import Callable
from pathlib import Path

from bsdrake.errors import UserError
from bsdrake.goals import ROTATIONS
from bsdrake.selection import RULES

RECORD_COLUMNS = [
    "direction_deg",
    "fitness",
    "d_path_mm",
    "d_target_mm",
    "n_excess",
    "n_off_home",
    "dx_mm",
    "dy_mm",
    "yaw_deg",
    "transitions",
    "sim_time_s",
    "faults",
]


def _finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


class _Parser(argparse.ArgumentParser):
    """argparse that exits 2 with one line (it already does; keep usage short)."""

    def error(self, message: str) -> None:
        self.exit(2, f"{self.prog}: error: {message}\n")


def _format_record(record) -> str:
    faults = ", ".join(record.faults) if record.faults else "none"
    goal = (
        f"rotation {record.rotation:>3}" if record.rotation else f"direction {record.direction_deg:6.1f} deg"
    )
    return (
        f"{goal}: F = {record.fitness:8.3f}  "
        f"D_path = {record.d_path_mm:7.3f} mm  D_target = {record.d_target_mm:7.3f} mm  "
        f"N = {record.n_excess}  off HOME {record.n_off_home}  "
        f"moved ({record.dx_mm:+.2f}, {record.dy_mm:+.2f}) mm  "
        f"yaw {record.yaw_deg:+.2f} deg  {record.transitions} transitions  "
        f"{record.sim_time_s:.2f} s sim  faults: {faults}"
    )


def _records_csv(records) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=RECORD_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for r in records:
        row = {k: getattr(r, k) for k in RECORD_COLUMNS}
        row["faults"] = ";".join(r.faults)
        writer.writerow(row)
    return buffer.getvalue()


def _goal(args, required: bool = True):
    """--direction DEG or --rotation ccw|cw (one of them, not both)."""
    from bsdrake.goals import Rotation, Translation

    if args.direction is not None and args.rotation is not None:
        raise UserError(
            f"give --direction or --rotation, not both (got --direction "
            f"{args.direction:g} and --rotation {args.rotation})"
        )
    if args.rotation is not None:
        return Rotation(args.rotation)
    if args.direction is not None:
        return Translation(args.direction)
    if required:
        raise UserError("give --direction DEG or --rotation ccw|cw")
    return None


def cmd_simulate(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.encoding import chromosome_from_hex
    from bsdrake.evaluator import Evaluator

    goal = _goal(args)
    scenario = load_scenario(args.config)
    chromosome = chromosome_from_hex(
        args.chromosome,
        scenario.module_count,
        scenario.fitness.n_min,
        scenario.fitness.n_max,
        scenario.states.levels,
    )
    replay = _replay(args)
    evaluator = Evaluator(scenario, meshcat=replay.meshcat if replay else None)
    if replay:
        record = replay.record(lambda: evaluator.evaluate(chromosome, goal))
    else:
        record = evaluator.evaluate(chromosome, goal)
    print(json.dumps(record.to_json(), sort_keys=True) if args.json else _format_record(record))
    _save_replay(replay, args)
    return 0


def _replay(args):
    if not args.replay:
        return None
    from bsdrake.replay import Replay

    return Replay()


def _save_replay(replay, args) -> None:
    if replay is not None:
        path = replay.save(args.replay)
        print(f"wrote {path} (Meshcat replay)", file=sys.stderr)


def cmd_diagram(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.visualize import write_diagrams

    scenario = load_scenario(args.config)
    for path in write_diagrams(scenario, Path(args.out)):
        if path.suffix == ".svg":
            print(f"wrote {path}")
    return 0


PROFILES_DIR = Path(__file__).resolve().parent.parent / "studies" / "profiles"


def resolve_profile(profile: str | None, config: Path | None) -> Path | None:
    """--profile NAME (studies/profiles/NAME.yaml) or --config FILE."""
    if profile and config:
        raise UserError("give --profile or --config, not both")
    if profile is None:
        return config
    path = PROFILES_DIR / f"{profile}.yaml"
    if not path.exists():
        known = ", ".join(sorted(p.stem for p in PROFILES_DIR.glob("*.yaml")))
        raise UserError(f"unknown profile {profile!r} (available: {known})")
    return path


def _evolve_one(scenario, goal, seed: int, out: Path, backend, resume: bool) -> dict:
    from bsdrake.runs import EvolutionRun

    if resume:
        run = EvolutionRun.open(out)
    else:
        run = EvolutionRun.create(out, scenario, goal, seed)
    best = run.evolve(backend, resume=resume)
    r = best["record"]
    print(
        f"best for {run.goal.name}: F = {r['fitness']:.3f} (D_path {r['d_path_mm']:.3f} mm, "
        f"D_target {r['d_target_mm']:.3f} mm, q = {r['n_states']}) -> {out}/best.json"
    )
    return best


def cmd_evolve(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.executors import make_backend
    from bsdrake.runs import EvolutionRun

    goal = _goal(args, required=False)
    if args.resume:
        run = EvolutionRun.open(args.resume)
        scenario, goal, out = run.scenario, run.goal, Path(args.resume)
        run.load_state()  # a corrupt checkpoint stops us before any worker starts
    else:
        if goal is None or args.out is None:
            raise UserError(
                "evolve needs --direction DEG or --rotation ccw|cw, and --out (or --resume RUN_DIR)"
            )
        scenario = load_scenario(resolve_profile(args.profile, args.config))
        out = Path(args.out)
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        _announce(backend)
        _evolve_one(scenario, goal, args.seed, out, backend, resume=bool(args.resume))
    finally:
        backend.close()
    _write_run_diagrams(scenario, out)
    return 0


def cmd_extend(args) -> int:
    """More generations for run folders, finished or not; nothing is simulated."""
    from bsdrake.runs import EvolutionRun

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


def _write_run_diagrams(scenario, out: Path) -> None:
    """Every run folder carries the diagrams of the scenario it ran."""
    from bsdrake.visualize import write_diagrams

    if not (out / "diagrams" / "systems.svg").exists():
        write_diagrams(scenario, out / "diagrams")


def cmd_table2(args) -> int:
    """Table 2: the 8 directions (and, with --rotations, the turns) of one
    seed, plus any trial seeds of some directions, as one campaign; then the
    tables, plots and libraries."""
    from bsdrake.campaign import goals_of, prepare_runs, run_all, table2_layout, write_trials
    from bsdrake.config import load_scenario
    from bsdrake.executors import make_backend
    from bsdrake.table2 import DIRECTIONS_DEG, assemble, build_library

    out = Path(args.out)
    source = resolve_profile(args.profile, args.config)
    scenario = load_scenario(source)
    directions = [float(d) for d in args.directions] if args.directions else list(DIRECTIONS_DEG)
    rotations = list(ROTATIONS) if args.rotations else []
    goals = goals_of(directions, rotations)
    trial_seeds, trial_goals = _table2_trials(args, directions)
    layout = table2_layout(args.seed)
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        if not args.assemble_only:
            _announce(backend)
            runs = prepare_runs(out, scenario, goals, [args.seed], layout, resume=True)
            runs += prepare_runs(out, scenario, trial_goals, trial_seeds, layout, resume=True)
            for goal in goals:
                if all(run.goal != goal for run, _ in runs):
                    print(f"{goal.name}: finished run in {out / goal.folder}, reused")
            try:
                run_all(runs, backend, _progress, label_seed=bool(trial_seeds))
            except KeyboardInterrupt:
                raise _interrupted(f"bsdrake table2 {' '.join(sys.argv[2:])}") from None
        _write_run_diagrams(scenario, out)
        name = args.profile or (source.stem if source else "default")
        written = assemble(
            out,
            f"Table 2 ({name} profile, seed {args.seed})",
            directions,
            rotations,
            scenario.rotation.target_deg,
        )
        trial_folders = [layout(out, g, s) for s in trial_seeds for g in trial_goals]
        if trial_seeds:
            seeds = [args.seed, *trial_seeds]
            written += write_trials(
                out, trial_goals, seeds, f"Trials ({name} profile, seeds {_listed(seeds)})", layout
            )
        written += build_library(out, directions, rotations, backend, scenario.library, trial_folders)
    finally:
        backend.close()
    print((out / "table2.md").read_text())
    if rotations:
        print((out / "rotations.md").read_text())
    if trial_seeds:
        print((out / "trials.md").read_text())
    print(f"wrote {', '.join(str(p) for p in written if p.suffix not in ('.svg', '.png'))}")
    return 0


def _table2_trials(args, directions: list[float]) -> tuple[list[int], list]:
    """--trial-seeds and --trial-directions, checked against the table's seed and directions."""
    from bsdrake.campaign import check_unique, goals_of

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


def _listed(values) -> str:
    return ", ".join(str(v) for v in values)


def _progress(line: str) -> None:
    print(line, flush=True)


def _announce(backend) -> None:
    """The first progress line: where evaluations run, and with which malloc."""
    from bsdrake.allocator import active_allocator

    kind = type(backend).__name__.removesuffix("Backend").lower()
    print(f"evaluating on {backend.workers} worker(s) ({kind}); allocator: {active_allocator()}", flush=True)


def _interrupted(command: str):
    from bsdrake.campaign import CampaignInterrupted

    return CampaignInterrupted(command)


def cmd_campaign(args) -> int:
    """Every (goal, seed) run of a study concurrently over one executor."""
    from bsdrake.campaign import (
        goals_of,
        open_campaign,
        prepare_runs,
        run_all,
        seed_layout,
        start_campaign,
        write_trials,
    )
    from bsdrake.config import load_scenario
    from bsdrake.executors import make_backend
    from bsdrake.library_builder import write_library

    out = Path(args.out)
    if args.resume:
        info, scenario = open_campaign(out)
    else:
        if not args.seeds:
            raise UserError("campaign needs --seeds (or --resume)")
        scenario = load_scenario(resolve_profile(args.profile, args.config))
        info = start_campaign(out, scenario, args.directions or [], args.rotations or [], args.seeds)
    goals = goals_of(info["directions_deg"], info["rotations"])
    runs = prepare_runs(out, scenario, goals, info["seeds"], seed_layout, resume=True)
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        _announce(backend)
        print(
            f"campaign: {len(goals)} goals x {len(info['seeds'])} seeds, {len(runs)} runs to go", flush=True
        )
        try:
            run_all(runs, backend, _progress, label_seed=len(info["seeds"]) > 1)
        except KeyboardInterrupt:
            raise _interrupted(f"bsdrake campaign --resume {out}") from None
        written = write_trials(out, goals, info["seeds"], f"Trials ({len(info['seeds'])} seeds)")
        folders = [seed_layout(out, g, s) for s in info["seeds"] for g in goals]
        written += write_library(out, folders, backend, scenario.library)
    finally:
        backend.close()
    print((out / "trials.md").read_text())
    print(f"wrote {', '.join(str(p) for p in written if p.suffix not in ('.svg', '.png'))}")
    return 0


MAIN_JOB_PATH = PROFILES_DIR.parent / "paths" / "s_curve.yaml"
MAIN_JOB_LIBRARY = PROFILES_DIR.parent / "results" / "table2-paper-c30" / "primitives.yaml"


def cmd_run(args) -> int:
    """The main job: the quick Table 2 (all 8 directions) on all cores, then
    the robot walking a curved path with the committed paper-scale library,
    saved as a Meshcat replay."""
    import os

    from bsdrake.config import load_scenario
    from bsdrake.library import load_library
    from bsdrake.paths import load_path

    args.profile, args.config = args.profile or "quick", None
    args.workers = args.workers or min(2, os.cpu_count() or 1)
    args.dask_scheduler, args.directions, args.assemble_only = None, None, False
    args.rotations, args.trial_seeds, args.trial_directions = False, None, None
    cmd_table2(args)
    scenario = load_scenario()
    path = dataclasses.replace(load_path(MAIN_JOB_PATH), selection="adaptive")
    library = load_library(MAIN_JOB_LIBRARY)
    out = Path(args.out) / "follow"
    print(
        f"following {os.path.relpath(MAIN_JOB_PATH)} with {os.path.relpath(MAIN_JOB_LIBRARY)} ...", flush=True
    )
    result, _ = follow_path(scenario, path, library, out, out / "replay.html")
    print(_follow_summary(path, result))
    print(
        f"wrote {out}/ (result.json, trajectory.csv, decisions.json, follow.png/svg) and "
        f"{out / 'replay.html'}: open it in a browser to see the robot walk"
    )
    return 0


def cmd_demo(args) -> int:
    """Evaluate the config's demo chromosome in every direction."""
    import yaml

    from bsdrake.atomic import write_json_atomic, write_text_atomic
    from bsdrake.config import load_scenario, scenario_to_dict
    from bsdrake.encoding import chromosome_from_hex
    from bsdrake.evaluator import Evaluator
    from bsdrake.model import robot_sdf
    from bsdrake.visualize import write_diagrams

    scenario = load_scenario(args.config)
    demo = scenario.demo
    source = str(args.config or "models/default.yaml")
    try:
        chromosome = chromosome_from_hex(
            demo.chromosome,
            scenario.module_count,
            scenario.fitness.n_min,
            scenario.fitness.n_max,
            scenario.states.levels,
        )
    except UserError as e:
        raise UserError(f"{source}: demo.chromosome: {e}") from None
    out = Path(args.out)
    write_text_atomic(out / "config.yaml", yaml.safe_dump(scenario_to_dict(scenario), sort_keys=False))
    write_text_atomic(out / "brittle_star.sdf", robot_sdf(scenario.robot, scenario.states))
    evaluator = Evaluator(scenario)
    print(
        f"demo chromosome {' '.join(demo.chromosome)} on the Drake plant "
        f"({scenario.plant.discrete_contact_approximation}, {scenario.plant.time_step * 1e3:g} ms):"
    )
    records = []
    for direction in demo.directions_deg:
        record = evaluator.evaluate(chromosome, direction)
        records.append(record)
        print("  " + _format_record(record), flush=True)
    write_json_atomic(out / "records.json", [r.to_json() for r in records])
    write_text_atomic(out / "records.csv", _records_csv(records))
    for path in write_diagrams(scenario, out / "diagrams"):
        if path.suffix == ".svg":
            print(f"wrote {path}")
    print(f"results in {out}/ (records.json, records.csv, config.yaml, diagrams/)")
    return 0


def cmd_sdf(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.model import write_robot_sdf

    scenario = load_scenario(args.config)
    print(f"wrote {write_robot_sdf(scenario.robot, scenario.states, args.out)}")
    return 0


def follow_path(scenario, path, library, out: Path, replay_file: Path | None = None):
    """Follow a path, write its outputs (and a replay); returns (result, files written)."""
    from bsdrake.follower import PathFollower, write_follow_outputs

    replay = None
    if replay_file is not None:
        from bsdrake.replay import Replay

        replay = Replay()
    follower = PathFollower(scenario, path, library, meshcat=replay.meshcat if replay else None)
    result, trajectory, log = replay.record(follower.run, path) if replay else follower.run()
    written = write_follow_outputs(Path(out), result, trajectory, log, path, library)
    if replay is not None:
        written.append(replay.save(replay_file))
    return result, written


def _follow_summary(path, result) -> str:
    return (
        f"{path.name} ({path.selection} rule): "
        f"{'reached' if result.reached else 'stopped: ' + result.stop_reason}, "
        f"final error {result.final_error_mm:.1f} mm, cross-track max "
        f"{result.max_cross_track_mm:.1f} mm / RMS {result.rms_cross_track_mm:.1f} mm "
        f"(at step ends {result.max_step_end_cross_track_mm:.1f} mm), "
        f"{result.steps} primitives, {result.transitions} transitions, "
        f"{result.sim_time_s:.1f} s sim"
    )


def cmd_follow(args) -> int:
    from bsdrake.config import load_scenario
    from bsdrake.library import load_library
    from bsdrake.paths import load_path

    scenario = load_scenario(args.config)
    path = load_path(args.path)
    if args.selection:
        path = dataclasses.replace(path, selection=args.selection)
    library = load_library(
        args.library, scenario.module_count, scenario.fitness.n_max, scenario.states.levels
    )
    result, written = follow_path(scenario, path, library, Path(args.out), args.replay)
    if args.json:
        print(json.dumps(result.to_json(), sort_keys=True))
    else:
        print(_follow_summary(path, result))
        print(f"wrote {', '.join(str(p) for p in written)}")
    return 0


def cmd_chain(args) -> int:
    """The chaining matrix of a library: every ordered pair, played i, j, j."""
    from bsdrake.chaining import chain_matrix, write_chain
    from bsdrake.config import load_scenario
    from bsdrake.executors import make_backend
    from bsdrake.library import load_library

    scenario = load_scenario(args.config)
    library = load_library(
        args.library, scenario.module_count, scenario.fitness.n_max, scenario.states.levels
    )
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        matrix = chain_matrix(backend, library)
    finally:
        backend.close()
    written = write_chain(
        Path(args.out), matrix, f"chaining matrix of {args.library}", args.tolerance_mm, args.tolerance_deg
    )
    summary = matrix.summary(args.tolerance_mm, args.tolerance_deg)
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
    from bsdrake.config import load_scenario
    from bsdrake.executors import make_backend
    from bsdrake.library_builder import write_library

    scenario = load_scenario(args.config)
    for folder in args.runs:
        if not (folder / "run.json").exists():
            raise UserError(f"{folder}: not a run folder (no run.json)")
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        written = write_library(Path(args.out), args.runs, backend, scenario.library)
    finally:
        backend.close()
    print(f"wrote {', '.join(str(p) for p in written if p.suffix not in ('.svg', '.png'))}")
    return 0


def cmd_rescore(args) -> int:
    """Other runs' most promising records, simulated again for a new goal."""
    from bsdrake.config import load_scenario
    from bsdrake.executors import make_backend
    from bsdrake.rescore import rescore

    goal = _goal(args)
    scenario = load_scenario(args.config)
    for folder in args.runs:
        if not (folder / "evaluations.jsonl").exists():
            raise UserError(f"{folder}: not a run folder (no evaluations.jsonl)")
    backend = make_backend(scenario, args.workers, args.dask_scheduler)
    try:
        records = rescore(args.runs, goal, scenario, backend, args.top, Path(args.out))
    finally:
        backend.close()
    best = min(records, key=lambda r: r.fitness)
    print(f"rescored {len(records)} records for {goal.name}; best: {_format_record(best)}")
    print(f"wrote {args.out}/ (run.json, config.yaml, evaluations.jsonl, best.json)")
    return 0


def _positive_float(text: str) -> float:
    value = _finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0: {text!r}")
    return value


def build_parser() -> argparse.ArgumentParser:
    parser = _Parser(prog="bsdrake", description=__doc__.splitlines()[0])
    sub = parser.add_subparsers(dest="command", required=True, parser_class=_Parser)

    run = sub.add_parser("run", help="the main job: the quick Table 2 on the default robot")
    run.add_argument("--profile", default="quick", help="GA profile (default: quick)")
    run.add_argument("--seed", type=int, default=1)
    run.add_argument("--workers", type=int, default=None, help="default: 2 (or the cores)")
    run.add_argument("--out", type=Path, default=Path("runs/table2-quick"), help="run folder")
    run.set_defaults(func=cmd_run)

    def add_output_options(p):
        p.add_argument("--json", action="store_true", help="print one JSON object")
        p.add_argument(
            "--replay",
            type=Path,
            default=None,
            metavar="FILE.html",
            help="save a Meshcat replay as one self-contained HTML file",
        )

    def add_engine(p):
        p.add_argument("--workers", type=int, default=1, help="local worker processes")
        p.add_argument(
            "--dask-scheduler",
            default=None,
            metavar="ADDR",
            help="evaluate on a Dask cluster, e.g. tcp://127.0.0.1:8786",
        )

    evo = sub.add_parser("evolve", help="evolve one direction or rotation (resumable)")
    evo.add_argument("--direction", type=_finite_float, default=None, help="degrees")
    evo.add_argument(
        "--rotation", choices=ROTATIONS, default=None, help="evolve a turn on the spot instead of a direction"
    )
    evo.add_argument("--profile", default=None, help="studies/profiles/NAME.yaml")
    evo.add_argument("--config", type=Path, default=None, help="scenario YAML")
    evo.add_argument("--seed", type=int, default=1)
    evo.add_argument("--out", type=Path, default=None, help="run folder")
    evo.add_argument("--resume", type=Path, default=None, metavar="RUN_DIR")
    add_engine(evo)
    evo.set_defaults(func=cmd_evolve)

    ext = sub.add_parser(
        "extend", help="give run folders more generations (they then continue like longer runs)"
    )
    ext.add_argument("runs", nargs="+", type=Path, metavar="RUN_DIR")
    ext.add_argument("--generations", type=int, required=True, help="generations in all")
    ext.set_defaults(func=cmd_extend)

    t2 = sub.add_parser("table2", help="evolve all 8 directions and write Table 2")
    t2.add_argument("--profile", default=None, help="studies/profiles/NAME.yaml")
    t2.add_argument("--config", type=Path, default=None, help="scenario YAML")
    t2.add_argument("--seed", type=int, default=1)
    t2.add_argument("--out", type=Path, required=True, help="study folder")
    t2.add_argument(
        "--directions",
        nargs="+",
        type=_finite_float,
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
        type=_finite_float,
        default=None,
        metavar="DEG",
        help="the directions the trial seeds run (default: 90)",
    )
    add_engine(t2)
    t2.set_defaults(func=cmd_table2)

    demo = sub.add_parser("demo", help="evaluate the config's demo chromosome in 8 directions")
    demo.add_argument("--config", type=Path, default=None, help="scenario YAML")
    demo.add_argument("--out", type=Path, default=Path("runs/demo"), help="run folder")
    demo.set_defaults(func=cmd_demo)

    sim = sub.add_parser("simulate", help="evaluate one chromosome for one direction or rotation")
    sim.add_argument("--direction", type=_finite_float, default=None, help="degrees")
    sim.add_argument("--rotation", choices=ROTATIONS, default=None, help="score it as a turn")
    sim.add_argument(
        "--chromosome", nargs="+", required=True, metavar="HEX", help="robot states, one hex digit per module"
    )
    sim.add_argument("--config", type=Path, default=None, help="scenario YAML")
    add_output_options(sim)
    sim.set_defaults(func=cmd_simulate)

    dia = sub.add_parser("diagram", help="write the systems and state-machine diagrams as SVG")
    dia.add_argument("--out", type=Path, required=True, help="output folder")
    dia.add_argument("--config", type=Path, default=None, help="scenario YAML")
    dia.set_defaults(func=cmd_diagram)

    fol = sub.add_parser("follow", help="follow a path by chaining the evolved primitives")
    fol.add_argument("--path", type=Path, required=True, help="path YAML")
    fol.add_argument("--library", type=Path, required=True, help="primitives.yaml")
    fol.add_argument("--config", type=Path, default=None, help="scenario YAML")
    fol.add_argument("--out", type=Path, required=True, help="output folder")
    fol.add_argument(
        "--selection",
        choices=RULES,
        default=None,
        help="the selector's rule (default: the path file's, else paper)",
    )
    add_output_options(fol)
    fol.set_defaults(func=cmd_follow)

    camp = sub.add_parser("campaign", help="many (direction, seed) runs at once over one executor")
    camp.add_argument("--profile", default=None, help="studies/profiles/NAME.yaml")
    camp.add_argument("--config", type=Path, default=None, help="scenario YAML")
    camp.add_argument("--directions", nargs="+", type=_finite_float, default=None, metavar="DEG")
    camp.add_argument("--rotations", nargs="+", choices=ROTATIONS, default=None)
    camp.add_argument("--seeds", nargs="+", type=int, default=None, metavar="N")
    camp.add_argument("--out", type=Path, required=True, help="campaign folder")
    camp.add_argument("--resume", action="store_true", help="continue the campaign in --out")
    add_engine(camp)
    camp.set_defaults(func=cmd_campaign)

    chain = sub.add_parser("chain", help="the chaining matrix: every ordered pair of a library")
    chain.add_argument("--library", type=Path, required=True, help="primitives.yaml")
    chain.add_argument("--out", type=Path, required=True, help="output folder")
    chain.add_argument("--config", type=Path, default=None, help="scenario YAML")
    chain.add_argument(
        "--tolerance-mm",
        type=_positive_float,
        default=3.0,
        help="a pair is bad when a move is off by more than this (default 3)",
    )
    chain.add_argument(
        "--tolerance-deg",
        type=_positive_float,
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
        "--config", type=Path, default=None, help="scenario YAML (its library: block sets the search)"
    )
    add_engine(lib)
    lib.set_defaults(func=cmd_library)

    res = sub.add_parser("rescore", help="simulate other runs' most promising records for a new goal")
    res.add_argument("--runs", nargs="+", type=Path, required=True, metavar="RUN_DIR")
    res.add_argument("--direction", type=_finite_float, default=None, help="degrees")
    res.add_argument("--rotation", choices=ROTATIONS, default=None)
    res.add_argument("--top", type=int, default=200, help="records to simulate (default 200)")
    res.add_argument("--out", type=Path, required=True, help="candidate folder")
    res.add_argument("--config", type=Path, default=None, help="scenario YAML")
    add_engine(res)
    res.set_defaults(func=cmd_rescore)

    sdf = sub.add_parser("sdf", help="write the robot's SDFormat model for a config")
    sdf.add_argument("--out", type=Path, default=Path("models/brittle_star.sdf"))
    sdf.add_argument("--config", type=Path, default=None, help="scenario YAML")
    sdf.set_defaults(func=cmd_sdf)
    return parser


def report_errors(command: Callable[[], int], prog: str = "bsdrake") -> int:
    """Run an entry point (the CLI or a study script) the one way: a user
    mistake is one line and exit code 2, Ctrl-C or SIGTERM exits 130 and
    says how to resume, and only a bug shows a traceback."""
    import signal

    # Ctrl-C must reach a run even when a shell started us with SIGINT
    # ignored (as non-interactive shells do for background jobs).
    signal.signal(signal.SIGINT, signal.default_int_handler)
    try:
        return command()
    except UserError as e:
        print(f"{prog}: error: {e}", file=sys.stderr)
        return e.exit_code
    except KeyboardInterrupt:
        print(f"{prog}: interrupted", file=sys.stderr)
        return 130
    except Exception as e:
        from bsdrake.runs import Interrupted

        if isinstance(e, Interrupted):
            print(f"{prog}: {e}", file=sys.stderr)
            return 130
        raise


def main(argv: list[str] | None = None) -> int:
    if argv is None:  # the `bsdrake` command: with a faster malloc, when one is installed
        from bsdrake.allocator import preload_and_reexec

        preload_and_reexec(sys.argv[1:])
    args = build_parser().parse_args(argv)
    return report_errors(lambda: args.func(args))


if __name__ == "__main__":
    sys.exit(main())
