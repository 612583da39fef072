"""Faults and noisy sensing as scenario keys, on the real plant: each fault
mode changes the plant as documented, noise is seeded and reproducible, and
bad keys are one line naming file, key and value."""

import json

import numpy as np
import pytest

from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.evaluator import Evaluator
from bsdrake.robot.diagram import LIMP_EFFORT_LIMIT
from bsdrake.robot.sdf import MODEL_NAME
from tests.conftest import run_bsdrake
from tests.test_touch_sensors import OBSTACLE, SWEEP_LEFT, touch_after

# Leg 0 held near HOME (level 7, -4 deg) while legs 1-4 swing hard: a free
# leg 0 is dragged by its neighbours' push on the body.
DRAGGED = [tuple([7] * 6 + [3, 12, 3, 12, 3, 12] * 4)]
LEG0_LIMP = {"faults": [{"leg": 0, "module": "all", "mode": "limp"}]}


def leg0_excursion(overrides: dict) -> tuple[np.ndarray, list[str], np.ndarray]:
    """How far each of leg 0's joints moves from where it starts [rad], the
    faults, and each module's timed-out steps (the sequencer's unsettled_modules)."""
    evaluator = Evaluator(load_scenario(overrides=overrides))
    faults = evaluator.run_program(DRAGGED)
    q = evaluator.trajectory().joint_q[:, :6]
    return np.abs(q - q[0]).max(axis=0), faults, evaluator.unsettled_modules()


def test_a_limp_leg_swings_free_and_the_step_timeout_governs():
    nominal, nominal_faults, nominal_unsettled = leg0_excursion({})
    limp, limp_faults, limp_unsettled = leg0_excursion(LEG0_LIMP)
    assert nominal.max() < 0.2 and not nominal_faults  # held by its servos
    assert limp[0] > 0.3 and limp[0] > 2 * nominal[0]  # dragged round by the others
    assert "timeout:R1" in limp_faults  # a limp module never settles at its command
    # The sequencer tells which: leg 0's modules, and no other (what diagnosis reads).
    assert not nominal_unsettled.any()
    assert (limp_unsettled[:6] >= 1).sum() >= 5 and not limp_unsettled[6:].any()


def test_a_locked_module_stays_put_at_home_or_at_its_angle():
    held, faults, unsettled = leg0_excursion({"faults": [{"leg": 0, "module": "all", "mode": "locked"}]})
    assert held.max() < 0.02 and "timeout:R1" in faults
    assert (unsettled[:6] >= 1).all()  # held at HOME, commanded to level 7: never there
    evaluator = Evaluator(
        load_scenario(overrides={"faults": [{"leg": 1, "module": 0, "mode": "locked", "angle": 0.5}]})
    )
    evaluator.run_program([tuple([15] * 30)])  # every module commanded to +60 deg
    q = evaluator.trajectory().joint_q
    assert np.abs(q[:, 6] - 0.5).max() < 0.02  # leg 1's base, locked at 0.5 rad from the start
    assert q[-1, 7] < 0.1 and np.abs(q[:, 0]).max() > 0.9  # the others moved and came home
    # F's off-HOME term leaves the locked module out (no command brings it
    # HOME); counted as the intact robot counts, it is one module more.
    intact_count = Evaluator(load_scenario()).modules_off_home(q[-1])
    assert evaluator.modules_off_home(q[-1]) == intact_count - 1


def test_a_weak_servo_has_its_share_of_the_effort_and_a_limp_one_none():
    scenario = load_scenario(
        overrides={
            "faults": [
                {"leg": 4, "module": 3, "mode": "weak", "effort_scale": 0.3},
                {"leg": 2, "module": "all", "mode": "limp"},
                {"leg": 2, "module": 5, "mode": "weak", "effort_scale": 0.5},  # later overrides
            ]
        }
    )
    plant = Evaluator(scenario).robot.plant
    instance = plant.GetModelInstanceByName(MODEL_NAME)

    def limit(name):
        return plant.GetJointActuatorByName(name, instance).effort_limit()

    assert limit("leg4_joint3") == pytest.approx(0.3 * scenario.robot.effort_limit)
    assert [limit(f"leg2_joint{m}") for m in range(5)] == [LIMP_EFFORT_LIMIT] * 5
    assert limit("leg2_joint5") == pytest.approx(0.5 * scenario.robot.effort_limit)
    assert limit("leg0_joint0") == scenario.robot.effort_limit


