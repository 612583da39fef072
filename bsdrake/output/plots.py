"""The plots: GA convergence, path following, the chaining matrix."""

from __future__ import annotations

import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.patches  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

from bsdrake.core.atomic import write_bytes_atomic  # noqa: E402


def save_figure(figure, stem: Path) -> list[Path]:
    """Write PNG and SVG; the SVG has no date and fixed ids, so a replot is byte-identical."""
    import io

    paths = []
    for suffix in ("png", "svg"):
        buffer = io.BytesIO()
        with matplotlib.rc_context({"svg.hashsalt": "bsdrake"}):
            figure.savefig(
                buffer, format=suffix, dpi=120, metadata={"Date": None} if suffix == "svg" else None
            )
        path = Path(f"{stem}.{suffix}")
        write_bytes_atomic(path, buffer.getvalue())
        paths.append(path)
    plt.close(figure)
    return paths


F_LABEL = "F = D_path + D_target + N + off-HOME penalty [mm]"
# What a search with a swing term minimises and logs instead of F (docs/ga.md).
OBJECTIVE_LABEL = "objective = F + w max(0, d_swing - s) [mm]"
Q_LABEL = "mean chromosome length q"


def _draw(
    ax, history: list[dict], name: str, left_label: str | None = F_LABEL, right_label: str | None = Q_LABEL
):
    """Draw one run's convergence on ax; return the twin axis that holds mean q."""
    generations = [row["generation"] + 1 for row in history]
    ax.plot(
        generations,
        [row["best_so_far"] for row in history],
        color="tab:green",
        linewidth=3,
        alpha=0.5,
        label="best so far",
    )
    ax.plot(
        generations,
        [row["best_fitness"] for row in history],
        color="tab:blue",
        linestyle=":",
        marker=".",
        label="best of generation",
    )
    ax.plot(
        generations, [row["mean_fitness"] for row in history], color="tab:orange", label="mean", alpha=0.7
    )
    ax.set_yscale("log")
    ax.set_xlabel("generation")
    if left_label:
        ax.set_ylabel(left_label)
    ax.set_title(name)
    ax.grid(True, which="both", alpha=0.3)
    twin = ax.twinx()
    twin.plot(
        generations, [row["mean_q"] for row in history], color="tab:gray", linestyle="--", label="mean q"
    )
    if right_label:
        twin.set_ylabel(right_label)
    twin.set_ylim(0, 7)
    return twin


def convergence_plot(history: list[dict], name: str, stem: Path, value_label: str = F_LABEL) -> list[Path]:
    """One run; `name` says what it evolved ("direction 90°", "rotation ccw"),
    `value_label` what its history logs (F, or the objective with a swing term)."""
    figure, ax = plt.subplots(figsize=(7, 4.5))
    twin = _draw(ax, history, name, left_label=value_label)
    lines = ax.get_lines() + twin.get_lines()
    ax.legend(lines, [line.get_label() for line in lines], loc="upper right", fontsize=8)
    ax.set_title(f"GA convergence, {name}")
    figure.tight_layout()
    return save_figure(figure, stem)


def convergence_overview(
    histories: dict[float, list[dict]], stem: Path, value_label: str = F_LABEL
) -> list[Path]:
    """All directions on one page, four to a row; panels past the finished
    ones are left blank."""
    rows = max(1, math.ceil(len(histories) / 4))
    figure, axes = plt.subplots(rows, 4, figsize=(18, 4 * rows), sharey=True, squeeze=False)
    twin = None
    columns = axes.shape[1]
    for index, (ax, (direction, history)) in enumerate(zip(axes.flat, histories.items(), strict=False)):
        # Short labels on the outer columns only: the full ones overlap the neighbours.
        twin = _draw(
            ax,
            history,
            f"{direction:.0f}°",
            left_label=value_label.split(" = ")[0] + " [mm]" if index % columns == 0 else None,
            right_label="mean q" if index % columns == columns - 1 else None,
        )
    for ax in axes.flat[len(histories) :]:
        ax.set_axis_off()
    lines = axes.flat[0].get_lines() + (twin.get_lines() if twin else [])
    figure.suptitle(f"GA convergence per direction: {value_label}, and {Q_LABEL}")
    figure.tight_layout(rect=(0, 0.1 / rows, 1, 1 - 0.03 / rows))
    figure.legend(lines, [line.get_label() for line in lines], loc="lower center", ncol=4)
    return save_figure(figure, stem)


