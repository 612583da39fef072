"""What the command groups share: the parser class, option types, the scenario
options (`--config` and `--profile`, combined in order), the engine options,
and the lines every long command prints."""

from __future__ import annotations

import argparse
import csv
import io
import math
import os
from pathlib import Path

from bsdrake.core.errors import UserError
from bsdrake.core.scenario import PROFILES_DIR, Scenario, load_scenario, profile_path
from bsdrake.evaluation.goals import ROTATIONS, Goal, Rotation, Translation
from bsdrake.evaluation.record import EvaluationRecord

RECORD_COLUMNS = [
    "direction_deg",
    "fitness",
    "d_path_mm",
    "d_target_mm",
    "d_swing_mm",
    "n_excess",
    "n_off_home",
    "dx_mm",
    "dy_mm",
    "yaw_deg",
    "transitions",
    "sim_time_s",
    "faults",
]


class Parser(argparse.ArgumentParser):
    """argparse that exits 2 with one line (it already does; keep usage short)."""

    def error(self, message: str) -> None:
        self.exit(2, f"{self.prog}: error: {message}\n")


def finite_float(text: str) -> float:
    try:
        value = float(text)
    except ValueError:
        raise argparse.ArgumentTypeError(f"not a number: {text!r}") from None
    if not math.isfinite(value):
        raise argparse.ArgumentTypeError(f"not a finite number: {text!r}")
    return value


def positive_float(text: str) -> float:
    value = finite_float(text)
    if value <= 0:
        raise argparse.ArgumentTypeError(f"must be > 0: {text!r}")
    return value


# -- the scenario: --config FILE and --profile NAME, in the order given --------


class _ScenarioFile(argparse.Action):
    """Append a scenario file to `scenario_files`, so that --config and
    --profile keep their order on the command line."""

    def __call__(self, parser, namespace, value, option_string=None):
        files = list(getattr(namespace, "scenario_files", None) or [])
        files.append(("profile", value) if option_string == "--profile" else ("config", Path(value)))
        namespace.scenario_files = files


def add_scenario_options(p: argparse.ArgumentParser, fitness: bool = False) -> None:
    """--config, --profile and --world; with `fitness` (the commands that
    score), --played-after too."""
    p.set_defaults(scenario_files=[])
    p.add_argument(
        "--config",
        action=_ScenarioFile,
        metavar="FILE",
        help="scenario YAML; may repeat and mix with --profile: later files override earlier ones key by key",
    )
    p.add_argument(
        "--profile",
        action=_ScenarioFile,
        metavar="NAME",
        help="studies/profiles/NAME.yaml, applied where it stands among the --config files",
    )
    p.add_argument(
        "--world",
        nargs=2,
        default=None,
        metavar=("WORLDS.yaml", "NAME"),
        help="world NAME of a worlds file (a sample as drawn), applied over --config/--profile",
    )
    if fitness:
        p.add_argument(
            "--played-after",
            type=Path,
            default=None,
            metavar="LIB",
            help="also score each candidate played after each translation of LIB (fitness.played_after)",
        )


# The world studies' defaults: the robust library that does not lunge, in the study's worlds.
STUDY_LIBRARY = PROFILES_DIR.parent / "results" / "robustness" / "no-lunge" / "primitives.yaml"
STUDY_WORLDS = PROFILES_DIR.parent / "worlds" / "study.yaml"


def add_world_study_options(p: argparse.ArgumentParser, only: list[str], out: Path) -> None:
    """A study of a library in some worlds of a worlds file: --library
    (STUDY_LIBRARY), --worlds (STUDY_WORLDS), --only NAME ... (`only`),
    --out (`out`), --workers and the scenario's options."""
    p.add_argument("--library", type=Path, default=STUDY_LIBRARY, help="primitives.yaml")
    p.add_argument("--worlds", type=Path, default=STUDY_WORLDS, help="the worlds file")
    p.add_argument("--only", nargs="+", default=only, metavar="NAME", help="the worlds to study")
    p.add_argument("--out", type=Path, default=out, help="output folder")
    p.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1), help="local worker processes")
    add_scenario_options(p)


def add_intact_option(p: argparse.ArgumentParser) -> None:
    """--intact: the intact robot's steps, for the worlds with one leg limp (bsdrake.robustness.runner)."""
    p.add_argument(
        "--intact",
        type=Path,
        metavar="ROBUSTNESS.csv",
        help="another run's table with a `nominal` world on the same paths (e.g. of "
        "studies/worlds/intact.yaml): the intact steps that worlds with one leg limp are compared "
        "with, when --worlds has no `nominal`",
    )


def scenario_files(args) -> list[Path]:
    """The scenario files of --config and --profile, in the order given."""
    return [profile_path(v) if kind == "profile" else v for kind, v in args.scenario_files]


def scenario_files_label(files: list[Path]) -> str:
    """The scenario files as a study's markdown names them (none: the default robot)."""
    return ", ".join(f"`{os.path.relpath(p)}`" for p in files) or "the default robot"


