"""The map of moves' archive: one elite per cell of the move, on pyribs.

Two pyribs GridArchives (Mouret and Clune's MAP-Elites grid): steps over
the move (dx, dy) [mm] in cells of `map.cell_mm` up to `map.max_move_mm`
either way, and turns (moves no longer than `map.max_turn_move_mm`) over
their yaw in cells of `map.yaw_cell_deg` up to `map.max_yaw_deg` either
way. pyribs maximises, so a cell's objective is minus its quality (capped
at QUALITY_CAP_MM, so that a poor cell adds nothing rather than less than
nothing); its QD score is the sum over cells of (QUALITY_CAP_MM - quality).

The archives hold, as each elite's solution, the index of its measurement
in the run's log; the measurements themselves (chromosome, moves, F) are
the log's. A map is rebuilt by adding the log's measurements again in
order, which gives the same archive: pyribs' add keeps the first of equal
objectives, and no randomness is involved.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np
from ribs.archives import GridArchive

from bsdrake.core.scenario import GOOD_FITNESS_MM, MapConfig

# QD score offset: a cell of this quality or worse adds nothing [mm].
QUALITY_CAP_MM = 30.0


@dataclasses.dataclass(frozen=True)
class Cell:
    """Where a move falls: ("step", ix, iy) or ("turn", iyaw, 0)."""

    kind: str
    i: int
    j: int


def _bin(value: float, half_range: float, bins: int) -> int:
    return min(bins - 1, max(0, int(math.floor((value + half_range) / (2.0 * half_range) * bins))))


class MoveArchive:
    """The elites of the map: the best measurement per cell."""

    def __init__(self, config: MapConfig):
        self.config = c = config
        steps = int(round(2 * c.max_move_mm / c.cell_mm))
        turns = int(round(2 * c.max_yaw_deg / c.yaw_cell_deg))
        offset = -QUALITY_CAP_MM
        self.steps = GridArchive(
            solution_dim=1,
            dims=[steps, steps],
            ranges=[(-c.max_move_mm, c.max_move_mm)] * 2,
            qd_score_offset=offset,
        )
        self.turns = GridArchive(
            solution_dim=1, dims=[turns], ranges=[(-c.max_yaw_deg, c.max_yaw_deg)], qd_score_offset=offset
        )
        self.measurements: list[dict] = []  # every one added, in order (the log's)

    def cell_of(self, move) -> Cell | None:
        """The cell a move (dx, dy, yaw) falls in; None outside the map."""
        c = self.config
        dx, dy, yaw = (float(v) for v in move)
        if not all(math.isfinite(v) for v in (dx, dy, yaw)):
            return None
        # pyribs' own binning (GridArchive.index_of), done here without numpy per call:
        # a million seeds' moves are binned before one is simulated.
        if math.hypot(dx, dy) <= c.max_turn_move_mm:
            if abs(yaw) >= c.max_yaw_deg:
                return None
            return Cell("turn", _bin(yaw, c.max_yaw_deg, self.turns.dims[0]), 0)
        if max(abs(dx), abs(dy)) >= c.max_move_mm:
            return None
        n = self.steps.dims[0]
        return Cell("step", _bin(dx, c.max_move_mm, n), _bin(dy, c.max_move_mm, n))

    def add(self, measurement: dict) -> bool:
        """Add a measurement (Evaluator.measure_move's); whether it became its cell's elite."""
        k = len(self.measurements)
        self.measurements.append(measurement)
        if measurement.get("failed") or measurement.get("n_off_home", 1) > 0:
            return False
        cell = self.cell_of(measurement["move"])
        if cell is None:
            return False
        dx, dy, yaw = measurement["move"]
        archive, measures = (self.turns, [yaw]) if cell.kind == "turn" else (self.steps, [dx, dy])
        objective = -min(float(measurement["quality"]), QUALITY_CAP_MM)
        status = archive.add_single([float(k)], objective, measures)["status"]
        return int(status) > 0

    def elites(self) -> list[tuple[Cell, dict]]:
        """(cell, measurement) of every elite, steps then turns, in cell order."""
        out = []
        for kind, archive in (("step", self.steps), ("turn", self.turns)):
            data = archive.data(["index", "solution"])
            for index, solution in sorted(zip(data["index"], data["solution"], strict=True)):
                i, j = np.unravel_index(int(index), archive.dims) if kind == "step" else (int(index), 0)
                out.append((Cell(kind, int(i), int(j)), self.measurements[int(solution[0])]))
        return out

    def counted_steps(self) -> list[dict]:
        """The step elites whose moves count (from map.min_move_mm to map.max_move_mm long)."""
        c = self.config
        return [
            m
            for cell, m in self.elites()
            if cell.kind == "step" and c.min_move_mm <= math.hypot(*m["move"][:2]) <= c.max_move_mm
        ]

    def improvable(self, max_fitness_mm: float) -> list[dict]:
        """The counted step elites not yet good, with F at most `max_fitness_mm`."""
        return [m for m in self.counted_steps() if GOOD_FITNESS_MM < m["fitness"] <= max_fitness_mm]

    def stats(self) -> dict:
        """Cells filled, QD score, and the counts the map is judged by."""
        counted = self.counted_steps()
        good = [m for m in counted if m["fitness"] <= GOOD_FITNESS_MM]
        sectors = np.zeros(36, dtype=int)
        for m in good:
            sectors[int(math.degrees(math.atan2(m["move"][1], m["move"][0])) % 360.0 // 10) % 36] += 1
        turns = [m for cell, m in self.elites() if cell.kind == "turn"]
        return {
            "measurements": len(self.measurements),
            "cells": len(self.steps) + len(self.turns),
            "step_cells": len(counted),
            "good_step_cells": len(good),
            "sectors_with_5_good": int(np.count_nonzero(sectors >= 5)),
            "turn_cells": len(turns),
            "largest_turns_deg": [
                min((m["move"][2] for m in turns), default=0.0),
                max((m["move"][2] for m in turns), default=0.0),
            ],
            "qd_score": float(self.steps.stats.qd_score + self.turns.stats.qd_score),
        }
