"""Benchmark of the GA's evaluation throughput (docs/performance.md), measured in one run.

- parallel_speedup_2: wall time of the same seeded GA run with 1 worker over
  2 workers (their results are checked identical).
- cache_hit_rate: the fraction of individuals answered by the evaluation
  cache in that run (identical chromosomes are never simulated twice).
- evals_per_s: simulations per wall second with 2 workers.
- paper_run_hours: the projected wall time of the paper-scale run (8
  directions x 55 x 400) from the measured evals_per_s and a cache hit rate:
  the rate measured in a finished paper-profile direction under
  studies/results/table2-paper when there is one, else this run's.

Usage: python studies/bench_ga.py [--population N] [--generations N] [--json]
"""

from __future__ import annotations

import argparse
import csv
import json
import sys
import tempfile
import time
from pathlib import Path

from bsdrake.cli import report_errors
from bsdrake.config import load_scenario
from bsdrake.executors import make_backend
from bsdrake.runs import EvolutionRun

PAPER_RESULTS = Path(__file__).resolve().parent / "results" / "table2-paper"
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


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--population", type=int, default=20)
    parser.add_argument("--generations", type=int, default=8)
    parser.add_argument("--json", action="store_true")
    args = parser.parse_args(argv)
    scenario = load_scenario(PAPER_PROFILE, overrides={"ga": {
        "population": args.population, "generations": args.generations}})
    with tempfile.TemporaryDirectory() as tmp:
        wall_1, run_1 = timed_run(scenario, 1, Path(tmp) / "w1")
        wall_2, run_2 = timed_run(scenario, 2, Path(tmp) / "w2")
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
        "paper_run_hit_rate_source": (f"{measured[1]} finished paper direction(s)" if measured
                                      else "this run"),
        "run": {"population": args.population, "generations": args.generations,
                "simulations": run_2["evaluations"], "wall_1_worker_s": round(wall_1, 1),
                "wall_2_workers_s": round(wall_2, 1)},
        "targets": {"parallel_speedup_2": ">= 1.8", "paper_run_hours": "< 1"},
    }
    if args.json:
        print(json.dumps(result, sort_keys=True))
    else:
        for key, value in result.items():
            print(f"{key:28s} {value}")
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "bench_ga.py"))
