"""Where a local search starts: the best records of earlier runs for the
same goal, or what walks best on a damaged robot.

`bsdrake evolve --from RUN_DIR ...` takes run folders of the goal it
searches; `bsdrake table2 --from DIR ...` takes run folders or folders of
them (a Table 2 folder, a campaign) and finds each goal's own.  A run
folder is anything with a run.json and an evaluations.jsonl: a GA run, a
local search, a rescored candidate folder.

`bsdrake table2 --from-map MAPS.yaml NAME` starts each direction from the
translations whose repeated move on that map's damaged robot lands nearest
its target, whatever goal they were evolved for: on a robot with a limp leg
the intact robot's best records for a direction are seldom what walks there.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from bsdrake.core.errors import UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.core.scenario import Scenario
from bsdrake.evaluation.goals import Goal, goal_from_run_info
from bsdrake.evaluation.record import LOG_FILE, log_file, read_log
from bsdrake.library.damage_maps import DamageMap
from bsdrake.robot.encoding import chromosome_from_hex, chromosome_to_hex
from bsdrake.robot.symmetry import has_mirror, mirror_chromosome


def run_goal(folder: Path) -> Goal:
    """The goal of a run folder, from its run.json."""
    path = Path(folder) / "run.json"
    if not path.exists():
        raise UserError(f"{folder}: not a run folder (no run.json)")
    try:
        return goal_from_run_info(read_json_object(path))
    except (KeyError, TypeError, ValueError, UserError):
        raise UserError(f"{path}: corrupt (needs direction_deg or rotation)") from None


def run_folders_under(paths: Sequence[Path]) -> list[Path]:
    """Each path itself if it is a run folder, else the run folders one or
    two levels below it (a Table 2 folder holds seed_N/GOAL/ too)."""
    found: list[Path] = []
    for path in map(Path, paths):
        if (path / "run.json").exists():
            found.append(path)
            continue
        below = sorted({p.parent for pattern in ("*/run.json", "*/*/run.json") for p in path.glob(pattern)})
        if not below:
            raise UserError(f"{path}: no run folder (no run.json in it or below it)")
        found += below
    return found


def describe_goal(goal: Goal) -> str:
    return (
        f"rotation = {goal.sense!r}" if goal.kind == "rotation" else f"direction_deg = {goal.direction_deg!r}"
    )


def starting_points(folders: Sequence[Path], goal: Goal, count: int) -> list[list[str]]:
    """The `count` best distinct chromosomes of each run (by what the run
    minimised; failed simulations left out), pooled over the runs, best
    first; every run must be for `goal` and hold records."""
    pooled: dict[str, tuple[float, list[str]]] = {}
    for folder in map(Path, folders):
        found = run_goal(folder)
        if found != goal:
            raise UserError(
                f"{folder / 'run.json'}: {describe_goal(found)}: another goal than the search's ({goal.name})"
            )
        log = log_file(folder / LOG_FILE)
        if not log.exists():
            raise UserError(f"{log}: missing; no records to start from")
        best: dict[str, tuple[float, list[str]]] = {}
        for key, record in read_log(log):
            if not record.failed and (key not in best or record.score < best[key][0]):
                best[key] = (record.score, record.chromosome)
        if not best:
            raise UserError(f"{log}: no successful records to start from")
        for key, entry in sorted(best.items(), key=lambda kv: (kv[1][0], kv[0]))[:count]:
            if key not in pooled or entry[0] < pooled[key][0]:
                pooled[key] = entry
    return [c for _, (_, c) in sorted(pooled.items(), key=lambda kv: (kv[1][0], kv[0]))]


def with_mirrored(
    starts: list[list[str]], folders: Sequence[Path], goal: Goal, count: int, scenario: Scenario
) -> list[list[str]]:
    """`starts` and, after them, the mirror images of the starting points of
    the mirrored goal's runs in `folders` (bsdrake.robot.symmetry)."""
    if not has_mirror(scenario):
        raise UserError("local_search.mirror needs states.home_angle 0 (HOME must be its own mirror image)")
    s = scenario
    mirror_goal = goal.mirrored()
    sources = [folder for folder in folders if run_goal(folder) == mirror_goal]
    mirrored = []
    for hex_states in starting_points(sources, mirror_goal, count) if sources else []:
        chromosome = chromosome_from_hex(
            hex_states, s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels
        )
        mirrored.append(chromosome_to_hex(mirror_chromosome(chromosome, s)))
    return starts + [c for c in mirrored if c not in starts]


def starting_points_by_goal(
    paths: Sequence[Path], goals: Sequence[Goal], count: int, scenario: Scenario | None = None
) -> dict:
    """For each goal, (its starting points, the run folders they come from),
    from the runs found under `paths`; a goal with no run there is an error.
    With a `scenario` whose local_search.mirror is on, the mirrored goal's
    starting points are added, mirrored."""
    folders = run_folders_under(paths)
    by_goal: dict[Goal, list[Path]] = {}
    for folder in folders:
        by_goal.setdefault(run_goal(folder), []).append(folder)
    out = {}
    for goal in goals:
        if goal not in by_goal:
            shown = ", ".join(str(p) for p in paths)
            raise UserError(f"--from {shown}: no run folder for {goal.name} (run.json {describe_goal(goal)})")
        starts = starting_points(by_goal[goal], goal, count)
        origins = [str(f) for f in by_goal[goal]]
        if scenario is not None and scenario.local_search.mirror:
            starts = with_mirrored(starts, folders, goal, count, scenario)
            origins += [f"mirrored: {f}" for f in by_goal.get(goal.mirrored(), []) if str(f) not in origins]
        out[goal] = (starts, origins)
    return out


def starting_points_from_map(damage: DamageMap, goal: Goal, count: int, target_mm: float) -> list[list[str]]:
    """The `count` translations of `damage`'s map whose move there lands
    nearest `goal`'s target (`target_mm` along its direction), nearest first."""
    if goal.kind == "rotation":
        raise UserError(f"--from-map: a map's moves are translations; no starting points for {goal.name}")
    angle = math.radians(goal.direction_deg)
    target = (target_mm * math.cos(angle), target_mm * math.sin(angle))

    def miss(item: tuple[str, tuple[float, float, float]]) -> tuple[float, str]:
        key, (dx, dy, _) = item
        return (math.hypot(dx - target[0], dy - target[1]), key)

    return [key.split("-") for key, _ in sorted(damage.moves.items(), key=miss)[:count]]
