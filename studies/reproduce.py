"""Do the committed robustness runs come out the same today? Re-run them and compare.

Usage: python studies/reproduce.py [--folders DIR ...] [--sample N] [--seed S]
           [--diagnosed] [--write] [--rewrite] [--workers N]
       python studies/reproduce.py --runs RUN_DIR ... [--workers N]

Every folder under studies/results/ with a robustness.json (the runs of
`bsdrake robustness`, studies/robustness.py, diagnosis.py and
damage_library.py) names its library, paths, rules and worlds, so each of
its runs can be made again. The runs themselves (runs/*.json: result,
decisions, trajectory) are not committed; the folder's runs.sha256 holds
the digest of each as it was written. This re-runs N of them (all with
--sample 0), chosen at random with --seed, or only those that diagnosed a
damage (--diagnosed, which needs the run files), and prints, per folder,
how many came out identical (byte for byte, against the run file if it
is there, else against its digest), how many hold the same values and
fields added to the results since the run was stored (a run file that is
there), how many give the same row of the committed robustness.csv (a
run whose digest was written before a field was added), and how many
changed. The exit code is 1 if any changed.

--write keeps each run made again in runs/ (they are ignored by git).

Folders made at an older commit on purpose (they name it in their
README) are skipped: see SKIPPED.

--runs evolves run folders again and compares their files and evaluation
log; a log that is not committed is checked against its digest in a
logs.sha256 above the run (the campaign folder's). A run stored before a
record field was added (LATER_RECORD_FIELDS) holds the same values
without it: that is reported, not counted as changed.

--rewrite writes the runs that changed in place (atomically), after a
deliberate change of a default: the folder's tables must then be written
again by its own command with --resume, which reads the runs.
"""

from __future__ import annotations

import argparse
import csv
import hashlib
import json
import os
import random
import sys
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import csv_text, write_json_atomic
from bsdrake.core.digests import read_sha256sums
from bsdrake.core.errors import Interrupted, UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.core.scenario import load_scenario, scenario_to_dict
from bsdrake.following.follower import follow_task
from bsdrake.robustness.runner import COLUMNS, kept, read_digests, row_of, run_digest, stored_runs
from bsdrake.robustness.worlds import World
from bsdrake.search.executors import make_backend

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent
RESULTS = HERE / "results"
# Made at the commits their READMEs name, as records of trials: not today's code.
SKIPPED = ("robustness/tuning", "robustness/long_steps")


def folders_under(folder: Path) -> list[Path]:
    """The robustness runs in `folder` and below, except those in SKIPPED."""
    found = sorted(p.parent for p in folder.rglob("robustness.json"))
    return [f for f in found if not any(_under(f, RESULTS / s) for s in SKIPPED)]


def _under(folder: Path, parent: Path) -> bool:
    return folder == parent or parent in folder.parents


def shown(path: Path) -> str:
    """A path as the tables name it: from the repository's root if under it."""
    return str(path.relative_to(ROOT)) if _under(path, ROOT) else str(path)


def chosen_runs(
    folders: list[Path], sample: int, seed: int, diagnosed: bool
) -> list[tuple[Path, tuple, dict | None]]:
    """The runs to re-run: (file, follow_task arguments, what the file holds,
    None when only its digest is kept); a corrupt file or digest list stops
    us before any run."""
    runs = [run for folder in folders for run in stored_runs(folder, ROOT)]
    held: dict[Path, dict] = {}
    if diagnosed:  # every file read to choose: keep what was read
        runs = [(f, args) for f, args in runs if f.exists()]
        held = {f: read_json_object(f) for f, _ in runs}
        runs = [(f, args) for f, args in runs if held[f].get("result", {}).get("diagnosis")]
    if 0 < sample < len(runs):
        runs = sorted(random.Random(seed).sample(runs, sample), key=lambda r: r[0])
    return [
        (f, args, held[f] if f in held else read_json_object(f) if f.exists() else None) for f, args in runs
    ]


def committed_row(file: Path) -> dict | None:
    """The row of a run in the committed robustness.csv of its folder (or,
    for a study's controller folder, its parent's); None if there is none."""
    folder = file.parent.parent
    world, path, rule = file.stem.split("__")
    for table, names in ((folder, (rule,)), (folder.parent, (folder.name, rule))):
        if (table / "robustness.csv").exists():
            with open(table / "robustness.csv", newline="") as f:
                for row in csv.DictReader(f):
                    if (row["world"], row["path"]) == (world, path) and row["rule"] in names:
                        return row
    return None


