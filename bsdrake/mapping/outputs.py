"""What a map-of-moves run writes for a reader: the map as a library file,
its heat map, its QD figure, and its best cells beside Table 2.

    OUT/map.yaml       a library (bsdrake follow --library takes it): a `map:`
                       header, as `primitives` the best cells near the 8 Table 2
                       moves and the largest turn each way, and every cell
                       in its `repertoire` (what --selection map chooses among)
    OUT/map.md         coverage and QD score, and the best cell per Table 2 direction
    OUT/cells.csv      one row per cell
    OUT/heatmap.png/svg, OUT/qd.png/svg
"""

from __future__ import annotations

import dataclasses
import math
from pathlib import Path

from bsdrake.core.atomic import csv_text, write_text_atomic
from bsdrake.core.scenario import robot_overlay
from bsdrake.library.primitives import Primitive, library_yaml
from bsdrake.mapping.map_run import MapRun, is_map_folder

TABLE2_DIRECTIONS = (0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0)
# The paper's F per Table 2 direction.
PAPER_F = {0.0: 1.40, 45.0: 1.70, 90.0: 1.32, 135.0: 1.39, 180.0: 2.00, 225.0: 3.20, 270.0: 1.83, 315.0: 2.51}
CELL_COLUMNS = ["kind", "dx_mm", "dy_mm", "yaw_deg", "fitness", "quality", "d_swing_mm", "n_states", "origin"]


def primitive_of(measurement: dict, turn: bool) -> Primitive:
    dx, dy, yaw = measurement["move"]
    return Primitive(
        direction_deg=None if turn else round(math.degrees(math.atan2(dy, dx)) % 360.0, 3),
        chromosome=tuple(measurement["chromosome"]),
        dx_mm=dx,
        dy_mm=dy,
        yaw_deg=yaw,
        rotation=("ccw" if yaw > 0 else "cw") if turn else None,
        fitness=measurement["fitness"],
        from_initial=tuple(measurement["from_initial"]),
        swing_mm=measurement["d_swing_mm"],
    )


# How far from a Table 2 move (20 mm that way) a cell may land and still stand for it.
TABLE2_REACH_MM = 3.0


def table2_cells(run: MapRun) -> dict[float, dict]:
    """Per Table 2 direction, the step cell of least F among those landing within
    TABLE2_REACH_MM of its 20 mm move; the nearest cell where none does."""
    steps = [m for cell, m in run.archive.elites() if cell.kind == "step"]
    out = {}
    for d in TABLE2_DIRECTIONS:
        target = (20.0 * math.cos(math.radians(d)), 20.0 * math.sin(math.radians(d)))
        near = [m for m in steps if math.dist(m["move"][:2], target) <= TABLE2_REACH_MM]
        if near:
            out[d] = min(near, key=lambda m: (m["fitness"], math.dist(m["move"][:2], target)))
        else:
            out[d] = min(
                steps, key=lambda m: (round(math.dist(m["move"][:2], target), 6), m["fitness"]), default=None
            )
    return out


