"""Benchmark of the GA's evaluation throughput (docs/performance.md), measured in one run.

- parallel_speedup_2: wall time of the same seeded GA run with 1 worker over
  2 workers (their results are checked identical).
- cache_hit_rate: the fraction of individuals answered by the evaluation
  cache in that run (identical chromosomes are never simulated twice).
- evals_per_s: simulations per wall second with 2 workers.
- paper_run_hours: the projected wall time of the paper-scale run (8
  directions x 55 x 400) from the measured evals_per_s and a cache hit rate:
  the rate measured in a finished paper-profile direction under
  studies/results/table2-paper-c30 when there is one, else this run's.
- campaign_speedup: 4 short runs (4 directions) one after another on 2
  workers, over the same 4 runs as one campaign on 2 workers (results
  checked identical); also the campaign on a Dask LocalCluster of 2.
- model_check: a scheduling model (FIFO list scheduling of each
  generation's evaluations on W workers; a campaign releases a run's next
  generation when its last evaluation returns) fed with the per-evaluation
  wall times measured on 1 worker, against the walls measured on 2.
- projection_hours: the model fed with every evaluation of the committed
  paper-scale runs (their simulated seconds times the measured wall time
  per simulated second): the paper Table 2 (8 directions; and 3 seeds,
  each seed assumed to cost what seed 1 did) on 8, 64 and 512 workers, as
  sequential runs and as one campaign.

Usage: python studies/bench_ga.py [--population N] [--generations N] [--json]
"""

from __future__ import annotations

import argparse
import collections
import csv
import heapq
import json
import sys
import tempfile
import time
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.extras import require_extra
from bsdrake.core.scenario import load_scenario
from bsdrake.search.campaign import flat_layout, goals_of, prepare_runs, run_all
from bsdrake.search.executors import SerialBackend, make_backend
from bsdrake.search.runs import EvolutionRun

# The paper profile's committed Table 2 (C = 30 since the trials; its logs are read compressed).
PAPER_RESULTS = Path(__file__).resolve().parent / "results" / "table2-paper-c30"
PAPER_PROFILE = Path(__file__).resolve().parent / "profiles" / "paper.yaml"


def timed_run(scenario, workers: int, out: Path) -> tuple[float, dict]:
    backend = make_backend(scenario, workers)  # worker start-up is not timed
    backend.evaluate_many([], 0.0)
    try:
        start = time.perf_counter()
        EvolutionRun.create(out, scenario, 45.0, 11).evolve(backend, progress=lambda s: None)
        wall = time.perf_counter() - start
    finally:
        backend.close()
    with open(out / "history.csv") as f:
        rows = list(csv.DictReader(f))
    return wall, {
        "evaluations": sum(int(r["evaluations"]) for r in rows),
        "hits": sum(int(r["cache_hits"]) for r in rows),
        "best": (out / "best.json").read_bytes(),
    }


def paper_hit_rate() -> tuple[float, int] | None:
    """Cache hit rate over the finished paper-profile directions, if any."""
    hits = total = directions = 0
    for history in sorted(PAPER_RESULTS.glob("direction_*/history.csv")):
        with open(history) as f:
            rows = list(csv.DictReader(f))
        if len(rows) < 400:
            continue
        directions += 1
        hits += sum(int(r["cache_hits"]) for r in rows)
        total += sum(int(r["cache_hits"]) + int(r["evaluations"]) for r in rows)
    return (hits / total, directions) if total else None


# -- the scheduling model -------------------------------------------------------