def _primitive_label(primitive) -> str:
    return primitive.rotation if primitive.rotation else f"{primitive.direction_deg:g}°"


def follow_plot(
    runs: dict, path, library, stem: Path, title: str, library_size: int | None = None
) -> list[Path]:
    """Centre trajectories over the desired path (Fig. 6 / Fig. 7 style).

    `runs` maps a label to (xy array in m, decisions) where decisions are
    (primitive index or -1, x, y, heading) at each decision point; the
    primitive chosen there is marked, coloured by its direction.  Indices
    from `library_size` on are the recovery rule's repertoire: they share
    one grey cross and one legend entry (there may be dozens of them).
    """
    figure, ax = plt.subplots(figsize=(8, 6))
    ax.plot(path.points[:, 0] * 1000, path.points[:, 1] * 1000, "k--", linewidth=1.5, label="desired path")
    colours = matplotlib.colormaps["tab10"]
    styles = ["-", "-.", ":"]
    shown = set()
    for k, (label, (xy, decisions)) in enumerate(runs.items()):
        ax.plot(xy[:, 0] * 1000, xy[:, 1] * 1000, styles[k % 3], linewidth=1.8, label=label)
        for index, x, y, _ in decisions or []:
            if index < 0:
                continue
            alternative = library_size is not None and index >= library_size
            name = (
                "alternative from the repertoire"
                if alternative
                else f"{_primitive_label(library[index])} primitive"
            )
            ax.plot(
                x * 1000,
                y * 1000,
                "x" if alternative else "o",
                markersize=5,
                color="dimgray" if alternative else colours((index + 3) % 10),
                label=None if name in shown else name,
            )
            shown.add(name)
    ax.plot(0, 0, "ks", label="start")
    ax.plot(path.end[0] * 1000, path.end[1] * 1000, "k*", markersize=12, label="end")
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=7, loc="best")
    figure.tight_layout()
    return save_figure(figure, stem)


def chain_heat_map(matrix, tolerance_mm: float, tolerance_deg: float, stem: Path, title: str) -> list[Path]:
    """Rows: the primitive played first; columns: the one played after it.
    Colour and number: the second's worst position error [mm] against its
    library move; a red frame marks a pair over either tolerance."""
    import numpy as np

    names = matrix.names
    n = len(names)
    errors = np.array([[matrix.pairs[(a, b)].error_mm for b in names] for a in names])
    shown = np.where(np.isfinite(errors), errors, np.nan)
    figure, ax = plt.subplots(figsize=(1.0 + 0.75 * n, 0.8 + 0.7 * n))
    vmax = max(3 * tolerance_mm, float(np.nanmax(shown)) if np.isfinite(shown).any() else 1.0)
    image = ax.imshow(shown, cmap="viridis_r", vmin=0, vmax=vmax)
    for i, a in enumerate(names):
        for j, b in enumerate(names):
            pair = matrix.pairs[(a, b)]
            text = "fail" if not np.isfinite(errors[i, j]) else f"{errors[i, j]:.1f}"
            ax.text(
                j,
                i,
                text,
                ha="center",
                va="center",
                fontsize=8,
                color="white" if np.isfinite(errors[i, j]) and errors[i, j] > vmax / 2 else "black",
            )
            if pair.is_bad(tolerance_mm, tolerance_deg):
                ax.add_patch(
                    matplotlib.patches.Rectangle(
                        (j - 0.5, i - 0.5), 1, 1, fill=False, edgecolor="red", linewidth=2
                    )
                )
    labels = [f"{name}°" if name not in ("ccw", "cw") else name for name in names]
    ax.set_xticks(range(n), labels)
    ax.set_yticks(range(n), labels)
    ax.set_xlabel("played second (twice)")
    ax.set_ylabel("played first")
    bad = sum(p.is_bad(tolerance_mm, tolerance_deg) for p in matrix.pairs.values())
    ax.set_title(
        f"{title}\n{bad} of {n * n} pairs over {tolerance_mm:g} mm or {tolerance_deg:g}° (red)", fontsize=9
    )
    figure.colorbar(image, ax=ax, label="error of the second's move [mm]", shrink=0.8)
    figure.tight_layout()
    return save_figure(figure, stem)


