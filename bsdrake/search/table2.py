"""Table 2: evolve the 8 directions (and, with --rotations, the two turns),
one run folder each, and assemble the tables, convergence plots and the
primitive libraries from finished runs.

Each run is its own resumable folder, so a long study can be run, and
committed, one run at a time; `assemble` only reads run folders, and
`build_library` simulates only pairs its pair log does not hold yet.
"""

from __future__ import annotations

import csv
import json
import math
from collections.abc import Sequence
from pathlib import Path

from bsdrake.core.atomic import csv_text, write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.core.scenario import LibraryConfig, load_scenario
from bsdrake.evaluation.goals import Rotation
from bsdrake.library.primitives import Primitive, library_yaml, primitive_from_record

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

TABLE_COLUMNS = [
    "direction_deg",
    "fitness",
    "d_path_mm",
    "d_target_mm",
    "q",
    "n_off_home",
    "dx_mm",
    "dy_mm",
    "yaw_deg",
    "faults",
    "generations",
    "paper_fitness",
    "paper_d_path_mm",
    "paper_d_target_mm",
    "d_swing_mm",
    "simulations",
]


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


def simulations(run_dir: Path) -> int:
    """The simulations a run has spent (its checkpoint's count of logged records)."""
    from bsdrake.core.json_files import read_json_object

    return int(read_json_object(Path(run_dir) / "checkpoint.json")["evaluations_logged"])


def _swing(value) -> str:
    """A record's d_swing_mm for a table ("-" for records older than the measure)."""
    return "-" if value is None else f"{value:.2f}"


def read_history(run_dir: Path) -> list[dict]:
    path = Path(run_dir) / "history.csv"
    with open(path) as f:
        return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(f)]


def table_rows(out: Path, directions=DIRECTIONS_DEG, compare: Path | None = None) -> list[dict]:
    """One row per direction: the run's best record beside the paper's (and,
    with `compare`, another Table 2 folder's F)."""
    rows = []
    for d in directions:
        best = read_best(direction_dir(out, d))
        r = best["record"]
        paper = PAPER_TABLE2.get(float(d), (float("nan"),) * 3)
        rows.append(
            {
                "direction_deg": d,
                "fitness": r["fitness"],
                "d_path_mm": r["d_path_mm"],
                "d_target_mm": r["d_target_mm"],
                "q": r["n_states"],
                "n_off_home": r["n_off_home"],
                "dx_mm": r["dx_mm"],
                "dy_mm": r["dy_mm"],
                "yaw_deg": r["yaw_deg"],
                "faults": ";".join(r["faults"]),
                "generations": best["generations"],
                "paper_fitness": paper[0],
                "paper_d_path_mm": paper[1],
                "paper_d_target_mm": paper[2],
                "d_swing_mm": r.get("d_swing_mm"),
                "simulations": simulations(direction_dir(out, d)),
            }
            | (
                {}
                if compare is None
                else {"compare_fitness": read_best(direction_dir(compare, d))["record"]["fitness"]}
            )
        )
    return rows


def table_csv(rows: list[dict]) -> str:
    compared = rows and "compare_fitness" in rows[0]
    return csv_text(rows, TABLE_COLUMNS + (["compare_fitness"] if compared else []))


def table_markdown(rows: list[dict], title: str, compare_label: str | None = None) -> str:
    """F is always the paper's (eq. 4 with our off-HOME term), whatever the search minimised."""
    extra = f" F ({compare_label}) |" if compare_label else ""
    lines = [
        f"### {title}",
        "",
        "| direction | F (ours) | D_path mm | D_target mm | q | off HOME | swing mm | simulations |"
        f"{extra} F (paper) | D_path (paper) | D_target (paper) |",
        "| ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |"
        + (" ---: |" if extra else "")
        + " ---: | ---: | ---: |",
    ]
    for r in rows:
        compared = f" {r['compare_fitness']:.2f} |" if extra else ""
        lines.append(
            f"| {r['direction_deg']:.0f}° | {r['fitness']:.2f} | {r['d_path_mm']:.2f} | "
            f"{r['d_target_mm']:.2f} | {r['q']} | {r['n_off_home']} | {_swing(r['d_swing_mm'])} | "
            f"{r['simulations']} |{compared} {r['paper_fitness']:.2f} | "
            f"{r['paper_d_path_mm']:.2f} | {r['paper_d_target_mm']:.2f} |"
        )
    return "\n".join(lines) + "\n"


ROTATION_COLUMNS = [
    "rotation",
    "fitness",
    "yaw_deg",
    "target_yaw_deg",
    "displacement_mm",
    "d_path_mm",
    "d_target_mm",
    "q",
    "n_off_home",
    "faults",
    "generations",
    "simulations",
]


