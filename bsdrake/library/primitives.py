"""The primitive library: the evolved movements a path follower chains.

A library is a YAML file (`primitives.yaml`, written by `bsdrake table2`):

    primitives:
    - kind: translation          # or rotation
      direction_deg: 90.0        # a translation's direction (rotation: ccw or cw instead)
      chromosome: [52162442d0cc7fbd485943b7378a3e]
      dx_mm: -0.77               # its move from the initial posture, in the
      dy_mm: 19.84               #   robot's frame at the start [mm] ...
      yaw_deg: -0.81             # ... and its change of heading [deg]
      fitness: 6.18              # where it came from (optional):
      rank: 0                    #   its place among the run's candidates by F (0 = best)
      run: direction_090         #   its run folder, beside the library file
      from_initial: {dx_mm: -0.77, dy_mm: 19.84, yaw_deg: -0.81}   # optional: the move
                                 #   from the pristine posture, when the move above is
                                 #   the one measured chained (bsdrake.library.builder)
      swing_mm: 4.2              # optional: its in-step swing (a map of moves' cells)

A library of only some directions is fine: the selector uses what it has.
A library made on another robot than the default says so at the top:

    scenario: {robot: {leg_bumpers: true}}   # keys of a scenario file
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Sequence
from pathlib import Path

import yaml

from bsdrake.core.errors import MISSING, ConfigError
from bsdrake.core.typed_yaml import read_yaml_mapping
from bsdrake.evaluation.goals import ROTATIONS, Goal, Rotation, Translation

KINDS = ("translation", "rotation")


@dataclasses.dataclass(frozen=True)
class Primitive:
    """One evolved movement: its chromosome and what it measurably does."""

    direction_deg: float | None
    chromosome: tuple[str, ...]
    dx_mm: float
    dy_mm: float
    yaw_deg: float
    rotation: str | None = None
    fitness: float | None = None
    rank: int | None = None
    run: str | None = None
    # The move from the pristine initial posture (dx_mm, dy_mm, yaw_deg), when
    # dx_mm, dy_mm, yaw_deg above are the move measured chained.
    from_initial: tuple[float, float, float] | None = None
    # The in-step swing [mm] (d_swing of the fitness), where measured (the map of moves').
    swing_mm: float | None = None

    @property
    def kind(self) -> str:
        return "rotation" if self.rotation else "translation"

    @property
    def goal(self) -> Goal:
        return Rotation(self.rotation) if self.rotation else Translation(self.direction_deg)

    @property
    def name(self) -> str:
        """A short label: "90" for a translation, "ccw" for a rotation."""
        return self.rotation if self.rotation else f"{self.direction_deg:g}"

    def to_yaml(self) -> dict:
        entry: dict = {"kind": self.kind}
        if self.rotation:
            entry["rotation"] = self.rotation
        else:
            entry["direction_deg"] = float(self.direction_deg)
        entry |= {
            "chromosome": list(self.chromosome),
            "dx_mm": self.dx_mm,
            "dy_mm": self.dy_mm,
            "yaw_deg": self.yaw_deg,
        }
        for key in ("fitness", "rank", "run"):
            if getattr(self, key) is not None:
                entry[key] = getattr(self, key)
        if self.from_initial is not None:
            entry["from_initial"] = dict(zip(("dx_mm", "dy_mm", "yaw_deg"), self.from_initial, strict=True))
        if self.swing_mm is not None:
            entry["swing_mm"] = self.swing_mm
        return entry


def primitive_from_record(record: dict, rank: int | None = None, run: str | None = None) -> Primitive:
    """A library entry from an evaluation record (evaluations.jsonl, best.json)."""
    return Primitive(
        direction_deg=record.get("direction_deg"),
        chromosome=tuple(record["chromosome"]),
        dx_mm=record["dx_mm"],
        dy_mm=record["dy_mm"],
        yaw_deg=record["yaw_deg"],
        rotation=record.get("rotation"),
        fitness=record["fitness"],
        rank=rank,
        run=run,
    )


def library_yaml(
    primitives: Sequence[Primitive], header: dict | None = None, repertoire: Sequence[Primitive] = ()
) -> str:
    data = {**(header or {}), "primitives": [p.to_yaml() for p in primitives]}
    if repertoire:
        data["repertoire"] = [p.to_yaml() for p in repertoire]
    return yaml.safe_dump(data, sort_keys=False)


def _finite(item: dict, key: str, source: str, where: str) -> float:
    if key not in item:
        raise ConfigError(source, f"{where}.{key}", MISSING, "missing")
    value = item[key]
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise ConfigError(source, f"{where}.{key}", value, "expected a finite number")
    return float(value)


def _entry(item, source: str, where: str) -> Primitive:
    if not isinstance(item, dict):
        raise ConfigError(source, where, item, "expected a mapping")
    known = {
        "kind",
        "direction_deg",
        "rotation",
        "chromosome",
        "dx_mm",
        "dy_mm",
        "yaw_deg",
        "fitness",
        "rank",
        "run",
        "from_initial",
        "swing_mm",
        "transitions",
        "sim_time_s",
    }
    for key in item:
        if key not in known:
            raise ConfigError(
                source, f"{where}.{key}", item[key], f"unknown key (known: {', '.join(sorted(known))})"
            )
    kind = item.get("kind", "rotation" if "rotation" in item else "translation")
    if kind not in KINDS:
        raise ConfigError(source, f"{where}.kind", kind, "must be translation or rotation")
    direction, rotation = None, None
    if kind == "rotation":
        rotation = item.get("rotation", MISSING)
        if rotation not in ROTATIONS:
            raise ConfigError(source, f"{where}.rotation", rotation, "must be ccw or cw")
    else:
        direction = _finite(item, "direction_deg", source, where)
    chromosome = item.get("chromosome", MISSING)
    if isinstance(chromosome, str):
        chromosome = [chromosome]
    if not isinstance(chromosome, list) or not chromosome or not all(isinstance(h, str) for h in chromosome):
        raise ConfigError(
            source, f"{where}.chromosome", chromosome, "expected a list of robot states (hex strings)"
        )
    fitness = _finite(item, "fitness", source, where) if "fitness" in item else None
    rank = item.get("rank")
    if rank is not None and (isinstance(rank, bool) or not isinstance(rank, int) or rank < 0):
        raise ConfigError(source, f"{where}.rank", rank, "expected an integer >= 0")
    initial = item.get("from_initial")
    if initial is not None:
        if not isinstance(initial, dict):
            raise ConfigError(source, f"{where}.from_initial", initial, "expected a mapping")
        initial = tuple(
            _finite(initial, k, source, f"{where}.from_initial") for k in ("dx_mm", "dy_mm", "yaw_deg")
        )
    return Primitive(
        direction,
        tuple(chromosome),
        _finite(item, "dx_mm", source, where),
        _finite(item, "dy_mm", source, where),
        _finite(item, "yaw_deg", source, where),
        rotation,
        fitness,
        rank,
        None if item.get("run") is None else str(item["run"]),
        initial,
        _finite(item, "swing_mm", source, where) if "swing_mm" in item else None,
    )


TOP_LEVEL_KEYS = (
    "chain", "damage_maps", "damaged_maps", "map", "primitives", "repertoire", "robust", "scenario", "source",
)  # fmt: skip


def _entries(
    data: dict, key: str, source: str, module_count: int, n_max: int, levels: int
) -> list[Primitive]:
    from bsdrake.core.errors import UserError
    from bsdrake.robot.encoding import chromosome_from_hex

    entries = []
    for i, item in enumerate(data.get(key, [])):
        primitive = _entry(item, source, f"{key}[{i}]")
        try:
            chromosome_from_hex(list(primitive.chromosome), module_count, 1, n_max, levels)
        except UserError as e:
            raise ConfigError(source, f"{key}[{i}].chromosome", list(primitive.chromosome), str(e)) from None
        entries.append(primitive)
    return entries


def _read(path: Path | str) -> tuple[str, dict]:
    source = str(path)
    data = read_yaml_mapping(Path(path))
    for key in data:
        if key not in TOP_LEVEL_KEYS:
            raise ConfigError(
                source, str(key), data[key], f"unknown key (known: {', '.join(TOP_LEVEL_KEYS)})"
            )
    for key in ("primitives", "repertoire"):
        if key in data and not isinstance(data[key], list):
            raise ConfigError(source, key, data[key], "expected a list of primitives")
    return source, data


def library_scenario(path: Path | str) -> dict:
    """The robot a library was made for: its `scenario:` (keys of a scenario
    file over the defaults, for example `{robot: {leg_bumpers: true}}`), {} if
    none. Its moves hold on that robot only, so the commands that follow
    with a library apply it (bsdrake.core.scenario.load_scenario_for)."""
    source, data = _read(path)
    overlay = data.get("scenario") or {}
    if not isinstance(overlay, dict):
        raise ConfigError(source, "scenario", overlay, "expected a mapping of scenario keys")
    return overlay


def load_library(
    path: Path | str, module_count: int = 30, n_max: int = 6, levels: int = 16
) -> list[Primitive]:
    """Read and check a primitive library; errors name the file, key and value."""
    source, data = _read(path)
    if not data.get("primitives"):
        raise ConfigError(
            source, "primitives", data.get("primitives", MISSING), "expected a non-empty list of primitives"
        )
    library = []
    for i, primitive in enumerate(_entries(data, "primitives", source, module_count, n_max, levels)):
        if primitive.goal in [p.goal for p in library]:
            raise ConfigError(
                source, f"primitives[{i}]", primitive.name, "a second primitive for the same goal"
            )
        library.append(primitive)
    return library


def load_repertoire(
    path: Path | str, module_count: int = 30, n_max: int = 6, levels: int = 16
) -> list[Primitive]:
    """A library file's repertoire: alternatives for its directions (the
    recovery rule's), each with its move from the initial posture; [] if none."""
    source, data = _read(path)
    return _entries(data, "repertoire", source, module_count, n_max, levels)
