"""A library run across worlds: every (world, path, rule) follow at once, resumable.

    OUT/robustness.json   what the run is: library, paths, rules, the worlds' scenarios
    OUT/runs/W__P__R.json one result per (world, path, rule), written atomically as it finishes
    OUT/runs.sha256       the SHA-256 of each run file: the runs are not committed (they
                          are trajectories), and studies/reproduce.py checks a run made
                          again against its digest
    OUT/robustness.csv    one row per run
    OUT/robustness.md     the runs, and a summary per rule and per world
    OUT/robustness.png/svg  a grid: worlds down, (rule, path) across

Each follow depends only on its world's scenario, the path, the library and
the rule, so the results are the same on any number of workers and after a
Ctrl-C and `--resume`: finished runs are kept, the others run again.
"""

from __future__ import annotations

import csv
import hashlib
import os
from collections.abc import Callable, Sequence
from pathlib import Path

from bsdrake.core.atomic import json_text, write_csv_atomic, write_json_atomic, write_text_atomic
from bsdrake.core.digests import read_sha256sums
from bsdrake.core.errors import Interrupted, UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.following.follower import check_end_heading, follow_task
from bsdrake.robustness.worlds import World

FORMAT = "bsdrake-robustness/1"
DIGESTS_FILE = "runs.sha256"
# Every step end within this of the path: the bar a run must clear [mm].
STEP_END_TOLERANCE_MM = 15.0
COLUMNS = [
    "world",
    "kind",
    "path",
    "rule",
    "reached",
    "ok",
    "stop_reason",
    "steps",
    "final_error_mm",
    "max_step_end_cross_track_mm",
    "max_cross_track_mm",
    "sim_time_s",
    "faults",
    "recoveries",
    "trials",
    "diagnosis",
]


class RobustnessInterrupted(Interrupted):
    def __init__(self, out: Path, done: int, total: int):
        super().__init__(
            f"interrupted; {done} of {total} runs are in {out}/runs. "
            "Resume with the same command and --resume"
        )


def run_name(world: str, path: str, rule: str) -> str:
    return f"{world}__{path}__{rule}"


def run_file(out: Path, name: str) -> Path:
    """Where the run called `name` (`run_name`) of the robustness run in `out` is kept."""
    return Path(out) / "runs" / f"{name}.json"


def run_digest(run: dict) -> str:
    """The SHA-256 of a run file's bytes (`kept`, as written)."""
    return hashlib.sha256(json_text(run).encode()).hexdigest()


def read_digests(out: Path) -> dict[str, str]:
    """Run name -> digest from OUT/runs.sha256 ({} when there is none); a
    malformed line is a one-line error naming the file and the line."""
    file = Path(out) / DIGESTS_FILE
    digests = read_sha256sums(file)
    for name in digests:
        if not name.endswith(".json"):
            raise UserError(f"{file}: {name!r} is not a run (<run>.json)")
    return {name.removesuffix(".json"): digest for name, digest in digests.items()}


def write_digests(out: Path) -> Path:
    """OUT/runs.sha256 from the run files in OUT/runs (sorted, as sha256sum writes it)."""
    files = sorted((Path(out) / "runs").glob("*.json"))
    text = "".join(f"{hashlib.sha256(f.read_bytes()).hexdigest()}  {f.name}\n" for f in files)
    write_text_atomic(Path(out) / DIGESTS_FILE, text)
    return Path(out) / DIGESTS_FILE


def manifest(library: Path, paths: Sequence[Path], rules: Sequence[str], worlds: Sequence[World]) -> dict:
    return {
        "format": FORMAT,
        "library": os.path.relpath(library),
        "paths": [os.path.relpath(p) for p in paths],
        "rules": list(rules),
        "worlds": [{"name": w.name, "kind": w.kind, "scenario": w.scenario} for w in worlds],
    }


