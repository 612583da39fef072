"""Table 2 under two selections, side by side: the paper's GA with C = 100
(studies/results/table2-paper) against C = 30 (studies/results/table2-paper-c30,
what the trials study chose), with the paper's F.

Per direction: each campaign's best F so far at the last generation both
have reached (the fair comparison, also while a campaign still runs) and at
its own last generation. Further seeds of a direction (seed_S/direction_DDD)
get a row each. The figure draws best-so-far F against generation, one panel
per direction.

Usage: python studies/experiments/table2_selection.py [--c100 DIR] [--c30 DIR] [--out DIR]
Writes table2_selection.md and table2_selection.png/svg into --out
(default: the C = 30 folder).
"""

from __future__ import annotations

import argparse
import statistics
import sys
from pathlib import Path

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.core.scenario import load_scenario
from bsdrake.search.table2 import DIRECTIONS_DEG, PAPER_TABLE2, direction_dir, read_history

HERE = Path(__file__).resolve().parents[1]  # studies/
RESULTS = HERE / "results"


def runs_of(folder: Path) -> dict[tuple[float, str], tuple[list[dict], int]]:
    """(direction, further seed or "") -> (history, planned generations) of
    every started run in a Table 2 folder."""
    runs = {}
    for seed, parent in [("", folder)] + [
        (s.name.replace("_", " "), s) for s in sorted(folder.glob("seed_*"))
    ]:
        for d in DIRECTIONS_DEG:
            run = direction_dir(parent, d)
            if (run / "history.csv").exists():
                planned = load_scenario(run / "config.yaml").ga.generations
                runs[d, seed] = (read_history(run), planned)
    if not runs:
        raise UserError(f"{folder}: no run folder with a history.csv (has the campaign started?)")
    return runs


def selection_markdown(c100: dict, c30: dict) -> str:
    lines = [
        "| run | generations, C = 100 / C = 30 | C = 100 at the C = 30 generation | C = 30 | "
        "C = 100 at its end | paper |",
        "| --- | ---: | ---: | ---: | ---: | ---: |",
    ]
    ratios = []
    for (d, seed), (history, planned) in c30.items():
        label, paper = f"{d:.0f}° {seed}".strip(), PAPER_TABLE2[d][0]
        gen = len(history)
        done = "" if gen >= planned else " (running)"
        own = history[-1]["best_so_far"]
        if (d, seed) in c100:
            other = c100[d, seed][0]
            same = float("nan")  # C = 100 has not got this far
            if len(other) >= gen:
                same = other[gen - 1]["best_so_far"]
                ratios.append(own / same)
            lines.append(
                f"| {label} | {len(other)} / {gen}{done} | {same:.2f} | {own:.2f} | "
                f"{other[-1]['best_so_far']:.2f} | {paper:.2f} |"
            )
        else:
            lines.append(f"| {label} | - / {gen}{done} | | {own:.2f} | | {paper:.2f} |")
    lines.append("")
    lines.append(
        f"C = 30 over C = 100 at the same generation, median over {len(ratios)} directions: "
        f"{statistics.median(ratios):.2f} (range {min(ratios):.2f}-{max(ratios):.2f}); F in mm."
    )
    return "\n".join(lines) + "\n"


def selection_plot(c100: dict, c30: dict, stem: Path) -> None:
    import matplotlib.pyplot as plt
    from matplotlib.ticker import FormatStrFormatter

    from bsdrake.output.plots import save_figure

    figure, axes = plt.subplots(2, 4, figsize=(18, 8), sharey=True)
    for ax, d in zip(axes.flat, DIRECTIONS_DEG, strict=True):
        for runs, name, color in ((c100, "C = 100", "tab:blue"), (c30, "C = 30", "tab:red")):
            for (direction, seed), (history, _) in runs.items():
                if direction != d:
                    continue
                ax.plot(
                    [row["generation"] + 1 for row in history],
                    [row["best_so_far"] for row in history],
                    color=color,
                    linewidth=1 if seed else 2,
                    linestyle=":" if seed else "-",
                    label=f"{name}, {seed or 'seed 1'}",
                )
        ax.axhline(PAPER_TABLE2[d][0], color="black", linestyle="--", linewidth=1, label="paper")
        ax.set_yscale("log")
        ax.yaxis.set_major_formatter(FormatStrFormatter("%g"))
        ax.yaxis.set_minor_formatter(FormatStrFormatter("%g"))
        ax.set_title(f"{d:.0f}°")
        ax.set_xlabel("generation")
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    for ax in axes[:, 0]:
        ax.set_ylabel("best F so far [mm]")
    figure.suptitle("Table 2 at paper scale: best-so-far F per direction, C = 100 against C = 30")
    figure.tight_layout()
    save_figure(figure, stem)


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--c100", type=Path, default=RESULTS / "table2-paper")
    parser.add_argument("--c30", type=Path, default=RESULTS / "table2-paper-c30")
    parser.add_argument("--out", type=Path, default=None)
    args = parser.parse_args(argv)
    out = args.out or args.c30
    c100, c30 = runs_of(args.c100), runs_of(args.c30)
    text = selection_markdown(c100, c30)
    write_text_atomic(out / "table2_selection.md", text)
    selection_plot(c100, c30, out / "table2_selection")
    print(text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(main, "table2_selection.py"))
