"""Worlds: scenarios the robot may meet, as overlays on a base scenario.

A worlds file (YAML) names worlds and/or draws seeded samples from ranges:

    worlds:
      - name: nominal                       # the base scenario itself
      - name: icy
        scenario: {robot: {friction: 0.4}}
      - name: leg2_limp
        scenario: {faults: [{leg: 2, module: all, mode: limp}]}
    samples:                                # K worlds drawn from these ranges
      count: 10
      seed: 7
      friction: [0.4, 1.2]                  # robot.friction
      mass_scale: [0.7, 1.3]                # body and module masses x this
      servo_gain_scale: [0.6, 1.4]          # servo_kp and servo_kd x this
      servo_speed_scale: [0.6, 1.4]         # servo_speed x this
      effort_scale: [0.6, 1.4]              # effort_limit x this
      pose_noise_mm: [0.0, 5.0]             # sensing.pose_noise_mm
      heading_noise_deg: [0.0, 1.0]         # sensing.heading_noise_deg
      fault_probability: 0.3                # a random single limp or locked module

Every world's scenario is checked like any scenario file: an unknown key
or a bad value is one line naming the file, the key and the value.  A
sample's values depend only on (seed, its index), so adding samples does
not change the earlier ones.
"""

from __future__ import annotations

import copy
import dataclasses
import re
from pathlib import Path

import numpy as np

from bsdrake.core.errors import MISSING, ConfigError, UserError
from bsdrake.core.scenario import Scenario, scenario_from_dict, scenario_to_dict, validate_scenario
from bsdrake.core.typed_yaml import check, load_struct, read_yaml_mapping

NAME = re.compile(r"^[A-Za-z0-9_.-]+$")
RANGES = (
    "friction",
    "mass_scale",
    "servo_gain_scale",
    "servo_speed_scale",
    "effort_scale",
    "pose_noise_mm",
    "heading_noise_deg",
)


@dataclasses.dataclass
class WorldEntry:
    """A named world."""

    # Its name: letters, digits, _ . - (it names result files).
    name: str = ""
    # Its scenario, over the base scenario (keys of a scenario file).
    scenario: dict = dataclasses.field(default_factory=dict)


@dataclasses.dataclass
class SampleRanges:
    """Worlds drawn at random, uniformly from each [low, high] given."""

    # How many.
    count: int = 0
    # The draws' seed.
    seed: int = 0
    friction: list[float] | None = None
    mass_scale: list[float] | None = None
    servo_gain_scale: list[float] | None = None
    servo_speed_scale: list[float] | None = None
    effort_scale: list[float] | None = None
    pose_noise_mm: list[float] | None = None
    heading_noise_deg: list[float] | None = None
    # The probability of one random limp or locked module.
    fault_probability: float = 0.0


@dataclasses.dataclass
class WorldsFile:
    worlds: list[WorldEntry] = dataclasses.field(default_factory=list)
    samples: SampleRanges | None = None


@dataclasses.dataclass(frozen=True)
class World:
    """A world: its name and its whole scenario (as plain data, to ship to workers)."""

    name: str
    scenario: dict
    kind: str  # "named" or "sample"


def world_scenario(base: Scenario, overlay: dict, source: str, key: str) -> Scenario:
    """The base scenario with a world's overlay, checked; errors name `key`."""
    scenario = load_struct(Scenario, overlay, source, base=copy.deepcopy(base), prefix=key)
    try:
        validate_scenario(scenario, source)
    except ConfigError as e:
        raise ConfigError(source, f"{key}.{e.key}", e.value, e.problem) from None
    return scenario


def sample_overlay(base: Scenario, ranges: SampleRanges, index: int) -> dict:
    """Sample `index`'s overlay: one uniform draw per range given, and maybe one fault."""
    rng = np.random.default_rng([ranges.seed, index])
    r = base.robot
    draws = {}
    for name in RANGES:
        low_high = getattr(ranges, name)
        value = float(rng.uniform(*low_high)) if low_high is not None else None
        draws[name] = value
    overlay: dict = {"robot": {}, "sensing": {"seed": int(index)}}
    if draws["friction"] is not None:
        overlay["robot"]["friction"] = draws["friction"]
    if draws["mass_scale"] is not None:
        overlay["robot"] |= {"body_mass": r.body_mass * draws["mass_scale"]}
        overlay["robot"] |= {"module_mass": r.module_mass * draws["mass_scale"]}
    if draws["servo_gain_scale"] is not None:
        overlay["robot"] |= {"servo_kp": r.servo_kp * draws["servo_gain_scale"]}
        overlay["robot"] |= {"servo_kd": r.servo_kd * draws["servo_gain_scale"]}
    if draws["servo_speed_scale"] is not None:
        overlay["robot"]["servo_speed"] = r.servo_speed * draws["servo_speed_scale"]
    if draws["effort_scale"] is not None:
        overlay["robot"]["effort_limit"] = r.effort_limit * draws["effort_scale"]
    if draws["pose_noise_mm"] is not None:
        overlay["sensing"]["pose_noise_mm"] = draws["pose_noise_mm"]
    if draws["heading_noise_deg"] is not None:
        overlay["sensing"]["heading_noise_deg"] = draws["heading_noise_deg"]
    if rng.random() < ranges.fault_probability:
        leg, module = int(rng.integers(0, r.legs)), int(rng.integers(0, r.modules_per_leg))
        mode = "limp" if rng.random() < 0.5 else "locked"
        overlay["faults"] = [{"leg": leg, "module": module, "mode": mode}]
    return overlay


