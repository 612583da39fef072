"""A primitive library that chains, chosen from everything a GA run simulated.

Each direction's (and rotation's) best-F chromosome is evolved from the
pristine initial posture; nothing in its fitness checks what it leaves
behind for the next primitive.  Every simulated record of a run is in its
`evaluations.jsonl`, so the library can be chosen among those candidates
instead, in order of F, such that the chosen set chains: every ordered pair
(i, j) moves j within the tolerances of its library move.

The search is a deterministic greedy repair.  Start from the best-F
candidate of every goal; measure all pairs; while some pair is bad (or a
primitive's chained move has drifted off the move it was chosen for, by
more than the tolerances), give the primitive involved in most bad pairs
(ties: the one that is the second of more of them, whose move the pair
measured; then the larger error, then the smaller F) its next candidate, and
measure only the pairs that changed.
Pair measurements are cached by chromosome in `chain/pairs.jsonl`, so a
repeated or interrupted build simulates nothing twice.  Its first line
names the robot and simulation they were measured on, so that a build with
another robot in the same folder stops instead of reusing them.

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

from bsdrake.core.errors import UserError
from bsdrake.evaluation.record import LOG_FILE, EvaluationRecord, read_log
from bsdrake.library.chaining import SECOND_PLAYS, ChainMatrix, PairResult, chain_task, pair_result
from bsdrake.library.primitives import Primitive, primitive_from_record

PAIRS_FILE = "pairs.jsonl"
# The scenario's parts that change a measured move (not the GA's, the
# fitness's or the library's settings).
MEASURED_ON_KEYS = ("robot", "faults", "sensing", "states", "plant", "controller")
# ... less how the direction selector reads its pose: pairs are played without it.
SELECTOR_ONLY_KEYS = {"sensing": ("pose_filter",)}


def measured_on(scenario) -> dict:
    """What a pair log records of the scenario its moves were measured on."""
    from bsdrake.core.scenario import scenario_to_dict

    data = scenario_to_dict(scenario)
    kept = {k: data[k] for k in MEASURED_ON_KEYS}
    for part, keys in SELECTOR_ONLY_KEYS.items():
        kept[part] = {k: v for k, v in kept[part].items() if k not in keys}
    return kept


def _first_difference(a, b, prefix: str = "") -> str:
    if isinstance(a, dict) and isinstance(b, dict):
        for k in sorted(set(a) | set(b)):
            if a.get(k) != b.get(k):
                return _first_difference(a.get(k), b.get(k), f"{prefix}{k}.")
    return f"{prefix.rstrip('.')} = {a!r} there, {b!r} here"


@dataclasses.dataclass(frozen=True)
class Candidate:
    """A simulated record of a run, eligible for the library."""

    primitive: Primitive  # its move is the one from the initial posture
    key: str  # the chromosome's cache key
    # What its run minimised (EvaluationRecord.score); None: its F.
    objective: float | None = None

    @property
    def score(self) -> float:
        """Candidates are ranked by what their run minimised: F, unless a swing term was on."""
        return self.primitive.fitness if self.objective is None else self.objective


def read_candidates(
    run_dir: Path, limit: int, label: str | None = None, max_swing_mm: float | None = None
) -> list[Candidate]:
    """The `limit` best distinct, successful records of a run that end with
    every module back at HOME, in order of what the run minimised (F, unless a
    swing term was on; ties by chromosome).  With `max_swing_mm`, only records
    that swing at most that far (a record without the swing measure cannot
    show it, so it is left out), in order of F: the cap stands in for the
    swing term, and runs that weighed the swing differently compete on F."""
    seen: dict[str, EvaluationRecord] = {}
    capped = max_swing_mm is not None
    for key, record in read_log(Path(run_dir) / LOG_FILE):
        steady = not capped or (record.d_swing_mm is not None and record.d_swing_mm <= max_swing_mm)
        if not record.failed and record.n_off_home == 0 and steady:
            seen.setdefault(key, record)
    ordered = sorted(seen.items(), key=lambda kv: (kv[1].fitness if capped else kv[1].score, kv[0]))[:limit]
    label = label or os.path.relpath(run_dir)
    return [
        Candidate(primitive_from_record(r.to_json(), rank=i, run=label), k, None if capped else r.objective)
        for i, (k, r) in enumerate(ordered)
    ]


class PairStore:
    """Pair measurements by (first, second) chromosome key, kept in a JSONL
    file so that a build resumes where it stopped."""

    def __init__(self, path: Path | None, scenario: dict | None = None):
        self.path = path
        # measured_on(...), as JSON reads it back: checked against the log's, written first
        self.scenario = None if scenario is None else json.loads(json.dumps(scenario, sort_keys=True))
        self.measured: dict[tuple[str, str], dict] = {}
        if path is not None and path.exists():
            with open(path) as f:
                for number, line in enumerate(f, start=1):
                    try:
                        item = json.loads(line)
                        if number == 1 and "measured_on" in item:
                            self._check(item["measured_on"])
                            continue
                        self.measured[(item["first"], item["second"])] = item["measured"]
                    except (ValueError, KeyError, TypeError):
                        # A line cut short by a kill is the last one: drop it and what follows.
                        if line.endswith("\n"):
                            raise UserError(
                                f"{path}: corrupt pair log (line {number}); delete it to measure again"
                            ) from None
                        break

    def _check(self, logged: dict) -> None:
        if self.scenario is not None and logged != self.scenario:
            raise UserError(
                f"{self.path}: measured on another robot or simulation "
                f"({_first_difference(logged, self.scenario)}); delete it or choose another --out"
            )

    def measure(self, backend, pairs: Sequence[tuple[Candidate, Candidate]]) -> None:
        missing = [(a, b) for a, b in dict.fromkeys(pairs) if (a.key, b.key) not in self.measured]
        if not missing:
            return
        programs = [
            ([list(a.primitive.chromosome)] + [list(b.primitive.chromosome)] * SECOND_PLAYS,)
            for a, b in missing
        ]
        results = backend.map(chain_task, programs)
        lines = []
        for (a, b), measured in zip(missing, results, strict=True):
            self.measured[(a.key, b.key)] = measured
            lines.append(
                json.dumps({"first": a.key, "second": b.key, "measured": measured}, sort_keys=True) + "\n"
            )
        if self.path is not None:
            self.path.parent.mkdir(parents=True, exist_ok=True)
            if self.scenario is not None and not self.path.exists():
                lines.insert(0, json.dumps({"measured_on": self.scenario}, sort_keys=True) + "\n")
            with open(self.path, "a") as f:
                f.writelines(lines)
                f.flush()
                os.fsync(f.fileno())


def chained_move(
    second: Candidate, chosen: Sequence[Candidate], store: PairStore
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
        out.append(
            dataclasses.replace(
                p, dx_mm=dx, dy_mm=dy, yaw_deg=yaw, from_initial=(p.dx_mm, p.dy_mm, p.yaw_deg)
            )
        )
    return out


def matrix_of(chosen: Sequence[Candidate], library: Sequence[Primitive], store: PairStore) -> ChainMatrix:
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
    candidates: dict[str, list[Candidate]],
    backend,
    tolerance_mm: float,
    tolerance_deg: float,
    max_swaps: int,
    pairs_file: Path | None = None,
    progress: Callable[[str], None] = print,
    scenario: dict | None = None,
) -> BuildResult:
    """Choose one candidate per goal (keys in library order) so that every
    pair chains; the best set found if none within `max_swaps` does.
    `scenario` (measured_on) stamps the pair log and is checked against it."""
    goals = [g for g in candidates if candidates[g]]
    if not goals:
        raise UserError("no candidates: every run's records failed or left modules off HOME")
    store = PairStore(pairs_file, scenario)
    choice = {g: 0 for g in goals}
    log: list[dict] = []
    best: tuple | None = None
    for round_number in range(max_swaps + 1):
        chosen = [candidates[g][choice[g]] for g in goals]
        store.measure(backend, [(a, b) for a in chosen for b in chosen])
        library = calibrated(chosen, store)
        matrix = matrix_of(chosen, library, store)
        bad = [p for p in matrix.pairs.values() if p.is_bad(tolerance_mm, tolerance_deg)]
        # A primitive must still do its move when chained: its chained move
        # within the tolerances of the move it was evolved (and scored) for.
        drifted = [_drift(p) for p in library if _drift(p).is_bad(tolerance_mm, tolerance_deg)]
        bad += drifted
        cost = sum(c.score for c in chosen)
        entry = {
            "round": round_number,
            "ranks": {p.name: choice[g] for g, p in zip(goals, library, strict=True)},
            "bad_pairs": [f"{p.first}->{p.second}" for p in bad if p.moves],
            "drifted": [p.first for p in drifted],
            "total_fitness": cost,
        }
        log.append(entry)
        progress(
            f"chaining library, round {round_number}: ranks "
            f"{' '.join(f'{k}:{v}' for k, v in entry['ranks'].items())}; "
            f"{len(entry['bad_pairs'])} bad pairs{_listed(entry['bad_pairs'])}"
            f"{'; chained move off its own: ' + ', '.join(entry['drifted']) if drifted else ''}"
        )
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


def _listed(names: list[str]) -> str:
    return ": " + ", ".join(names) if names else ""


def _drift(primitive: Primitive) -> PairResult:
    """The primitive's chained move against its move from the initial posture,
    as a pseudo-pair (no moves): bad when it no longer does what it was chosen for."""
    from bsdrake.core.planar import move_error

    chained = (primitive.dx_mm, primitive.dy_mm, primitive.yaw_deg)
    error_mm, error_deg = move_error(primitive.from_initial, chained)
    return PairResult(primitive.name, primitive.name, [], error_mm, error_deg, [])


def _blame(
    bad: Sequence[PairResult],
    goals: list[str],
    library: Sequence[Primitive],
    choice: dict[str, int],
    candidates: dict[str, list[Candidate]],
) -> str | None:
    """The goal to give its next candidate: the one in most bad pairs (ties:
    the one that is the second of more of them, since a pair measures its
    second's move; then the larger summed error, then the smaller F), if it
    has one left."""
    by_name = {p.name: g for g, p in zip(goals, library, strict=True)}
    count: dict[str, int] = dict.fromkeys(goals, 0)
    second: dict[str, int] = dict.fromkeys(goals, 0)
    error: dict[str, float] = dict.fromkeys(goals, 0.0)
    for pair in bad:
        for name in {pair.first, pair.second}:
            count[by_name[name]] += 1
            error[by_name[name]] += min(pair.error_mm, 1e6)
        if pair.moves:  # a drifted primitive is its own pseudo-pair: no second
            second[by_name[pair.second]] += 1
    ranked = sorted(
        (g for g in goals if count[g]),
        key=lambda g: (-count[g], -second[g], -error[g], candidates[g][choice[g]].score, g),
    )
    for g in ranked:
        if choice[g] + 1 < len(candidates[g]):
            return g
    return None


def candidates_by_goal(
    out: Path, run_dirs: Sequence[Path], limit: int, max_swing_mm: float | None = None
) -> dict[str, list[Candidate]]:
    """Each goal's candidates, pooled over its runs (several seeds of one
    direction compete), in order of F; each primitive's `run` is its run
    folder relative to `out`, the library's folder."""
    from bsdrake.core.json_files import read_json_object
    from bsdrake.evaluation.goals import goal_from_run_info

    pooled: dict[str, list[Candidate]] = {}
    for folder in run_dirs:
        info = read_json_object(Path(folder) / "run.json")
        try:
            goal = goal_from_run_info(info)
        except (KeyError, TypeError, ValueError, UserError):
            raise UserError(
                f"{Path(folder) / 'run.json'}: corrupt (needs direction_deg or rotation)"
            ) from None
        label = Path(os.path.relpath(folder, out)).as_posix()
        pooled.setdefault(goal.folder, []).extend(read_candidates(folder, limit, label, max_swing_mm))
    merged = {}
    for name, items in pooled.items():
        items = sorted(dict((c.key, c) for c in reversed(items)).values(), key=lambda c: (c.score, c.key))[
            :limit
        ]
        merged[name] = [
            Candidate(dataclasses.replace(c.primitive, rank=i), c.key, c.objective)
            for i, c in enumerate(items)
        ]
    left_out = sorted(name for name, items in merged.items() if not items)
    if max_swing_mm is not None and left_out:
        # A goal the cap empties would silently drop out of the library.
        raise UserError(
            f"library.max_swing_mm = {max_swing_mm:g}: no successful record of {', '.join(left_out)} "
            f"swings at most that far and ends at HOME; raise the cap or add runs"
        )
    return merged


