"""A primitive library that chains, chosen from everything a GA run simulated.

Each direction's (and rotation's) best-F chromosome is evolved from the
pristine initial posture; nothing in its fitness checks what it leaves
behind for the next primitive.  Every simulated record of a run is in its
`evaluations.jsonl`, so the library can be chosen among those candidates
instead, in order of F, such that the chosen set chains: every ordered pair
(i, j) moves j within the tolerances of its library move.

The search is a deterministic greedy repair.  Start from the best-F
candidate of every goal; measure all pairs; while some pair is bad, give
the primitive involved in most bad pairs (ties: the larger error, then the
smaller F) its next candidate, and measure only the pairs that changed.
Pair measurements are cached by chromosome in `chain_pairs.jsonl`, so a
repeated or interrupted build simulates nothing twice.

A library's move is what the primitive does when chained: the median of
its measured moves over all predecessors.  The move from the pristine
posture, which the GA scored, is kept beside it (`from_initial`); on this
robot the two differ by up to about 2.5 mm for some primitives, for every
predecessor alike, so the median is what a selector should predict with.
"""

from __future__ import annotations

import dataclasses
import json
import os
import statistics
from collections.abc import Callable, Sequence
from pathlib import Path

from bsdrake.chaining import SECOND_PLAYS, ChainMatrix, PairResult, chain_task, pair_result
from bsdrake.errors import UserError
from bsdrake.library import Primitive, primitive_from_record

PAIRS_FILE = "chain_pairs.jsonl"


@dataclasses.dataclass(frozen=True)
class Candidate:
    """A simulated record of a run, eligible for the library."""

    primitive: Primitive  # its move is the one from the initial posture
    key: str  # the chromosome's cache key

    @property
    def fitness(self) -> float:
        return self.primitive.fitness


def read_candidates(run_dir: Path, limit: int, label: str | None = None) -> list[Candidate]:
    """The `limit` best distinct, successful records of a run that end with
    every module back at HOME, in order of F (ties by chromosome)."""
    path = Path(run_dir) / "evaluations.jsonl"
    seen: dict[str, dict] = {}
    try:
        with open(path) as f:
            for number, line in enumerate(f, start=1):
                try:
                    item = json.loads(line)
                    key, record = item["key"], item["record"]
                    float(record["fitness"])
                except (ValueError, KeyError, TypeError):
                    raise UserError(f"{path}: corrupt evaluation log (line {number})") from None
                if not record["failed"] and record["n_off_home"] == 0:
                    seen.setdefault(key, record)
    except OSError as e:
        raise UserError(f"{path}: cannot read ({e.strerror})") from None
    ordered = sorted(seen.items(), key=lambda kv: (kv[1]["fitness"], kv[0]))[:limit]
    label = label or os.path.relpath(run_dir)
    return [Candidate(primitive_from_record(r, rank=i, run=label), k)
            for i, (k, r) in enumerate(ordered)]


class PairStore:
    """Pair measurements by (first, second) chromosome key, kept in a JSONL
    file so that a build resumes where it stopped."""

    def __init__(self, path: Path | None):
        self.path = path
        self.measured: dict[tuple[str, str], dict] = {}
        if path is not None and path.exists():
            with open(path) as f:
                for number, line in enumerate(f, start=1):
                    try:
                        item = json.loads(line)
                        self.measured[(item["first"], item["second"])] = item["measured"]
                    except (ValueError, KeyError, TypeError):
                        # A line cut short by a kill is the last one: drop it and what follows.
                        if line.endswith("\n"):
                            raise UserError(f"{path}: corrupt pair log (line {number}); "
                                            "delete it to measure again") from None
                        break

    def measure(self, backend, pairs: Sequence[tuple[Candidate, Candidate]]) -> None:
        missing = [(a, b) for a, b in dict.fromkeys(pairs) if (a.key, b.key) not in self.measured]
        if not missing:
            return
        programs = [([list(a.primitive.chromosome)] + [list(b.primitive.chromosome)] * SECOND_PLAYS,)
                    for a, b in missing]
        results = backend.map(chain_task, programs)
        lines = []
        for (a, b), measured in zip(missing, results, strict=True):
            self.measured[(a.key, b.key)] = measured
            lines.append(json.dumps({"first": a.key, "second": b.key, "measured": measured},
                                    sort_keys=True) + "\n")
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            with open(self.path, "a") as f:
                f.writelines(lines)
                f.flush()
                os.fsync(f.fileno())


