"""The formal state-machine model, checked exhaustively (pure logic: no plant)."""

import itertools

import pytest

from bsdrake.robot import fsm

LEVELS = 16
TIMING = fsm.SequencerTiming(step_timeout=0.7, rest_duration=0.06, rest_timeout=1.0)
FRAME = 0.02


def test_every_module_state_reaches_settled_under_a_held_command():
    commands = [fsm.HOME_TARGET, *range(LEVELS)]
    for start in fsm.all_module_states(LEVELS):
        for c in commands:
            for delay in range(4):  # the guard may be false for a while
                s = start
                for step in range(delay + 2):
                    s = fsm.module_transition(s, c, at_target=step >= delay)
                assert s.settled_at(c), (start, c, delay, s)
                expected = fsm.ModuleMode.HOME if c == fsm.HOME_TARGET else fsm.ModuleMode.SETTLED
                assert s.mode is expected


def test_module_transitions_stay_in_the_state_space_and_follow_the_rules():
    space = set(fsm.all_module_states(LEVELS))
    for s in space:
        for c in [fsm.HOME_TARGET, *range(LEVELS)]:
            for g in (False, True):
                t = fsm.module_transition(s, c, g)
                assert t in space
                if c != s.target:
                    assert t == fsm.ModuleState(fsm.ModuleMode.MOVING, c)
                elif s.mode is not fsm.ModuleMode.MOVING:
                    assert t == s  # settled modules hold
                else:
                    assert t.mode is (
                        fsm.ModuleMode.MOVING
                        if not g
                        else (fsm.ModuleMode.HOME if c == fsm.HOME_TARGET else fsm.ModuleMode.SETTLED)
                    )


def test_level_angles_span_the_range_in_16_states():
    import math

    angles = [fsm.level_angle(k, LEVELS, math.pi / 3) for k in range(LEVELS)]
    assert angles[0] == pytest.approx(-math.pi / 3) and angles[-1] == pytest.approx(math.pi / 3)
    assert all(b > a for a, b in zip(angles, angles[1:], strict=False))


def _run_sequencer(q: int, settle_pattern, rest_pattern):
    program = fsm.played_program([(k % LEVELS,) * 3 for k in range(q)])
    s = fsm.sequencer_start(0.0)
    t = 0.0
    phases = [s.phase]
    for i in range(10_000):
        t = round(t + FRAME, 10)
        s2 = fsm.sequencer_transition(
            s,
            program,
            settle_pattern[i % len(settle_pattern)],
            rest_pattern[i % len(rest_pattern)],
            t,
            TIMING,
        )
        # Legal moves only: the step index never goes back, phases only advance.
        assert s2.phase >= s.phase and (s2.step >= s.step)
        s = s2
        phases.append(s.phase)
        if s.phase is fsm.SequencerPhase.DONE:
            return s, t, program
    raise AssertionError("sequencer never finished")


@pytest.mark.parametrize("q", range(1, 7))
def test_every_sequence_ends_at_home_and_done(q):
    """All settle/rest input patterns up to period 3 (incl. never settling, never at rest)."""
    patterns = [p for n in (1, 2, 3) for p in itertools.product((False, True), repeat=n)]
    bound = fsm.worst_case_duration(q + 1, TIMING, FRAME)
    for settle, rest in itertools.product(patterns, patterns):
        s, t, program = _run_sequencer(q, settle, rest)
        assert fsm.sequencer_command(s, program) == fsm.home_robot_state(3)
        assert t <= bound
        assert s.transitions == q + 1
        if not any(settle):
            assert [f for f in s.faults if f.startswith("timeout")] == (
                [f"timeout:R{i + 1}" for i in range(q)] + ["timeout:HOME"]
            )
        if all(settle):
            assert not any(f.startswith("timeout") for f in s.faults)
        if not any(rest):
            assert "rest_timeout" in s.faults


def test_sequencer_commands_the_program_in_order():
    program = fsm.played_program([(1, 2), (3, 4)])
    s = fsm.sequencer_start(0.0)
    seen = [fsm.sequencer_command(s, program)]
    t = 0.0
    while s.phase is fsm.SequencerPhase.STEPPING:
        t += FRAME
        s = fsm.sequencer_transition(s, program, True, False, t, TIMING)
        seen.append(fsm.sequencer_command(s, program))
    assert seen == [(1, 2), (3, 4), (fsm.HOME_TARGET,) * 2, (fsm.HOME_TARGET,) * 2]
