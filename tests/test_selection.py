"""The direction-selection rule (Fig. 5) and path specs, on synthetic
primitives (pure logic: no plant)."""

import math
import subprocess
import sys

import numpy as np
import pytest

from bsdrake.errors import ConfigError
from bsdrake.library import Primitive
from bsdrake.paths import PathSpec, load_path
from bsdrake.selection import choose_primitive, predicted_position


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


@pytest.mark.parametrize("text, fragment", [
    ("path: {type: polyline, points: [[0, 0]]}\n",
     "path.points = [[0, 0]]: a path needs at least 2 points"),
    ("path: {type: polyline, points: [[0, 0], [0, 0]]}\n", "has zero length"),
    ("path: {type: polyline, points: [[0, 0], [a, 1]]}\n",
     "path.points[1][0] = 'a': expected a finite number"),
    ("path: {type: line, length: 0}\n", "path.length = 0.0: must be > 0"),
    ("path: {type: spiral}\n", "path.type = 'spiral': must be line, polyline, arc or samples"),
    ("path: {type: arc, radius: 0.1}\n", "path.sweep_deg: missing"),
    ("path: {type: line, length: 0.1}\nspeed: 3\n", "speed = 3: unknown key"),
])
def test_bad_paths_are_one_line_errors(tmp_path, text, fragment):
    f = tmp_path / "p.yaml"
    f.write_text(text)
    with pytest.raises(ConfigError) as info:
        load_path(f)
    assert fragment in str(info.value) and str(f) in str(info.value)
    result = subprocess.run([sys.executable, "-m", "bsdrake", "follow", "--path", str(f), "--library",
                             str(f), "--out", str(tmp_path / "o")], capture_output=True, text=True)
    assert result.returncode == 2 and fragment in result.stderr and "Traceback" not in result.stderr


def test_path_types():
    arc = PathSpec(np.zeros((2, 2)) + [[0, 0], [1, 0]])
    assert arc.length == pytest.approx(1.0)
    import yaml

    from bsdrake.paths import path_from_data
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