def rotation_rows(out: Path, rotations: Sequence[str], target_deg: float) -> list[dict]:
    rows = []
    for sense in rotations:
        best = read_best(Path(out) / Rotation(sense).folder)
        r = best["record"]
        rows.append(
            {
                "rotation": sense,
                "fitness": r["fitness"],
                "yaw_deg": r["yaw_deg"],
                "target_yaw_deg": Rotation(sense).sign * target_deg,
                "displacement_mm": math.hypot(r["dx_mm"], r["dy_mm"]),
                "d_path_mm": r["d_path_mm"],
                "d_target_mm": r["d_target_mm"],
                "q": r["n_states"],
                "n_off_home": r["n_off_home"],
                "faults": ";".join(r["faults"]),
                "generations": best["generations"],
                "simulations": simulations(Path(out) / Rotation(sense).folder),
            }
        )
    return rows


def rotation_markdown(rows: list[dict], title: str) -> str:
    lines = [
        f"### {title}",
        "",
        "| rotation | F | yaw reached | target | displacement mm | D_path mm | D_target mm | q | off HOME "
        "| simulations |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for r in rows:
        lines.append(
            f"| {r['rotation']} | {r['fitness']:.2f} | {r['yaw_deg']:+.2f}° | "
            f"{r['target_yaw_deg']:+.0f}° | {r['displacement_mm']:.2f} | {r['d_path_mm']:.2f} | "
            f"{r['d_target_mm']:.2f} | {r['q']} | {r['n_off_home']} | {r['simulations']} |"
        )
    return "\n".join(lines) + "\n"


def run_folders(out: Path, directions: Sequence[float], rotations: Sequence[str]) -> list[Path]:
    return [direction_dir(out, d) for d in directions] + [Path(out) / Rotation(r).folder for r in rotations]


def best_f_library(out: Path, directions: Sequence[float], rotations: Sequence[str]) -> list[Primitive]:
    """Each run's best chromosome, with its move from the initial posture."""
    return [
        primitive_from_record(read_best(folder)["record"], rank=0, run=folder.name)
        for folder in run_folders(out, directions, rotations)
    ]


def assemble(
    out: Path,
    title: str,
    directions=DIRECTIONS_DEG,
    rotations: Sequence[str] = (),
    target_deg: float = 10.0,
    compare: Path | None = None,
) -> list[Path]:
    """Write table2.csv, table2.md (and rotations.csv/.md), primitives_best_f.yaml
    and the convergence plots from finished runs; with `compare`, another
    Table 2 folder's F goes beside ours."""
    from bsdrake.output.plots import F_LABEL, OBJECTIVE_LABEL, convergence_overview, convergence_plot

    out = Path(out)
    rows = table_rows(out, directions, compare)
    label = None if compare is None else Path(compare).name
    outputs = [("table2.csv", table_csv(rows)), ("table2.md", table_markdown(rows, title, label))]
    if rotations:
        rot = rotation_rows(out, rotations, target_deg)
        outputs += [
            ("rotations.csv", csv_text(rot, ROTATION_COLUMNS)),
            ("rotations.md", rotation_markdown(rot, f"Rotations, {title[0].lower()}{title[1:]}")),
        ]
    outputs.append(
        (
            "primitives_best_f.yaml",
            library_yaml(
                best_f_library(out, directions, rotations),
                {"source": "each run's best-F chromosome; moves from the initial posture"},
            ),
        )
    )
    written = []
    for name, text in outputs:
        write_text_atomic(out / name, text)
        written.append(out / name)
    histories = {d: read_history(direction_dir(out, d)) for d in directions}
    run_dirs = [direction_dir(out, d) for d in directions] + [out / Rotation(s).folder for s in rotations]
    # The history logs what the search minimised: F, or F with a swing term.
    swing = any(load_scenario(r / "config.yaml").fitness.swing_weight > 0 for r in run_dirs)
    value_label = OBJECTIVE_LABEL if swing else F_LABEL
    for d, history in histories.items():
        written += convergence_plot(
            history, f"direction {d:.0f}°", out / "plots" / f"convergence_{int(d):03d}", value_label
        )
    if histories:
        written += convergence_overview(histories, out / "plots" / "convergence_overview", value_label)
    for sense in rotations:
        written += convergence_plot(
            read_history(out / Rotation(sense).folder),
            f"rotation {sense}",
            out / "plots" / f"convergence_{sense}",
            value_label,
        )
    return written


def build_library(
    out: Path,
    directions: Sequence[float],
    rotations: Sequence[str],
    backend,
    settings: LibraryConfig,
    trial_folders: Sequence[Path] = (),
    scenario=None,
) -> list[Path]:
    """The chaining library of a Table 2 folder's runs, trial seeds pooled
    with the first seed's run of the same goal (bsdrake.library.builder.write_library)."""
    from bsdrake.library.builder import write_library

    folders = run_folders(out, directions, rotations) + list(trial_folders)
    return write_library(out, folders, backend, settings, scenario=scenario)