def _check_ranges(ranges: SampleRanges, source: str) -> None:
    check(ranges.count >= 0, source, "samples.count", ranges.count, "must be >= 0")
    p = ranges.fault_probability
    check(0 <= p <= 1, source, "samples.fault_probability", p, "must be in [0, 1]")
    for name in RANGES:
        value = getattr(ranges, name)
        if value is None:
            continue
        key = f"samples.{name}"
        check(
            len(value) == 2 and value[0] <= value[1], source, key, value, "expected [low, high], low <= high"
        )
        check(value[0] >= 0, source, key, value, "must be >= 0")


def load_worlds(path: Path, base: Scenario) -> list[World]:
    """The worlds of a worlds file over `base`, named first, then the samples."""
    source = str(path)
    spec = load_struct(WorldsFile, read_yaml_mapping(Path(path)), source)
    worlds: list[World] = []
    for i, entry in enumerate(spec.worlds):
        key = f"worlds[{i}]"
        check(entry.name != "", source, f"{key}.name", MISSING, "missing")
        check(bool(NAME.match(entry.name)), source, f"{key}.name", entry.name, "letters, digits, _ . - only")
        scenario = world_scenario(base, entry.scenario, source, f"{key}.scenario")
        worlds.append(World(entry.name, scenario_to_dict(scenario), "named"))
    if spec.samples is not None:
        _check_ranges(spec.samples, source)
        for index in range(spec.samples.count):
            overlay = sample_overlay(base, spec.samples, index)
            scenario = world_scenario(base, overlay, source, f"samples[{index}]")
            worlds.append(World(f"sample_{index:02d}", scenario_to_dict(scenario), "sample"))
    names = [w.name for w in worlds]
    for name in names:
        check(names.count(name) == 1, source, "worlds", name, "a world name given twice")
    if not worlds:
        raise ConfigError(source, "", None, "no worlds (give worlds: or samples: with count >= 1)")
    return worlds


def named_worlds(path: Path, base: Scenario, names: list[str], option: str = "--only") -> list[World]:
    """The worlds of a worlds file called `names`, in that order; a name it
    does not hold is a one-line error naming the file and the `option`."""
    return picked(load_worlds(path, base), names, path, option)


def picked(worlds: list[World], names: list[str], path: Path, option: str = "--only") -> list[World]:
    """The `worlds` (loaded from `path`) called `names`, as `named_worlds`."""
    by_name = {w.name: w for w in worlds}
    for name in names:
        if name not in by_name:
            raise UserError(f"{path}: no world named {name!r} ({option})")
    return [by_name[name] for name in names]


def scenario_of(world: World) -> Scenario:
    return scenario_from_dict(world.scenario, f"<world {world.name}>")


def limp_leg(world: World, base: Scenario) -> int | None:
    """The leg that is limp when that is all that sets `world` apart from
    `base` (one whole leg limp, nothing else changed); otherwise None."""
    faults = world.scenario.get("faults", [])
    if len(faults) != 1 or faults[0].get("module") != "all" or faults[0].get("mode") != "limp":
        return None
    others = {k: v for k, v in world.scenario.items() if k != "faults"}
    intact = {k: v for k, v in scenario_to_dict(base).items() if k != "faults"}
    return int(faults[0]["leg"]) if others == intact else None


def limp_leg_worlds(worlds: list[World], base: Scenario) -> list[str]:
    """The names of the worlds with one whole leg limp and nothing else changed (`limp_leg`)."""
    return [w.name for w in worlds if limp_leg(w, base) is not None]


def damage_kind(world: World, base: Scenario) -> str:
    """What sets `world` apart from `base`, as the study reports it: "intact",
    one thing wrong ("physics", "sensing", "module" for one broken module,
    "limp leg" for one whole leg limp), or "several" (two legs limp, or two
    of those at once)."""
    faults = world.scenario.get("faults", [])
    intact = scenario_to_dict(base)
    wrong = []
    if world.scenario.get("robot") != intact.get("robot") or world.scenario.get("plant") != intact.get(
        "plant"
    ):
        wrong.append("physics")
    sensing = world.scenario.get("sensing", {})
    if (
        sensing.get("pose_noise_mm", 0)
        or sensing.get("heading_noise_deg", 0)
        or sensing.get("touch_dropout", 0)
    ):
        wrong.append("sensing")
    if len(faults) == 1:
        whole_limp = faults[0].get("module") == "all" and faults[0].get("mode") == "limp"
        wrong.append("limp leg" if whole_limp else "module")
    if not wrong and not faults:
        return "intact"
    return wrong[0] if len(wrong) == 1 and len(faults) <= 1 else "several"