def same_row(file: Path, task_args: tuple, new: dict) -> bool:
    """Whether a run made again gives the row its folder's table holds (as CSV text)."""
    old = committed_row(file)
    if old is None:
        return False
    world_name, path_name, _ = file.stem.split("__")
    row = row_of(World(world_name, task_args[3], old["kind"]), path_name, old["rule"], new)
    return csv_text([row], COLUMNS) == csv_text([old], COLUMNS)


def verdict_of(file: Path, task_args: tuple, new: dict, old: dict | None, digests: dict[str, str]) -> str:
    """identical, agrees (the same values, and fields added since), same row, or changed."""
    if old is not None:
        plain = json.loads(json.dumps(new))
        return "identical" if plain == old else "agrees" if agrees(plain, old) else "changed"
    if digests.get(file.stem) == run_digest(new):
        return "identical"
    return "same row" if same_row(file, task_args, new) else "changed"


def agrees(new, old) -> bool:
    """Whether every value a stored run holds is the same in the new one (a
    run stored before a field was added to the results does not hold it)."""
    if isinstance(old, dict):
        return isinstance(new, dict) and all(k in new and agrees(new[k], v) for k, v in old.items())
    if isinstance(old, list):
        return isinstance(new, list) and len(new) == len(old) and all(map(agrees, new, old))
    return new == old


RUN_FILES = ("run.json", "config.yaml", "checkpoint.json", "history.csv", "best.json")
# The digests of evaluation logs that are not committed (sha256sum's format,
# paths relative to the file), in a folder above their runs.
LOG_DIGESTS = "logs.sha256"


def committed_log_digest(run_dir: Path) -> str | None:
    """The sha256 of a run's evaluation log as it was, from the nearest
    LOG_DIGESTS above it (None if none names it)."""
    from bsdrake.evaluation.record import LOG_FILE

    run_dir = run_dir.resolve()
    for folder in (run_dir, *run_dir.parents):
        name = (run_dir / LOG_FILE).relative_to(folder).as_posix()
        digest = read_sha256sums(folder / LOG_DIGESTS).get(name)
        if digest is not None or folder.name == "results":
            return digest
    return None


def expected_log_digest(run_dir: Path) -> str | None:
    """None when the run's log is committed (compared byte for byte), else
    its digest from LOG_DIGESTS; neither is a one-line error."""
    from bsdrake.evaluation.record import has_log

    if has_log(run_dir):
        return None
    digest = committed_log_digest(run_dir)
    if digest is None:
        raise UserError(f"{run_dir}: no evaluation log, and no {LOG_DIGESTS} above it names one")
    return digest


# Fields an evaluation record gained after some committed runs were made
# (EvaluationRecord.to_json leaves them out when unset, so such a run's log
# and best.json hold none of them).
LATER_RECORD_FIELDS = ("d_swing_mm", "objective")


def _without_later_fields(log: bytes) -> bytes:
    """A log as a run made before LATER_RECORD_FIELDS would have written it."""
    lines = []
    for line in log.decode().splitlines():
        item = json.loads(line)
        for key in LATER_RECORD_FIELDS:
            item["record"].pop(key, None)
        lines.append(json.dumps(item, sort_keys=True) + "\n")
    return "".join(lines).encode()


def compare_run(again: Path, run_dir: Path, digest: str | None, scenario) -> tuple[list[str], list[str]]:
    """The files of a run made again (`again`) against the stored run's: those
    that differ, and those that hold the same values and fields added since
    (a run stored before them). Its log is compared with the committed one,
    or with `digest` when it is not committed."""
    from bsdrake.evaluation.record import LOG_FILE, log_bytes

    differ, newer = [], []
    for name in RUN_FILES:
        if name == "config.yaml":
            continue
        made, stored = (again / name).read_bytes(), (run_dir / name).read_bytes()
        if made != stored:
            later = name.endswith(".json") and agrees(json.loads(made), json.loads(stored))
            (newer if later else differ).append(name)
    # The same scenario (a config.yaml written before a section was added reads it as its defaults).
    if scenario_to_dict(load_scenario(again / "config.yaml")) != scenario_to_dict(scenario):
        differ.append("config.yaml")
    made = log_bytes(again / LOG_FILE)
    stored_log = log_bytes(run_dir / LOG_FILE) if digest is None else None  # read (and unpacked) once

    def matches(log: bytes) -> bool:
        return log == stored_log if digest is None else hashlib.sha256(log).hexdigest() == digest

    if not matches(made):
        (newer if matches(_without_later_fields(made)) else differ).append(LOG_FILE)
    return differ, newer