def library_requirements(libraries) -> tuple[dict, str]:
    """The robot the libraries were made for (their `scenario:` overlays,
    which must agree) and who requires it, for load_scenario_for."""
    from bsdrake.core.scenario import scenario_differences
    from bsdrake.library.primitives import library_scenario

    required, by = {}, []
    for library in libraries:
        overlay = library_scenario(library)
        if not overlay:
            continue
        if required and overlay != required:
            a, b = load_scenario([], required), load_scenario([], overlay)
            raise UserError(
                f"{library}: made for another robot than {by[0]} ({'; '.join(scenario_differences(a, b))})"
            )
        required, by = overlay, [*by, str(library)]
    return required, " and ".join(by)


def scenario_of(args, libraries=()) -> Scenario:
    """The scenario of --config/--profile (none given: models/default.yaml),
    on the robot the `libraries` were made for (their `scenario:`, which a
    given file must not contradict), and over it --world's, as `bsdrake
    robustness` runs that world; --played-after sets fitness.played_after
    over the files."""
    from bsdrake.core.scenario import load_scenario_for

    overrides = None
    if getattr(args, "played_after", None):
        from bsdrake.library.primitives import load_library

        base = load_scenario(scenario_files(args))
        library = load_library(args.played_after, base.module_count, base.fitness.n_max, base.states.levels)
        leads = [list(p.chromosome) for p in library if not p.rotation]
        if not leads:
            raise UserError(f"--played-after {args.played_after}: the library has no translations")
        overrides = {"fitness": {"played_after": leads}}
    scenario = load_scenario_for(scenario_files(args), *library_requirements(libraries), overrides)
    if getattr(args, "world", None):
        from bsdrake.robustness.worlds import named_worlds
        from bsdrake.robustness.worlds import scenario_of as scenario_of_world

        path, name = args.world
        scenario = scenario_of_world(named_worlds(Path(path), scenario, [name], "--world")[0])
    return scenario


def scenario_name(args) -> str:
    """A short name of the scenario for table titles: --world's, else the last file's."""
    if getattr(args, "world", None):
        return f"{Path(args.world[0]).stem} {args.world[1]}"
    files = args.scenario_files
    if not files:
        return "default"
    kind, value = files[-1]
    return value if kind == "profile" else Path(value).stem


# -- goals and engines -----------------------------------------------------------


def add_goal_options(p: argparse.ArgumentParser, rotation_help: str) -> None:
    p.add_argument("--direction", type=finite_float, default=None, help="degrees")
    p.add_argument("--rotation", choices=ROTATIONS, default=None, help=rotation_help)


def goal_of_args(args, required: bool = True) -> Goal | None:
    """--direction DEG or --rotation ccw|cw (one of them, not both)."""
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


def add_engine(p: argparse.ArgumentParser) -> None:
    p.add_argument("--workers", type=int, default=1, help="local worker processes")
    p.add_argument(
        "--dask-scheduler",
        default=None,
        metavar="ADDR",
        help="evaluate on a Dask cluster, e.g. tcp://127.0.0.1:8786",
    )


def add_output_options(p: argparse.ArgumentParser) -> None:
    p.add_argument("--json", action="store_true", help="print one JSON object")
    p.add_argument(
        "--replay",
        type=Path,
        default=None,
        metavar="FILE.html",
        help="save a Meshcat replay as one self-contained HTML file",
    )


def announce(backend) -> None:
    """The first progress line: where evaluations run, and with which malloc."""
    from bsdrake.cli.allocator import active_allocator

    kind = type(backend).__name__.removesuffix("Backend").lower()
    print(f"evaluating on {backend.workers} worker(s) ({kind}); allocator: {active_allocator()}", flush=True)


def progress(line: str) -> None:
    print(line, flush=True)


def listed(values) -> str:
    return ", ".join(str(v) for v in values)


def written_line(written: list[Path]) -> str:
    return f"wrote {', '.join(str(p) for p in written if p.suffix not in ('.svg', '.png'))}"


# -- records ---------------------------------------------------------------------


def format_record(record: EvaluationRecord) -> str:
    faults = ", ".join(record.faults) if record.faults else "none"
    goal = (
        f"rotation {record.rotation:>3}" if record.rotation else f"direction {record.direction_deg:6.1f} deg"
    )
    return (
        f"{goal}: F = {record.fitness:8.3f}  "
        f"D_path = {record.d_path_mm:7.3f} mm  D_target = {record.d_target_mm:7.3f} mm  "
        f"swing {'?' if record.d_swing_mm is None else f'{record.d_swing_mm:.2f}'} mm  "
        f"N = {record.n_excess}  off HOME {record.n_off_home}  "
        f"moved ({record.dx_mm:+.2f}, {record.dy_mm:+.2f}) mm  "
        f"yaw {record.yaw_deg:+.2f} deg  {record.transitions} transitions  "
        f"{record.sim_time_s:.2f} s sim  faults: {faults}"
    )


def records_csv(records) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=RECORD_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for r in records:
        row = {k: getattr(r, k) for k in RECORD_COLUMNS}
        row["faults"] = ";".join(r.faults)
        writer.writerow(row)
    return buffer.getvalue()
