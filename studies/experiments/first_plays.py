"""Where the recovery rule's runs leave the 15 mm corridor: at a primitive's first play.

Usage: python studies/experiments/first_plays.py [--folders DIR ...] [--kernel-deg D] [--out FILE]

Reads robustness runs (no simulation; runs are not committed: make a
folder's again with `python studies/reproduce.py --folders DIR --sample 0
--write`): each folder's robust+recovery runs, their decisions (the true pose at every decision
point) and the library they name.  Every step is classed by what the rule
knew of it when it chose it:

- a *first play*: the primitive had not been played in this run; the rule
  predicted its landing with its prior move (the library's, or a damage
  map's once one is diagnosed);
- a *new pair*: the primitive had been played, but not after this one;
- a *known pair*: both had been played in this order before.

It prints, and writes to --out: for the runs that are not ok, the class of
the step whose end first left the corridor; for the runs without pose
noise, how far each class of step landed from what was known of it (a
first play from its prior, a new pair from the primitive's mean move so
far, a known pair from that pair's mean); and how well a first play would
be predicted by carrying the errors of the primitives tried so far to it,
weighted by how close their directions are (the Gaussian process of
Intelligent Trial and Error with a kernel over directions; ``--kernel-deg``
is its width), or by scaling its prior move by how far the moves so far
went along theirs (a *stride*: a damaged robot's moves fall short); and
how a first play's error splits along its prior move and across it.
"""

from __future__ import annotations

import argparse
import dataclasses
import math
import sys
from collections.abc import Sequence
from pathlib import Path

import numpy as np

from bsdrake.cli.main import report_errors
from bsdrake.core.atomic import write_text_atomic
from bsdrake.core.errors import UserError
from bsdrake.core.json_files import read_json_object
from bsdrake.core.planar import move_in_frame
from bsdrake.following.paths import load_path
from bsdrake.library.damage_maps import library_damage_maps
from bsdrake.library.primitives import load_library, load_repertoire
from bsdrake.robustness.runner import STEP_END_TOLERANCE_MM, is_ok, stored_runs

HERE = Path(__file__).resolve().parents[1]  # studies/
ROOT = HERE.parent
RESULTS = HERE / "results" / "robustness"
HELD_OUT = ("holdout", "holdout2", "holdout3", "holdout4", "holdout5", "holdout6", "holdout8")
CONTROLLER = "robust+recovery"
NOISE_KEYS = ("pose_noise_mm", "heading_noise_deg")
KINDS = ("first play", "new pair", "known pair")
# A step that lands this far from what was known of it is a surprise [mm].
SURPRISE_MM = 10.0
# The kernel's prior weight: the errors of this many tried primitives in the
# very direction count as much as the prior (a ridge toward it).
KERNEL_PRIOR_WEIGHT = 1.0
# The stride's: it is shrunk toward 1 by this many observations of 1 ...
STRIDE_PRIOR_WEIGHT = 1.0
# ... over the moves whose prior is at least this long [mm] (not the turns).
STRIDE_MIN_MM = 5.0


@dataclasses.dataclass(frozen=True)
class Step:
    """One primitive played on a path: what the rule knew and what it did."""

    index: int
    previous: int | None
    kind: str  # one of KINDS
    prior: tuple[float, float]  # the move the rule expected of a first play [mm]
    move: tuple[float, float]  # the move it made, in the frame of the step's start [mm]
    end_mm: float  # the step end's distance from the path [mm]


def is_noisy(scenario: dict) -> bool:
    """Whether a world's scenario measures the pose or the heading with noise."""
    sensing = scenario.get("sensing", {})
    return any(sensing.get(k, 0.0) > 0.0 for k in NOISE_KEYS)


