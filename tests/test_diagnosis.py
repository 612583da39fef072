"""Diagnosis of damage and damage maps.

Pure logic (no plant): the unsettled-module rule, the diagnosis from
timeouts, the maps file and a map's library choice, and how the recovery
rule's memory takes a map's moves.  The real plant's timeouts are tested in
test_faults.py, and a diagnosed walk in test_follow.py."""

from pathlib import Path

import numpy as np
import pytest

from bsdrake.core.errors import ConfigError
from bsdrake.following import diagnosis
from bsdrake.following.rules import Candidates, Memory, rebased
from bsdrake.library.damage_maps import (
    DamageMap,
    damage_maps_yaml,
    library_damage_maps,
    load_damage_maps,
    merged_damage_maps,
)
from bsdrake.library.primitives import Primitive
from bsdrake.robot import fsm
from bsdrake.robustness.damage_mapping import Damage, damage_map, limp_leg_damages

MOVING, SETTLED, HOME = fsm.ModuleMode.MOVING, fsm.ModuleMode.SETTLED, fsm.ModuleMode.HOME


def test_a_module_is_unsettled_while_moving_or_not_yet_targeting_the_command():
    modes = [SETTLED, MOVING, SETTLED, HOME]
    targets = [3, 4, 2, fsm.HOME_TARGET]
    assert fsm.unsettled_modules(modes, targets, (3, 4, 5, fsm.HOME_TARGET)) == [1, 2]
    assert fsm.unsettled_modules([SETTLED] * 2, [1, 2], (1, 2)) == []


def leg(n: int) -> set[tuple[int, int]]:
    return {(n, m) for m in range(6)}


MAPS = [
    DamageMap("leg3_limp", tuple(sorted(leg(3))), ("a",), {"a": (1.0, 0.0, 0.0)}),
    DamageMap("legs_1_and_4_limp", tuple(sorted(leg(1) | leg(4))), ("a",), {"a": (1.0, 0.0, 0.0)}),
]


def window_of(rows: list[list[int]]) -> np.ndarray:
    window = np.zeros((diagnosis.WINDOW, 30))
    for row in rows:
        flags = np.zeros(30)
        flags[row] = 1.0
        window = diagnosis.pushed(window, flags)
    return window


def test_a_module_timing_out_in_most_recent_primitives_is_broken():
    leg3 = list(range(18, 24))
    # The +x leg's base times out every other primitive on the intact robot: not broken.
    window = window_of([[0, *leg3], leg3, [0, *leg3], leg3[1:]])
    assert diagnosis.broken_modules(window, 6) == leg(3)
    assert diagnosis.diagnose(diagnosis.broken_modules(window, 6), MAPS) == 0
    assert diagnosis.broken_modules(window_of([leg3, leg3]), 6) == set()  # too few primitives yet
    # The oldest primitive leaves the window: a module that stopped timing out is no longer broken.
    assert diagnosis.broken_modules(window_of([leg3, leg3, leg3, [], []]), 6) == set()


def test_a_timeout_the_intact_robot_shows_too_is_no_evidence():
    """The +x base module (module 0) times out in three of four primitives,
    held by contact: broken, unless those primitives time it out on the
    intact robot too; a limp leg 3 is still diagnosed beside it."""
    leg3 = list(range(18, 24))
    played = [[0, *leg3], [0, *leg3], leg3, [0, *leg3]]
    expected = np.zeros(30, dtype=bool)
    expected[0] = True
    window = np.zeros((diagnosis.WINDOW, 30))
    bare, masked = window.copy(), window.copy()
    for i, modules in enumerate(played):
        flags = np.zeros(30)
        flags[modules] = 1
        bare = diagnosis.pushed(bare, flags)
        masked = diagnosis.pushed(masked, flags, expected if i != 2 else None)
    assert diagnosis.broken_modules(bare, 6) == leg(3) | {(0, 0)}
    assert diagnosis.broken_modules(masked, 6) == leg(3)


