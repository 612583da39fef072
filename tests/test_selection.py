"""The direction-selection rule (Fig. 5) and path specs, on synthetic
primitives (pure logic: no plant)."""

import math

import numpy as np
import pytest

from bsdrake.core.errors import ConfigError
from bsdrake.core.planar import predicted_pose
from bsdrake.following.paths import PathSpec, load_path
from bsdrake.following.rules import (
    AVOID_STEPS,
    FAIL_TOLERANCE_DEG,
    FAIL_TOLERANCE_MM,
    PAIR_SPREAD_MM,
    Candidates,
    Memory,
    choose_adaptive,
    choose_heading,
    choose_primitive,
    choose_recovery,
    fail_tolerances_for_noise,
    observe,
    predicted_position,
    predictions,
    prior_weight_for_noise,
)
from bsdrake.library.primitives import Primitive
from tests.conftest import run_bsdrake


def compass(step_mm=20.0, skew_deg=0.0):
    """Eight ideal primitives of `step_mm`, optionally all skewed by an angle."""
    out = []
    for d in range(0, 360, 45):
        a = math.radians(d + skew_deg)
        out.append(Primitive(float(d), ("0" * 30,), step_mm * math.cos(a), step_mm * math.sin(a), 0.0))
    return out


LINE = PathSpec(np.array([[0.0, 0.0], [0.2, 0.0]]), end_tolerance_m=0.01, max_primitives=50)


def test_picks_the_advancing_primitive_with_least_deviation():
    # Robot 12 mm above the line: 315 deg (down-right) lands 2.1 mm from it,
    # straight ahead stays 12 mm off.
    d = choose_primitive([0.05, 0.012], 0.0, LINE, compass())
    assert d.reason == "advance" and compass()[d.index].direction_deg == 315.0
    # On the line: straight ahead (0 deg) has zero deviation.
    assert compass()[choose_primitive([0.05, 0.0], 0.0, LINE, compass()).index].direction_deg == 0.0


def test_heading_rotates_the_predictions():
    # Facing +y (90 deg), the robot's own 270 deg primitive moves it along +x.
    d = choose_primitive([0.05, 0.0], math.pi / 2, LINE, compass())
    assert compass()[d.index].direction_deg == 270.0
    p = predicted_position([0.0, 0.0], math.pi / 2, compass()[0])
    assert p == pytest.approx([0.0, 0.02])


def test_never_picks_a_primitive_that_goes_backwards():
    rng = np.random.default_rng(0)
    for _ in range(500):
        library = [Primitive(float(i), ("0" * 30,), *rng.normal(0, 15, 2), 0.0) for i in range(8)]
        xy, heading = rng.uniform(-0.02, 0.18, 2) * [1, 0.2], rng.uniform(-math.pi, math.pi)
        d = choose_primitive(xy, heading, LINE, library)
        if d.index is None:
            continue
        s_now, _ = LINE.project(xy)
        s_next, dev = LINE.project(predicted_position(xy, heading, library[d.index]))
        assert s_next > s_now
        for p in library:  # and it is the least-deviation advancing one
            s_k, dev_k = LINE.project(predicted_position(xy, heading, p))
            if s_k - s_now > 1e-4:
                assert dev <= dev_k + 1e-12


def test_stops_when_nothing_advances_or_at_the_end_or_out_of_budget():
    backwards = [Primitive(180.0, ("0" * 30,), -20.0, 0.0, 0.0), Primitive(90.0, ("0" * 30,), 0, 20, 0)]
    assert choose_primitive([0.05, 0.0], 0.0, LINE, backwards).reason == "no_primitive_advances"
    assert choose_primitive([0.195, 0.003], 0.0, LINE, compass()).reason == "reached"
    assert choose_primitive([0.05, 0.0], 0.0, LINE, compass(), steps_taken=50).reason == "max_primitives"


def test_behind_the_start_still_counts_progress():
    d = choose_primitive([-0.03, 0.0], 0.0, LINE, compass())
    assert d.reason == "advance" and compass()[d.index].direction_deg == 0.0


