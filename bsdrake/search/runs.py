"""One evolution run in its own folder (docs/ga.md): resolved config, a checkpoint
per generation written atomically, history, best chromosome, and the
evaluation log that persists the cache.  `--resume` continues from the last
checkpoint and ends bit-identical to a run that was never interrupted.

    RUN_DIR/config.yaml        the resolved scenario (what --resume reloads)
    RUN_DIR/run.json           the goal (direction_deg, or rotation) and seed
    RUN_DIR/checkpoint.json    generation, RNG state, next population, history, best
    RUN_DIR/evaluations.jsonl  every simulated record, in order (the cache)
    RUN_DIR/history.csv        per generation: best/mean/worst F, mean q, evaluations, cache hits
    RUN_DIR/best.json          the best chromosome and its full fitness record
"""

from __future__ import annotations

import csv
import dataclasses
import io
import math
import time
from collections.abc import Callable
from pathlib import Path

import numpy as np
import yaml

from bsdrake.core import portable_math
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.errors import Interrupted, UserError, interrupts_as_keyboard_interrupt
from bsdrake.core.json_files import read_json_object
from bsdrake.core.scenario import Scenario, load_scenario, scenario_to_dict
from bsdrake.evaluation.goals import Goal, goal_from_run_info, goal_of
from bsdrake.evaluation.record import LOG_FILE, EvaluationRecord, append_log, read_log
from bsdrake.robot.encoding import chromosome_from_hex, chromosome_to_hex
from bsdrake.search import ga, local_search
from bsdrake.search.executors import EvaluationCache

CHECKPOINT = "checkpoint.json"
CHECKPOINT_FORMAT = "bsdrake-checkpoint/1"
EXTENDING = "extending_to"  # in a checkpoint only while `extend` writes
HISTORY_COLUMNS = [
    "generation",
    "best_fitness",
    "mean_fitness",
    "worst_fitness",
    "mean_q",
    "evaluations",
    "cache_hits",
    "best_so_far",
]


class RunInterrupted(Interrupted):
    """Ctrl-C or SIGTERM during a run; the last checkpoint is on disk."""

    def __init__(self, run_dir: Path, generation: int):
        self.run_dir, self.generation = run_dir, generation
        super().__init__(
            f"interrupted; generation {generation} is checkpointed in {run_dir}/{CHECKPOINT}. "
            f"Resume with: bsdrake evolve --resume {run_dir}"
        )


def _walk_of(data: dict | None, decode) -> local_search.Walk | None:
    """A checkpoint's walk (None for a GA run)."""
    if data is None:
        return None
    return local_search.Walk(
        decode(data["point"]), float(data["score"]), int(data["stalled"]), bool(data["kicked"])
    )


def record_score(record: dict) -> float:
    """A record's score (EvaluationRecord.score) from its JSON."""
    objective = record.get("objective")
    return float(record["fitness"] if objective is None else objective)


def run_rng(seed: int, goal: float | Goal) -> np.random.Generator:
    """The one Generator of a run: from the seed and the goal, so each
    direction (and rotation) evolves independently and a table2 run equals
    8 evolve runs."""
    return np.random.default_rng([int(seed), goal_of(goal).rng_tag])


@dataclasses.dataclass
class RunState:
    completed: int  # generations evaluated so far
    rng: np.random.Generator
    population: list  # the population to evaluate next
    history: list[dict]
    best: dict | None  # {"generation": g, "record": {...}}
    logged: int  # lines of evaluations.jsonl that belong to this state
    extending_to: int | None = None  # set only while `extend` writes
    walk: local_search.Walk | None = None  # a local search's walk (its checkpoint's "walk")


def _history_csv(history: list[dict]) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=HISTORY_COLUMNS, lineterminator="\n")
    writer.writeheader()
    for row in history:
        writer.writerow({k: (repr(v) if isinstance(v, float) else v) for k, v in row.items()})
    return buffer.getvalue()