def test_the_map_that_explains_the_broken_modules_best_is_diagnosed():
    assert diagnosis.diagnose(leg(1) | leg(4), MAPS) == 1
    assert diagnosis.diagnose(leg(1) | leg(4) - {(4, 5)}, MAPS) == 1
    assert diagnosis.diagnose(set(), MAPS) is None
    assert diagnosis.diagnose({(3, 0)}, MAPS) is None  # one module is not a limp leg
    assert diagnosis.diagnose(leg(1), MAPS) is None  # half of two legs: no better than chance
    assert diagnosis.diagnose(leg(3), []) is None


def primitive(direction: float | None, key: str, move=(10.0, 0.0, 0.0), rotation=None) -> Primitive:
    return Primitive(direction, (key,), *move, rotation=rotation)


def test_a_map_library_is_chosen_for_the_worst_world_and_the_line():
    library = [primitive(0.0, "a"), primitive(90.0, "b"), primitive(None, "r", (0, 0, 9), "ccw")]
    translations = [primitive(0.0, "a"), primitive(90.0, "b"), primitive(0.0, "c"), primitive(0.0, "d")]
    moves = [  # per world: a, b, c, d
        [[8, 0, 0], [0, 12, 0], [15, 1, 0], [20, 0, 5]],
        [[8, 0, 0], [0, 12, 0], [4, 2, 0], [20, 0, 5]],
    ]
    m = damage_map(
        Damage("leg0_limp", ({"leg": 0, "module": "all", "mode": "limp"},)), 6, library, translations, moves
    )
    # c is faster on average but slower in the worst world; d turns too much.
    assert m.library == ("a", "b") and m.modules == tuple(sorted(leg(0)))
    assert m.moves["c"] == pytest.approx((9.5, 1.5, 0.0))
    priors, chosen = m.priors([*library, primitive(0.0, "c")])
    assert chosen == [0, 1, 2] and priors[3] == pytest.approx((9.5, 1.5, 0.0)) and priors[2] == (0, 0, 9)
    with pytest.raises(ValueError, match="no translation advances"):
        damage_map(Damage("x", ()), 6, library, translations[:1], [[[-5, 0, 0]]])


def test_limp_leg_damages_are_the_legs_and_their_pairs():
    names = [d.name for d in limp_leg_damages(5)]
    assert len(names) == 15 and names[0] == "leg0_limp" and "legs_1_and_4_limp" in names
    assert limp_leg_damages(5)[-1].modules(6) == tuple(sorted(leg(3) | leg(4)))


def test_only_a_map_of_one_whole_leg_limp_is_one_whole_leg():
    # Under such a map the recovery rule asks for longer steps (rules.MAP_GOOD_ADVANCE_M).
    def named(damage: Damage) -> DamageMap:
        return DamageMap(damage.name, damage.modules(6), (), {})

    one, *_, two = [named(d) for d in limp_leg_damages(5)]
    assert one.is_one_whole_leg(6) and not two.is_one_whole_leg(6)
    assert not one.is_one_whole_leg(7)  # a leg of 7 modules: six of them limp is not the whole leg
    assert not DamageMap("base", ((2, 0),), (), {}).is_one_whole_leg(6)
    assert not DamageMap("two bases", ((2, 0), (3, 0)), (), {}).is_one_whole_leg(6)


def test_the_memory_takes_a_map_moves_where_nothing_was_measured():
    primitives = [primitive(0.0, "a"), primitive(90.0, "b", (0, 10, 0)), primitive(0.0, "c")]
    memory = Memory.initial(primitives)
    memory = Memory(
        memory.moves.copy(), np.array([3.0, 1.0, 1.0]), *[getattr(memory, f) for f in (
            "pair_failed_at", "pair_moves", "pair_counts", "scatter", "pair_scatter")],
        np.array([50.0, 2.0]),
    )  # fmt: skip
    memory.moves[0] = (6.0, 1.0, 0.0)  # measured
    priors = np.array([[7.0, 0, 0], [0, 5.0, 0], [4.0, 0, 0]])
    after = rebased(memory, priors)
    assert after.moves[0] == pytest.approx((6.0, 1.0, 0.0)) and after.moves[1:] == pytest.approx(priors[1:])
    assert not after.discrepancy.any()
    candidates = Candidates.of(primitives, 2).with_priors(priors, [2])
    assert candidates.library == (2,) and candidates.translations == (0, 1, 2)