def reproduce_runs(run_dirs: list[Path], workers: int) -> int:
    """Evolve each run folder again and compare its files; 1 if any differs."""
    import tempfile

    from bsdrake.search.runs import EvolutionRun

    changed = 0
    for run_dir in run_dirs:
        stored = EvolutionRun.open(run_dir)  # one line if it is not a run folder
        info = read_json_object(run_dir / "run.json")
        digest = expected_log_digest(run_dir)
        with tempfile.TemporaryDirectory() as tmp:
            again = EvolutionRun.create(
                Path(tmp) / "run", stored.scenario, stored.goal, stored.seed, stored.starts or None,
                info.get("started_from"),
            )  # fmt: skip
            backend = make_backend(stored.scenario, workers)
            try:
                again.evolve(backend, progress=lambda line: None)
            finally:
                backend.close()
            differ, newer = compare_run(again.dir, run_dir, digest, stored.scenario)
        changed += bool(differ)
        if differ:
            verdict = f"differs: {', '.join(differ)}"
        elif newer:
            verdict = f"the same values, and fields added since in {', '.join(newer)}"
        else:
            verdict = f"identical ({len(RUN_FILES) + 1} files)"
        print(f"{shown(run_dir.resolve())}: {verdict}", flush=True)
    print(f"\n{len(run_dirs) - changed} of {len(run_dirs)} runs reproduce", flush=True)
    return 1 if changed else 0


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--folders", nargs="+", type=Path, help="folders holding robustness runs (default: studies/results)"
    )
    parser.add_argument("--sample", type=int, default=40, help="runs to re-run, at random (0: all)")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--diagnosed", action="store_true", help="only the runs that diagnosed a damage")
    parser.add_argument("--write", action="store_true", help="keep every run made again in runs/")
    parser.add_argument("--rewrite", action="store_true", help="write the runs that changed in place")
    parser.add_argument("--workers", type=int, default=min(2, os.cpu_count() or 1))
    parser.add_argument(
        "--runs", nargs="+", type=Path, help="GA or local-search run folders to evolve again and compare"
    )
    args = parser.parse_args(argv)
    if args.runs:
        try:
            return reproduce_runs(args.runs, args.workers)
        except KeyboardInterrupt:
            raise Interrupted("interrupted; nothing was written") from None
    given = [Path(f).resolve() for f in args.folders] if args.folders else [RESULTS]
    folders = [f for g in given for f in folders_under(g)]
    if not folders:
        raise UserError(f"no robustness runs (robustness.json) under {', '.join(map(str, given))}")
    runs = chosen_runs(folders, args.sample, args.seed, args.diagnosed)
    stored = {file: held for file, _, held in runs}
    task_of = {file: task_args for file, task_args, _ in runs}
    digests = {folder: read_digests(folder) for folder in {file.parent.parent for file, _, _ in runs}}
    print(f"{len(runs)} runs of {len(folders)} folders", flush=True)
    backend = make_backend(load_scenario(), args.workers)
    queue = backend.queue()
    for file, task_args, _ in runs:
        queue.put(file, follow_task, task_args)
    # Per folder, per run: "identical", "agrees", "same row" or "changed" (verdict_of).
    same: dict[Path, list[str]] = {}
    try:
        while queue:
            file, outcome = queue.get()
            new, old = kept(outcome), stored[file]
            verdict = verdict_of(file, task_of[file], new, old, digests[file.parent.parent])
            same.setdefault(file.parent.parent, []).append(verdict)
            if args.write or (args.rewrite and verdict == "changed"):
                write_json_atomic(file, new)
            if verdict == "changed":
                a, b = (old or {}).get("result", {}), new["result"]
                print(
                    f"changed: {shown(file)}: steps {a.get('steps')} -> {b['steps']}, "
                    f"reached {a.get('reached')} -> {b['reached']}, worst step end "
                    f"{a.get('max_step_end_cross_track_mm')} -> {b['max_step_end_cross_track_mm']:.1f} mm",
                    flush=True,
                )
    except KeyboardInterrupt:
        queue.cancel()
        done = sum(len(flags) for flags in same.values())
        written = "; the changed runs above were rewritten" if args.rewrite else "; nothing was written"
        raise Interrupted(f"interrupted after {done} of {len(runs)} runs{written}") from None
    finally:
        backend.close()
    print(
        "\n| folder | re-run | identical | the same values, and fields added since "
        "| the same table row | changed |"
    )
    print("| --- | ---: | ---: | ---: | ---: | ---: |")
    for folder, verdicts in sorted(same.items()):
        counts = " | ".join(str(verdicts.count(v)) for v in ("identical", "agrees", "same row", "changed"))
        print(f"| {shown(folder)} | {len(verdicts)} | {counts} |")
    changed = sum(v == "changed" for verdicts in same.values() for v in verdicts)
    print(f"\n{len(runs) - changed} of {len(runs)} reproduce", flush=True)
    if changed and args.rewrite:
        print("rewritten: write each folder's tables again with its command and --resume")
    return 1 if changed and not args.rewrite else 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "reproduce.py"))