def write_map_outputs(run: MapRun, command: str, commit: str) -> list[Path]:
    from bsdrake.output.plots import move_map_plot, qd_plot

    out, config = run.out, run.scenario.map
    stats = run.archive.stats()
    elites = run.archive.elites()
    origin_of = {id(m): o for m, o in zip(run.archive.measurements, run.origins, strict=True)}
    steps = [m for cell, m in elites if cell.kind == "step"]
    turns = [m for cell, m in elites if cell.kind == "turn"]
    nearest = table2_cells(run)
    # Named by the Table 2 direction each stands for, so a library's one-per-goal rule holds.
    library = [
        dataclasses.replace(primitive_of(m, False), direction_deg=d)
        for d, m in nearest.items()
        if m is not None
    ]
    for sign in (1.0, -1.0):  # the largest turn each way
        best = max(
            (m for m in turns if sign * m["move"][2] > 0), key=lambda m: sign * m["move"][2], default=None
        )
        if best is not None:
            library.append(primitive_of(best, True))
    header = {
        "source": "the map of moves (bsdrake map): per Table 2 direction the best cell within "
        f"{TABLE2_REACH_MM:g} mm of its 20 mm move, the largest turn each way; every cell in the repertoire",
        **({"scenario": robot_overlay(run.scenario)} if robot_overlay(run.scenario) else {}),
        "map": {
            "cell_mm": config.cell_mm,
            "max_move_mm": config.max_move_mm,
            "min_move_mm": config.min_move_mm,
            "yaw_cell_deg": config.yaw_cell_deg,
            "simulations": stats["measurements"],
            "seeds": len(run.seeds),
            "step_cells": stats["step_cells"],
            "good_step_cells": stats["good_step_cells"],
            "turn_cells": stats["turn_cells"],
            "qd_score": round(stats["qd_score"], 3),
            "commit": commit,
            "command": command,
        },
    }
    repertoire = [primitive_of(m, False) for m in steps] + [primitive_of(m, True) for m in turns]
    write_text_atomic(out / "map.yaml", library_yaml(library, header, repertoire))
    rows = [
        {
            "kind": cell.kind,
            "dx_mm": f"{m['move'][0]:.3f}",
            "dy_mm": f"{m['move'][1]:.3f}",
            "yaw_deg": f"{m['move'][2]:.3f}",
            "fitness": f"{m['fitness']:.3f}",
            "quality": f"{m['quality']:.3f}",
            "d_swing_mm": f"{m['d_swing_mm']:.2f}",
            "n_states": len(m["chromosome"]),
            "origin": origin_of[id(m)],
        }
        for cell, m in elites
    ]
    write_text_atomic(out / "cells.csv", csv_text(rows, CELL_COLUMNS))
    maps = [f for f in run.seeded_from if is_map_folder(Path(f))]
    improved = run.simulations > 0 and config.improves_at(run.simulations - 1)
    improve_from = config.improve_from if improved else None
    write_text_atomic(out / "map.md", map_markdown(stats, nearest, len(run.seeds), maps, improve_from))
    written = [out / "map.yaml", out / "cells.csv", out / "map.md"]
    cells = [(m["move"][0], m["move"][1], m["fitness"]) for m in steps]
    written += move_map_plot(
        cells,
        config,
        out / "heatmap",
        f"The map of moves: {stats['step_cells']} step cells of "
        f"{config.min_move_mm:g}-{config.max_move_mm:g} mm ({len(steps)} in all)",
    )
    written += qd_plot(run.history(), out / "qd", "The map of moves: coverage and QD score", improve_from)
    return written


def map_markdown(
    stats: dict,
    nearest: dict[float, dict | None],
    seeds: int,
    maps_seeded_from: list[str] = (),
    improve_from: int | None = None,
) -> str:
    lo, hi = stats["largest_turns_deg"]
    origin = f"the cells of the map in {', '.join(maps_seeded_from)}" if maps_seeded_from else "the records"
    improving = f"; improvement from simulation {improve_from} on" if improve_from is not None else ""
    lines = [
        "### The map of moves",
        "",
        f"{stats['measurements']} simulations ({seeds} seeds from {origin}, then the search{improving}).",
        "",
        "| | cells |",
        "| --- | ---: |",
        f"| step cells, moves of 5-40 mm | {stats['step_cells']} |",
        f"| ... with F <= 3 mm toward their own move | {stats['good_step_cells']} |",
        f"| 10° sectors with at least 5 such | {stats['sectors_with_5_good']} of 36 |",
        f"| turn cells (moves of at most 5 mm) | {stats['turn_cells']}, {lo:+.1f}° to {hi:+.1f}° |",
        f"| QD score | {stats['qd_score']:.0f} |",
        "",
        f"The best cell within {TABLE2_REACH_MM:g} mm of each Table 2 move (20 mm that way), "
        "beside the paper's F:",
        "",
        "| direction | move dx, dy mm | F (map) | swing mm | F (paper) |",
        "| ---: | --- | ---: | ---: | ---: |",
    ]
    for d, m in nearest.items():
        if m is None:
            lines.append(f"| {d:g}° | (no cell) | | | {PAPER_F[d]:.2f} |")
            continue
        lines.append(
            f"| {d:g}° | {m['move'][0]:+.1f}, {m['move'][1]:+.1f} | {m['fitness']:.2f} | "
            f"{m['d_swing_mm']:.1f} | {PAPER_F[d]:.2f} |"
        )
    return "\n".join(lines) + "\n"