def path_suite_grid(runs: dict, library, stem: Path, title: str) -> list[Path]:
    """One panel per path: the desired path and each rule's centre trajectory,
    with the decision points marked (hollow: a recovery step)."""
    import math

    names = list(runs)
    columns = min(4, len(names))
    rows = math.ceil(len(names) / columns)
    figure, axes = plt.subplots(rows, columns, figsize=(4.2 * columns, 4.0 * rows), squeeze=False)
    # The first rule broad and pale beneath, so that where both rules agree both show.
    styles = {
        "paper": ("tab:blue", 2.6, 0.45),
        "adaptive": ("tab:orange", 1.0, 0.9),
        "heading": ("tab:green", 1.0, 0.9),
    }
    for ax, name in zip(axes.flat, names, strict=False):
        path, by_rule = runs[name]
        ax.plot(
            path.points[:, 0] * 1000, path.points[:, 1] * 1000, "k--", linewidth=1.2, label="desired path"
        )
        for rule, (xy, log) in by_rule.items():
            colour, width, alpha = styles.get(rule, ("tab:green", 1.0, 0.9))
            ax.plot(
                xy[:, 0] * 1000,
                xy[:, 1] * 1000,
                "-",
                color=colour,
                linewidth=width,
                alpha=alpha,
                label=f"{rule} rule",
            )
            ends = [(row["x_m"] * 1000, row["y_m"] * 1000, row["reason"]) for row in log]
            ax.plot([e[0] for e in ends], [e[1] for e in ends], ".", color=colour, markersize=4)
            recovered = [e for e in ends if e[2] == "recover"]
            if recovered:
                ax.plot(
                    [e[0] for e in recovered],
                    [e[1] for e in recovered],
                    "o",
                    color=colour,
                    markerfacecolor="none",
                    markersize=7,
                )
        ax.plot(0, 0, "ks", markersize=4)
        ax.plot(path.end[0] * 1000, path.end[1] * 1000, "k*", markersize=9)
        ax.set_title(name, fontsize=10)
        ax.set_aspect("equal", adjustable="datalim")
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=7)
    for ax in axes.flat[len(names) :]:
        ax.set_axis_off()
    handles, labels = axes.flat[0].get_legend_handles_labels()
    figure.legend(handles, labels, loc="lower center", ncol=len(labels))
    figure.suptitle(f"{title} (x, y in mm; dots: where each step landed; o: a recovery step)")
    figure.tight_layout(rect=(0, 0.04, 1, 0.97))
    return save_figure(figure, stem)


def heading_plot(runs: dict, stem: Path, title: str) -> list[Path]:
    """The robot's heading [deg] against its x position, one line per rule,
    with the decision points marked (a cross: a turn)."""
    import math

    figure, ax = plt.subplots(figsize=(8, 4.5))
    for label, (trajectory, log) in runs.items():
        ax.plot(
            trajectory.xy[:, 0] * 1000,
            [math.degrees(y) for y in trajectory.yaw],
            linewidth=1.2,
            label=f"{label} rule",
            alpha=0.85,
        )
        turns = [row for row in log if row["reason"] == "turn"]
        ax.plot(
            [row["x_m"] * 1000 for row in turns],
            [math.degrees(row["heading_rad"]) for row in turns],
            "kx",
            markersize=5,
            label=None if label != "heading" else "a turn starts",
        )
    ax.axhline(0.0, color="k", linestyle="--", linewidth=0.8)
    ax.set_xlabel("x [mm] (the line runs along +x)")
    ax.set_ylabel("heading [deg]")
    ax.set_title(title, fontsize=10)
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    figure.tight_layout()
    return save_figure(figure, stem)


