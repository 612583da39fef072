"""The trials study: does the GA beat random sampling at the same cost, how
much does C matter, is the paper's no-elitism choice costly?

Reads the committed campaigns under studies/results/trials/VARIANT/ (90
deg, seeds 1-3, 100 generations, or 5,500 simulations for the hybrid; made
by the commands in that folder's README) and draws best-so-far F against
the number of simulations (the cost), the median over seeds as a line and
their range as a band, one per variant. "Best so far" is the F of the best
record by what the run minimised: F itself, except for the hybrid, whose
swing term makes it keep a record that does not lunge over one of lower F.
Unfinished runs are drawn as far as they got and marked so.

Usage: python studies/trials.py [--results DIR] [--out DIR]
Writes trials_study.md, trials_study.png/svg.
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

import numpy as np

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_text_atomic
from bsdrake.core.scenario import load_scenario
from bsdrake.search.runs import incumbent_curve
from bsdrake.search.table2 import PAPER_TABLE2

HERE = Path(__file__).resolve().parent
VARIANTS = {
    "c100": "paper GA, C = 100",
    "c30": "paper GA, C = 30",
    "window": "paper GA, windowing",
    "elitist": "paper GA + 2 elites",
    "random": "random search",
    "hybrid": "hybrid: elitist GA, then local search (ours)",
}


def best_at(run: tuple[np.ndarray, np.ndarray, int], simulations: float) -> float:
    """A run's best F so far once it had spent this many simulations (before
    its first generation is done, that generation's best)."""
    sims, best, _ = run
    return float(best[max(int(np.searchsorted(sims, simulations, side="right")) - 1, 0)])


def main(argv: list[str] | None = None) -> int:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bsdrake.output.plots import save_figure

    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=HERE / "results" / "trials")
    parser.add_argument("--out", type=Path, default=HERE / "results" / "trials")
    args = parser.parse_args(argv)
    figure, ax = plt.subplots(figsize=(8, 5))
    curves_of = {
        variant: [
            incumbent_curve(h.parent)
            for h in sorted((args.results / variant).glob("seed_*/direction_090/history.csv"))
        ]
        for variant in VARIANTS
    }
    # The common budget: the fewest simulations any run has spent, so that
    # every variant is compared at the same cost, finished or not.
    budget = min((int(c[0][-1]) for curves in curves_of.values() for c in curves), default=0)
    lines = [
        "| variant | seeds done | generations | simulations (median) | best F by seed | median best F | "
        f"median best F at {budget} simulations |",
        "| --- | ---: | --- | ---: | --- | ---: | ---: |",
    ]
    for variant, label in VARIANTS.items():
        curves = curves_of[variant]
        if not curves:
            lines.append(f"| {label} | 0 | not run yet | | | | |")
            continue
        # Best so far at common costs: each run's step curve sampled on one grid.
        top = min(c[0][-1] for c in curves)
        grid = np.linspace(0, top, 200)
        sampled = np.array([[best_at(c, x) for x in grid] for c in curves])
        planned = load_scenario(args.results / variant / "config.yaml")
        finished = [
            c[0][-1] >= planned.local_search.budget
            if planned.ga.search == "hybrid"
            else c[2] >= planned.ga.generations
            for c in curves
        ]
        status = "" if all(finished) else ", unfinished"
        (line,) = ax.plot(grid, np.median(sampled, axis=0), label=f"{label} ({len(curves)} seeds{status})")
        ax.fill_between(grid, sampled.min(axis=0), sampled.max(axis=0), color=line.get_color(), alpha=0.15)
        finals = [c[1][-1] for c in curves]
        gens = ", ".join(str(c[2]) for c in curves)
        lines.append(
            f"| {label} | {len(curves)} | {gens} | "
            f"{statistics.median(int(c[0][-1]) for c in curves)} | "
            f"{', '.join(f'{v:.2f}' for v in finals)} | {statistics.median(finals):.2f} | "
            f"{statistics.median(best_at(c, budget) for c in curves):.2f} |"
        )
    ax.axhline(PAPER_TABLE2[90.0][0], color="black", linestyle="--", linewidth=1, label="paper, Table 2")
    ax.set_yscale("log")
    ax.set_xlabel("simulations (the cost)")
    ax.set_ylabel("best F so far [mm] (median over seeds; band: range)")
    ax.set_title("90°: best-so-far F against simulations, per variant")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    figure.tight_layout()
    save_figure(figure, args.out / "trials_study")
    text = "\n".join(lines) + "\n"
    write_text_atomic(args.out / "trials_study.md", text)
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "trials.py"))