def classified(indices: Sequence[int]) -> list[str]:
    """Each step's class (KINDS) from the primitives played, in order."""
    played: set[int] = set()
    pairs: set[tuple[int | None, int]] = set()
    kinds, previous = [], None
    for i in indices:
        kinds.append(
            "first play" if i not in played else "new pair" if (previous, i) not in pairs else "known pair"
        )
        played.add(i)
        pairs.add((previous, i))
        previous = i
    return kinds


def first_breach(steps: Sequence[Step], tolerance_mm: float = STEP_END_TOLERANCE_MM) -> Step | None:
    """The first step whose end lies beyond `tolerance_mm` of the path, if any."""
    return next((s for s in steps if s.end_mm > tolerance_mm), None)


def surprises(steps: Sequence[Step]) -> list[tuple[str, float]]:
    """Each step's class and how far it landed from what was known of it [mm]:
    a first play from its prior, a new pair from the primitive's mean move
    so far, a known pair from that pair's mean move so far."""
    by_primitive: dict[int, list[tuple[float, float]]] = {}
    by_pair: dict[tuple[int | None, int], list[tuple[float, float]]] = {}
    out = []
    for s in steps:
        if s.kind == "first play":
            known = s.prior
        else:
            mine = by_pair[(s.previous, s.index)] if s.kind == "known pair" else by_primitive[s.index]
            known = tuple(np.mean(mine, axis=0))
        out.append((s.kind, math.hypot(s.move[0] - known[0], s.move[1] - known[1])))
        by_primitive.setdefault(s.index, []).append(s.move)
        by_pair.setdefault((s.previous, s.index), []).append(s.move)
    return out


def kernel_errors(
    steps: Sequence[Step], directions_deg: Sequence[float], width_deg: float
) -> list[tuple[float, float]]:
    """For each first play after the first step: its error from the prior, and
    from the prior plus the tried primitives' mean errors weighted by
    exp(-d^2 / 2 width^2), d the angle between their prior directions."""
    tried: dict[int, list[np.ndarray]] = {}
    out = []
    for k, s in enumerate(steps):
        error = np.subtract(s.move, s.prior)
        if s.kind == "first play" and k > 0:
            js = list(tried)
            d = np.array(
                [abs(math.remainder(directions_deg[s.index] - directions_deg[j], 360.0)) for j in js]
            )
            w = np.exp(-0.5 * (d / width_deg) ** 2)
            mean_errors = np.array([np.mean(tried[j], axis=0) for j in js])
            carried = (w[:, None] * mean_errors).sum(axis=0) / (w.sum() + KERNEL_PRIOR_WEIGHT)
            out.append((float(np.linalg.norm(error)), float(np.linalg.norm(error - carried))))
        tried.setdefault(s.index, []).append(error)
    return out


def stride_errors(steps: Sequence[Step]) -> list[tuple[float, float, float, float]]:
    """For each first play after the first step whose prior is a translation:
    its error from the prior; from the prior scaled by the stride, the mean
    fraction of their prior moves that the steps so far advanced along them
    (shrunk toward 1 by STRIDE_PRIOR_WEIGHT); and its error from the prior
    along the prior move and across it [mm]."""
    fractions: list[float] = []
    out = []
    for k, s in enumerate(steps):
        prior, move = np.asarray(s.prior), np.asarray(s.move)
        length = float(np.linalg.norm(prior))
        if length < STRIDE_MIN_MM:
            continue
        along = prior / length
        if s.kind == "first play" and k > 0:
            stride = (sum(fractions) + STRIDE_PRIOR_WEIGHT) / (len(fractions) + STRIDE_PRIOR_WEIGHT)
            error = move - prior
            out.append(
                (
                    float(np.linalg.norm(error)),
                    float(np.linalg.norm(move - stride * prior)),
                    float(error @ along),
                    float(error @ np.array([-along[1], along[0]])),
                )
            )
        fractions.append(float(move @ along) / length)
    return out