def follow(tmp_path, name: str, config: str) -> dict:
    cfg = tmp_path / f"{name}.yaml"
    cfg.write_text(config)
    path = tmp_path / "line.yaml"
    path.write_text("path: {type: line, length: 0.06, heading_deg: 0}\nmax_primitives: 5\n")
    library = "studies/results/table2-paper-c30/primitives.yaml"
    result = run_bsdrake(
        "follow", "--path", path, "--library", library, "--config", cfg, "--out", tmp_path / name,
        "--selection", "adaptive", "--json",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    return json.loads((tmp_path / name / "decisions.json").read_text())


def test_pose_noise_is_seeded_the_same_scenario_gives_the_same_walk(tmp_path):
    noisy = "sensing: {pose_noise_mm: 4.0, heading_noise_deg: 2.0, seed: 3}\n"
    first, again = follow(tmp_path, "a", noisy), follow(tmp_path, "b", noisy)
    other = follow(tmp_path, "c", noisy.replace("seed: 3", "seed: 4"))
    quiet = follow(tmp_path, "d", "sensing: {pose_noise_mm: 0.0}\n")
    assert first == again
    # The measured progress differs with the noise; where the robot truly is
    # is logged, so a noise-free walk's progress is its position's.
    assert [d["progress_m"] for d in first] != [d["progress_m"] for d in other]
    assert all(abs(d["progress_m"] - d["x_m"]) < 1e-9 for d in quiet[:3])
    assert any(abs(d["progress_m"] - d["x_m"]) > 1e-4 for d in first)


def test_the_pose_filter_changes_nothing_without_noise_and_is_seeded_with_it(tmp_path):
    """On the plant: the learning rule decides from the estimate (the logged
    progress is the estimate's), the same as from the measurement when the
    pose is exact, and the same every time when it is not."""
    quiet = follow(tmp_path, "a", "sensing: {pose_noise_mm: 0.0}\n")
    quiet_filtered = follow(tmp_path, "b", "sensing: {pose_noise_mm: 0.0, pose_filter: true}\n")
    noisy = "sensing: {pose_noise_mm: 4.0, seed: 3}\n"
    filtered = noisy.replace("}", ", pose_filter: true}")
    plain = follow(tmp_path, "c", noisy)
    first, again = follow(tmp_path, "d", filtered), follow(tmp_path, "e", filtered)
    assert quiet == quiet_filtered
    assert first == again
    assert [d["progress_m"] for d in first[1:]] != [d["progress_m"] for d in plain[1:]]


def test_touch_dropout_is_seeded_and_loses_readings(scenario):
    def readings(dropout: float, seed: int = 0) -> np.ndarray:
        s = load_scenario(overrides={"sensing": {"touch_dropout": dropout, "seed": seed}})
        return touch_after(Evaluator(s, obstacles=[OBSTACLE]), SWEEP_LEFT, 0.5)

    assert readings(0.0)[:6, 0].any()  # the wall is felt ...
    assert not readings(1.0).any()  # ... and lost with certainty
    half = readings(0.5, seed=1)
    assert np.array_equal(half, readings(0.5, seed=1)) and half.sum() <= readings(0.0).sum()


@pytest.mark.parametrize(
    "text, fragment",
    [
        (
            "faults: [{leg: 0, module: 0, mode: melted}]",
            "faults[0].mode = 'melted': must be limp, locked or weak",
        ),
        ("faults: [{leg: 5, module: 0, mode: limp}]", "faults[0].leg = 5: must be in 0..4"),
        ("faults: [{leg: 1, module: 6, mode: limp}]", "faults[0].module = 6: must be all or in 0..5"),
        (
            "faults: [{leg: 1, module: 2, mode: weak, effort_scale: 1.2}]",
            "faults[0].effort_scale = 1.2: must be in (0, 1]",
        ),
        ("faults: [{leg: 1, module: 2, mode: weak, effort_scale: 0}]", "faults[0].effort_scale = 0.0"),
        ("sensing: {pose_noise_mm: -2}", "sensing.pose_noise_mm = -2.0: must be >= 0"),
        ("sensing: {touch_dropout: 1.5}", "sensing.touch_dropout = 1.5: must be in [0, 1]"),
        ("sensing: {pose_filter: 1}", "sensing.pose_filter = 1: expected true or false"),
        ("faults: [{leg: 1, mode: limp}]", "faults[0].module: missing"),
    ],
)
def test_bad_fault_and_sensing_keys_are_one_line_errors(tmp_path, text, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(text + "\n")
    result = run_bsdrake("simulate", "--direction", "0", "--chromosome", "7" * 30, "--config", path)
    assert result.returncode == 2 and "Traceback" not in result.stderr
    assert result.stderr.count("\n") == 1 and str(path) in result.stderr and fragment in result.stderr


def test_a_repeated_primitive_times_out_only_the_broken_module():
    """The data a per-primitive diagnosis reads (studies/experiments/intact_timeouts.py):
    played a second time after itself, a primitive that swings leg 0's base
    module times that module out when it is limp, and nothing on the intact robot."""
    from bsdrake.robustness.damage_mapping import repeated_timeouts_task

    program = ["f00000777777777777777777777777"]
    intact = repeated_timeouts_task(Evaluator(load_scenario()), program)
    limp_base = {"faults": [{"leg": 0, "module": 0, "mode": "limp"}]}
    broken = repeated_timeouts_task(Evaluator(load_scenario(overrides=limp_base)), program)
    assert not any(intact)
    assert broken[0] >= 1 and not any(broken[1:])