def write(path: Path, text: str) -> Path:
    path.write_text(text)
    return path


def test_a_maps_file_round_trips_and_a_library_names_it(tmp_path):
    write(tmp_path / "maps.yaml", damage_maps_yaml(MAPS, {"source": "a test"}))
    assert list(load_damage_maps(tmp_path / "maps.yaml")) == MAPS
    lib = write(tmp_path / "primitives.yaml", "damage_maps: maps.yaml\nprimitives: []\n")
    assert list(library_damage_maps(lib)) == MAPS
    assert list(library_damage_maps(write(tmp_path / "plain.yaml", "primitives: []\n"))) == []
    with_timeouts = damage_maps_yaml(MAPS, {"intact_timeouts": {"k": [[0, 0], [4, 1]]}})
    maps = load_damage_maps(write(tmp_path / "timeouts.yaml", with_timeouts))
    assert list(maps) == MAPS and maps.intact_timeouts == {"k": ((0, 0), (4, 1))}


def test_maps_files_merge_and_of_two_maps_with_one_name_the_first_file_wins(tmp_path):
    other = DamageMap("leg3_limp", MAPS[0].modules, ("b",), {"b": (2.0, 0.0, 0.0)})
    first = write(tmp_path / "first.yaml", damage_maps_yaml(MAPS[:1]))
    second = write(tmp_path / "second.yaml", damage_maps_yaml([other, MAPS[1]]))
    third = write(tmp_path / "third.yaml", damage_maps_yaml(MAPS, {"intact_timeouts": {"k": [[0, 0]]}}))
    assert list(merged_damage_maps([first, second])) == MAPS
    assert list(merged_damage_maps([second, first])) == [other, MAPS[1]]
    merged = merged_damage_maps([second, third])
    assert list(merged) == [other, MAPS[1]] and merged.intact_timeouts == {"k": ((0, 0),)}
    assert list(merged_damage_maps([])) == []
    with pytest.raises(ConfigError, match="maps"):
        merged_damage_maps([first, write(tmp_path / "bad.yaml", "maps: []\n")])


ONE = "name: x, modules: [[0, 0]], library: [a], moves: {a: [1, 0, 0]}"


@pytest.mark.parametrize(
    ("text", "key", "value"),
    [
        ("maps: []\n", "maps", "[]"),
        ("mapz: 1\n", "mapz", "1"),
        (f"maps: [{{{ONE.replace('[[0, 0]]', '[[5, 0]]')}}}]", "maps[0].modules[0]", "[5, 0]"),
        (f"maps: [{{{ONE.replace('library: [a]', 'library: [b]')}}}]", "maps[0].library[0]", "b"),
        (f"maps: [{{{ONE.replace('[1, 0, 0]', '[1, .nan, 0]')}}}]", "maps[0].moves.a", "nan"),
        ("maps: [{name: x, modules: [[0, 0]], library: [a]}]", "maps[0].moves", "missing"),
        (f"maps: [{{{ONE}, colour: red}}]", "maps[0].colour", "red"),
        (f"maps: [{{{ONE}}}, {{{ONE}}}]", "maps[1].name", "x"),
        (f"maps: [{{{ONE}}}]\nintact_timeouts: {{a: [[0, 6]]}}", "intact_timeouts.a[0]", "[0, 6]"),
        (f"maps: [{{{ONE}}}]\nintact_timeouts: [a]", "intact_timeouts", "['a']"),
    ],
)  # fmt: skip
def test_a_bad_maps_file_names_file_key_and_value(tmp_path, text, key, value):
    path = write(tmp_path / "maps.yaml", text)
    with pytest.raises(ConfigError) as e:
        load_damage_maps(path)
    message = str(e.value)
    assert str(path) in message and key in message and value in message and "\n" not in message


def test_a_library_naming_a_missing_maps_file_is_an_error(tmp_path):
    lib = write(tmp_path / "primitives.yaml", "damage_maps: nosuch.yaml\nprimitives: []\n")
    with pytest.raises(ConfigError, match="damage_maps.*nosuch.yaml"):
        library_damage_maps(lib)