class Priors:
    """The moves a library file's translations are expected to make: on the
    intact robot, or under each of its damage maps."""

    def __init__(self, library: Path):
        primitives = [*load_library(library), *load_repertoire(library)]
        self.nominal = [(p.dx_mm, p.dy_mm) for p in primitives]
        # Each map's move per primitive, as the recovery rule takes them (DamageMap.priors).
        self.mapped = {
            m.name: [(float(dx), float(dy)) for dx, dy, _ in m.priors(primitives)[0]]
            for m in library_damage_maps(library)
        }
        self.directions_deg = [math.degrees(math.atan2(dy, dx)) for dx, dy in self.nominal]

    def of(self, index: int, damage_map: str | None) -> tuple[float, float]:
        if not damage_map:
            return self.nominal[index]
        if damage_map not in self.mapped:
            raise UserError(f"a run walked with damage map {damage_map!r}, which its library does not name")
        return self.mapped[damage_map][index]


def steps_of(run: dict, path_file: str, priors: Priors) -> list[Step]:
    """A stored run's steps, each classed by what the rule knew of it."""
    decisions = run["decisions"]
    path = load_path(path_file)
    ends = path.cross_track_mm(np.array([[d["x_m"], d["y_m"]] for d in decisions]))
    played = [k for k in range(len(decisions) - 1) if decisions[k]["index"] is not None]
    indices = [int(decisions[k]["index"]) for k in played]
    steps = []
    for k, i, kind, previous in zip(played, indices, classified(indices), [None, *indices[:-1]], strict=True):
        a, b = decisions[k], decisions[k + 1]
        move = move_in_frame((a["x_m"], a["y_m"], a["heading_rad"]), (b["x_m"], b["y_m"], b["heading_rad"]))
        steps.append(Step(i, previous, kind, priors.of(i, a["damage_map"]), move[:2], float(ends[k + 1])))
    return steps


def runs_of(folder: Path) -> list[tuple[dict, list[Step], bool, Priors]]:
    """Each stored run of a folder's robust+recovery runs: its result, its
    steps, whether its world measures poses with noise, and its library's priors."""
    out, cache = [], {}
    for file, (path_file, library, _, scenario) in stored_runs(folder / CONTROLLER, ROOT):
        if not file.exists():
            raise UserError(
                f"{folder / CONTROLLER}: its runs are not committed; make them with "
                f"`python studies/reproduce.py --folders {folder} --sample 0 --write`"
            )
        if library not in cache:
            cache[library] = Priors(Path(library))
        run = read_json_object(file)
        noisy = is_noisy(scenario)
        out.append((run["result"], steps_of(run, path_file, cache[library]), noisy, cache[library]))
    return out


