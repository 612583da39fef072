"""How far primitives step in a world, and a library chosen again by it.

A primitive's *repeated move* in a world is what it does played again and
again: it is played PLAYS times in a row from the initial posture, and its
moves after the first (each from the posture it left itself) are averaged.
Its *reach* along a direction of travel is the longest mean advance per step
of one primitive repeated, or of two played in turn (the zig-zag by which a
library's 8 directions walk the ones between them), whose mean move ends
within a lateral tolerance of that direction and each single move within
STEP_LATERAL_MM.

A library chosen again in a world (`rechosen_library`) takes, for each of a
library's directions, the translation of the library or its repertoire
whose repeated move advances furthest along it: what a robot that knew its
damage, and had simulated it, would walk with.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from typing import TypeVar

import numpy as np

from bsdrake.library.chaining import chain_task
from bsdrake.library.primitives import Primitive

T = TypeVar("T")
PLAYS = 3
# In a zig-zag each single move must end within this of the direction [mm]
# (the robustness study's step-end tolerance).
STEP_LATERAL_MM = 15.0


def played_moves(backend, primitives: Sequence[Primitive]) -> tuple[list[list[float]], list[list[float]]]:
    """Each primitive's first move and repeated move [dx_mm, dy_mm, yaw_deg] in the backend's world."""
    plays = backend.map(chain_task, [([list(p.chromosome)] * PLAYS,) for p in primitives])
    first = [list(m["moves"][0]) for m in plays]
    repeated = [[float(v) for v in np.mean(m["moves"][1:], axis=0)] for m in plays]
    return first, repeated


def along_across(move: Sequence[float], direction_deg: float) -> tuple[float, float]:
    c, s = math.cos(math.radians(direction_deg)), math.sin(math.radians(direction_deg))
    return move[0] * c + move[1] * s, -move[0] * s + move[1] * c


def reach(moves: Sequence[Sequence[float]], direction_deg: float, lateral_mm: float) -> float:
    """The longest mean advance per step along `direction_deg` [mm] of one of
    `moves` repeated or two in turn (see the module's docstring); 0 if none advances."""
    parts = [along_across(m, direction_deg) for m in moves]
    usable = [p for p in parts if abs(p[1]) <= STEP_LATERAL_MM]
    best = 0.0
    for i, (along_a, across_a) in enumerate(usable):
        for along_b, across_b in usable[i:]:
            if abs(across_a + across_b) / 2 <= lateral_mm:
                best = max(best, (along_a + along_b) / 2)
    return best


def furthest_within(options: Sequence[tuple[float, float, T]], lateral_mm: float) -> T | None:
    """The item of the (along, across, item) options that advances furthest
    (the first of equals) with |across| within `lateral_mm`, the tolerance
    doubled until one does, up to STEP_LATERAL_MM; None if none does."""
    tolerance = lateral_mm
    while tolerance <= STEP_LATERAL_MM:
        fits = [o for o in options if o[0] > 0 and abs(o[1]) <= tolerance]
        if fits:
            return max(fits, key=lambda o: o[0])[2]
        tolerance *= 2
    return None


def rechosen_library(
    library: Sequence[Primitive],
    repertoire: Sequence[Primitive],
    repeated: Sequence[Sequence[float]],
    lateral_mm: float,
) -> tuple[list[Primitive], list[Primitive]]:
    """The library's translations chosen again among the library's and the
    repertoire's translations (`repeated`: their repeated moves, in that
    order): per direction, the one whose repeated move advances furthest
    along it within `lateral_mm` (the tolerance doubled until one does, up to
    STEP_LATERAL_MM), with its repeated move as its move.  The rotations are
    kept; the rest become the repertoire, with their repeated moves."""
    translations = [p for p in [*library, *repertoire] if not p.rotation]
    if len(translations) != len(repeated):
        raise ValueError("one repeated move per translation of the library and the repertoire")
    moved = [
        dataclasses.replace(p, dx_mm=m[0], dy_mm=m[1], yaw_deg=m[2], from_initial=None)
        for p, m in zip(translations, repeated, strict=True)
    ]
    chosen: list[Primitive] = []
    for p in library:
        if p.rotation:
            continue
        options = [(*along_across((q.dx_mm, q.dy_mm), p.direction_deg), q) for q in moved]
        best = furthest_within(options, lateral_mm)
        if best is None:
            raise ValueError(f"no translation advances along {p.direction_deg:g} deg in this world")
        chosen.append(dataclasses.replace(best, direction_deg=p.direction_deg, rank=None))
    taken = {q.chromosome for q in chosen}
    rest = [q for q in moved if q.chromosome not in taken]
    return chosen + [p for p in library if p.rotation], rest