def test_ideal_primitives_follow_a_polyline_to_its_end():
    path = PathSpec(np.array([[0, 0], [0.1, 0], [0.1, 0.1]]), 0.012, 100)
    library = compass(10.0)
    xy = np.zeros(2)
    for _ in range(100):
        d = choose_primitive(xy, 0.0, path, library)
        if d.index is None:
            break
        xy = predicted_position(xy, 0.0, library[d.index])
        assert path.project(xy)[1] < 0.0075
    assert d.reason == "reached"


@pytest.mark.parametrize(
    "text, fragment",
    [
        (
            "path: {type: polyline, points: [[0, 0]]}\n",
            "path.points = [[0, 0]]: a path needs at least 2 points",
        ),
        ("path: {type: polyline, points: [[0, 0], [0, 0]]}\n", "has zero length"),
        (
            "path: {type: polyline, points: [[0, 0], [a, 1]]}\n",
            "path.points[1][0] = 'a': expected a finite number",
        ),
        ("path: {type: line, length: 0}\n", "path.length = 0.0: must be > 0"),
        ("path: {type: spiral}\n", "path.type = 'spiral': must be line, polyline, arc or samples"),
        ("path: {type: arc, radius: 0.1}\n", "path.sweep_deg: missing"),
        ("path: {type: line, length: 0.1}\nspeed: 3\n", "speed = 3: unknown key"),
    ],
)
def test_bad_paths_are_one_line_errors(tmp_path, text, fragment):
    f = tmp_path / "p.yaml"
    f.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_path(f)
    assert fragment in str(info.value) and str(f) in str(info.value)
    result = run_bsdrake("follow", "--path", str(f), "--library", str(f), "--out", str(tmp_path / "o"))
    assert result.returncode == 2 and fragment in result.stderr and "Traceback" not in result.stderr


def test_path_types():
    arc = PathSpec(np.zeros((2, 2)) + [[0, 0], [1, 0]])
    assert arc.length == pytest.approx(1.0)
    import yaml

    from bsdrake.following.paths import path_from_data

    quarter = path_from_data(yaml.safe_load("path: {type: arc, radius: 0.1, sweep_deg: 90}"), "x")
    assert quarter.end == pytest.approx([0.1, 0.1], abs=1e-9)
    assert quarter.length == pytest.approx(math.pi * 0.1 / 2, rel=1e-3)
    right = path_from_data(yaml.safe_load("path: {type: arc, radius: 0.1, sweep_deg: -90}"), "x")
    assert right.end == pytest.approx([0.1, -0.1], abs=1e-9)
    line = path_from_data(yaml.safe_load("path: {type: line, length: 0.2, heading_deg: 90}"), "x")
    assert line.end == pytest.approx([0, 0.2], abs=1e-12)


def test_nothing_advances_past_the_end_of_the_path():
    # Beside and beyond the end, no move increases the arc length: stop there.
    d = choose_primitive([0.25, 0.05], 0.0, LINE, compass())
    assert d.reason == "no_primitive_advances"
    assert LINE.project([0.25, 0.0]) == pytest.approx((0.2, 0.05))


# -- progress along the path, closed paths, and the adaptive rule (pure) -------

CIRCLE = PathSpec(
    np.array([[0.1 * math.sin(a), 0.1 * (1 - math.cos(a))] for a in np.linspace(0, 2 * math.pi, 120)]),
    0.01,
    100,
    "circle",
)


def test_a_closed_path_is_walked_round_not_reached_at_the_start():
    assert CIRCLE.closed and not CIRCLE.is_reached([0.0, 0.0], 0.0)
    for rule in ("paper", "adaptive"):
        library, xy, s, steps = compass(10.0), np.zeros(2), 0.0, 0
        memory = Memory.initial(library)
        while True:
            if rule == "paper":
                d = choose_primitive(xy, 0.0, CIRCLE, library, steps, s)
            else:
                d = choose_adaptive(memory, xy, 0.0, CIRCLE, s, steps)
            if d.index is None:
                break
            xy = predicted_position(xy, 0.0, library[d.index])
            s = CIRCLE.project(xy, near_s=s)[0]
            steps += 1
        assert d.reason == "reached", rule
        # Round the whole circle (2 pi x 100 mm) in 10 mm steps, not 0 steps.
        assert 55 <= steps <= 75, (rule, steps)
        assert s == pytest.approx(CIRCLE.length, abs=0.012)


