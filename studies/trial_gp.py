"""The trial rule's Gaussian process, measured: how the moves of the intact
map's cells change on each damaged robot, and the kernel that explains it.

Every map of a damaged robot (studies/damage_classes.py) begins with 240 of
the intact map's cells simulated again on that robot, so for each of them
the error (its move there minus its move on the intact robot) is measured,
at its intact move. This is what the trial rule's GP must correct before
the diagnosis names the damage, and what it may still have to when the
diagnosis is wrong. Over a grid of hyperparameters (the squared
exponential's length scale, its spread, the spread every cell shares; the
noise of a play fixed at the map rule's) the study takes the one of
highest log marginal likelihood (MoveGP.log_likelihood, the rule's own
kernel), per class and over all classes together.

Usage: python studies/trial_gp.py [--maps DIR] [--out FILE]
Writes OUT (default studies/results/robustness/trial/gp.md); 20 s.
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import sys
from pathlib import Path

import numpy as np

from bsdrake.core.atomic import write_text_atomic
from bsdrake.following.rules import MAP_MOVE_NOISE_MM, TRIAL, MoveGP

HERE = Path(__file__).resolve().parent
INTACT = HERE / "results" / "map"
MAPS = HERE / "results" / "robustness" / "trial" / "maps"
LENGTH_SCALES_MM = (1.0, 2.0, 3.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0, 32.0)
ERROR_STDS_MM = (2.0, 4.0, 6.0, 8.0, 12.0, 16.0, 24.0)
SHARED_STDS_MM = (0.0, 1.0, 2.0, 3.0, 5.0, 8.0)


def measurements(folder: Path) -> dict[tuple[str, ...], list[float]]:
    """A map folder's moves by chromosome (the first measurement of each)."""
    out: dict[tuple[str, ...], list[float]] = {}
    for line in (folder / "moves.jsonl").read_text().splitlines():
        m = json.loads(line)
        if not m.get("failed") and m.get("n_off_home", 1) == 0:
            out.setdefault(tuple(m["chromosome"]), m["move"])
    return out


def errors_of(intact: dict, damaged: dict) -> tuple[np.ndarray, np.ndarray]:
    """(intact moves, their errors on the damaged robot) of the cells measured on both, steps only."""
    shared = [c for c in damaged if c in intact and math.hypot(*intact[c][:2]) >= 5.0]
    moves = np.array([intact[c][:2] for c in shared], dtype=float).reshape(-1, 2)
    errors = np.array([np.subtract(damaged[c][:2], intact[c][:2]) for c in shared], dtype=float).reshape(
        -1, 2
    )
    return moves, errors


def best_kernel(moves: np.ndarray, errors: np.ndarray) -> tuple[MoveGP, float]:
    best, best_ll = None, -math.inf
    for length, local, common in itertools.product(LENGTH_SCALES_MM, ERROR_STDS_MM, SHARED_STDS_MM):
        gp = MoveGP(length, local, MAP_MOVE_NOISE_MM, common)
        ll = gp.log_likelihood(moves, errors)
        if ll > best_ll:
            best, best_ll = gp, ll
    return best, best_ll


def main(argv: list[str] | None = None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maps", type=Path, default=MAPS)
    ap.add_argument("--out", type=Path, default=MAPS.parent / "gp.md")
    args = ap.parse_args(argv)
    intact = measurements(INTACT)
    folders = sorted(p for p in args.maps.iterdir() if (p / "moves.jsonl").is_file())
    if not folders:
        print(f"error: {args.maps}: no map folder", file=sys.stderr)
        return 2
    rows, everything = [], []
    for folder in folders:
        moves, errors = errors_of(intact, measurements(folder))
        gp, ll = best_kernel(moves, errors)
        rms = float(np.sqrt((errors**2).sum(axis=1).mean()))
        rows.append((folder.name, len(moves), rms, gp, ll))
        everything.append((moves, errors))
    # All classes together: each its own GP draw, so the likelihoods add.
    best, best_ll = None, -math.inf
    for length, local, common in itertools.product(LENGTH_SCALES_MM, ERROR_STDS_MM, SHARED_STDS_MM):
        gp = MoveGP(length, local, MAP_MOVE_NOISE_MM, common)
        ll = sum(gp.log_likelihood(m, e) for m, e in everything)
        if ll > best_ll:
            best, best_ll = gp, ll
    used = TRIAL.gp(MAP_MOVE_NOISE_MM)
    used_ll = sum(used.log_likelihood(m, e) for m, e in everything)
    lines = [
        "### The trial rule's GP, measured",
        "",
        "Per class of damage, the intact map's cells simulated again on the damaged robot: the rms",
        "of their move errors, and the kernel of highest log marginal likelihood over the grid",
        f"(length scale {', '.join(f'{v:g}' for v in LENGTH_SCALES_MM)} mm; spreads",
        f"{', '.join(f'{v:g}' for v in ERROR_STDS_MM)} and {', '.join(f'{v:g}' for v in SHARED_STDS_MM)} mm;",
        f"a play's noise {MAP_MOVE_NOISE_MM:g} mm). Made by `python studies/trial_gp.py`.",
        "",
        "| class | cells | rms error mm | length scale mm | local spread mm | shared spread mm | log lik. |",
        "| --- | ---: | ---: | ---: | ---: | ---: | ---: |",
    ]
    for name, n, rms, gp, ll in rows:
        lines.append(
            f"| {name} | {n} | {rms:.1f} | {gp.length_scale_mm:g} | {gp.error_std_mm:g} | "
            f"{gp.shared_std_mm:g} | {ll:.0f} |"
        )
    lines += [
        f"| all together | {sum(r[1] for r in rows)} | | {best.length_scale_mm:g} | {best.error_std_mm:g} | "
        f"{best.shared_std_mm:g} | {best_ll:.0f} |",
        f"| the rule's (rules.TRIAL_*) | | | {used.length_scale_mm:g} | {used.error_std_mm:g} | "
        f"{used.shared_std_mm:g} | {used_ll:.0f} |",
    ]
    text = "\n".join(lines) + "\n"
    write_text_atomic(args.out, text)
    print(text)
    print(f"wrote {os.path.relpath(args.out)}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