def report(folders: Sequence[Path], width_deg: float) -> str:
    runs = [r for f in folders for r in runs_of(f)]
    breaches = {(k, noisy): 0 for k in KINDS for noisy in (False, True)}
    failed = 0
    for result, steps, noisy, _ in runs:
        ok = is_ok(result)
        step = None if ok else first_breach(steps)
        failed += not ok
        if step is not None:
            breaches[(step.kind, noisy)] += 1
    named = ", ".join(f.name for f in folders)
    lines = [
        "### Where the recovery rule leaves the corridor",
        "",
        f"The {CONTROLLER} runs of {named}: {len(runs)} runs, {failed} not ok. "
        f"The step whose end first lay beyond {STEP_END_TOLERANCE_MM:g} mm, by what the rule knew of it:",
        "",
        "| step | runs without pose noise | with pose noise |",
        "| --- | ---: | ---: |",
        *(f"| {k} | {breaches[(k, False)]} | {breaches[(k, True)]} |" for k in KINDS),
        "",
        "Every step of the runs without pose noise: how far it landed from what was known of it "
        "(a first play from its prior move, a new pair from the primitive's mean move so far, a known "
        "pair from the pair's):",
        "",
        f"| step | steps | median mm | beyond {SURPRISE_MM:g} mm |",
        "| --- | ---: | ---: | ---: |",
    ]
    quiet = [e for _, steps, noisy, _ in runs if not noisy for e in surprises(steps)]
    for k in KINDS:
        errors = np.array([e for kind, e in quiet if kind == k])
        if len(errors):
            lines.append(
                f"| {k} | {len(errors)} | {np.median(errors):.1f} | {np.mean(errors > SURPRISE_MM):.0%} |"
            )
    pairs = np.array(
        [
            e
            for _, steps, noisy, p in runs
            if not noisy
            for e in kernel_errors(steps, p.directions_deg, width_deg)
        ]
    )
    if len(pairs):
        rms = np.sqrt(np.mean(pairs**2, axis=0))
        beyond = np.mean(pairs > SURPRISE_MM, axis=0)
        lines += [
            "",
            f"The same runs' first plays after the first step ({len(pairs)}), predicted with the prior "
            f"move, and with the tried primitives' errors carried to it by a kernel over directions "
            f"({width_deg:g}°):",
            "",
            f"| prediction | rms error mm | beyond {SURPRISE_MM:g} mm |",
            "| --- | ---: | ---: |",
            f"| prior | {rms[0]:.1f} | {beyond[0]:.0%} |",
            f"| prior + kernel | {rms[1]:.1f} | {beyond[1]:.0%} |",
        ]
    strides = np.array([e for _, steps, noisy, _ in runs if not noisy for e in stride_errors(steps)])
    if len(strides):
        rms = np.sqrt(np.mean(strides[:, :2] ** 2, axis=0))
        beyond = np.mean(strides[:, :2] > SURPRISE_MM, axis=0)
        big = strides[strides[:, 0] > SURPRISE_MM]
        lines += [
            "",
            f"The first plays after the first step of a translation ({len(strides)}), predicted with the "
            f"prior move, and with the prior scaled by the stride (the mean fraction of their prior moves "
            f"that the steps so far advanced along them):",
            "",
            f"| prediction | rms error mm | beyond {SURPRISE_MM:g} mm |",
            "| --- | ---: | ---: |",
            f"| prior | {rms[0]:.1f} | {beyond[0]:.0%} |",
            f"| prior x stride | {rms[1]:.1f} | {beyond[1]:.0%} |",
            "",
            f"Their errors from the prior, along the prior move and across it (rms mm); of the "
            f"{len(big)} beyond {SURPRISE_MM:g} mm, {np.mean(big[:, 2] < 0):.0%} fall short along it:",
            "",
            "| first plays | along | across |",
            "| --- | ---: | ---: |",
            *(
                f"| {name} | {np.sqrt(np.mean(e[:, 2] ** 2)):.1f} | {np.sqrt(np.mean(e[:, 3] ** 2)):.1f} |"
                for name, e in (("all", strides), (f"beyond {SURPRISE_MM:g} mm", big))
            ),
        ]
    return "\n".join(lines) + "\n"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--folders", nargs="+", type=Path, help="robustness folders (default: the six held-out)"
    )
    parser.add_argument("--kernel-deg", type=float, default=30.0, help="the kernel's width over directions")
    parser.add_argument("--out", type=Path, help="also write the tables here")
    args = parser.parse_args(argv)
    if not args.kernel_deg > 0:
        raise UserError(f"--kernel-deg: {args.kernel_deg}: must be positive")
    folders = args.folders or [RESULTS / name for name in HELD_OUT]
    for f in folders:
        if not (f / CONTROLLER / "robustness.json").is_file():
            raise UserError(f"{f}: no {CONTROLLER}/robustness.json (not a robustness study's folder)")
    text = report(folders, args.kernel_deg)
    print(text, end="")
    if args.out:
        write_text_atomic(args.out, text)
    return 0


if __name__ == "__main__":
    sys.exit(report_errors(lambda: main(), prog="first_plays.py"))
