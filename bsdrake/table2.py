"""Table 2: evolve the 8 directions (one run folder each) and assemble the
table, convergence plots and the primitive library from finished runs (D7).

Each direction is its own resumable run, so a long study can be run, and
committed, one direction at a time; `assemble` only reads run folders.
"""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

import yaml

from bsdrake.atomic import write_text_atomic
from bsdrake.errors import UserError

DIRECTIONS_DEG = (0.0, 45.0, 90.0, 135.0, 180.0, 225.0, 270.0, 315.0)

# The paper's Table 2: direction -> (fitness, D_path mm, D_target mm).
PAPER_TABLE2 = {
    0.0: (1.40, 1.03, 0.37),
    45.0: (1.70, 1.30, 0.40),
    90.0: (1.32, 1.02, 0.30),
    135.0: (1.39, 1.23, 0.16),
    180.0: (2.00, 1.46, 0.54),
    225.0: (3.20, 1.98, 1.22),
    270.0: (1.83, 1.68, 0.15),
    315.0: (2.51, 1.61, 0.90),
}

TABLE_COLUMNS = ["direction_deg", "fitness", "d_path_mm", "d_target_mm", "q", "n_off_home",
                 "dx_mm", "dy_mm",
                 "yaw_deg", "faults", "generations", "paper_fitness", "paper_d_path_mm",
                 "paper_d_target_mm"]


def direction_dir(out: Path, direction_deg: float) -> Path:
    return Path(out) / f"direction_{int(round(direction_deg)):03d}"


def read_best(run_dir: Path) -> dict:
    path = Path(run_dir) / "best.json"
    try:
        return json.loads(path.read_text())
    except OSError:
        raise UserError(f"{path}: missing (has this direction been evolved?)") from None
    except ValueError:
        raise UserError(f"{path}: corrupt, not valid JSON") from None


def read_history(run_dir: Path) -> list[dict]:
    path = Path(run_dir) / "history.csv"
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def table_rows(out: Path, directions=DIRECTIONS_DEG) -> list[dict]:
    rows = []
    for d in directions:
        best = read_best(direction_dir(out, d))
        r = best["record"]
        paper = PAPER_TABLE2.get(float(d), (float("nan"),) * 3)
        rows.append({
            "direction_deg": d, "fitness": r["fitness"], "d_path_mm": r["d_path_mm"],
            "d_target_mm": r["d_target_mm"], "q": r["n_states"],
            "n_off_home": r["n_off_home"], "dx_mm": r["dx_mm"],
            "dy_mm": r["dy_mm"], "yaw_deg": r["yaw_deg"], "faults": ";".join(r["faults"]),
            "generations": best["generations"], "paper_fitness": paper[0],
            "paper_d_path_mm": paper[1], "paper_d_target_mm": paper[2],
        })
    return rows


def table_csv(rows: list[dict]) -> str:
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=TABLE_COLUMNS, lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def table_markdown(rows: list[dict], title: str) -> str:
    lines = [f"### {title}", "",
             "| direction | F (ours) | D_path mm | D_target mm | q | off HOME | F (paper) | "
             "D_path (paper) | D_target (paper) |",
             "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"]
    for r in rows:
        lines.append(
            f"| {r['direction_deg']:.0f}° | {r['fitness']:.2f} | {r['d_path_mm']:.2f} | "
            f"{r['d_target_mm']:.2f} | {r['q']} | {r['n_off_home']} | {r['paper_fitness']:.2f} | "
            f"{r['paper_d_path_mm']:.2f} | {r['paper_d_target_mm']:.2f} |")
    return "\n".join(lines) + "\n"


def primitives_yaml(rows: list[dict], out: Path) -> str:
    """The primitive library for the path follower (D6)."""
    library = {"primitives": []}
    for r in rows:
        best = read_best(direction_dir(out, r["direction_deg"]))
        rec = best["record"]
        library["primitives"].append({
            "direction_deg": float(r["direction_deg"]),
            "chromosome": list(rec["chromosome"]),
            "dx_mm": rec["dx_mm"], "dy_mm": rec["dy_mm"], "yaw_deg": rec["yaw_deg"],
            "fitness": rec["fitness"], "transitions": rec["transitions"],
            "sim_time_s": rec["sim_time_s"],
        })
    return yaml.safe_dump(library, sort_keys=False)


def assemble(out: Path, title: str, directions=DIRECTIONS_DEG) -> list[Path]:
    """Write table2.csv, table2.md, primitives.yaml and the plots from finished runs."""
    from bsdrake.plots import convergence_overview, convergence_plot

    out = Path(out)
    rows = table_rows(out, directions)
    written = []
    for name, text in (("table2.csv", table_csv(rows)), ("table2.md", table_markdown(rows, title)),
                       ("primitives.yaml", primitives_yaml(rows, out))):
        write_text_atomic(out / name, text)
        written.append(out / name)
    histories = {d: read_history(direction_dir(out, d)) for d in directions}
    for d, history in histories.items():
        written += convergence_plot(history, d, out / "plots" / f"convergence_{int(d):03d}")
    written += convergence_overview(histories, out / "plots" / "convergence_overview")
    return written
