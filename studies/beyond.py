"""Beyond the paper's GA: the local search's Table 2 beside the paper's and
the C = 30 GA's, and F against simulations for the paper's GA, random
search, the hybrid and the local search at 90 and 135 deg.

Usage: python studies/beyond.py [--results DIR] [--out DIR]

Reads studies/results/beyond/ (the local search, two stages of 1,500
simulations per goal: stage1/ from the C = 30 GA's records, then the
folder itself from stage 1's), studies/results/table2-paper-c30/ (the GA,
400 generations), studies/results/trials/ (random search and the hybrid,
90 and 135 deg, seeds 1-3) and writes beyond.md and beyond.png/svg.

The x axis counts every simulation a result cost: the local search's
curve starts where the C = 30 GA run it started from ended.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_text_atomic
from bsdrake.search.runs import incumbent_curve
from bsdrake.search.table2 import DIRECTIONS_DEG, PAPER_TABLE2, direction_dir, simulations

HERE = Path(__file__).resolve().parent


def table_markdown(results: Path) -> str:
    beyond, stage1, c30 = results / "beyond", results / "beyond" / "stage1", results / "table2-paper-c30"
    lines = [
        "### Table 2 beyond the paper's GA: local search from the C = 30 GA's records",
        "",
        "| direction | F (local search) | D_path mm | D_target mm | swing mm | q | simulations | "
        "F (C = 30 GA) | F (paper) |",
        "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for d in DIRECTIONS_DEG:
        r = json.loads((direction_dir(beyond, d) / "best.json").read_text())["record"]
        f30 = json.loads((direction_dir(c30, d) / "best.json").read_text())["record"]["fitness"]
        sims = simulations(direction_dir(stage1, d)) + simulations(direction_dir(beyond, d))
        lines.append(
            f"| {d:.0f}° | {r['fitness']:.2f} | {r['d_path_mm']:.2f} | {r['d_target_mm']:.2f} | "
            f"{r['d_swing_mm']:.2f} | {r['n_states']} | {sims} | {f30:.2f} | {PAPER_TABLE2[d][0]:.2f} |"
        )
    return "\n".join(lines) + "\n"


def runs_of(folder: Path, direction: float) -> list[Path]:
    name = direction_dir(Path("."), direction).name
    return sorted(p.parent for p in folder.glob(f"seed_*/{name}/history.csv"))


def draw(results: Path, stem: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from bsdrake.output.plots import save_figure

    figure, axes = plt.subplots(1, 2, figsize=(12, 4.8), sharey=True)
    c30 = results / "table2-paper-c30"
    for ax, d in zip(axes, (90.0, 135.0), strict=True):
        ga_runs = [direction_dir(c30, d)] + [
            c30 / f"seed_{s}" / direction_dir(Path("."), d).name for s in (2, 3)
        ]
        ga_runs = [r for r in ga_runs if (r / "history.csv").exists()]
        styles = [
            ("paper GA, C = 30 (400 generations)", ga_runs, "tab:blue", 0),
            ("random search (runs at 90° only)", runs_of(results / "trials" / "random", d), "tab:gray", 0),
            ("hybrid (ours)", runs_of(results / "trials" / "hybrid", d), "tab:green", 0),
        ]
        for label, runs, colour, _ in styles:
            for k, run in enumerate(runs):
                sims, best, _ = incumbent_curve(run)
                ax.step(sims, best, where="post", color=colour, alpha=0.8, label=label if k == 0 else None)
        # The local search starts where the seed-1 GA run it started from ended.
        offset = simulations(direction_dir(c30, d))
        stage1, stage2 = direction_dir(results / "beyond" / "stage1", d), direction_dir(results / "beyond", d)
        x, y = [], []
        for run in (stage1, stage2):
            if (run / "history.csv").exists():
                sims, best, _ = incumbent_curve(run)
                x += list(offset + sims)
                y += list(best)
                offset += int(sims[-1])
        if x:
            ax.step(x, y, where="post", color="tab:red", label="local search from the GA's records (ours)")
        ax.axhline(PAPER_TABLE2[d][0], color="black", linestyle="--", linewidth=1, label="paper, Table 2")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("simulations (every one the result cost)")
        ax.set_title(f"{d:.0f}°")
        ax.grid(True, which="both", alpha=0.3)
    axes[0].set_ylabel("F of the best record so far [mm]")
    handles: dict = {}  # every variant once, from whichever panel has it (random search: 90 deg only)
    for ax in axes:
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    axes[1].legend(handles.values(), handles.keys(), fontsize=8, loc="upper right")
    figure.suptitle("F against simulations: the paper's GA, random search, the hybrid and the local search")
    figure.tight_layout()
    save_figure(figure, stem)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--results", type=Path, default=HERE / "results")
    parser.add_argument("--out", type=Path, default=HERE / "results" / "beyond")
    args = parser.parse_args(argv)
    text = table_markdown(args.results)
    write_text_atomic(args.out / "beyond.md", text)
    draw(args.results, args.out / "beyond")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "beyond.py"))
