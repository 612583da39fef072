"""Real evaluations through Drake's Simulator on the MultibodyPlant with contact."""

import json
import subprocess
import sys

import numpy as np
import pytest

from bsdrake.evaluation.fitness import fitness_terms
from bsdrake.robot import fsm
from tests.conftest import DEMO_STATE


def test_one_state_chromosome_moves_the_robot_and_returns_home(traced_evaluator, demo_chromosome):
    record = traced_evaluator.evaluate(demo_chromosome, 0.0)
    assert not record.failed and record.faults == []
    assert np.hypot(record.dx_mm, record.dy_mm) > 2.0  # a measurable move
    assert record.transitions == 2  # HOME -> R1 -> HOME
    assert traced_evaluator.sequencer_state().phase is fsm.SequencerPhase.DONE
    states = traced_evaluator.module_states()
    assert all(s == fsm.MODULE_INITIAL_STATE for s in states)  # every module back at HOME, settled
    q = traced_evaluator.trajectory().joint_q[-1]
    assert np.max(np.abs(q)) < traced_evaluator.scenario.controller.settle_angle_tolerance


def test_record_agrees_with_the_logged_trajectory(traced_evaluator, demo_chromosome):
    for direction in (0.0, 135.0, 270.0):
        record = traced_evaluator.evaluate(demo_chromosome, direction)
        traj = traced_evaluator.trajectory()
        assert np.allclose(traj.xy[0], 0.0, atol=1e-9)  # starts at the origin
        assert traj.t[-1] == pytest.approx(record.sim_time_s)
        dt = np.diff(traj.t)
        assert np.allclose(dt, traced_evaluator.scenario.plant.time_step)  # every plant step
        terms = fitness_terms(traj.xy, direction, 20.0, 1, 1)
        assert record.n_off_home == 0
        assert record.d_path_mm == terms.d_path_mm and record.d_target_mm == terms.d_target_mm
        assert record.fitness == pytest.approx(record.d_path_mm + record.d_target_mm + 0)
        assert record.dx_mm == pytest.approx(traj.xy[-1, 0] * 1000)
        assert record.dy_mm == pytest.approx(traj.xy[-1, 1] * 1000)
        assert record.yaw_deg == pytest.approx(np.degrees(traj.yaw[-1] - traj.yaw[0]))


# Found by the paper profile under eq. (4) alone (direction 0, F 2.59): legs 1
# and 2 curl into each other, hook, and stay hooked when commanded HOME.
HOOKED_LEGS = ["945d44af1aef4a760d92ee45074a50"]


def test_legs_that_stay_hooked_are_counted_off_home_and_penalised(traced_evaluator):
    from bsdrake.robot.encoding import chromosome_from_hex

    evaluator = traced_evaluator
    f = evaluator.scenario.fitness
    record = evaluator.evaluate(chromosome_from_hex(HOOKED_LEGS, 30, f.n_min, f.n_max), 0.0)
    q = evaluator.trajectory().joint_q[-1].reshape(5, 6)
    tolerance = evaluator.scenario.controller.settle_angle_tolerance
    off = np.abs(q) > tolerance
    assert off[1].any() and off[2].any() and not off[[0, 3, 4]].any()  # only legs 1 and 2
    assert record.n_off_home == int(off.sum()) >= 4
    assert record.fitness == pytest.approx(
        record.d_path_mm + record.d_target_mm + f.off_home_penalty_mm * record.n_off_home
    )


def test_module_and_sequencer_traces_follow_the_formal_model(traced_evaluator):
    rng = np.random.default_rng(7)
    chromosome = [tuple(int(x) for x in rng.integers(0, 16, 30)) for _ in range(3)]
    traced_evaluator.evaluate(chromosome, 0.0)
    logs = {
        k: v.FindLog(traced_evaluator.context).data().T
        for k, v in traced_evaluator.robot.trace_loggers.items()
    }
    modes, targets, commands = logs["mode"], logs["target"], logs["command"]
    status = logs["sequencer_status"]
    assert len(modes) > 10
    # Drake publishes a sample at time t before the updates at t, so sample
    # k + 1 is what the update at t_k made of sample k.
    checked = 0
    for k in range(len(modes) - 1):
        for i in range(30):
            before = fsm.ModuleState(fsm.ModuleMode(int(modes[k, i])), int(targets[k, i]))
            after = fsm.ModuleState(fsm.ModuleMode(int(modes[k + 1, i])), int(targets[k + 1, i]))
            command = int(commands[k, i])
            legal = {fsm.module_transition(before, command, g) for g in (False, True)}
            assert after in legal, (k, i, before, command, after)
            checked += after != before
        # Sequencer: phases only advance, transitions count only up.
        assert status[k + 1, 0] >= status[k, 0] and status[k + 1, 1] >= status[k, 1]
    assert checked > 30  # the trace really moved through states
    # The commands played are exactly R1, R2, R3, HOME in that order.
    played = [tuple(int(x) for x in row) for row in commands]
    distinct = [s for j, s in enumerate(played) if j == 0 or s != played[j - 1]]
    assert distinct[-4:] == [*chromosome, fsm.home_robot_state(30)]


def test_same_chromosome_gives_a_bit_identical_record(traced_evaluator, demo_chromosome):
    first = traced_evaluator.evaluate(demo_chromosome, 45.0).to_json()
    rng = np.random.default_rng(1)
    traced_evaluator.evaluate([tuple(int(x) for x in rng.integers(0, 16, 30))], 90.0)
    again = traced_evaluator.evaluate(demo_chromosome, 45.0).to_json()
    assert json.dumps(first, sort_keys=True) == json.dumps(again, sort_keys=True)
    out = subprocess.run(
        [
            sys.executable,
            "-m",
            "bsdrake",
            "simulate",
            "--direction",
            "45",
            "--chromosome",
            DEMO_STATE,
            "--json",
        ],
        capture_output=True,
        text=True,
        check=True,
    )
    fresh = json.loads(out.stdout)
    # The new process built its own diagram with the trace loggers off: same physics.
    assert json.dumps(fresh, sort_keys=True) == json.dumps(first, sort_keys=True)
