"""Damage maps: what the library's translations do on a robot broken in a
known way, so a robot that diagnoses its damage can walk with it at once.

A map names the modules that are broken, the move each translation of the
library and its repertoire makes when played again and again on that
robot (simulated in advance, `bsdrake.robustness.damage_mapping`), and the
library chosen by those moves: one translation per direction.  A library
file names its maps beside it:

    damage_maps: damage_maps.yaml     # in primitives.yaml, relative to it

and the maps file reads:

    source: ...                        # how the maps were made (free text)
    maps:
    - name: leg3_limp
      modules: [[3, 0], [3, 1], [3, 2], [3, 3], [3, 4], [3, 5]]   # (leg, module)
      library: [0a1b..-77c0.., ...]    # chromosome keys, one per direction
      moves:                           # chromosome key -> [dx_mm, dy_mm, yaw_deg]
        0a1b..-77c0..: [12.1, -0.4, 0.8]

A chromosome key is its robot states' hex strings joined by "-".

The file may also say which modules time out on the intact robot when
each translation is played again after itself (studies/experiments/intact_timeouts.py),
so the diagnosis does not take a module held by contact for a broken one:

    intact_timeouts:                   # chromosome key -> [[leg, module], ...]
      0a1b..-77c0..: [[0, 0]]
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path

import yaml

from bsdrake.core.errors import MISSING, ConfigError
from bsdrake.core.typed_yaml import read_yaml_mapping
from bsdrake.library.primitives import Primitive

MAP_KEYS = ("name", "modules", "library", "moves")


def chromosome_key(primitive: Primitive) -> str:
    return "-".join(primitive.chromosome)


@dataclasses.dataclass(frozen=True)
class DamageMap:
    """The moves of a library's translations on one broken robot."""

    name: str
    modules: tuple[tuple[int, int], ...]  # the broken modules, (leg, module)
    library: tuple[str, ...]  # the chosen translations' chromosome keys
    moves: dict[str, tuple[float, float, float]]  # chromosome key -> repeated move

    def to_yaml(self) -> dict:
        return {
            "name": self.name,
            "modules": [list(m) for m in self.modules],
            "library": list(self.library),
            "moves": {k: [float(v) for v in m] for k, m in self.moves.items()},
        }

    def is_one_whole_leg(self, modules_per_leg: int) -> bool:
        """Whether the map is of one whole leg limp: every module of one leg
        and no other (a one-leg map's moves were searched on that robot)."""
        legs = {leg for leg, _ in self.modules}
        return len(legs) == 1 and sorted(m for _, m in self.modules) == list(range(modules_per_leg))

    def priors(self, candidates: Sequence[Primitive]) -> tuple[list[tuple[float, float, float]], list[int]]:
        """Each candidate's move on this robot (its own where the map has
        none: the rotations) and the indices of the map's library among them."""
        keys = [chromosome_key(p) for p in candidates]
        moves = [
            self.moves.get(k, (p.dx_mm, p.dy_mm, p.yaw_deg)) for k, p in zip(keys, candidates, strict=True)
        ]
        library = [keys.index(k) for k in self.library if k in keys]
        library += [i for i, p in enumerate(candidates) if p.rotation]
        return moves, library


@dataclasses.dataclass(frozen=True)
class DamageMaps(Sequence):
    """A maps file: its maps (the sequence) and the intact robot's timeouts
    per translation (chromosome key -> the (leg, module) that time out)."""

    maps: tuple[DamageMap, ...] = ()
    intact_timeouts: dict[str, tuple[tuple[int, int], ...]] = dataclasses.field(default_factory=dict)

    def __getitem__(self, index):
        return self.maps[index]

    def __len__(self) -> int:
        return len(self.maps)


def damage_maps_yaml(maps: Sequence[DamageMap], header: dict | None = None) -> str:
    return yaml.safe_dump({**(header or {}), "maps": [m.to_yaml() for m in maps]}, sort_keys=False)


def _move(value, source: str, key: str) -> tuple[float, float, float]:
    ok = isinstance(value, list) and len(value) == 3
    ok = ok and all(
        not isinstance(v, bool) and isinstance(v, int | float) and math.isfinite(v) for v in value
    )
    if not ok:
        raise ConfigError(source, key, value, "expected [dx_mm, dy_mm, yaw_deg], finite numbers")
    return float(value[0]), float(value[1]), float(value[2])


