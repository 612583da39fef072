"""Benchmark of one fitness evaluation (docs/performance.md), every figure measured in this run.

- realtime_factor: simulated seconds per wall second of Evaluator.evaluate
  on a fixed, seeded set of chromosomes, one core.
- overhead_ratio: wall time of the full diagram (Python state machines and
  sequencer) over the bare plant stepping the same command schedule from a
  C++ TrajectorySource: the servo set points recorded from the diagram run,
  through the same C++ rate-limited ramps, from the same initial state for
  the same duration.  The run also reports how far the two final body
  positions differ, which shows the comparison is like for like.
- timestep_halving_delta_mm: the largest change of D_path or D_target when
  the plant's time step is halved, over fixed fault-free chromosomes (legs
  reach every state); also reported over the random set, whose legs often
  jam against each other (a chaotic, collision-dominated regime).
- grouping: realtime factor and overhead ratio with the module machines as
  30 ("module"), 5 ("leg") or 1 ("robot") LeafSystems.
- allocator_speedup: the realtime factor with the installed faster malloc
  (tcmalloc or jemalloc, LD_PRELOAD) over glibc's, each measured in a fresh
  process on the same chromosomes, alternating for ALLOCATOR_ROUNDS rounds
  (the median of the rounds' ratios); the records are checked bit-identical.
  Skipped when neither library is installed.

Usage: python studies/bench_eval.py [--config FILE] [--chromosomes N] [--json]
"""

from __future__ import annotations

import argparse
import json
import statistics
import sys
import time

import numpy as np
from pydrake.systems.analysis import Simulator
from pydrake.systems.framework import DiagramBuilder
from pydrake.systems.primitives import LogVectorOutput, TrajectorySource
from pydrake.trajectories import PiecewisePolynomial

from bsdrake.cli.main import report_errors
from bsdrake.core import portable_math
from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.evaluator import Evaluator
from bsdrake.robot.diagram import add_robot_plant
from bsdrake.robot.encoding import state_from_hex
from bsdrake.robot.sdf import MODEL_NAME
from bsdrake.robot.systems.servo_references import make_servo_references, set_reference

ALLOCATOR_ROUNDS = 5
# Collision-free one-state chromosomes (every module settles, no faults).
FAULT_FREE = [
    "f00000777777777777777777777777",
    "777777b8b8b8777777777777484848",
    "c77777777777777777777777777777",
]


def fixed_chromosomes(count: int, modules: int, seed: int = 2024) -> list:
    """Seeded chromosomes of 1-3 states: the same workload every run."""
    rng = np.random.default_rng(seed)
    return [
        [tuple(int(x) for x in rng.integers(0, 16, modules)) for _ in range(1 + i % 3)] for i in range(count)
    ]


def time_evaluations(evaluator: Evaluator, chromosomes: list) -> tuple[float, float, list]:
    records = []
    evaluator.evaluate(chromosomes[0], 0.0)  # warm-up
    start = time.perf_counter()
    for chromosome in chromosomes:
        records.append(evaluator.evaluate(chromosome, 0.0))
    wall = time.perf_counter() - start
    return wall, sum(r.sim_time_s for r in records), records


def bare_plant_wall(scenario, evaluator: Evaluator, chromosomes: list) -> tuple[float, float]:
    """Replay each chromosome's recorded set points on a plant-only diagram.

    Drake applies the machines' unrestricted update at a frame time before
    the discrete updates at that time, so the set point the ramp and plant
    used at t_k is the logged sample k + 1 (published after the updates).
    Returns (wall seconds, largest final body-position difference in mm).
    """
    builder = DiagramBuilder()
    plant, _ = add_robot_plant(builder, scenario)
    instance = plant.GetModelInstanceByName(MODEL_NAME)
    count = plant.num_actuated_dofs()
    h = scenario.plant.time_step
    source = builder.AddSystem(TrajectorySource(PiecewisePolynomial(np.zeros((count, 1)))))
    ramps = builder.AddSystem(make_servo_references(count, h, scenario.robot.servo_speed, "ramps"))
    builder.Connect(source.get_output_port(), ramps.GetInputPort("setpoint"))
    builder.Connect(ramps.GetOutputPort("desired_state"), plant.get_desired_state_input_port(instance))
    logger = LogVectorOutput(plant.get_state_output_port(), builder, h)
    diagram = builder.Build()
    simulator = Simulator(diagram)
    context = simulator.get_mutable_context()
    plant_context = plant.GetMyMutableContextFromRoot(context)
    x0 = evaluator.initial_plant_state()
    body_xy = slice(evaluator.robot.body_q_start + 4, evaluator.robot.body_q_start + 6)
    wall, worst = 0.0, 0.0
    for chromosome in chromosomes:
        evaluator.evaluate(chromosome, 0.0)
        log = evaluator.robot.trace_loggers["servo_setpoint"].FindLog(evaluator.context)
        times, values = log.sample_times(), log.data()
        applied = np.hstack([values[:, 1:], values[:, -1:]])
        final_xy = evaluator.trajectory().xy[-1]
        source.UpdateTrajectory(
            PiecewisePolynomial.ZeroOrderHold(
                np.append(times, times[-1] + h), np.hstack([applied, applied[:, -1:]])
            )
        )
        context.SetTime(0.0)
        plant.SetPositionsAndVelocities(plant_context, x0)
        set_reference(ramps, context, evaluator.robot.home_angles)
        logger.FindMutableLog(context).Clear()
        start = time.perf_counter()
        simulator.Initialize()
        simulator.AdvanceTo(evaluator.context.get_time())
        wall += time.perf_counter() - start
        xy = plant.GetPositions(plant_context)[body_xy]
        worst = max(worst, portable_math.norm2(xy - final_xy) * 1000)
    return wall, worst