def prepare(out: Path, plan: dict, resume: bool) -> None:
    """Write the manifest of a new run, or check a resumed one's against it."""
    path = Path(out) / "robustness.json"
    if path.exists():
        if not resume:
            raise UserError(f"{out} already holds a robustness run; continue it with --resume")
        if _normalised(read_json_object(path)) != _normalised(plan):
            raise UserError(
                f"{path}: another library, paths, rules or worlds than given now; "
                "resume with the same ones, or choose another --out"
            )
        return
    write_json_atomic(path, plan)


def _normalised(plan: dict) -> dict:
    """A manifest with every world's scenario read back with today's
    defaults, so that a scenario key added since (at its default) does not
    turn a resumable run into another one."""
    from bsdrake.core.scenario import scenario_from_dict, scenario_to_dict

    try:
        worlds = [
            {**w, "scenario": scenario_to_dict(scenario_from_dict(w["scenario"]))} for w in plan["worlds"]
        ]
    except (KeyError, TypeError, UserError):
        return plan
    return {**plan, "worlds": worlds}


def kept(outcome: dict) -> dict:
    """What a run file keeps of a follow: the result, the decisions and
    every 5th point of the trajectory."""
    return {"result": outcome["result"], "decisions": outcome["decisions"], "xy": outcome["xy"][::5]}


def stored_runs(out: Path, root: Path = Path()) -> list[tuple[Path, tuple]]:
    """Each run of the robustness run in `out` that was kept (its file is
    there, or its digest in runs.sha256), with the follow_task arguments
    that make it again (from the manifest; its paths are relative to
    `root`, the folder the run was made from)."""
    from bsdrake.following.paths import load_path

    plan = read_json_object(Path(out) / "robustness.json")
    digests = read_digests(out)
    try:
        paths = [str(root / p) for p in plan["paths"]]
        library, rules, worlds = str(root / plan["library"]), plan["rules"], plan["worlds"]
        names = [load_path(p).name for p in paths]
        found = []
        for w in worlds:
            for p, name in zip(paths, names, strict=True):
                for rule in rules:
                    file = run_file(out, run_name(w["name"], name, rule))
                    if file.exists() or file.stem in digests:
                        found.append((file, (p, library, rule, w["scenario"])))
    except (KeyError, TypeError) as e:
        raise UserError(f"{out}/robustness.json: not a robustness manifest ({e})") from None
    return found


def is_ok(result: dict) -> bool:
    """A run's verdict: it reached the end with every step end within STEP_END_TOLERANCE_MM."""
    return bool(result["reached"]) and result["max_step_end_cross_track_mm"] <= STEP_END_TOLERANCE_MM


def row_of(world: World, path_name: str, rule: str, outcome: dict) -> dict:
    r = outcome["result"]
    ok = is_ok(r)
    return {
        "world": world.name,
        "kind": world.kind,
        "path": path_name,
        "rule": rule,
        "reached": r["reached"],
        "ok": ok,
        "stop_reason": r["stop_reason"],
        "steps": r["steps"],
        "final_error_mm": r["final_error_mm"],
        "max_step_end_cross_track_mm": r["max_step_end_cross_track_mm"],
        "max_cross_track_mm": r["max_cross_track_mm"],
        "sim_time_s": r["sim_time_s"],
        "faults": r["faults"],
        "recoveries": r["recoveries"],
        "trials": r["trials"],
        "diagnosis": r.get("diagnosis", ""),  # results written before diagnosis have none
    }