def test_progress_is_tracked_along_a_spiral_not_jumping_between_turns():
    turns = [
        [(0.03 + 0.02 * u) * math.cos(6 * math.pi * u), (0.03 + 0.02 * u) * math.sin(6 * math.pi * u)]
        for u in np.linspace(0, 1, 600)
    ]
    spiral = PathSpec(np.array(turns), 0.005, 100)
    # A point on the second turn: tracked from the first turn's end it is found
    # there, while the global projection may pick another turn.
    s_mid = spiral.length / 2
    p = spiral.point_at(s_mid)
    s, d = spiral.project(p, near_s=s_mid - 0.01)
    assert s == pytest.approx(s_mid, abs=1e-6) and d == pytest.approx(0, abs=1e-9)


def test_observe_learns_the_actual_move_and_flags_the_pair_that_failed():
    library = compass(20.0)
    memory = Memory.initial(library)
    # 90 deg (index 2) expected (0, 20); after 45 deg (index 1) it moved (5, 8).
    learned = observe(memory, previous=1, index=2, observed=(5.0, 8.0, 1.0), step=4)
    assert learned.pair_failed_at[1, 2] == 4 and (learned.pair_failed_at >= 0).sum() == 1
    assert learned.moves[2] == pytest.approx([2.5, 14.0, 0.5])  # halfway: one prior observation
    assert learned.counts[2] == 2 and (memory.counts == 1).all()  # the input is not changed
    # A move within the tolerance updates the mean but flags nothing.
    again = observe(learned, previous=0, index=2, observed=(2.0, 15.0, 0.0), step=5)
    assert (again.pair_failed_at >= 0).sum() == 1
    assert again.moves[2] == pytest.approx([2.5 - 0.5 / 3, 14.0 + 1 / 3, 0.5 - 0.5 / 3])
    # Round trip through the LeafSystem's numeric state.
    back = Memory.from_vector(again.to_vector(), len(library))
    assert (back.moves == again.moves).all() and (back.pair_failed_at == again.pair_failed_at).all()


def test_adaptive_avoids_a_pair_that_just_failed_and_predicts_with_what_it_learned():
    library = compass(20.0)
    memory = Memory.initial(library)
    # On the line: 0 deg is the pick ...
    assert choose_adaptive(memory, [0.05, 0.0], 0.0, LINE, 0.05, 3, previous=0).index == 0
    # ... unless 0 after 0 just failed: then the next best advancing one.
    failed = observe(memory, previous=0, index=0, observed=(4.0, 6.0, 0.0), step=3)
    d = choose_adaptive(failed, [0.05, 0.0], 0.0, LINE, 0.05, 4, previous=0)
    assert d.reason == "advance" and library[d.index].direction_deg in (45.0, 315.0)
    # After AVOID_STEPS more steps the pair is tried again.
    assert choose_adaptive(failed, [0.05, 0.0], 0.0, LINE, 0.05, 4 + AVOID_STEPS, previous=0).index == 0


def test_measurement_noise_alone_does_not_mark_a_pair_failed():
    """Pure logic: with pose noise sigma, a measured move is off by about
    1.41 sigma per axis from noise alone; the recovery rule's tolerance
    widens with it, so a move 7 mm off (4.2 mm noise per axis at 3 mm) is
    not a failure there, but is on a noiseless robot."""
    memory = Memory.initial(compass(20.0))
    off = (20.0 + 5.0, 5.0, 0.0)
    assert observe(memory, 0, 0, off, step=3).pair_failed_at[0, 0] == 3
    noisy = fail_tolerances_for_noise(3.0, 1.5)
    assert noisy[0] > 13.0 and noisy[1] > 7.0
    assert observe(memory, 0, 0, off, step=3, fail_tolerances=noisy).pair_failed_at[0, 0] == -1
    assert fail_tolerances_for_noise(0.0, 0.0) == (FAIL_TOLERANCE_MM, FAIL_TOLERANCE_DEG)


