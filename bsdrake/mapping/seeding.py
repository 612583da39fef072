"""Seeds of the map of moves from records already simulated (pure).

Every committed run's evaluation log holds, per record, the chromosome and
its move from the initial posture. The robot's exact symmetries (its
rotations by 360/legs degrees and its mirror, bsdrake.robot.symmetry)
turn each record into ten, each with its move turned or mirrored the same
way. Each lands in a cell of the map by that move; per cell, the
`map.seeds_per_cell` best-ranked are the seeds (at most `map.max_seeds`,
spread over the cells), to be simulated again with
the map's own measurement (the records were made on another robot, or
scored another way, and a cell's quality needs plays a record lacks).

A map of moves can seed another (a map made on a damaged robot from the
intact one's cells, `seeds_from_elites`): its elites' chromosomes, as they
are (a damage breaks the symmetries), turns first, then the steps spread
over the plane.

Rank: fewer robot states first (N of eq. 4, and fewer states are steadier
chained), then the smaller in-step swing, then the smaller D_path, then
the chromosome text (so that ties are broken the same on every machine).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Sequence
from pathlib import Path

from bsdrake.core.scenario import Scenario
from bsdrake.evaluation.record import LOG_FILE, EvaluationRecord, read_log
from bsdrake.mapping.archive import MoveArchive
from bsdrake.robot.encoding import chromosome_from_hex, chromosome_to_hex
from bsdrake.robot.symmetry import has_mirror, mirror_chromosome, rotate_chromosome, symmetric_move


def seed_rank(record: EvaluationRecord) -> tuple:
    swing = record.d_swing_mm if record.d_swing_mm is not None and math.isfinite(record.d_swing_mm) else 1e9
    return (record.n_states, swing, record.d_path_mm, " ".join(record.chromosome))


def symmetric_images(scenario: Scenario) -> list[tuple[int, bool]]:
    """(legs turned, mirrored) of each of the robot's symmetries, the identity first."""
    mirrors = (False, True) if has_mirror(scenario) else (False,)
    return [(turned, mirrored) for mirrored in mirrors for turned in range(scenario.robot.legs)]


def image_of(hex_states: Sequence[str], turned: int, mirrored: bool, scenario: Scenario) -> list[str]:
    """A chromosome mirrored (first) and turned by `turned` legs, as hex states."""
    s = scenario
    chromosome = chromosome_from_hex(list(hex_states), s.module_count, 1, s.fitness.n_max, s.states.levels)
    if mirrored:
        chromosome = mirror_chromosome(chromosome, s)
    return chromosome_to_hex(rotate_chromosome(chromosome, turned, s))


def seeds_from_records(
    records: Iterable[EvaluationRecord], scenario: Scenario, archive: MoveArchive
) -> list[list[str]]:
    """The seeds: per cell, the best-ranked symmetric images of the records
    whose move lands in it (failed records and those off HOME left out), in
    cell order; a chromosome is seeded once."""
    keep = scenario.map.seeds_per_cell
    images = symmetric_images(scenario)
    per_cell: dict = {}
    for record in records:
        if record.failed or record.n_off_home > 0 or not math.isfinite(record.dx_mm):
            continue
        rank = seed_rank(record)
        for turned, mirrored in images:
            move = symmetric_move(
                (record.dx_mm, record.dy_mm, record.yaw_deg), turned, mirrored, scenario.robot.legs
            )
            cell = archive.cell_of(move)
            if cell is None:
                continue
            kept = per_cell.setdefault(cell, [])
            if len(kept) >= keep and rank >= kept[-1][0]:
                continue
            kept.append((rank, record.chromosome, turned, mirrored))
            kept.sort(key=lambda entry: entry[0])
            del kept[keep:]
    seeds, seen = [], set()
    for cell in sorted(per_cell, key=lambda c: (c.kind, c.i, c.j)):
        for _, hex_states, turned, mirrored in per_cell[cell]:
            chromosome = image_of(hex_states, turned, mirrored, scenario)
            if tuple(chromosome) not in seen:
                seen.add(tuple(chromosome))
                seeds.append(chromosome)
    cap = scenario.map.max_seeds
    if 0 < cap < len(seeds):  # every k-th, so that the seeds still spread over the plane
        seeds = [seeds[int(k * len(seeds) / cap)] for k in range(cap)]
    return seeds


def seeds_from_elites(elites: Sequence[tuple], cap: int) -> list[list[str]]:
    """The chromosomes of a map's elites ((cell, measurement) pairs), every
    turn first, then the steps in cell order, at most `cap` in all (0: all),
    every k-th step so that they spread over the plane."""
    turns = [list(m["chromosome"]) for cell, m in elites if cell.kind == "turn"]
    steps = [list(m["chromosome"]) for cell, m in elites if cell.kind != "turn"]
    if 0 < cap:
        turns = turns[:cap]
        room = cap - len(turns)
        if room < len(steps):
            steps = [steps[int(k * len(steps) / room)] for k in range(room)]
    return turns + steps


def records_of(folders: Sequence[Path]) -> Iterable[EvaluationRecord]:
    """Every record of the runs' logs (plain or compressed), in order."""
    for folder in folders:
        for _, record in read_log(Path(folder) / LOG_FILE):
            yield record


def run_folders(roots: Sequence[Path]) -> list[Path]:
    """The run folders (with an evaluation log) at or under each root, sorted."""
    found = set()
    for root in map(Path, roots):
        for log in [*root.rglob(LOG_FILE), *root.rglob(LOG_FILE + ".gz")]:
            found.add(log.parent)
    return sorted(found)
