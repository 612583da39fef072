"""The formal state-machine model of the robot (docs/state-machines.md), pure Python.

A module is a small state machine; the robot is a state machine of state
machines (paper eq. 2), played by a sequencer.  This file is the only place
the transition rules live: the LeafSystems in ``bsdrake.robot.systems`` call these
functions, the tests check them exhaustively, and ``bsdrake.diagrams`` draws
them.  No Drake imports here.
"""

from __future__ import annotations

import dataclasses
import enum
import math
from collections.abc import Sequence

# Target code of the predetermined initial posture; levels are 0..levels-1.
HOME_TARGET = -1


class ModuleMode(enum.IntEnum):
    """What a module is doing.  HOME means settled at the home posture."""

    HOME = 0
    MOVING = 1
    SETTLED = 2


@dataclasses.dataclass(frozen=True)
class ModuleState:
    """HOME, MOVING(target) or SETTLED(level); target is HOME_TARGET or a level."""

    mode: ModuleMode
    target: int

    def __str__(self) -> str:
        if self.mode is ModuleMode.HOME:
            return "HOME"
        name = "HOME" if self.target == HOME_TARGET else str(self.target)
        return f"{self.mode.name}({name})"

    def settled_at(self, target: int) -> bool:
        return self.target == target and self.mode is not ModuleMode.MOVING


MODULE_INITIAL_STATE = ModuleState(ModuleMode.HOME, HOME_TARGET)


def level_angle(level: int, levels: int, angle_max: float) -> float:
    """Angle of discrete level k: -max + k * 2 max / (levels - 1)."""
    return -angle_max + level * (2.0 * angle_max) / (levels - 1)


def target_angle(target: int, levels: int, angle_max: float, home_angle: float) -> float:
    """Servo set point for a target code (a level, or HOME_TARGET)."""
    if target == HOME_TARGET:
        return home_angle
    return level_angle(target, levels, angle_max)


def module_at_target(q: float, v: float, goal: float, angle_tol: float, speed_tol: float) -> bool:
    """The settle guard: the joint is near its set point and nearly still."""
    return abs(q - goal) < angle_tol and abs(v) < speed_tol


def module_transition(state: ModuleState, command: int, at_target: bool) -> ModuleState:
    """One decision step of a module's machine.

    A command different from the current target starts MOVING toward it,
    from any state.  MOVING becomes SETTLED (or HOME, for the home target)
    once the settle guard holds.  Otherwise the state is kept.
    """
    if command != state.target:
        return ModuleState(ModuleMode.MOVING, command)
    if state.mode is ModuleMode.MOVING and at_target:
        mode = ModuleMode.HOME if command == HOME_TARGET else ModuleMode.SETTLED
        return ModuleState(mode, command)
    return state


def all_module_states(levels: int) -> list[ModuleState]:
    """Every reachable module state (for exhaustive checks and drawings)."""
    states = [MODULE_INITIAL_STATE, ModuleState(ModuleMode.MOVING, HOME_TARGET)]
    for k in range(levels):
        states += [ModuleState(ModuleMode.MOVING, k), ModuleState(ModuleMode.SETTLED, k)]
    return states


# ----------------------------------------------------------------------------
# The robot: a sequencer that plays R^0 = HOME, R^1..R^q, HOME.

RobotState = tuple[int, ...]


def home_robot_state(module_count: int) -> RobotState:
    return (HOME_TARGET,) * module_count


class SequencerPhase(enum.IntEnum):
    """IDLE holds HOME with no program; STEPPING plays program[step];
    RESTING waits for the body to come to rest; DONE holds HOME."""

    IDLE = 0
    STEPPING = 1
    RESTING = 2
    DONE = 3


@dataclasses.dataclass(frozen=True)
class SequencerTiming:
    step_timeout: float
    rest_duration: float
    rest_timeout: float