def chained_move(second: Candidate, chosen: Sequence[Candidate], store: PairStore
                 ) -> tuple[float, float, float]:
    """The median of `second`'s measured moves after every chosen primitive."""
    moves = [m for first in chosen for m in store.measured[(first.key, second.key)]["moves"][1:]]
    if not moves:
        p = second.primitive
        return p.dx_mm, p.dy_mm, p.yaw_deg
    return tuple(statistics.median(m[k] for m in moves) for k in range(3))


def calibrated(chosen: Sequence[Candidate], store: PairStore) -> list[Primitive]:
    """The chosen primitives with their chained moves (and the initial ones kept)."""
    out = []
    for c in chosen:
        dx, dy, yaw = chained_move(c, chosen, store)
        p = c.primitive
        out.append(dataclasses.replace(p, dx_mm=dx, dy_mm=dy, yaw_deg=yaw,
                                       from_initial=(p.dx_mm, p.dy_mm, p.yaw_deg)))
    return out


def matrix_of(chosen: Sequence[Candidate], library: Sequence[Primitive], store: PairStore
              ) -> ChainMatrix:
    pairs: dict[tuple[str, str], PairResult] = {}
    for a, pa in zip(chosen, library, strict=True):
        for b, pb in zip(chosen, library, strict=True):
            pairs[(pa.name, pb.name)] = pair_result(pa, pb, store.measured[(a.key, b.key)])
    return ChainMatrix([p.name for p in library], pairs)


@dataclasses.dataclass
class BuildResult:
    library: list[Primitive]  # chained moves
    matrix: ChainMatrix
    chains: bool
    log: list[dict]  # one entry per round: choice ranks, bad pairs, what was swapped
    best_f: list[Candidate]  # the starting point: every goal's best-F candidate
    store: PairStore


def build_chaining_library(
    candidates: dict[str, list[Candidate]], backend, tolerance_mm: float, tolerance_deg: float,
    max_swaps: int, pairs_file: Path | None = None, progress: Callable[[str], None] = print,
) -> BuildResult:
    """Choose one candidate per goal (keys in library order) so that every
    pair chains; the best set found if none within `max_swaps` does."""
    goals = [g for g in candidates if candidates[g]]
    if not goals:
        raise UserError("no candidates: every run's records failed or left modules off HOME")
    store = PairStore(pairs_file)
    choice = {g: 0 for g in goals}
    log: list[dict] = []
    best: tuple | None = None
    for round_number in range(max_swaps + 1):
        chosen = [candidates[g][choice[g]] for g in goals]
        store.measure(backend, [(a, b) for a in chosen for b in chosen])
        library = calibrated(chosen, store)
        matrix = matrix_of(chosen, library, store)
        bad = [p for p in matrix.pairs.values() if p.is_bad(tolerance_mm, tolerance_deg)]
        cost = sum(c.fitness for c in chosen)
        entry = {"round": round_number, "ranks": {p.name: choice[g] for g, p in zip(goals, library,
                                                                                    strict=True)},
                 "bad_pairs": [f"{p.first}->{p.second}" for p in bad], "total_fitness": cost}
        log.append(entry)
        progress(f"chaining library, round {round_number}: ranks "
                 f"{' '.join(f'{k}:{v}' for k, v in entry['ranks'].items())}; "
                 f"{len(bad)} bad pairs{': ' + ', '.join(entry['bad_pairs']) if bad else ''}")
        if best is None or (len(bad), cost) < (len(best[2]), best[3]):
            best = (library, matrix, bad, cost)
        if not bad:
            break
        swap = _blame(bad, goals, library, choice, candidates)
        if swap is None:
            break
        entry["swapped"] = swap
        choice[swap] += 1
    library, matrix, bad, _ = best
    return BuildResult(library, matrix, not bad, log, [candidates[g][0] for g in goals], store)


def _blame(bad: Sequence[PairResult], goals: list[str], library: Sequence[Primitive],
           choice: dict[str, int], candidates: dict[str, list[Candidate]]) -> str | None:
    """The goal to give its next candidate: the one in most bad pairs (ties:
    the larger summed error, then the smaller F), if it has one left."""
    by_name = {p.name: g for g, p in zip(goals, library, strict=True)}
    count: dict[str, int] = dict.fromkeys(goals, 0)
    error: dict[str, float] = dict.fromkeys(goals, 0.0)
    for pair in bad:
        for name in {pair.first, pair.second}:
            count[by_name[name]] += 1
            error[by_name[name]] += min(pair.error_mm, 1e6)
    ranked = sorted((g for g in goals if count[g]),
                    key=lambda g: (-count[g], -error[g], candidates[g][choice[g]].fitness, g))
    for g in ranked:
        if choice[g] + 1 < len(candidates[g]):
            return g
    return None