def schedule_wall(runs: list[list[list[float]]], workers: int, campaign: bool) -> float:
    """Wall time of runs (each a list of generations, each a list of evaluation
    times) on `workers`: one run after another, or all at once (a campaign)."""
    if not campaign:
        return sum(schedule_wall([run], workers, True) for run in runs)
    ready = collections.deque((r, d) for r, run in enumerate(runs) if run for d in run[0])
    pending = {r: len(run[0]) for r, run in enumerate(runs) if run}
    generation = dict.fromkeys(pending, 0)
    running: list[tuple[float, int]] = []
    now, free = 0.0, workers
    while ready or running:
        while free and ready:
            r, duration = ready.popleft()
            heapq.heappush(running, (now + duration, r))
            free -= 1
        now, r = heapq.heappop(running)
        free += 1
        pending[r] -= 1
        if pending[r] == 0:
            generation[r] += 1
            if generation[r] < len(runs[r]):
                tasks = runs[r][generation[r]]
                pending[r] = len(tasks)
                ready.extend((r, d) for d in tasks)
    return now


class TimedSerialBackend(SerialBackend):
    """In process, recording each task's wall time (the model's input)."""

    def __init__(self, scenario):
        super().__init__(scenario)
        self.durations: list[float] = []

    def map(self, task, arg_tuples):
        out = []
        for args in arg_tuples:
            start = time.perf_counter()
            out.append(task(self._evaluator, *args))
            self.durations.append(time.perf_counter() - start)
        return out


def generation_counts(run_dir: Path) -> list[int]:
    """Evaluations simulated in each generation of a run (history.csv)."""
    with open(run_dir / "history.csv") as f:
        return [int(r["evaluations"]) for r in csv.DictReader(f)]


def run_generations(run_dir: Path, durations: list[float]) -> list[list[float]]:
    """A run's evaluation times split by generation."""
    out, start = [], 0
    for n in generation_counts(run_dir):
        out.append(durations[start : start + n])
        start += n
    return out


def campaign_benchmark(scenario, tmp: Path) -> dict:
    directions = [0.0, 45.0, 90.0, 135.0]
    goals = goals_of(directions, [])
    timed = TimedSerialBackend(scenario)
    runs_1 = prepare_runs(tmp / "seq1", scenario, goals, [11], flat_layout, resume=False)
    start = time.perf_counter()
    for run, _ in runs_1:
        run.evolve(timed, progress=lambda s: None)
    wall_1 = time.perf_counter() - start
    measured_runs, offset = [], 0
    for run, _ in runs_1:
        count = sum(generation_counts(run.dir))
        measured_runs.append(run_generations(run.dir, timed.durations[offset : offset + count]))
        offset += count
    walls = {}
    for label, campaign, dask in (
        ("sequential_2", False, False),
        ("campaign_2", True, False),
        ("campaign_dask_2", True, True),
    ):
        out = tmp / label
        cluster = None
        if dask:
            from distributed import LocalCluster

            cluster = LocalCluster(n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None)
        backend = make_backend(scenario, 2, cluster.scheduler_address if cluster else None)
        backend.evaluate_many([], 0.0)
        try:
            runs = prepare_runs(out, scenario, goals, [11], flat_layout, resume=False)
            start = time.perf_counter()
            if campaign:
                run_all(runs, backend, lambda s: None)
            else:
                for run, _ in runs:
                    run.evolve(backend, progress=lambda s: None)
            walls[label] = time.perf_counter() - start
        finally:
            backend.close()
            if cluster:
                cluster.close()
        for goal in goals:
            if (out / goal.folder / "best.json").read_bytes() != (
                tmp / "seq1" / goal.folder / "best.json"
            ).read_bytes():
                raise SystemExit(f"{label} gave a different result for {goal.name}")
    model = {
        "sequential_1": schedule_wall(measured_runs, 1, False),
        "sequential_2": schedule_wall(measured_runs, 2, False),
        "campaign_2": schedule_wall(measured_runs, 2, True),
    }
    return {
        "campaign_speedup": round(walls["sequential_2"] / walls["campaign_2"], 3),
        "campaign_speedup_dask": round(walls["sequential_2"] / walls["campaign_dask_2"], 3),
        "walls_s": {"sequential_1": round(wall_1, 1), **{k: round(v, 1) for k, v in walls.items()}},
        "model_check": {
            k: {
                "measured_s": round(walls.get(k, wall_1), 1),
                "model_s": round(v, 1),
                "measured_over_model": round(walls.get(k, wall_1) / v, 3),
            }
            for k, v in model.items()
        },
        "model_check_dask_campaign_over_model": round(walls["campaign_dask_2"] / model["campaign_2"], 3),
        "wall_per_simulated_s": round(
            sum(timed.durations)
            / max(sum(r.sim_time_s for run, _ in runs_1 for r in _records(run.dir)), 1e-9),
            5,
        ),
    }


