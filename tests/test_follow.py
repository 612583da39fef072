"""Path following through Drake's Simulator with real primitives: one
simulation, chained primitives, the end of a short line reached."""

import json
import math

import yaml

from bsdrake.robot.encoding import chromosome_from_hex
from tests.conftest import run_bsdrake

# A one-state chromosome evolved by the paper-profile GA for 0 deg (generation
# 53 of seed 1).  Only the chromosome is taken from there: what it does is
# measured here, on the plant.
PRIMITIVE = ["1e48d4ffa9057704e7669a076a4bc4"]


def test_follows_a_short_line_to_its_end(traced_evaluator, tmp_path):
    record = traced_evaluator.evaluate(chromosome_from_hex(PRIMITIVE, 30, 1, 6), 0.0)
    step = math.hypot(record.dx_mm, record.dy_mm)
    assert step > 10.0
    library = {
        "primitives": [
            {
                "direction_deg": 0.0,
                "chromosome": PRIMITIVE,
                "dx_mm": record.dx_mm,
                "dy_mm": record.dy_mm,
                "yaw_deg": record.yaw_deg,
            }
        ]
    }
    (tmp_path / "lib.yaml").write_text(yaml.safe_dump(library))
    heading = math.degrees(math.atan2(record.dy_mm, record.dx_mm))
    (tmp_path / "line.yaml").write_text(
        f"path: {{type: line, length: {3 * step / 1000:.4f}, heading_deg: {heading:.3f}}}\n"
        "end_tolerance_mm: 10\nmax_primitives: 8\n"
    )
    result = run_bsdrake(
        "follow",
        "--path",
        str(tmp_path / "line.yaml"),
        "--library",
        str(tmp_path / "lib.yaml"),
        "--out",
        str(tmp_path / "out"),
        "--json",
    )
    assert result.returncode == 0, result.stderr
    out = json.loads(result.stdout)
    assert out["reached"] and out["stop_reason"] == "reached"
    assert out["final_error_mm"] <= 10.0
    assert out["steps"] >= 2 and out["primitives_used"] == {"0": out["steps"]}
    assert out["transitions"] == 2 * out["steps"]  # HOME -> R1 -> HOME each, never reset
    for key in ("max_cross_track_mm", "rms_cross_track_mm", "sim_time_s"):
        assert out[key] > 0
    # Where the steps land is part of the trajectory, so it cannot exceed its worst point.
    assert 0 <= out["max_step_end_cross_track_mm"] <= out["max_cross_track_mm"]
    lines = (tmp_path / "out" / "trajectory.csv").read_text().splitlines()
    assert lines[0] == "t_s,x_m,y_m,yaw_rad,cross_track_mm"
    t = [float(row.split(",")[0]) for row in lines[1:]]
    assert t[0] == 0.0 and all(b > a for a, b in zip(t, t[1:], strict=False))  # one simulation
    assert (tmp_path / "out" / "follow.png").stat().st_size > 10000


def _chained_step_errors_mm(evaluator, hex_states: list[str], steps: int) -> list[float]:
    """Chain one primitive `steps` times along a long line; return how far each
    step lands from the position predicted from its measured displacement."""
    import numpy as np

    from bsdrake.following.follower import PathFollower, plot_decisions
    from bsdrake.following.paths import path_from_data
    from bsdrake.following.rules import predicted_position
    from bsdrake.library.primitives import Primitive

    record = evaluator.evaluate(chromosome_from_hex(hex_states, 30, 1, 6), 0.0)
    primitive = Primitive(0.0, tuple(hex_states), record.dx_mm, record.dy_mm, record.yaw_deg)
    path = path_from_data(
        {"path": {"type": "line", "length": 1.0, "heading_deg": 0}, "max_primitives": steps}, "<test>"
    )
    _, _, log = PathFollower(evaluator.scenario, path, [primitive]).run()
    decisions = plot_decisions(log)
    errors = []
    for (_, x0, y0, h0), (_, x1, y1, _) in zip(decisions, decisions[1:], strict=False):
        predicted = predicted_position((x0, y0), h0, primitive)
        errors.append(float(np.linalg.norm(predicted - (x1, y1)) * 1000.0))
    return errors


def test_a_primitive_back_at_home_repeats_its_move_and_hooked_legs_do_not(traced_evaluator):
    """Why F penalises modules off HOME: chaining relies on every step doing
    what the primitive did from the initial posture."""
    from tests.test_evaluator import HOOKED_LEGS

    returning = _chained_step_errors_mm(traced_evaluator, PRIMITIVE, 4)
    assert len(returning) == 4 and max(returning) < 2.0
    hooked = _chained_step_errors_mm(traced_evaluator, HOOKED_LEGS, 4)
    assert hooked[0] < 0.1  # the first step starts from the initial posture ...
    assert min(hooked[1:]) > 8.0  # ... the later ones from legs still hooked


def test_the_follow_plot_groups_the_repertoires_alternatives_in_one_legend_entry(tmp_path):
    """Plotting only (no plant): a recovery run may try dozens of
    alternatives; they share one legend entry, the library's are named."""
    import matplotlib
    import numpy as np

    from bsdrake.following.paths import PathSpec
    from bsdrake.library.primitives import Primitive
    from bsdrake.output.plots import follow_plot

    library = [Primitive(float(d), ("0" * 30,), 20.0, 0.0, 0.0) for d in (0, 90)]
    repertoire = [Primitive(float(d), ("1" * 30,), 20.0, 0.0, 0.0) for d in range(5, 360, 13)]
    path = PathSpec(np.array([[0.0, 0.0], [0.1, 0.0]]), end_tolerance_m=0.01, max_primitives=40)
    decisions = [(i, 0.003 * i, 0.0, 0.0) for i in range(len(library) + len(repertoire))]
    xy = np.array([[0.0, 0.0], [0.1, 0.0]])
    with matplotlib.rc_context({"svg.fonttype": "none"}):  # legend text kept as text
        follow_plot({"run": (xy, decisions)}, path, library + repertoire, tmp_path / "f", "t", len(library))
    svg = (tmp_path / "f.svg").read_text()
    assert svg.count("alternative from the repertoire") == 1
    assert "0° primitive" in svg and "90° primitive" in svg and "5° primitive" not in svg