class EvolutionRun:
    """An evolution run bound to its folder."""

    def __init__(
        self, run_dir: Path, scenario: Scenario, goal: float | Goal, seed: int, starts: list | None = None
    ):
        self.dir = Path(run_dir)
        self.scenario, self.goal, self.seed = scenario, goal_of(goal), int(seed)
        # A local search's starting chromosomes (as hex robot states).
        self.starts = starts or []

    @property
    def strategy(self) -> str:
        return self.scenario.ga.search

    @property
    def direction(self) -> float:
        """The direction of a translation run [deg]."""
        return self.goal.direction_deg

    # -- creating and reopening -------------------------------------------

    @classmethod
    def create(
        cls,
        run_dir: Path,
        scenario: Scenario,
        goal: float | Goal,
        seed: int,
        starts: list[list[str]] | None = None,
        started_from: list[str] | None = None,
    ) -> EvolutionRun:
        """A new run folder.  A local search (ga.search "local") needs `starts`,
        the chromosomes it starts from (hex robot states); `started_from`
        names where they came from, for the record."""
        run_dir = Path(run_dir)
        if (run_dir / CHECKPOINT).exists():
            raise UserError(
                f"{run_dir} already holds a run ({CHECKPOINT}); "
                f"continue it with --resume {run_dir} or choose another --out"
            )
        if (scenario.ga.search == "local") != bool(starts):
            raise UserError(
                "ga.search local starts from given runs' records: give --from RUN_DIR"
                if not starts
                else f"--from: starting points are for ga.search local, not {scenario.ga.search}"
            )
        run = cls(run_dir, scenario, goal, seed, [list(c) for c in starts or []])
        run._write_config()
        info = {**run.goal.run_info(), "seed": run.seed}
        if starts:
            info |= {"starts": run.starts, "started_from": list(started_from or [])}
        write_json_atomic(run_dir / "run.json", info)
        return run

    @classmethod
    def open(cls, run_dir: Path) -> EvolutionRun:
        run_dir = Path(run_dir)
        for name in ("run.json", "config.yaml", CHECKPOINT):
            if not (run_dir / name).exists():
                raise UserError(f"{run_dir / name}: missing; is {run_dir} a bsdrake run folder?")
        info = read_json_object(run_dir / "run.json")
        try:
            goal, seed = goal_from_run_info(info), int(info["seed"])
            starts = [[str(h) for h in c] for c in info.get("starts", [])]
        except (KeyError, TypeError, ValueError, UserError):
            raise UserError(
                f"{run_dir / 'run.json'}: corrupt (needs direction_deg or rotation, and seed)"
            ) from None
        return cls(run_dir, load_scenario(run_dir / "config.yaml"), goal, seed, starts)

    # -- state on disk ------------------------------------------------------

    def _write_config(self) -> None:
        write_text_atomic(
            self.dir / "config.yaml", yaml.safe_dump(scenario_to_dict(self.scenario), sort_keys=False)
        )

    def _fresh_state(self) -> RunState:
        s, f = self.scenario, self.scenario.fitness
        rng = run_rng(self.seed, self.goal)
        if self.strategy == "local":
            population = [self._decode(c) for c in self.starts]
        else:
            population = ga.initial_population(
                rng, s.ga.population, s.module_count, f.n_min, f.n_max, s.states.levels
            )
        return RunState(0, rng, population, [], None, 0)

    def _decode(self, hex_states: list[str]) -> ga.Chromosome:
        s = self.scenario
        return chromosome_from_hex(
            hex_states, s.module_count, s.fitness.n_min, s.fitness.n_max, s.states.levels
        )

    def in_ga_phase(self, completed: int) -> bool:
        """Whether round `completed` (0-based) is a GA generation (else local search)."""
        return self.strategy in ("ga", "random") or (
            self.strategy == "hybrid" and completed < self.scenario.ga.generations
        )

    def finished(self, completed: int, logged: int, population: list) -> bool:
        """The GA after its generations; a local search (and the hybrid) once
        it has spent its budget of simulations or has no neighbour left."""
        if self.strategy in ("ga", "random"):
            return completed >= self.scenario.ga.generations
        return logged >= self.scenario.local_search.budget or not population

    def rounds_left(self, state: RunState) -> float:
        """Generations (or local-search rounds, as far as the budget goes) still to run."""
        if self.finished(state.completed, state.logged, state.population):
            return 0
        if self.strategy in ("ga", "random"):
            return self.scenario.ga.generations - state.completed
        ls = self.scenario.local_search
        ga_left = max(0, self.scenario.ga.generations - state.completed) if self.strategy == "hybrid" else 0
        return ga_left + math.ceil(
            max(0, ls.budget - state.logged - ga_left * self.scenario.ga.population) / ls.batch
        )

    def load_state(self, extending: bool = False) -> tuple[RunState, EvaluationCache]:
        """Read and check the checkpoint and the evaluation log (never writes)."""
        path = self.dir / CHECKPOINT
        data = read_json_object(path)
        if (
            not extending
            and data.get(EXTENDING, self.scenario.ga.generations) != self.scenario.ga.generations
        ):
            raise UserError(
                f"{path}: an extension to {data[EXTENDING]} generations was cut short; "
                f"finish it with: bsdrake extend --generations {data[EXTENDING]} {self.dir}"
            )
        s, f = self.scenario, self.scenario.fitness
        try:
            if data.get("format") != CHECKPOINT_FORMAT:
                raise ValueError(f"format is {data.get('format')!r}, expected {CHECKPOINT_FORMAT!r}")
            rng = np.random.default_rng()
            rng.bit_generator.state = data["rng_state"]
            population = [
                chromosome_from_hex(c, s.module_count, f.n_min, f.n_max, s.states.levels)
                for c in data["population"]
            ]
            state = RunState(
                int(data["completed_generations"]),
                rng,
                population,
                list(data["history"]),
                data["best"],
                int(data["evaluations_logged"]),
                data.get(EXTENDING),
                _walk_of(data.get("walk"), self._decode),
            )
            if len(state.history) != state.completed:
                raise ValueError("history does not match the generation count")
            if self.in_ga_phase(state.completed) and len(population) != s.ga.population:
                raise ValueError("population size does not match ga.population")
        except (KeyError, TypeError, ValueError, UserError) as e:
            raise UserError(f"{path}: corrupt checkpoint ({e}); left untouched") from None
        cache = EvaluationCache(self._read_log(state.logged))
        return state, cache

    def _read_log(self, count: int) -> dict[str, EvaluationRecord]:
        if count == 0:
            return {}
        return dict(read_log(self.dir / LOG_FILE, count))

    def _append_log(self, records: list[EvaluationRecord], state: RunState) -> None:
        # Lines written after the last checkpoint (an interrupted generation) are dropped.
        state.logged += append_log(self.dir / LOG_FILE, records, keep_lines=state.logged)

    def _save(self, state: RunState) -> None:
        extra = {} if state.extending_to is None else {EXTENDING: state.extending_to}
        if state.walk is not None:
            w = state.walk
            extra["walk"] = {
                "point": chromosome_to_hex(w.point),
                "score": w.score,
                "stalled": w.stalled,
                "kicked": w.kicked,
            }
        write_json_atomic(
            self.dir / CHECKPOINT,
            {
                **extra,
                "format": CHECKPOINT_FORMAT,
                **self.goal.run_info(),
                "seed": self.seed,
                "completed_generations": state.completed,
                "rng_state": state.rng.bit_generator.state,
                "population": [chromosome_to_hex(c) for c in state.population],
                "history": state.history,
                "best": state.best,
                "evaluations_logged": state.logged,
            },
        )
        write_text_atomic(self.dir / "history.csv", _history_csv(state.history))
        if state.best is not None:
            write_json_atomic(
                self.dir / "best.json",
                {
                    **self.goal.run_info(),
                    "seed": self.seed,
                    "generations": state.completed,
                    **state.best,
                },
            )

    # -- the loop -----------------------------------------------------------

    def is_complete(self) -> bool:
        """Whether the checkpoint has all generations (reads only the checkpoint)."""
        path = self.dir / CHECKPOINT
        if not path.exists():
            return False
        data = read_json_object(path)
        try:
            completed, logged = int(data["completed_generations"]), int(data["evaluations_logged"])
            population = list(data["population"])
        except (KeyError, TypeError, ValueError):
            raise UserError(
                f"{path}: corrupt checkpoint (no completed_generations, evaluations_logged or "
                "population); left untouched"
            ) from None
        return self.finished(completed, logged, population)

    def begin(self, resume: bool) -> tuple[RunState, EvaluationCache]:
        """The state to continue from: the checkpoint's, or a fresh one."""
        return self.load_state() if resume else (self._fresh_state(), EvaluationCache())

    def end_generation(
        self,
        state: RunState,
        records: list[EvaluationRecord],
        fresh: list[EvaluationRecord],
        hits: int,
        cache: EvaluationCache,
    ) -> dict:
        """Score a fully evaluated generation (or round), breed the next one,
        and write the log and the checkpoint; returns its history row.
        Selection and the best record go by what the search minimises
        (`EvaluationRecord.score`: F, unless a swing term is on)."""
        scores = [r.score for r in records]
        g = state.completed
        best_index = int(np.argmin(scores))
        if state.best is None or scores[best_index] < record_score(state.best["record"]):
            state.best = {"generation": g, "record": records[best_index].to_json()}
        state.history.append(
            {
                "generation": g,
                "best_fitness": float(min(scores)),
                "mean_fitness": portable_math.mean(scores),
                "worst_fitness": float(max(scores)),
                "mean_q": portable_math.mean(len(c) for c in state.population),
                "evaluations": len(fresh),
                "cache_hits": hits,
                "best_so_far": record_score(state.best["record"]),
            }
        )
        logged = state.logged + len(fresh)
        if self.in_ga_phase(g + 1) and g + 1 < self.scenario.ga.generations:
            self._breed(state, records)
        elif not self.in_ga_phase(g + 1) and not self.finished(g + 1, logged, state.population):
            state.population = self._next_round(state, records, len(fresh), cache, logged)
        self._append_log(fresh, state)
        state.completed = g + 1
        self._save(state)
        return state.history[-1]

    def _breed(self, state: RunState, records: list[EvaluationRecord]) -> None:
        """Replace the evaluated population by the next generation's."""
        s, f = self.scenario, self.scenario.fitness
        # A failed simulation is infinitely bad for selection (windowing
        # must not take its failure value as the generation's worst).
        selection = [math.inf if r.failed else r.score for r in records]
        state.population = ga.next_generation(
            state.rng, state.population, selection, s.ga, s.module_count, f.n_min, f.n_max, s.states.levels
        )

    def _next_round(
        self, state: RunState, records: list[EvaluationRecord], simulated: int, cache, logged: int
    ) -> list:
        """The next local-search round (local_search.step): the walk moves on,
        and draws as many candidates as the batch and the budget allow."""
        s, f, ls = self.scenario, self.scenario.fitness, self.scenario.local_search
        best = (self._decode(state.best["record"]["chromosome"]), record_score(state.best["record"]))
        evaluated = [(c, r.score) for c, r in zip(state.population, records, strict=True)]
        state.walk, batch = local_search.step(
            state.rng,
            state.walk,
            evaluated,
            best,
            simulated,
            min(ls.batch, ls.budget - logged),
            ls,
            cache.seen(),
            f.n_min,
            f.n_max,
            s.states.levels,
        )
        return batch

    def plan_extension(self, generations: int) -> RunState | None:
        """Check an extension to `generations` generations in all and breed,
        in memory, what it needs; None if the run has that many already.  A
        finished run did not breed after its last generation, so that is done
        here, from the records in its log (nothing is simulated)."""
        path = self.dir / CHECKPOINT
        if self.strategy not in ("ga", "random"):
            raise UserError(
                f"{self.dir}: a {self.strategy} run spends local_search.budget simulations; "
                "extend gives GA runs more generations"
            )
        state, cache = self.load_state(extending=True)
        marked = state.extending_to
        if marked is None and generations == self.scenario.ga.generations:
            return None
        if marked is None and generations <= state.completed:
            raise UserError(
                f"--generations {generations}: must be more than the {state.completed} "
                f"generations {self.dir} has completed"
            )
        if marked is not None and marked != generations:
            raise UserError(
                f"{path}: an extension to {marked} generations was cut short; "
                f"finish it with --generations {marked}"
            )
        if marked is None and state.completed >= self.scenario.ga.generations:
            try:
                records = cache.lookup(state.population)
            except KeyError:
                raise UserError(
                    f"{path}: its last population is not in evaluations.jsonl; left untouched"
                ) from None
            self._breed(state, records)
        return state

    def extend(self, generations: int, state: RunState | None = None) -> None:
        """Give the run `generations` generations in all (planned by
        `plan_extension`, unless its plan is given); it then ends byte-identical
        to a run started with that many.  The checkpoint is written first,
        marked, so an extension cut short is finished by running it again."""
        if state is None:
            state = self.plan_extension(generations)
        if state is None:
            return
        state.extending_to = generations
        self._save(state)
        self.scenario = dataclasses.replace(
            self.scenario, ga=dataclasses.replace(self.scenario.ga, generations=generations)
        )
        self._write_config()
        state.extending_to = None
        self._save(state)

    def progress_line(self, row: dict, evaluations_per_s: float, eta_s: float, logged: int = 0) -> str:
        g = row["generation"]
        if self.in_ga_phase(g):
            size = self.scenario.ga.population
            where = f"gen {g + 1}/{self.scenario.ga.generations}"
        else:
            size = max(row["evaluations"] + row["cache_hits"], 1)
            where = f"local round {g + 1}, {logged}/{self.scenario.local_search.budget} simulations"
        return (
            f"[{self.goal.label}] {where}  "
            f"best {row['best_fitness']:.3f}  mean {row['mean_fitness']:.3f}  "
            f"best-so-far {row['best_so_far']:.3f}  q {row['mean_q']:.2f}  "
            f"{evaluations_per_s:.1f} eval/s  "
            f"cache {row['cache_hits']}/{size} ({100.0 * row['cache_hits'] / size:.0f}%)  "
            f"ETA {format_duration(eta_s)}"
        )

    def evolve(self, backend, progress: Callable[[str], None] | None = None, resume: bool = False) -> dict:
        """Run (or continue) the GA to the configured number of generations."""
        if progress is None:

            def progress(line: str) -> None:  # flushed, so logs of background runs keep up
                print(line, flush=True)

        state, cache = self.begin(resume)
        started = time.monotonic()
        done_here = 0
        with interrupts_as_keyboard_interrupt():
            try:
                while not self.finished(state.completed, state.logged, state.population):
                    t0 = time.monotonic()
                    records, fresh, hits = cache.evaluate(backend, state.population, self.goal)
                    row = self.end_generation(state, records, fresh, hits, cache)
                    done_here += 1
                    per_gen = (time.monotonic() - started) / done_here
                    progress(
                        self.progress_line(
                            row,
                            len(fresh) / max(time.monotonic() - t0, 1e-9),
                            per_gen * self.rounds_left(state),
                            state.logged,
                        )
                    )
            except KeyboardInterrupt:
                raise RunInterrupted(self.dir, state.completed) from None
        return state.best


def incumbent_curve(run_dir: Path) -> tuple[np.ndarray, np.ndarray, int]:
    """(cumulative simulations, F of the best record so far, rounds) of a run
    after each generation or round: the best by what the run minimised, its
    F shown (from history.csv's simulations per round and the evaluation log)."""
    with open(Path(run_dir) / "history.csv") as f:
        rows = list(csv.DictReader(f))
    sims = np.cumsum([int(r["evaluations"]) for r in rows])
    records = [record for _, record in read_log(Path(run_dir) / LOG_FILE)]
    best, shown, done = None, [], 0
    for count in sims:
        for record in records[done:count]:
            if best is None or record.score < best.score:
                best = record
        done = count
        shown.append(best.fitness)
    return sims, np.array(shown), len(rows)


def format_duration(seconds: float) -> str:
    if not math.isfinite(seconds):
        return "?"
    seconds = int(round(seconds))
    h, rem = divmod(seconds, 3600)
    m, s = divmod(rem, 60)
    return f"{h}h{m:02d}m" if h else f"{m}m{s:02d}s"