def run_all(
    out: Path,
    library: Path,
    paths: Sequence[Path],
    rules: Sequence[str],
    worlds: Sequence[World],
    backend,
    progress: Callable[[str], None],
    resume: bool = False,
) -> list[dict]:
    """Follow every path in every world under every rule; one row per run."""
    import dataclasses

    from bsdrake.following.paths import TRIAL_RULES, load_path
    from bsdrake.library.primitives import load_library

    out = Path(out)
    specs = [load_path(p) for p in paths]
    entries = load_library(library)  # for its turns: a path with an end heading needs them
    for spec, p in zip(specs, paths, strict=True):
        for rule in rules:
            check_end_heading(dataclasses.replace(spec, selection=rule), entries, p, library)
    # The maps of damaged robots: a bad one is named before any simulation.
    if set(TRIAL_RULES) & set(rules) and worlds:
        from bsdrake.core.scenario import scenario_from_dict
        from bsdrake.library.move_maps import library_move_maps

        library_move_maps(library, scenario_from_dict(worlds[0].scenario, "<world>"))
    names = [spec.name for spec in specs]
    prepare(out, manifest(library, paths, rules, worlds), resume)
    tasks = [(w, p, n, rule) for w in worlds for p, n in zip(paths, names, strict=True) for rule in rules]
    done = {}
    for w, _, n, rule in tasks:
        file = run_file(out, run_name(w.name, n, rule))
        if file.exists():
            done[run_name(w.name, n, rule)] = read_json_object(file)
    queue = backend.queue()
    for w, p, n, rule in tasks:
        if run_name(w.name, n, rule) not in done:
            queue.put((w.name, n, rule), follow_task, (str(p), str(library), rule, w.scenario))
    total = len(tasks)
    try:
        while queue:
            (world, path_name, rule), outcome = queue.get()
            key = run_name(world, path_name, rule)
            done[key] = kept(outcome)
            write_json_atomic(run_file(out, key), done[key])
            r = outcome["result"]
            progress(
                f"[{len(done)}/{total}] {world} {path_name} {rule}: "
                f"{'reached' if r['reached'] else 'stopped: ' + r['stop_reason']}, {r['steps']} steps, "
                f"step ends within {r['max_step_end_cross_track_mm']:.1f} mm"
            )
    except KeyboardInterrupt:
        queue.cancel()
        raise RobustnessInterrupted(out, len(done), total) from None
    write_digests(out)
    by_name = {w.name: w for w in worlds}
    return [row_of(by_name[w.name], n, rule, done[run_name(w.name, n, rule)]) for w, _, n, rule in tasks]


def read_rows(file: Path) -> list[dict]:
    """The rows of a robustness.csv, with the steps and `reached` typed; a
    file that is not one is a one-line error naming it."""
    try:
        with open(file, newline="") as f:
            rows = list(csv.DictReader(f))
    except OSError as e:
        raise UserError(f"{file}: cannot read ({e.strerror})") from None
    if not rows:
        raise UserError(f"{file}: not a robustness.csv (no rows)")
    missing = [c for c in ("world", "path", "rule", "reached", "steps") if c not in rows[0]]
    if missing:
        raise UserError(f"{file}: not a robustness.csv (no column {', '.join(missing)})")
    try:
        typed = [{**r, "steps": int(r["steps"]), "reached": r["reached"] == "True"} for r in rows]
    except ValueError:
        raise UserError(f"{file}: a `steps` value is not a whole number") from None
    for r in typed:  # the other columns the tables read, where the file has them
        if "ok" in r:
            r["ok"] = r["ok"] == "True"
        for key in ("max_step_end_cross_track_mm", "max_cross_track_mm", "final_error_mm", "sim_time_s"):
            if key in r:
                try:
                    r[key] = float(r[key])
                except ValueError:
                    raise UserError(f"{file}: a `{key}` value is not a number ({r[key]!r})") from None
    return typed


def write_tables(
    out: Path, rows: list[dict], title: str, limp_worlds: Sequence[str] = (), intact_rows: Sequence[dict] = ()
) -> list[Path]:
    write_csv_atomic(Path(out) / "robustness.csv", rows, COLUMNS)
    write_text_atomic(Path(out) / "robustness.md", markdown(rows, title, limp_worlds, intact_rows))
    return [Path(out) / "robustness.csv", Path(out) / "robustness.md"]


