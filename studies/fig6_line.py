"""Fig. 6: a 20 cm straight line, chained primitives vs a sequence evolved
for that 200 mm target by the same GA.  Writes fig6.json, fig6.md and the
centre-displacement plot fig6.png/svg.

Usage: python studies/fig6_line.py --library PRIMITIVES.yaml --out DIR
           [--profile line200] [--seed 1] [--workers 2]
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_json_atomic, write_text_atomic
from bsdrake.core.scenario import load_scenario, profile_path
from bsdrake.evaluation.evaluator import Evaluator
from bsdrake.following.follower import PathFollower, path_metrics, plot_decisions
from bsdrake.following.paths import load_path
from bsdrake.library.primitives import load_library
from bsdrake.output.plots import follow_plot
from bsdrake.robot.encoding import chromosome_from_hex
from bsdrake.search.executors import make_backend
from bsdrake.search.runs import EvolutionRun

HERE = Path(__file__).resolve().parent
LINE = HERE / "paths" / "line_200mm.yaml"


def evolved_for_the_line(profile: str, seed: int, workers: int, out: Path) -> dict:
    """Evolve (or finish evolving) the 200 mm sequence; resumable in out."""
    scenario = load_scenario(profile_path(profile))
    run_dir = out / "evolved_200mm"
    if (run_dir / "checkpoint.json").exists():
        run, resume = EvolutionRun.open(run_dir), True
    else:
        run, resume = EvolutionRun.create(run_dir, scenario, 0.0, seed), False
    if not run.is_complete():
        backend = make_backend(scenario, workers)
        try:
            run.evolve(backend, resume=resume)
        finally:
            backend.close()
    best = json.loads((run_dir / "best.json").read_text())
    evaluator = Evaluator(run.scenario)
    chromosome = chromosome_from_hex(
        best["record"]["chromosome"], scenario.module_count, scenario.fitness.n_min, scenario.fitness.n_max
    )
    record = evaluator.evaluate(chromosome, 0.0)
    return {"record": record, "trajectory": evaluator.trajectory()}


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--library", type=Path, required=True)
    parser.add_argument("--out", type=Path, required=True)
    parser.add_argument("--profile", default="line200")
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--workers", type=int, default=2)
    args = parser.parse_args(argv)
    path, library = load_path(LINE), load_library(args.library)

    chained, chained_traj, decisions = PathFollower(load_scenario(), path, library).run()
    evolved = evolved_for_the_line(args.profile, args.seed, args.workers, args.out)
    final, max_dev, rms_dev = path_metrics(path, evolved["trajectory"].xy)
    record = evolved["record"]
    summary = {
        "chained_primitives": chained.to_json(),
        "evolved_for_200mm": {
            "chromosome": record.chromosome,
            "states": record.n_states,
            "transitions": record.transitions,
            "final_error_mm": final,
            "max_cross_track_mm": max_dev,
            "rms_cross_track_mm": rms_dev,
            "sim_time_s": record.sim_time_s,
            "faults": len(record.faults),
            "fitness": record.fitness,
        },
        "library": str(args.library),
    }
    write_json_atomic(args.out / "fig6.json", summary)
    e = summary["evolved_for_200mm"]
    c = summary["chained_primitives"]
    table = (
        "\n".join(
            [
                "| 20 cm line | transitions | final error mm | max dev mm | RMS dev mm "
                "| max dev at step ends mm | sim s | faults |",
                "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
                f"| chained primitives ({c['steps']} steps, {c['stop_reason']}) | "
                f"{c['transitions']} | {c['final_error_mm']:.1f} | {c['max_cross_track_mm']:.1f} | "
                f"{c['rms_cross_track_mm']:.1f} | {c['max_step_end_cross_track_mm']:.1f} | "
                f"{c['sim_time_s']:.1f} | {c['faults']} |",
                f"| evolved for 200 mm (q = {e['states']}) | {e['transitions']} | "
                f"{e['final_error_mm']:.1f} | {e['max_cross_track_mm']:.1f} | "
                f"{e['rms_cross_track_mm']:.1f} | no steps | {e['sim_time_s']:.1f} | {e['faults']} |",
            ]
        )
        + "\n"
    )
    write_text_atomic(args.out / "fig6.md", table)
    follow_plot(
        {
            "chained primitives": (chained_traj.xy, plot_decisions(decisions)),
            f"evolved for 200 mm (q = {e['states']})": (evolved["trajectory"].xy, []),
        },
        path,
        library,
        args.out / "fig6",
        "Fig. 6: centre of the robot, 20 cm line",
    )
    print(table)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "fig6_line.py"))
