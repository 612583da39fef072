"""The direction-selection rule of paper section 4 (Fig. 5), one pure function.

At a decision point the robot is back at HOME.  For each primitive, predict
the next centre position (its measured displacement, turned into the
robot's current heading); keep those that advance along the path (the
direction of travel); pick the one whose predicted position deviates least
from the path.  Stop at the path's end, or when nothing advances.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence

import numpy as np

from bsdrake import portable_math
from bsdrake.library import Primitive
from bsdrake.paths import PathSpec

# A primitive must advance at least this far along the path to count [m].
MIN_ADVANCE_M = 1e-4


@dataclasses.dataclass(frozen=True)
class Decision:
    """The outcome of one decision point."""

    index: int | None  # chosen primitive, or None to stop
    reason: str  # "advance", "reached", "no_primitive_advances", "max_primitives"
    predicted_xy: tuple[float, float] | None = None
    deviation_m: float | None = None


def predicted_position(xy, heading_rad: float, primitive: Primitive) -> np.ndarray:
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    d = np.array([primitive.dx_mm, primitive.dy_mm]) / 1000.0
    return np.asarray(xy, dtype=float) + np.array([c * d[0] - s * d[1], s * d[0] + c * d[1]])


def choose_primitive(
    xy, heading_rad: float, path: PathSpec, primitives: Sequence[Primitive], steps_taken: int = 0
) -> Decision:
    """Pick the next primitive (Fig. 5), or say why the robot stops."""
    if portable_math.norm2(np.asarray(xy) - path.end) <= path.end_tolerance_m:
        return Decision(None, "reached")
    if steps_taken >= path.max_primitives:
        return Decision(None, "max_primitives")
    s_now, _ = path.project(xy)
    best: Decision | None = None
    for i, primitive in enumerate(primitives):
        p = predicted_position(xy, heading_rad, primitive)
        s_next, deviation = path.project(p)
        if s_next - s_now < MIN_ADVANCE_M:
            continue  # does not advance in the direction of travel
        if best is None or deviation < best.deviation_m:
            best = Decision(i, "advance", (float(p[0]), float(p[1])), deviation)
    return best or Decision(None, "no_primitive_advances")