def test_adaptive_prefers_a_useful_step_to_a_creep_on_the_line():
    creep = Primitive(0.0, ("0" * 30,), 2.0, 0.0, 0.0)
    step = Primitive(45.0, ("0" * 30,), 14.0, 3.0, 0.0)
    memory = Memory.initial([creep, step])
    assert choose_primitive([0.05, 0.0], 0.0, LINE, [creep, step], 0, 0.05).index == 0  # the paper's
    assert choose_adaptive(memory, [0.05, 0.0], 0.0, LINE, 0.05, 0).index == 1


def test_adaptive_recovers_when_stuck_instead_of_stopping():
    library = compass(20.0)
    memory = Memory.initial(library)
    # Nothing advances past the end of an open line, but it is not reached (y = 50 mm).
    assert choose_primitive([0.25, 0.05], 0.0, LINE, library).reason == "no_primitive_advances"
    d = choose_adaptive(memory, [0.25, 0.05], 0.0, LINE, 0.2, 10, previous=0)
    assert d.reason == "recover" and library[d.index].direction_deg == 225.0  # toward the end
    # No progress over the last STUCK_STEPS steps: recover, not the primitive just played.
    d = choose_adaptive(
        memory, [0.05, 0.0], 0.0, LINE, 0.05, 8, previous=0, recent_s=[0.050, 0.050, 0.051, 0.051, 0.05]
    )
    assert d.reason == "recover" and d.index != 0


def test_bad_selection_and_heading_in_a_path_file(tmp_path):
    for text, fragment in (
        ("selection: greedy\n", "'greedy': must be paper, adaptive, heading, recovery, map, trial or safe"),
        ("end_heading_deg: north\n", "end_heading_deg = 'north': expected a finite number"),
    ):
        f = tmp_path / "p.yaml"
        f.write_text("path: {type: line, length: 0.1}\n" + text)
        result = run_bsdrake("follow", "--path", str(f), "--library", str(f), "--out", str(tmp_path / "o"))
        assert result.returncode == 2 and fragment in result.stderr and str(f) in result.stderr
        assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr


GOOD = {
    "kind": "translation",
    "direction_deg": 0.0,
    "chromosome": ["0" * 30],
    "dx_mm": 20.0,
    "dy_mm": 0.0,
    "yaw_deg": 0.0,
}


@pytest.mark.parametrize(
    "entry, fragment",
    [
        ({k: v for k, v in GOOD.items() if k != "direction_deg"}, "primitives[1].direction_deg: missing"),
        (GOOD | {"dx_mm": float("nan")}, "primitives[1].dx_mm = nan: expected a finite number"),
        (GOOD | {"yaw_deg": float("inf")}, "primitives[1].yaw_deg = inf: expected a finite number"),
        (
            GOOD | {"kind": "rotation", "rotation": "left"},
            "primitives[1].rotation = 'left': must be ccw or cw",
        ),
        (GOOD | {"chromosome": ["0" * 29]}, "primitives[1].chromosome"),
        (GOOD | {"speed": 2}, "primitives[1].speed = 2: unknown key"),
    ],
)
def test_bad_library_entries_are_one_line_errors(tmp_path, entry, fragment):
    import yaml

    f = tmp_path / "lib.yaml"
    f.write_text(yaml.safe_dump({"primitives": [GOOD | {"direction_deg": 90.0}, entry]}))
    result = run_bsdrake("chain", "--library", str(f), "--out", str(tmp_path / "o"))
    assert result.returncode == 2, result.stderr
    assert fragment in result.stderr and str(f) in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
    assert not (tmp_path / "o").exists()


