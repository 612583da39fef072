"""Damage maps built by simulation (bsdrake.library.damage_maps).

For a damage (a set of faults, e.g. a limp leg) and a few worlds of varied
physics, every translation of a library and its repertoire is played
repeated on the robot so damaged (`reach.played_moves`); its map move is
the mean of its repeated moves over the worlds.  Per direction the map's
library is the translation whose worst-case advance over the worlds is
longest among those whose every move ends within a lateral tolerance of
that direction and turns at most MAX_YAW_DEG: chosen robustly, as the
robust library is, and for staying on the line as much as for speed (a
bold step that lands off the path costs a path more than it gains).
"""

from __future__ import annotations

import dataclasses
import itertools
from collections.abc import Sequence

import numpy as np

from bsdrake.core.scenario import scenario_from_dict
from bsdrake.library.damage_maps import DamageMap, chromosome_key
from bsdrake.library.primitives import Primitive
from bsdrake.robustness.reach import along_across, furthest_within
from bsdrake.robustness.worlds import World

# The lateral tolerance a map's library is chosen within, doubled until a
# translation meets it (reach.furthest_within) [mm].
LATERAL_MM = 5.0
# A map's library turns at most this much per step, in every world [deg].
MAX_YAW_DEG = 3.0


@dataclasses.dataclass(frozen=True)
class Damage:
    """A damage to map: a name and the faults that make it (scenario `faults:`)."""

    name: str
    faults: tuple[dict, ...]

    def modules(self, modules_per_leg: int) -> tuple[tuple[int, int], ...]:
        out = []
        for f in self.faults:
            ms = range(modules_per_leg) if f["module"] == "all" else [f["module"]]
            out += [(f["leg"], m) for m in ms]
        return tuple(sorted(set(out)))


def limp_leg_damages(legs: int, pairs: bool = True) -> list[Damage]:
    """Each leg limp and, with `pairs`, each two legs limp."""
    out = [Damage(f"leg{leg}_limp", ({"leg": leg, "module": "all", "mode": "limp"},)) for leg in range(legs)]
    if pairs:
        for a, b in itertools.combinations(range(legs), 2):
            faults = tuple({"leg": leg, "module": "all", "mode": "limp"} for leg in (a, b))
            out.append(Damage(f"legs_{a}_and_{b}_limp", faults))
    return out


def base_module_damages(legs: int) -> list[Damage]:
    """Each leg's base module limp.  The diagnosis sees a limp and a weak
    base module alike (it times out, the rest of the leg does not), so one
    map serves both; limp is the worse of the two."""
    limp_base = [{"leg": leg, "module": 0, "mode": "limp"} for leg in range(legs)]
    return [Damage(f"leg{f['leg']}_base_limp", (f,)) for f in limp_base]


def repeated_timeouts_task(evaluator, program: Sequence[str]) -> list[int]:
    """Per module, the steps that timed out with it unsettled when the hex
    `program` is played a second time after itself (the diagnosis's view of
    a repeated primitive, `Evaluator.unsettled_modules`)."""
    from bsdrake.library.chaining import chain_task

    chain_task(evaluator, [program, program])
    return [int(v) for v in evaluator.unsettled_modules()]


def damaged_world(world: World, damage: Damage) -> World:
    """`world` with its own faults replaced by `damage`'s (checked as a scenario)."""
    scenario = {**world.scenario, "faults": [dict(f) for f in damage.faults]}
    scenario_from_dict(scenario, f"<world {world.name} with {damage.name}>")
    return World(f"{world.name}+{damage.name}", scenario, world.kind)


def damage_map(
    damage: Damage,
    modules_per_leg: int,
    library: Sequence[Primitive],
    translations: Sequence[Primitive],
    moves_per_world: Sequence[Sequence[Sequence[float]]],
) -> DamageMap:
    """The map of `damage` from each translation's repeated move in each world
    (`moves_per_world[w][i]`, `translations` in that order); its library
    has one translation per direction of `library`'s translations."""
    moves = np.asarray(moves_per_world, dtype=float)  # (worlds, translations, 3)
    if moves.shape[1:] != (len(translations), 3):
        raise ValueError("one repeated move per translation in every world")
    chosen: list[str] = []
    for p in library:
        if p.rotation:
            continue
        options = []
        for i, q in enumerate(translations):
            parts = [along_across(m, p.direction_deg) for m in moves[:, i]]
            if float(np.abs(moves[:, i, 2]).max()) <= MAX_YAW_DEG:
                worst_across = max(parts, key=lambda a: abs(a[1]))[1]
                options.append((min(a for a, _ in parts), worst_across, chromosome_key(q)))
        best = furthest_within(options, LATERAL_MM)
        if best is not None and best not in chosen:
            chosen.append(best)
    if not chosen:
        raise ValueError(f"no translation advances on a robot with {damage.name}")
    mean = moves.mean(axis=0)
    return DamageMap(
        damage.name,
        damage.modules(modules_per_leg),
        tuple(chosen),
        {chromosome_key(q): tuple(float(v) for v in mean[i]) for i, q in enumerate(translations)},
    )