def write_library(
    out: Path,
    run_dirs: Sequence[Path],
    backend,
    settings,
    rank: Callable[[dict[str, list[Candidate]]], dict[str, list[Candidate]]] | None = None,
    about: dict | None = None,
    scenario=None,
) -> list[Path]:
    """Choose the chaining library from the runs' records and write
    primitives.yaml (with `settings.repertoire` alternatives per direction),
    chain/ (its matrix, the search, the pair log) and chain_best_f/ (the
    best-F library's matrix, against its moves from the initial posture).
    `rank` re-orders each goal's candidates first (the robust library's
    worlds); `about` goes into the file's header.  The `scenario` stamps
    the pair log (a build on another robot in the same folder stops), and a
    symmetric repertoire (settings.symmetric_repertoire) needs it (the robot's shape)."""
    from bsdrake.core.atomic import write_json_atomic, write_text_atomic
    from bsdrake.core.scenario import robot_overlay
    from bsdrake.library.chaining import write_chain
    from bsdrake.library.primitives import library_yaml

    out = Path(out)
    candidates = candidates_by_goal(out, run_dirs, settings.candidates, settings.max_swing_mm)
    if not any(candidates.values()):
        raise UserError(
            f"{out}: no chaining library: every record of the {len(run_dirs)} runs "
            "failed or left modules off HOME"
        )
    if rank is not None:
        candidates = rank(candidates)
    result = build_chaining_library(
        candidates,
        backend,
        settings.tolerance_mm,
        settings.tolerance_deg,
        settings.max_swaps,
        out / "chain" / PAIRS_FILE,
        scenario=None if scenario is None else measured_on(scenario),
    )
    tol = (settings.tolerance_mm, settings.tolerance_deg)
    summary = result.matrix.summary(*tol)
    header = {
        "source": f"chosen to chain (bsdrake.library.builder): every pair within "
        f"{tol[0]:g} mm and {tol[1]:g} deg; moves measured chained",
        "chain": {
            "chains": result.chains,
            "bad_pairs": summary["bad_pairs"],
            "max_error_mm": summary["max_error_mm"],
            "max_error_deg": summary["max_error_deg"],
            "rounds": len(result.log),
        },
        **(about or {}),
    }
    if scenario is not None and robot_overlay(scenario):  # the robot its moves hold on
        header["scenario"] = robot_overlay(scenario)
    alternatives = repertoire_of(candidates, result.library, settings.repertoire)
    if settings.symmetric_repertoire:
        if scenario is None:
            raise ValueError("a symmetric repertoire needs the scenario")
        alternatives = symmetric_variants(result.library, scenario) + alternatives
    write_text_atomic(out / "primitives.yaml", library_yaml(result.library, header, alternatives))
    written = [out / "primitives.yaml"]
    written += write_chain(out / "chain", result.matrix, "chaining library (moves measured chained)", *tol)
    write_json_atomic(out / "chain" / "search.json", result.log)
    written.append(out / "chain" / "search.json")
    best_f = [c.primitive for c in result.best_f]
    written += write_chain(
        out / "chain_best_f",
        matrix_of(result.best_f, best_f, result.store),
        "best-F library (moves from the initial posture)",
        *tol,
    )
    return written


