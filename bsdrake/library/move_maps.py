"""Maps of moves for damaged robots: what the trial-and-error rule walks
with once the diagnosis names a damage (`--selection trial`).

A library file (a map of moves, `bsdrake map`) names them beside it:

    damaged_maps:                      # relative to the library file
    - name: leg0_limp
      modules: [[0, 0], [0, 1], [0, 2], [0, 3], [0, 4], [0, 5]]   # (leg, module)
      map: maps/leg0_limp/map.yaml     # a map searched on that robot

Each map was made for one class of damage on one leg (or pair of legs);
the robot's rotations (exact, bsdrake.robot.symmetry) turn it onto every
other leg: leg i's commands played by leg i + k, each move turned by
360 k / legs degrees. So five maps per class stand for every leg.
"""

from __future__ import annotations

import dataclasses
from pathlib import Path

from bsdrake.core.errors import MISSING, ConfigError
from bsdrake.core.scenario import Scenario
from bsdrake.core.typed_yaml import read_yaml_mapping
from bsdrake.library.damage_maps import named_damage
from bsdrake.library.primitives import Primitive, load_repertoire
from bsdrake.robot.encoding import chromosome_from_hex, chromosome_to_hex
from bsdrake.robot.symmetry import rotate_chromosome, symmetric_move

ENTRY_KEYS = ("name", "modules", "map")


@dataclasses.dataclass(frozen=True)
class MoveMap:
    """The cells of a map of moves made on a robot with `modules` broken."""

    name: str
    modules: tuple[tuple[int, int], ...]
    cells: tuple[Primitive, ...]

    def turned(self, legs_turned: int, scenario: Scenario) -> MoveMap:
        """The same map on the robot turned by `legs_turned` legs: the damage
        on leg + k, each cell's chromosome played by the legs k on, its moves turned."""
        k, legs = legs_turned % scenario.robot.legs, scenario.robot.legs
        if k == 0:
            return self
        s = scenario
        cells = []
        for p in self.cells:
            chromosome = chromosome_from_hex(
                list(p.chromosome), s.module_count, 1, s.fitness.n_max, s.states.levels
            )
            dx, dy, yaw = symmetric_move((p.dx_mm, p.dy_mm, p.yaw_deg), k, False, legs)
            initial = None if p.from_initial is None else symmetric_move(p.from_initial, k, False, legs)
            direction = None if p.direction_deg is None else (p.direction_deg + 360.0 * k / legs) % 360.0
            cells.append(
                dataclasses.replace(
                    p,
                    chromosome=tuple(chromosome_to_hex(rotate_chromosome(chromosome, k, s))),
                    dx_mm=dx,
                    dy_mm=dy,
                    yaw_deg=yaw,
                    direction_deg=direction,
                    from_initial=initial,
                )
            )
        modules = tuple(((leg + k) % legs, module) for leg, module in self.modules)
        return MoveMap(f"{self.name}@leg+{k}", modules, tuple(cells))


def library_move_maps(library: Path | str, scenario: Scenario) -> list[MoveMap]:
    """The maps a library file names (`damaged_maps:`), each turned onto every
    leg; [] if it names none. Errors name the file, key and value."""
    source, s = str(library), scenario
    entries = read_yaml_mapping(Path(library)).get("damaged_maps")
    if entries is None:
        return []
    if not isinstance(entries, list) or not entries:
        raise ConfigError(source, "damaged_maps", entries, "expected a non-empty list of maps")
    maps = []
    for i, item in enumerate(entries):
        where = f"damaged_maps[{i}]"
        name, broken = named_damage(item, source, where, ENTRY_KEYS, s.robot.legs, s.robot.modules_per_leg)
        file = item["map"]
        path = Path(library).parent / str(file)
        if not isinstance(file, str) or not path.is_file():
            raise ConfigError(source, f"{where}.map", file, f"no such map file ({path})")
        cells = load_repertoire(path, s.module_count, s.fitness.n_max, s.states.levels)
        if not cells:
            raise ConfigError(str(path), "repertoire", MISSING, "a map of moves needs its cells")
        base = MoveMap(name, broken, tuple(cells))
        maps += [base.turned(k, s) for k in range(s.robot.legs)]
    return maps