def test_a_library_of_some_directions_is_fine(tmp_path):
    import yaml

    from bsdrake.library.primitives import load_library

    f = tmp_path / "lib.yaml"
    f.write_text(yaml.safe_dump({"primitives": [GOOD, GOOD | {"direction_deg": 270.0, "dy_mm": -20}]}))
    assert [p.name for p in load_library(f)] == ["0", "270"]


# -- the heading rule (pure: ideal translations and two ideal 10-degree turns) --


def with_turns(step_mm=20.0):
    return compass(step_mm) + [
        Primitive(None, ("0" * 30,), 0.0, 0.0, 10.0, rotation="ccw"),
        Primitive(None, ("0" * 30,), 0.0, 0.0, -10.0, rotation="cw"),
    ]


def test_heading_rule_turns_back_when_the_drift_builds_up_and_walks_otherwise():
    library = with_turns()
    memory = Memory.initial(library)
    # 15 deg off: the nearest translation (0 deg) points 15 deg left of the line; turn cw.
    d = choose_heading(memory, library, [0.05, 0.0], math.radians(15), LINE, 0.05, 3)
    assert d.reason == "turn" and library[d.index].rotation == "cw"
    # 3 deg off is under 0.6 of a turn: walk, with a translation (never a turn).
    d = choose_heading(memory, library, [0.05, 0.0], math.radians(3), LINE, 0.05, 3)
    assert d.reason == "advance" and library[d.index].rotation is None


def test_heading_rule_turns_to_the_end_heading_at_the_end():
    library = with_turns()
    memory = Memory.initial(library)
    path = PathSpec(LINE.points, 0.01, 50, end_heading_deg=30.0)
    d = choose_heading(memory, library, [0.2, 0.0], 0.0, path, 0.2, 10)
    assert d.reason == "turn" and library[d.index].rotation == "ccw"
    assert (
        choose_heading(memory, library, [0.2, 0.0], math.radians(26), path, 0.2, 12).reason == "reached"
    )  # within half a turn
    # Without rotations in the library the rule is the adaptive one.
    plain = compass()
    assert choose_heading(Memory.initial(plain), plain, [0.05, 0.012], 0.0, LINE, 0.05, 0) == choose_adaptive(
        Memory.initial(plain), [0.05, 0.012], 0.0, LINE, 0.05, 0
    )


def test_heading_rule_walks_a_line_between_the_compass_directions_straight():
    """A line at 20 deg: the paper's rule must zig-zag 0 and 45; the heading rule
    turns twice and then walks with one translation."""
    line20 = PathSpec(np.array([[0, 0], [0.3 * math.cos(0.349), 0.3 * math.sin(0.349)]]), 0.01, 60)
    library = with_turns()
    memory = Memory.initial(library)
    xy, heading, s, chosen = np.zeros(2), 0.0, 0.0, []
    for steps in range(60):
        d = choose_heading(memory, library, xy, heading, line20, s, steps)
        if d.index is None:
            break
        p = library[d.index]
        xy, heading = predicted_pose(xy, heading, (p.dx_mm, p.dy_mm, p.yaw_deg))
        s = line20.project(xy, near_s=s)[0]
        chosen.append(p.name)
    assert d.reason == "reached"
    assert chosen[:2] == ["ccw", "ccw"] and set(chosen[2:]) == {"0"}


# -- the recovery rule's memory (pure logic: no plant) -------------------------


def damaged_compass_memory():
    """Eight ideal primitives (the library) and one untried alternative for
    0 deg (index 8) on a robot whose 0 deg move has shrunk to (8, -1):
    measured three times, each time after 0 deg (the repeat pair)."""
    library = compass(20.0)
    alternative = Primitive(0.0, ("0" * 30,), 20.0, 0.0, 0.0)
    memory = Memory.initial([*library, alternative])
    for step in range(3):
        previous = None if step == 0 else 0
        memory = observe(memory, previous, 0, (6.0, -2.0, 0.0), step, trust_prior=False, prior=(20.0, 0, 0))
    return [*library, alternative], memory


