"""Re-scoring other runs' records for a new goal.

A GA run's `evaluations.jsonl` holds every chromosome it simulated with
its net move and yaw.  A chromosome evolved for one goal may serve another:
of 134k HOME-returning records of the paper-scale translation runs, 131
turned by more than 10 degrees.  `bsdrake rescore` ranks all records of
the given runs by a lower bound of their fitness for the new goal (from
what they recorded), simulates the best `top` of them again for that goal
on the plant, and writes a candidate folder shaped like a run folder
(run.json, config.yaml, evaluations.jsonl, best.json) that the library
builder reads like any other run.
"""

from __future__ import annotations

import math
import os
from collections.abc import Sequence
from pathlib import Path

import yaml

from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.scenario import Scenario, scenario_to_dict
from bsdrake.evaluation.fitness import target_point_m
from bsdrake.evaluation.goals import Goal, Rotation
from bsdrake.evaluation.record import LOG_FILE, EvaluationRecord, hex_key, log_line, read_log
from bsdrake.robot.encoding import chromosome_from_hex


def lower_bound(record: EvaluationRecord, goal: Goal, scenario: Scenario) -> float:
    """A lower bound of the record's F for `goal`, from its final pose alone
    (the excursion D_path is at least the final offset)."""
    n = record.n_states - scenario.fitness.n_min
    dx, dy = record.dx_mm, record.dy_mm
    if isinstance(goal, Rotation):
        moved = math.hypot(dx, dy)
        yaw_error = scenario.yaw_weight_mm_per_deg * (
            record.yaw_deg - goal.sign * scenario.rotation.target_deg
        )
        return moved + math.hypot(moved, yaw_error) + n
    target = target_point_m(goal.direction_deg, scenario.fitness.target_distance_mm) * 1000.0
    return math.hypot(dx - target[0], dy - target[1]) + n


def rescore(
    run_dirs: Sequence[Path], goal: Goal, scenario: Scenario, backend, top: int, out: Path
) -> list[EvaluationRecord]:
    """Simulate the `top` most promising records of the runs for `goal`; write `out`."""
    ranked: dict[str, tuple[float, list[str]]] = {}
    for folder in run_dirs:
        for key, record in read_log(Path(folder) / LOG_FILE):
            if record.failed or record.n_off_home:
                continue
            bound = lower_bound(record, goal, scenario)
            if key not in ranked or bound < ranked[key][0]:
                ranked[key] = (bound, record.chromosome)
    chosen = sorted(ranked.items(), key=lambda kv: (kv[1][0], kv[0]))[:top]
    s = scenario
    chromosomes = [
        chromosome_from_hex(c, s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels)
        for _, (_, c) in chosen
    ]
    records = backend.evaluate_many(chromosomes, goal)
    out = Path(out)
    write_text_atomic(out / "config.yaml", yaml.safe_dump(scenario_to_dict(scenario), sort_keys=False))
    write_json_atomic(
        out / "run.json",
        {
            **goal.run_info(),
            "seed": None,
            "rescored_from": [Path(os.path.relpath(d, out)).as_posix() for d in run_dirs],
            "top": top,
        },
    )
    write_text_atomic(out / LOG_FILE, "".join(log_line(r) for r in records))
    best = min(records, key=lambda r: (r.fitness, hex_key(r.chromosome)))
    write_json_atomic(
        out / "best.json",
        {**goal.run_info(), "seed": None, "generations": 0, "generation": None, "record": best.to_json()},
    )
    return records
