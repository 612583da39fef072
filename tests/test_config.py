"""The strict config loader: every mistake names file, key and value."""

import pytest

from bsdrake.core.errors import ConfigError
from bsdrake.core.scenario import DEFAULT_CONFIG_PATH, Scenario, load_scenario, scenario_to_dict


def test_default_file_matches_the_dataclass_defaults():
    assert scenario_to_dict(load_scenario(DEFAULT_CONFIG_PATH)) == scenario_to_dict(Scenario())


def test_default_file_lists_every_key():
    import yaml

    def keys(data: dict, prefix: str = "") -> set[str]:
        found = set()
        for name, value in data.items():
            found.add(prefix + name)
            if isinstance(value, dict):
                found |= keys(value, f"{prefix}{name}.")
        return found

    written = keys(yaml.safe_load(DEFAULT_CONFIG_PATH.read_text()))
    assert keys(scenario_to_dict(Scenario())) - written == set()


@pytest.mark.parametrize(
    "text, message",
    [
        ("robot:\n  legz: 5\n", "bad.yaml: robot.legz = 5: unknown key"),
        ("plant:\n  time_stepp: 0.001\n", "bad.yaml: plant.time_stepp = 0.001: unknown key"),
        ("robot:\n  legs: five\n", "bad.yaml: robot.legs = 'five': expected an integer"),
        ("robot:\n  friction: -0.1\n", "bad.yaml: robot.friction = -0.1: must be >= 0"),
        ("plant:\n  time_step: 0\n", "bad.yaml: plant.time_step = 0.0: must be > 0"),
        ("states:\n  levels: 17\n", "bad.yaml: states.levels = 17: must be in 2..16"),
        (
            "fitness:\n  off_home_penalty_mm: -1\n",
            "bad.yaml: fitness.off_home_penalty_mm = -1.0: must be >= 0",
        ),
        ("fitness:\n  n_min: 3\n  n_max: 2\n", "bad.yaml: fitness.n_max = 2: must be >= fitness.n_min"),
        ("controller:\n  module_grouping: legs\n", "module_grouping = 'legs': must be module, leg or robot"),
        ("robot: [1, 2]\n", "bad.yaml: robot = [1, 2]: expected a mapping"),
        ("robot:\n  legs: 5\n   x: 1\n", "bad.yaml: not valid YAML at line"),
        ("- 1\n", "bad.yaml: expected a mapping at the top level"),
    ],
)
def test_bad_values_name_file_key_and_value(tmp_path, text, message):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_scenario(path)
    assert message in str(info.value)
    assert "\n" not in str(info.value)


def test_missing_file_is_a_config_error(tmp_path):
    with pytest.raises(ConfigError, match="nope.yaml: cannot read file"):
        load_scenario(tmp_path / "nope.yaml")


def test_partial_file_keeps_other_defaults(tmp_path):
    path = tmp_path / "p.yaml"
    path.write_text("robot:\n  friction: 0.5\nplant:\n  time_step: 0.0025\n")
    s = load_scenario(path)
    assert s.robot.friction == 0.5 and s.plant.time_step == 0.0025
    assert s.robot.legs == 5 and s.plant.discrete_contact_approximation == "lagged"


def test_files_overlay_key_by_key_in_order(tmp_path):
    robot, ga, late = tmp_path / "four_legs.yaml", tmp_path / "ga.yaml", tmp_path / "late.yaml"
    robot.write_text("robot:\n  legs: 4\n  friction: 0.5\n")
    ga.write_text("ga:\n  population: 8\nrobot:\n  friction: 0.6\n")
    late.write_text("robot:\n  friction: 0.7\n")
    s = load_scenario([robot, ga])
    assert (s.robot.legs, s.robot.friction, s.ga.population) == (4, 0.6, 8)
    assert s.robot.modules_per_leg == 6 and s.ga.generations == 400  # defaults kept
    assert load_scenario([robot, ga, late]).robot.friction == 0.7
    assert load_scenario([late, robot]).robot.friction == 0.5


def test_a_range_error_names_the_file_that_set_the_key(tmp_path):
    first, second = tmp_path / "first.yaml", tmp_path / "second.yaml"
    first.write_text("fitness:\n  n_min: 3\n")
    second.write_text("fitness:\n  n_max: 2\n")
    with pytest.raises(ConfigError) as info:
        load_scenario([first, second])
    assert str(info.value).startswith(f"{second}: fitness.n_max = 2: must be >= fitness.n_min (3)")
    bad = tmp_path / "bad.yaml"
    bad.write_text("ga:\n  popsize: 3\n")
    with pytest.raises(ConfigError, match=f"{bad}: ga.popsize = 3: unknown key"):
        load_scenario([first, bad])
