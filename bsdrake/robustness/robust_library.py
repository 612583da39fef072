"""A robust library: candidates ranked by how their move holds across worlds.

Each candidate of each goal (the runs' best records, as for any library)
is simulated again from the initial posture in the same K worlds (common
random numbers: every candidate meets the same frictions, masses, servos
and faults).  Its error in a world is how far its move there lies from its
move in the base scenario, in mm, a degree of heading counted as the arc
the body's corners sweep (1.745 mm); its robust score is the mean (or the
worst) error over the worlds, plus its F, so that a candidate that moves
the same everywhere but poorly does not win.  The library builder then
chooses, in that order, a set that chains (bsdrake.library.builder), and
writes the repertoire the recovery rule tries beside it.
"""

from __future__ import annotations

import dataclasses
import statistics
from collections.abc import Sequence
from pathlib import Path

from bsdrake.core.planar import move_error
from bsdrake.evaluation.evaluator import evaluator_for
from bsdrake.library.builder import Candidate, write_library
from bsdrake.robot.encoding import chromosome_from_hex
from bsdrake.robustness.worlds import World

CRITERIA = ("mean", "worst")


def world_move_task(evaluator, scenario_data: dict, hex_states: list[str], goal) -> list[float]:
    """A chromosome's move from the initial posture in a world: [dx_mm, dy_mm, yaw_deg]."""
    world = evaluator_for(scenario_data)
    s = world.scenario
    chromosome = chromosome_from_hex(
        hex_states, s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels
    )
    record = world.evaluate(chromosome, goal)
    return [record.dx_mm, record.dy_mm, record.yaw_deg]


def world_errors(
    candidates: dict[str, list[Candidate]], worlds: Sequence[World], backend, mm_per_deg: float
) -> dict[str, list[list[float]]]:
    """Per goal, per candidate: its move error [mm] in each world."""
    order = [(goal, c) for goal, items in candidates.items() for c in items]
    tasks = [(w.scenario, list(c.primitive.chromosome), c.primitive.goal) for _, c in order for w in worlds]
    moves = backend.map(world_move_task, tasks)
    errors: dict[str, list[list[float]]] = {goal: [] for goal in candidates}
    for k, (goal, c) in enumerate(order):
        p = c.primitive
        nominal = (p.dx_mm, p.dy_mm, p.yaw_deg)
        per_world = moves[k * len(worlds) : (k + 1) * len(worlds)]
        errors[goal].append(
            [mm + mm_per_deg * deg for mm, deg in (move_error(nominal, m) for m in per_world)]
        )
    return errors


def robust_ranking(worlds: Sequence[World], backend, criterion: str, mm_per_deg: float):
    """The builder's `rank`: each goal's candidates in order of robust score."""

    def rank(candidates: dict[str, list[Candidate]]) -> dict[str, list[Candidate]]:
        errors = world_errors(candidates, worlds, backend, mm_per_deg)
        ranked = {}
        for goal, items in candidates.items():
            scored = []
            for c, e in zip(items, errors[goal], strict=True):
                spread = statistics.mean(e) if criterion == "mean" else max(e)
                scored.append(Candidate(c.primitive, c.key, spread + c.score))
            scored.sort(key=lambda c: (c.score, c.key))
            ranked[goal] = [
                Candidate(dataclasses.replace(c.primitive, rank=i), c.key, c.objective)
                for i, c in enumerate(scored)
            ]
        return ranked

    return rank


def write_robust_library(
    out: Path, run_dirs: Sequence[Path], worlds: Sequence[World], backend, scenario, criterion: str
) -> list[Path]:
    """write_library (scenario.library's settings) with each goal's candidates
    ranked by their robust score over `worlds`."""
    about = {
        "robust": {
            "criterion": f"{criterion} move error over the worlds, plus F",
            "worlds": [w.name for w in worlds],
        }
    }
    rank = robust_ranking(worlds, backend, criterion, scenario.yaw_weight_mm_per_deg)
    return write_library(out, run_dirs, backend, scenario.library, rank=rank, about=about, scenario=scenario)