def named_damage(
    item, source: str, where: str, keys: Sequence[str], legs: int, modules_per_leg: int
) -> tuple[str, tuple[tuple[int, int], ...]]:
    """The name and broken modules of one entry of a list of damages (a maps
    file's, a library's `damaged_maps:`), with exactly `keys`, checked."""
    if not isinstance(item, dict):
        raise ConfigError(source, where, item, "expected a mapping")
    for key in item:
        if key not in keys:
            raise ConfigError(source, f"{where}.{key}", item[key], f"unknown key (known: {', '.join(keys)})")
    for key in keys:
        if key not in item:
            raise ConfigError(source, f"{where}.{key}", MISSING, "missing")
    name, modules = item["name"], item["modules"]
    if not isinstance(name, str) or not name:
        raise ConfigError(source, f"{where}.name", name, "expected a name")
    if not isinstance(modules, list) or not modules:
        raise ConfigError(source, f"{where}.modules", modules, "expected a non-empty list of [leg, module]")
    return name, parse_modules(modules, source, f"{where}.modules", legs, modules_per_leg)


def _map(item, source: str, where: str, legs: int, modules_per_leg: int) -> DamageMap:
    name, broken = named_damage(item, source, where, MAP_KEYS, legs, modules_per_leg)
    library, moves = item["library"], item["moves"]
    if not isinstance(moves, dict) or not moves:
        raise ConfigError(source, f"{where}.moves", moves, "expected a mapping of chromosome key to move")
    parsed = {str(k): _move(v, source, f"{where}.moves.{k}") for k, v in moves.items()}
    if not isinstance(library, list) or not library:
        raise ConfigError(source, f"{where}.library", library, "expected a non-empty list of chromosome keys")
    for j, k in enumerate(library):
        if k not in parsed:
            raise ConfigError(source, f"{where}.library[{j}]", k, "not among the map's moves")
    return DamageMap(name, broken, tuple(library), parsed)


def parse_modules(
    value, source: str, key: str, legs: int, modules_per_leg: int
) -> tuple[tuple[int, int], ...]:
    """A list of [leg, module], checked."""
    if not isinstance(value, list):
        raise ConfigError(source, key, value, "expected a list of [leg, module]")
    out = []
    for j, m in enumerate(value):
        ok = isinstance(m, list) and len(m) == 2 and all(type(v) is int for v in m)
        if not ok or not (0 <= m[0] < legs and 0 <= m[1] < modules_per_leg):
            raise ConfigError(
                source, f"{key}[{j}]", m, f"expected [leg 0..{legs - 1}, module 0..{modules_per_leg - 1}]"
            )
        out.append((m[0], m[1]))
    return tuple(out)


def load_damage_maps(path: Path | str, legs: int = 5, modules_per_leg: int = 6) -> DamageMaps:
    """Read and check a maps file; errors name the file, key and value."""
    source = str(path)
    data = read_yaml_mapping(Path(path))
    for key in data:
        if key not in ("source", "maps", "intact_timeouts"):
            raise ConfigError(
                source, str(key), data[key], "unknown key (known: source, maps, intact_timeouts)"
            )
    items = data.get("maps", MISSING)
    if not isinstance(items, list) or not items:
        raise ConfigError(source, "maps", items, "expected a non-empty list of damage maps")
    maps = [_map(item, source, f"maps[{i}]", legs, modules_per_leg) for i, item in enumerate(items)]
    names = [m.name for m in maps]
    for i, name in enumerate(names):
        if names.index(name) != i:
            raise ConfigError(source, f"maps[{i}].name", name, "a map name given twice")
    timeouts = data.get("intact_timeouts", {})
    if not isinstance(timeouts, dict):
        raise ConfigError(
            source, "intact_timeouts", timeouts, "expected a mapping of chromosome key to modules"
        )
    intact = {
        str(k): parse_modules(v, source, f"intact_timeouts.{k}", legs, modules_per_leg)
        for k, v in timeouts.items()
    }
    return DamageMaps(tuple(maps), intact)


def merged_damage_maps(paths: Sequence[Path | str], legs: int = 5, modules_per_leg: int = 6) -> DamageMaps:
    """The maps of the files, each checked, and their intact timeouts; of two
    maps with one name, or two timeouts of one translation, the first file's."""
    maps: dict[str, DamageMap] = {}
    timeouts: dict[str, tuple[tuple[int, int], ...]] = {}
    for path in paths:
        loaded = load_damage_maps(path, legs, modules_per_leg)
        for m in loaded:
            maps.setdefault(m.name, m)
        for key, modules in loaded.intact_timeouts.items():
            timeouts.setdefault(key, modules)
    return DamageMaps(tuple(maps.values()), timeouts)


def library_damage_maps(library: Path | str, legs: int = 5, modules_per_leg: int = 6) -> DamageMaps:
    """The maps a library file names (`damage_maps:`, relative to it); none if it names none."""
    source = str(library)
    name = read_yaml_mapping(Path(library)).get("damage_maps")
    if name is None:
        return DamageMaps()
    path = Path(library).parent / str(name)
    if not isinstance(name, str) or not path.is_file():
        raise ConfigError(source, "damage_maps", name, f"no such maps file ({path})")
    return load_damage_maps(path, legs, modules_per_leg)