def test_observe_keeps_each_pairs_move_and_how_far_moves_scatter():
    _, memory = damaged_compass_memory()
    assert memory.pair_counts[0, 0] == 2 and memory.pair_moves[0, 0] == pytest.approx([6.0, -2.0, 0.0])
    assert memory.pair_counts.sum() == 2  # the first step has no previous
    # Every move lay 14.14 mm from the library's; once measured, 0 deg kept its move.
    assert math.sqrt(memory.discrepancy[0] / memory.discrepancy[1]) == pytest.approx(math.hypot(14, 2))
    assert memory.scatter[0] == pytest.approx([0.0, 2.0])
    back = Memory.from_vector(memory.to_vector(), len(memory.moves))
    for field in ("pair_moves", "pair_counts", "scatter", "pair_scatter", "discrepancy"):
        assert (getattr(back, field) == getattr(memory, field)).all()
    assert memory.to_vector().size == Memory.size(len(memory.moves))


def test_recovery_predicts_a_measured_pair_and_doubts_what_it_has_not_tried():
    _, memory = damaged_compass_memory()
    moves, spreads = predictions(memory, previous=0, tried_floor_mm=0.0)
    assert moves[0] == pytest.approx([6.0, -2.0, 0.0])
    # Its spread: the damage's size, shrunk by each measurement that agreed
    # (2 of 0 deg's moves, 1 of the pair's), never under PAIR_SPREAD_MM.
    assert spreads[0] == pytest.approx(math.hypot(14, 2) / math.sqrt(3 * 2)) and spreads[0] > PAIR_SPREAD_MM
    # The untried alternative keeps its library move, as uncertain as the
    # library's moves have turned out to be.
    assert moves[8] == pytest.approx([20.0, 0.0, 0.0]) and spreads[8] == pytest.approx(math.hypot(14, 2))


def test_recovery_repeats_what_works_and_tries_an_alternative_where_nothing_does():
    primitives, memory = damaged_compass_memory()
    # On the line after 0 deg: the measured 6 mm repeat beats the untried
    # 20 mm alternative, whose promise is as doubtful as the damage is large.
    d = choose_recovery(memory, Candidates.of(primitives, 8), [0.05, 0.0], 0.0, LINE, 0.05, 3, previous=0)
    assert d.index == 0
    # Once 0 deg after 0 deg no longer advances, the alternative is tried.
    stalled = observe(memory, 0, 0, (0.0, -1.0, 0.0), 3, trust_prior=False, prior=(20.0, 0, 0))
    stalled = observe(stalled, 0, 0, (0.0, -1.0, 0.0), 4, trust_prior=False, prior=(20.0, 0, 0))
    d = choose_recovery(stalled, Candidates.of(primitives, 8), [0.05, 0.0], 0.0, LINE, 0.05, 5, previous=0)
    assert d.index == 8 and d.reason == "advance"
    # An intact robot (no move has failed) only ever uses the library.
    fresh = Memory.initial(primitives)
    assert choose_recovery(fresh, Candidates.of(primitives, 8), [0.05, 0.0], 0.0, LINE, 0.05, 0).index == 0


def test_a_noisy_pose_makes_the_library_move_count_for_more():
    library = compass(20.0)
    quiet = observe(Memory.initial(library), None, 0, (8.0, 0.0, 0.0), 0, trust_prior=False, prior=(20, 0, 0))
    assert quiet.moves[0][0] == pytest.approx(8.0)  # no noise: the measurement replaces the prior
    weight = prior_weight_for_noise(3.0)
    assert weight == pytest.approx(2.0)
    noisy = observe(
        Memory.initial(library), None, 0, (8.0, 0.0, 0.0), 0, trust_prior=False, prior=(20, 0, 0),
        prior_weight=weight,
    )  # fmt: skip
    assert noisy.moves[0][0] == pytest.approx(20.0 - 12.0 / 3.0)  # worth two observations besides