def robustness_grid(rows: list[dict], stem: Path, title: str, tolerance_mm: float) -> list[Path]:
    """Worlds down, (rule, path) across: green when the path was reached with
    every step end within the tolerance (darker: closer), orange when reached
    but a step end strayed further, red when not reached; the number is the steps."""
    import numpy as np

    worlds = list(dict.fromkeys(r["world"] for r in rows))
    columns = list(dict.fromkeys((r["rule"], r["path"]) for r in rows))
    cell = {(r["world"], r["rule"], r["path"]): r for r in rows}
    colours = np.ones((len(worlds), len(columns), 3))
    # At least wide enough for the three-line title, and tall enough for it and the column labels.
    height = max(3.2, 1.2 + 0.32 * len(worlds))
    figure, ax = plt.subplots(figsize=(max(7.0, 2.0 + 0.55 * len(columns)), height))
    for i, world in enumerate(worlds):
        for j, (rule, path) in enumerate(columns):
            r = cell.get((world, rule, path))
            if r is None:
                continue
            error = r["max_step_end_cross_track_mm"]
            if not r["reached"]:
                colours[i, j] = (0.85, 0.25, 0.2)
            elif error > tolerance_mm:
                colours[i, j] = (0.95, 0.6, 0.2)
            else:
                shade = 0.45 + 0.45 * min(error / tolerance_mm, 1.0)
                colours[i, j] = (shade * 0.6, shade, shade * 0.6)
            ax.text(j, i, str(r["steps"]), ha="center", va="center", fontsize=6)
    ax.imshow(colours, aspect="auto")
    ax.set_yticks(range(len(worlds)), worlds, fontsize=7)
    ax.set_xticks(
        range(len(columns)),
        [f"{rule}: {path}" for rule, path in columns],
        rotation=70,
        fontsize=7,
        ha="right",
    )
    rules = list(dict.fromkeys(rule for rule, _ in columns))
    for k in range(1, len(rules)):
        ax.axvline(k * len(columns) / len(rules) - 0.5, color="black", linewidth=1.5)
    reached_ok = sum(r["reached"] and r["max_step_end_cross_track_mm"] <= tolerance_mm for r in rows)
    ax.set_title(
        f"{title}\n{reached_ok} of {len(rows)} runs reached with every step end within {tolerance_mm:g} mm\n"
        "(green; orange: reached, strayed further; red: not reached; number: steps)",
        fontsize=8,
    )
    figure.tight_layout()
    return save_figure(figure, stem)


def move_map_plot(cells: list[tuple[float, float, float]], config, stem: Path, title: str) -> list[Path]:
    """The map of moves at a glance: each step cell over (dx, dy), coloured by
    its F (green good, red poor), the 5 and 40 mm circles, and the 8 Table 2 targets."""
    figure, ax = plt.subplots(figsize=(7.5, 6.4))
    size = config.cell_mm
    norm = matplotlib.colors.Normalize(vmin=0.0, vmax=10.0)
    cmap = matplotlib.colormaps["RdYlGn_r"]
    for dx, dy, fitness in cells:
        x0, y0 = math.floor(dx / size) * size, math.floor(dy / size) * size
        ax.add_patch(matplotlib.patches.Rectangle((x0, y0), size, size, color=cmap(norm(fitness)), lw=0))
    for radius in (config.min_move_mm, 20.0, config.max_move_mm):
        ax.add_patch(matplotlib.patches.Circle((0, 0), radius, fill=False, ls="--", lw=0.7, color="0.4"))
    for k in range(8):
        a = math.radians(45 * k)
        ax.plot(20 * math.cos(a), 20 * math.sin(a), "k+", ms=9)
    limit = config.max_move_mm
    ax.set_xlim(-limit, limit)
    ax.set_ylim(-limit, limit)
    ax.set_aspect("equal")
    ax.set_xlabel("dx, robot frame [mm]")
    ax.set_ylabel("dy, robot frame [mm]")
    ax.set_title(title)
    bar = figure.colorbar(matplotlib.cm.ScalarMappable(norm=norm, cmap=cmap), ax=ax)
    bar.set_label("F toward the cell's own move [mm] (10 and over: red)")
    ax.grid(alpha=0.2)
    return save_figure(figure, stem)


def qd_plot(history: list[dict], stem: Path, title: str, improve_from: int | None = None) -> list[Path]:
    """Coverage and QD score against simulations; the seeds' share shaded,
    and where improvement began (`improve_from`, if it did) marked."""
    figure, (cover, qd) = plt.subplots(1, 2, figsize=(11, 4.2))
    sims = [r["simulations"] for r in history]
    seeded = [r["simulations"] for r in history if r["origin"] == "seed"]
    for ax in (cover, qd):
        if seeded:
            ax.axvspan(0, max(seeded), color="0.92", label="seeds from the records")
        if improve_from is not None:
            ax.axvline(improve_from, color="0.4", linestyle="--", linewidth=1, label="improvement from here")
        ax.set_xlabel("simulations")
        ax.grid(alpha=0.3)
    cover.plot(sims, [r["step_cells"] for r in history], label="step cells, 5-40 mm")
    cover.plot(sims, [r["good_step_cells"] for r in history], label="... with F <= 3 mm")
    cover.plot(sims, [r["turn_cells"] for r in history], label="turn cells")
    cover.set_ylabel("cells")
    cover.legend(fontsize=8)
    qd.plot(sims, [r["qd_score"] for r in history], color="C3")
    qd.set_ylabel("QD score (sum over cells of 30 mm - quality)")
    figure.suptitle(title)
    figure.tight_layout()
    return save_figure(figure, stem)