def limp_leg_steps(
    rows: list[dict], limp_worlds: Sequence[str], intact_rows: Sequence[dict] = ()
) -> list[str]:
    """The markdown table of the steps with one whole leg limp (`limp_worlds`,
    `worlds.limp_leg`) against the intact robot's: the `nominal` world of
    `rows` or, where they hold none, of `intact_rows` (another run's: a
    study's, whose rules name controllers, robust+recovery, or the
    command's, which name rules, recovery; the same rule matches either way)."""
    lines = [
        "Steps with one whole leg limp against the intact robot (the nominal world), per path:",
        "",
        "| rule | world | path | nominal steps | limp-leg steps | ratio | reached |",
        "| --- | --- | --- | ---: | ---: | ---: | --- |",
    ]
    names = list(dict.fromkeys(r["rule"] for r in rows))

    def rule_of(name: str) -> str:  # a study's controller, library+rule, or a rule
        return name.split("+")[-1]

    steps = {
        (name, r["world"], r["path"]): r
        for r in intact_rows
        for name in names
        if rule_of(r["rule"]) == rule_of(name)
    }
    steps |= {(r["rule"], r["world"], r["path"]): r for r in intact_rows if r["rule"] in names}
    steps |= {(r["rule"], r["world"], r["path"]): r for r in rows}
    compared = 0
    for rule in names:
        for world in limp_worlds:
            for path in dict.fromkeys(r["path"] for r in rows):
                intact, limp = steps.get((rule, "nominal", path)), steps.get((rule, world, path))
                if intact and limp:
                    compared += 1
                    lines.append(
                        f"| {rule} | {world} | {path} | {intact['steps']} | {limp['steps']} | "
                        f"{limp['steps'] / intact['steps']:.2f} | {'yes' if limp['reached'] else 'no'} |"
                    )
    if not compared:
        lines.append(
            "| (none: no world with one leg limp, or no `nominal` world; give --intact) | | | | | | |"
        )
    return lines


def summary_rows(rows: list[dict], key: str) -> list[tuple[str, str, dict]]:
    """Per rule and per `key` value: runs, reached, ok, median steps, worst step end."""
    import statistics

    groups: dict[tuple[str, str], list[dict]] = {}
    for r in rows:
        groups.setdefault((r["rule"], r[key]), []).append(r)
    out = []
    for (rule, value), runs in groups.items():
        out.append(
            (
                rule,
                value,
                {
                    "runs": len(runs),
                    "reached": sum(r["reached"] for r in runs),
                    "ok": sum(r["ok"] for r in runs),
                    "median_steps": statistics.median(r["steps"] for r in runs),
                    "worst_step_end_mm": max(r["max_step_end_cross_track_mm"] for r in runs),
                    "worst_deviation_mm": max(r["max_cross_track_mm"] for r in runs),
                },
            )
        )
    return out


def markdown(
    rows: list[dict], title: str, limp_worlds: Sequence[str] = (), intact_rows: Sequence[dict] = ()
) -> str:
    lines = [
        f"### {title}",
        "",
        f"A run is ok when it reaches the end with every step end within {STEP_END_TOLERANCE_MM:g} mm "
        "of the path.",
        "",
    ]
    for key, label in (("rule", "worlds"), ("world", "world")):
        lines += [
            f"| rule | {label} | runs | reached | ok | median steps | worst step end mm "
            "| worst deviation mm |",
            "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |",
        ]
        for rule, value, s in summary_rows(rows, key):
            shown = "all worlds" if key == "rule" else value
            lines.append(
                f"| {rule} | {shown} | {s['runs']} | {s['reached']} | {s['ok']} | {s['median_steps']:g} | "
                f"{s['worst_step_end_mm']:.1f} | {s['worst_deviation_mm']:.1f} |"
            )
        lines.append("")
    if limp_worlds:
        lines += [*limp_leg_steps(rows, limp_worlds, intact_rows), ""]
    lines += [
        "| world | path | rule | reached | steps | final error mm | worst step end mm | worst deviation mm "
        "| trials |",
        "| --- | --- | --- | --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in rows:
        reached = "yes" if r["reached"] else f"no ({r['stop_reason']})"
        lines.append(
            f"| {r['world']} | {r['path']} | {r['rule']} | {reached} | {r['steps']} | "
            f"{r['final_error_mm']:.1f} | {r['max_step_end_cross_track_mm']:.1f} | "
            f"{r['max_cross_track_mm']:.1f} | {r['trials']} |"
        )
    return "\n".join(lines) + "\n"
