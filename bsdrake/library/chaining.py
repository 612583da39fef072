"""The chaining matrix: does a primitive still do its move when it follows
another one?

A library's moves are measured from the pristine initial posture, but on a
path every primitive starts where the previous one left the robot: back at
HOME within the settle tolerance, at rest, its legs in whatever contact
the last move left them.  For every ordered pair (i, j), i = j and
reversals included, one simulation plays i, then j twice, never resetting;
each of j's two moves, in the robot's frame at its start, is compared with
j's library move.  A pair is bad when either move is off by more than the
tolerance in position [mm] or in heading [deg].
"""

from __future__ import annotations

import dataclasses
import math
import statistics
from collections.abc import Sequence
from pathlib import Path

from bsdrake.core.planar import move_in_frame
from bsdrake.library.primitives import Primitive
from bsdrake.robot.encoding import chromosome_from_hex

CHAIN_FORMAT = "bsdrake-chain/1"
DEFAULT_TOLERANCE_MM = 3.0
DEFAULT_TOLERANCE_DEG = 2.0
SECOND_PLAYS = 2  # how often j is played after i


def chain_task(evaluator, programs: Sequence[Sequence[str]], with_postures: bool = False) -> dict:
    """Play hex programs back to back on a worker's Evaluator; each move in its
    own frame and, `with_postures`, the posture each program leaves
    (Evaluator.end_posture; the pair logs and chain.json keep without)."""
    s = evaluator.scenario
    decoded = [
        chromosome_from_hex(list(p), s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels)
        for p in programs
    ]
    if not with_postures:
        poses, faults = evaluator.play_chain(decoded)
        return {"moves": _moves(poses), "faults": faults}
    poses, faults, postures = evaluator.play_chain_with_postures(decoded)
    return {"moves": _moves(poses), "faults": faults, "postures": [list(p) for p in postures]}


def _moves(poses) -> list[list[float]]:
    """Each move between consecutive poses, in the frame of its start."""
    return [list(move_in_frame(a, b)) for a, b in zip(poses, poses[1:], strict=False)]


@dataclasses.dataclass(frozen=True)
class PairResult:
    """Primitive `second` played SECOND_PLAYS times after `first`."""

    first: str
    second: str
    moves: list  # the second's moves after the first, [[dx_mm, dy_mm, dyaw_deg], ...]
    error_mm: float  # the largest position error of those moves against the library move
    error_deg: float  # the largest heading error
    faults: list  # faults of every program played: first, then each play of second
    # (joint off HOME [rad], pads touching) each program left, as `faults`
    postures: list = dataclasses.field(default_factory=list)

    def is_bad(self, tolerance_mm: float, tolerance_deg: float) -> bool:
        return not (self.error_mm <= tolerance_mm and self.error_deg <= tolerance_deg)

    def to_json(self) -> dict:
        data = dataclasses.asdict(self)
        if not data["postures"]:  # measured only on request (chain_task)
            del data["postures"]
        for key in ("error_mm", "error_deg"):  # a failed chain has no error to give
            data[key] = data[key] if math.isfinite(data[key]) else None
        return data


def pair_result(first: Primitive, second: Primitive, measured: dict) -> PairResult:
    """Score a chain_task result of [first, second, second, ...] against second's library move."""
    moves = measured["moves"][1:]
    postures = measured.get("postures", [])  # pair logs written before postures have none
    if len(moves) < SECOND_PLAYS:  # a solver failure stopped the chain
        return PairResult(first.name, second.name, moves, math.inf, math.inf, measured["faults"], postures)
    error_mm = max(math.hypot(m[0] - second.dx_mm, m[1] - second.dy_mm) for m in moves)
    error_deg = max(abs(m[2] - second.yaw_deg) for m in moves)
    return PairResult(first.name, second.name, moves, error_mm, error_deg, measured["faults"], postures)


def measure_pairs(
    backend, pairs: Sequence[tuple[Primitive, Primitive]], with_postures: bool = False
) -> list[PairResult]:
    """Simulate each (first, second) pair on the back end's workers."""
    flag = (True,) if with_postures else ()
    programs = [([list(a.chromosome)] + [list(b.chromosome)] * SECOND_PLAYS, *flag) for a, b in pairs]
    measured = backend.map(chain_task, programs)
    return [pair_result(a, b, m) for (a, b), m in zip(pairs, measured, strict=True)]


@dataclasses.dataclass
class ChainMatrix:
    """Every ordered pair of a library, measured."""

    names: list[str]
    pairs: dict[tuple[str, str], PairResult]

    def summary(
        self, tolerance_mm: float = DEFAULT_TOLERANCE_MM, tolerance_deg: float = DEFAULT_TOLERANCE_DEG
    ) -> dict:
        errors = [p.error_mm for p in self.pairs.values()]
        bad = [p for p in self.pairs.values() if p.is_bad(tolerance_mm, tolerance_deg)]
        return {
            "pairs": len(self.pairs),
            "max_error_mm": max(errors),
            "median_error_mm": statistics.median(errors),
            "max_error_deg": max(p.error_deg for p in self.pairs.values()),
            "tolerance_mm": tolerance_mm,
            "tolerance_deg": tolerance_deg,
            "bad_pairs": [f"{p.first}->{p.second}" for p in bad],
        }

    def to_json(self, tolerance_mm: float, tolerance_deg: float) -> dict:
        return {
            "format": CHAIN_FORMAT,
            "primitives": self.names,
            "summary": self.summary(tolerance_mm, tolerance_deg),
            "pairs": [self.pairs[(a, b)].to_json() for a in self.names for b in self.names],
        }


def chain_matrix(backend, library: Sequence[Primitive], with_postures: bool = False) -> ChainMatrix:
    pairs = [(a, b) for a in library for b in library]
    results = measure_pairs(backend, pairs, with_postures)
    return ChainMatrix([p.name for p in library], {(r.first, r.second): r for r in results})


def write_chain(
    out: Path,
    matrix: ChainMatrix,
    title: str,
    tolerance_mm: float = DEFAULT_TOLERANCE_MM,
    tolerance_deg: float = DEFAULT_TOLERANCE_DEG,
) -> list[Path]:
    """chain.json (every pair) and the heat map chain.png/svg."""
    from bsdrake.core.atomic import write_json_atomic
    from bsdrake.output.plots import chain_heat_map

    out = Path(out)
    write_json_atomic(out / "chain.json", matrix.to_json(tolerance_mm, tolerance_deg))
    plots = chain_heat_map(matrix, tolerance_mm, tolerance_deg, out / "chain", title)
    return [out / "chain.json", *plots]