def realtime_only(scenario, chromosomes) -> dict:
    """The realtime factor alone, and a digest of the records (one process)."""
    import hashlib

    wall, sim, records = time_evaluations(Evaluator(scenario), chromosomes)
    digest = hashlib.sha256(json.dumps([r.to_json() for r in records], sort_keys=True).encode())
    return {"realtime_factor": sim / wall, "records_sha256": digest.hexdigest()}


def allocator_comparison(config, count: int) -> dict | None:
    """allocator_speedup: fresh processes with and without the faster malloc."""
    import os
    import subprocess

    from bsdrake.cli.allocator import find_allocator

    found = find_allocator()
    if found is None:
        return None
    name, path = found
    runs: dict[str, list[dict]] = {"glibc": [], name: []}
    for _ in range(ALLOCATOR_ROUNDS):
        for label in runs:
            env = {k: v for k, v in os.environ.items() if k != "LD_PRELOAD"}
            if label != "glibc":
                env["LD_PRELOAD"] = path
            argv = [sys.executable, __file__, "--realtime-only", "--json", "--chromosomes", str(count)]
            if config:
                argv += ["--config", str(config)]
            out = subprocess.run(argv, env=env, capture_output=True, text=True, check=True).stdout
            runs[label].append(json.loads(out))
    digests = {r["records_sha256"] for rs in runs.values() for r in rs}
    ratios = sorted(
        b["realtime_factor"] / a["realtime_factor"] for a, b in zip(runs["glibc"], runs[name], strict=True)
    )
    median = statistics.median
    return {
        "allocator": f"{name} ({path})",
        "allocator_speedup": round(median(ratios), 3),
        "allocator_speedup_each_round": [round(r, 3) for r in ratios],
        "realtime_factor_glibc": round(median(r["realtime_factor"] for r in runs["glibc"]), 2),
        "realtime_factor_with_allocator": round(median(r["realtime_factor"] for r in runs[name]), 2),
        "bit_identical": len(digests) == 1,
    }


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--config", default=None)
    parser.add_argument("--chromosomes", type=int, default=12)
    parser.add_argument("--json", action="store_true")
    parser.add_argument("--realtime-only", action="store_true", help=argparse.SUPPRESS)
    args = parser.parse_args(argv)
    scenario = load_scenario(args.config)
    chromosomes = fixed_chromosomes(args.chromosomes, scenario.module_count)
    if args.realtime_only:
        print(json.dumps(realtime_only(scenario, chromosomes)))
        return 0

    evaluator = Evaluator(scenario, log_setpoints=True)
    wall, sim, records = time_evaluations(evaluator, chromosomes)
    realtime_factor = sim / wall
    bare_wall, bare_diff_mm = bare_plant_wall(scenario, evaluator, chromosomes)
    # The same diagram without the extra desired-state logger, timed alone.
    plain = Evaluator(scenario)
    plain_wall, _, _ = time_evaluations(plain, chromosomes)
    overhead_ratio = plain_wall / bare_wall

    halved = load_scenario(args.config, overrides={"plant": {"time_step": scenario.plant.time_step / 2}})
    fine_evaluator = Evaluator(halved)
    _, _, fine = time_evaluations(fine_evaluator, chromosomes)
    deltas = [
        max(abs(a.d_path_mm - b.d_path_mm), abs(a.d_target_mm - b.d_target_mm))
        for a, b in zip(records, fine, strict=True)
    ]
    clean = [[state_from_hex(h, scenario.module_count)] for h in FAULT_FREE]
    clean_deltas = []
    for chromosome in clean:
        a, b = plain.evaluate(chromosome, 0.0), fine_evaluator.evaluate(chromosome, 0.0)
        clean_deltas.append(max(abs(a.d_path_mm - b.d_path_mm), abs(a.d_target_mm - b.d_target_mm)))

    grouping = {}
    for mode in ("module", "leg", "robot"):
        grouped = load_scenario(args.config, overrides={"controller": {"module_grouping": mode}})
        g_wall, g_sim, _ = time_evaluations(Evaluator(grouped), chromosomes)
        grouping[mode] = {
            "realtime_factor": round(g_sim / g_wall, 2),
            "overhead_ratio": round(g_wall / bare_wall, 3),
        }

    result = {
        "realtime_factor": round(realtime_factor, 2),
        "overhead_ratio": round(overhead_ratio, 3),
        "timestep_halving_delta_mm": round(max(clean_deltas), 3),
        "timestep_halving_delta_mm_each_fault_free": [round(d, 3) for d in clean_deltas],
        "timestep_halving_delta_mm_random_median": round(float(np.median(deltas)), 3),
        "timestep_halving_delta_mm_random_max": round(max(deltas), 3),
        "bare_plant_same_schedule_final_diff_mm": round(bare_diff_mm, 4),
        "grouping": grouping,
        "module_grouping": scenario.controller.module_grouping,
        "evaluations": len(chromosomes),
        "simulated_seconds": round(sim, 2),
        "wall_seconds": round(wall, 2),
        "seconds_per_evaluation": round(wall / len(chromosomes), 3),
        "time_step": scenario.plant.time_step,
        "allocator": allocator_comparison(args.config, args.chromosomes),
        "targets": {
            "realtime_factor": ">= 20",
            "overhead_ratio": "<= 1.15",
            "timestep_halving_delta_mm": "< 0.2",
        },
    }
    if args.json:
        print(json.dumps(result, sort_keys=True))
    else:
        for key, value in result.items():
            print(f"{key:40s} {value}")
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "bench_eval.py"))