def repertoire_of(
    candidates: dict[str, list[Candidate]], library: Sequence[Primitive], count: int
) -> list[Primitive]:
    """Each translation's best `count` candidates besides its library primitive,
    with their moves from the initial posture (the recovery rule's alternatives)."""
    chosen = {(p.name, p.chromosome) for p in library}
    out = []
    for items in candidates.values():
        alternatives = [
            c.primitive for c in items if (c.primitive.name, c.primitive.chromosome) not in chosen
        ]
        out += [p for p in alternatives if not p.rotation][:count]
    return out


def symmetric_variants(library: Sequence[Primitive], scenario) -> list[Primitive]:
    """Every translation's mirror image and rotations by 360/legs degrees,
    each with its library move mirrored and turned (bsdrake.robot.symmetry)."""
    import math

    from bsdrake.robot.encoding import chromosome_from_hex, chromosome_to_hex
    from bsdrake.robot.symmetry import has_mirror, mirror_chromosome, rotate_chromosome, symmetric_move

    s, f = scenario, scenario.fitness
    legs = s.robot.legs
    out = []
    for p in library:
        if p.rotation:
            continue
        chromosome = chromosome_from_hex(
            list(p.chromosome), s.module_count, f.n_min, f.n_max, s.states.levels
        )
        for mirrored in (False, True) if has_mirror(s) else (False,):
            base = mirror_chromosome(chromosome, s) if mirrored else chromosome
            for k in range(legs):
                if k == 0 and not mirrored:
                    continue  # the primitive itself
                dx, dy, yaw = symmetric_move((p.dx_mm, p.dy_mm, p.yaw_deg), k, mirrored, legs)
                direction = round(math.degrees(math.atan2(dy, dx)) % 360.0, 2)
                hex_states = tuple(chromosome_to_hex(rotate_chromosome(base, k, s)))
                how = f"{'mirrored, ' if mirrored else ''}turned {k} legs"
                out.append(
                    dataclasses.replace(
                        p, direction_deg=direction, chromosome=hex_states, dx_mm=dx, dy_mm=dy, yaw_deg=yaw,
                        run=f"{p.name} {how}", rank=None, from_initial=None,
                    )
                )  # fmt: skip
    return out