@dataclasses.dataclass(frozen=True)
class SequencerState:
    """Where the sequencer is in its program, and what went wrong so far."""

    phase: SequencerPhase = SequencerPhase.IDLE
    # Index into the played program (robot states R^1..R^q then HOME).
    step: int = 0
    # Time the current step (or the rest wait) began.
    since: float = 0.0
    # Time the body was first seen at rest in the current rest streak.
    rest_since: float | None = None
    # Faults of this run, e.g. "timeout:R2", "rest_timeout".
    faults: tuple[str, ...] = ()
    # Number of robot-state transitions commanded so far.
    transitions: int = 0


def played_program(chromosome: Sequence[RobotState]) -> tuple[RobotState, ...]:
    """The robot states the sequencer commands: R^1..R^q, then HOME again."""
    if not chromosome:
        raise ValueError("a program needs at least one robot state")
    return tuple(tuple(s) for s in chromosome) + (home_robot_state(len(chromosome[0])),)


def sequencer_start(t: float, previous: SequencerState | None = None) -> SequencerState:
    """Begin playing a program at time t (from IDLE, or DONE when chaining).

    Transitions count on across chained programs; faults are per program."""
    transitions = previous.transitions if previous else 0
    return SequencerState(SequencerPhase.STEPPING, 0, t, None, (), transitions + 1)


def sequencer_command(state: SequencerState, program: Sequence[RobotState]) -> RobotState:
    """The robot state commanded in `state` (HOME outside STEPPING)."""
    if state.phase is SequencerPhase.STEPPING:
        return tuple(program[state.step])
    return home_robot_state(len(program[-1]))


def unsettled_modules(modes: Sequence[float], targets: Sequence[float], command: RobotState) -> list[int]:
    """The modules not yet settled at the commanded state: still MOVING, or
    not yet targeting it.  A step whose modules are all settled may advance;
    those left when it times out are the ones whose servos did not get there
    (a limp module never settles: the diagnosis of damage reads them)."""
    return [
        i for i, c in enumerate(command) if int(modes[i]) == ModuleMode.MOVING or int(round(targets[i])) != c
    ]


def step_label(step: int, program_length: int) -> str:
    return "HOME" if step == program_length - 1 else f"R{step + 1}"


def sequencer_transition(
    state: SequencerState,
    program: Sequence[RobotState],
    all_settled: bool,
    at_rest: bool,
    t: float,
    timing: SequencerTiming,
) -> SequencerState:
    """One decision step of the robot's machine.

    STEPPING(i) advances when every module is settled at program[i], or
    after `step_timeout` (a fault); after the final HOME it goes RESTING.
    RESTING ends in DONE once the body has been at rest for `rest_duration`,
    or after `rest_timeout` (a fault).  IDLE and DONE are kept.
    """
    phase = state.phase
    if phase is SequencerPhase.STEPPING:
        timed_out = t - state.since >= timing.step_timeout - 1e-12
        if not (all_settled or timed_out):
            return state
        faults = state.faults
        if not all_settled:
            faults += (f"timeout:{step_label(state.step, len(program))}",)
        if state.step + 1 < len(program):
            return dataclasses.replace(
                state,
                step=state.step + 1,
                since=t,
                faults=faults,
                transitions=state.transitions + 1,
            )
        return SequencerState(SequencerPhase.RESTING, state.step, t, None, faults, state.transitions)
    if phase is SequencerPhase.RESTING:
        rest_since = (state.rest_since if state.rest_since is not None else t) if at_rest else None
        if rest_since is not None and t - rest_since >= timing.rest_duration - 1e-12:
            return dataclasses.replace(state, phase=SequencerPhase.DONE, rest_since=rest_since)
        if t - state.since >= timing.rest_timeout - 1e-12:
            return dataclasses.replace(
                state,
                phase=SequencerPhase.DONE,
                rest_since=rest_since,
                faults=state.faults + ("rest_timeout",),
            )
        return dataclasses.replace(state, rest_since=rest_since)
    return state


def worst_case_duration(program_length: int, timing: SequencerTiming, frame: float) -> float:
    """An upper bound on how long a program can take (every step timing out)."""
    frames = math.ceil(timing.step_timeout / frame) + 2
    return program_length * frames * frame + timing.rest_timeout + 4 * frame