def _records(run_dir: Path):
    from bsdrake.evaluation.record import LOG_FILE, read_log

    return [record for _, record in read_log(run_dir / LOG_FILE)]


def projection(wall_per_simulated_s: float) -> dict | None:
    """The paper Table 2's wall time from its committed runs' evaluations."""
    folders = sorted(PAPER_RESULTS.glob("direction_*"))
    if len(folders) < 8:
        return None
    runs = [run_generations(f, [r.sim_time_s * wall_per_simulated_s for r in _records(f)]) for f in folders]
    out = {}
    for seeds in (1, 3):
        for workers in (8, 64, 512):
            key = f"{seeds}_seed{'s' if seeds > 1 else ''}_{workers}_workers"
            out[key] = {
                "sequential_h": round(schedule_wall(runs * seeds, workers, False) / 3600, 2),
                "campaign_h": round(schedule_wall(runs * seeds, workers, True) / 3600, 2),
            }
    return out


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=20)
    parser.add_argument("--generations", type=int, default=8)
    parser.add_argument("--campaign-generations", type=int, default=5)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    require_extra("distributed", "dask", "bench_ga.py (its campaign on a Dask cluster)")
    scenario = load_scenario(
        PAPER_PROFILE, overrides={"ga": {"population": args.population, "generations": args.generations}}
    )
    with tempfile.TemporaryDirectory() as tmp:
        wall_1, run_1 = timed_run(scenario, 1, Path(tmp) / "w1")
        wall_2, run_2 = timed_run(scenario, 2, Path(tmp) / "w2")
        short = load_scenario(
            PAPER_PROFILE,
            overrides={"ga": {"population": args.population, "generations": args.campaign_generations}},
        )
        campaign = campaign_benchmark(short, Path(tmp))
    if run_1["best"] != run_2["best"]:
        raise SystemExit("1 and 2 workers gave different results")
    individuals = args.population * args.generations
    evals_per_s = run_2["evaluations"] / wall_2
    measured = paper_hit_rate()
    hit_rate = measured[0] if measured else run_2["hits"] / individuals
    paper_individuals = 8 * 55 * 400
    result = {
        "parallel_speedup_2": round(wall_1 / wall_2, 3),
        "cache_hit_rate": round(run_2["hits"] / individuals, 3),
        "evals_per_s": round(evals_per_s, 2),
        "evals_per_s_1_worker": round(run_1["evaluations"] / wall_1, 2),
        "paper_run_hours": round(paper_individuals * (1 - hit_rate) / evals_per_s / 3600, 2),
        "paper_run_hit_rate_used": round(hit_rate, 3),
        "paper_run_hit_rate_source": (
            f"{measured[1]} finished paper direction(s)" if measured else "this run"
        ),
        **campaign,
        "projection_hours": projection(campaign["wall_per_simulated_s"]),
        "run": {
            "population": args.population,
            "generations": args.generations,
            "simulations": run_2["evaluations"],
            "wall_1_worker_s": round(wall_1, 1),
            "wall_2_workers_s": round(wall_2, 1),
        },
        "targets": {
            "parallel_speedup_2": ">= 1.8",
            "paper_run_hours": "< 1",
            "projection_hours 1 seed 64 workers campaign": "< 1",
        },
    }
    if args.json:
        print(json.dumps(result, sort_keys=True))
    else:
        for key, value in result.items():
            print(f"{key:28s} {value}")
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "bench_ga.py"))
