"""The GA sequencer: a LeafSystem that plays a chromosome on the robot (docs/state-machines.md).

It commands R^1..R^q and then HOME, advancing when every module machine
reports settled at the commanded target (or on a timeout, a fault), then
waits for the body to come to rest.  The rules are ``fsm.sequencer_*``;
this system only reads its inputs, calls them, and writes state.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from pydrake.systems.framework import Context, EventStatus, LeafSystem, State

from bsdrake.robot import fsm


def program_vector(program: Sequence[fsm.RobotState], max_steps: int, module_count: int) -> np.ndarray:
    """A program as numbers: [q, state 1, ..., state max_steps], unused rows HOME.

    The layout of the sequencer's program state and, after a request id, of
    its program_request input."""
    rows = np.full((max_steps, module_count), float(fsm.HOME_TARGET))
    rows[: len(program)] = np.asarray(program, dtype=float)
    return np.concatenate([[len(program)], rows.reshape(-1)])


# Layout of the "machine" discrete state: fsm.SequencerState as numbers,
# then the id of the last program request started.
_PHASE, _STEP, _SINCE, _REST_SINCE, _TRANSITIONS, _STARTED = range(6)


class Sequencer(LeafSystem):
    """Plays the program held in its discrete state.

    Input ports:
      module_modes, module_targets: the module machines' outputs, concatenated.
      plant_state: the plant's full state [q; v] (for the body's velocity).
      program_request (optional): [id, q, states...] from the direction
        selector; a new id starts that program when IDLE or DONE (chaining).
    Output ports (read state only):
      command: target code per module.
      status: [phase, transitions, fault count of the current program,
        id of the last request started].
      unsettled_modules: per module, the steps of the current program that
        timed out with it unsettled (fsm.unsettled_modules), for diagnosis.
    With `stop_when_done`, the update that reaches DONE ends the simulation
    (EventStatus.ReachedTermination), so an evaluation lasts as long as the
    robot needs and no longer.

    All state is numeric (program, machine, fault flags): Drake copies it in
    C++ at every update, where Python objects would be deep-copied.
    """

    def __init__(
        self,
        module_count: int,
        max_states: int,
        plant_state_size: int,
        body_velocity_indices: Sequence[int],
        frame_period: float,
        timing: fsm.SequencerTiming,
        rest_linear_speed: float,
        rest_angular_speed: float,
        stop_when_done: bool = True,
    ):
        super().__init__()
        self._count = module_count
        self._max_steps = max_states + 1  # R^1..R^q and the final HOME
        self._body_v = np.asarray(body_velocity_indices, dtype=int)  # [wx wy wz vx vy vz]
        self._timing = timing
        self._rest_linear, self._rest_angular = rest_linear_speed, rest_angular_speed
        self._stop_when_done = stop_when_done
        self.DeclareVectorInputPort(name="module_modes", size=module_count)
        self.DeclareVectorInputPort(name="module_targets", size=module_count)
        self.DeclareVectorInputPort(name="plant_state", size=plant_state_size)
        self._request_port = self.DeclareVectorInputPort(
            name="program_request", size=2 + self._max_steps * module_count
        )
        home = fsm.home_robot_state(module_count)
        self._machine = self.DeclareDiscreteState(self._machine_vector(fsm.SequencerState(), 0))
        self._faults = self.DeclareDiscreteState(np.zeros(self._max_steps + 1))
        self._program = self.DeclareDiscreteState(self._program_vector((home,)))
        self._command = self.DeclareDiscreteState(np.full(module_count, float(fsm.HOME_TARGET)))
        self._status = self.DeclareDiscreteState(np.zeros(4))
        self._unsettled = self.DeclareDiscreteState(np.zeros(module_count))
        self.DeclareStateOutputPort("command", self._command)
        self.DeclareStateOutputPort("status", self._status)
        self.DeclareStateOutputPort("unsettled_modules", self._unsettled)
        self.DeclarePeriodicUnrestrictedUpdateEvent(
            period_sec=frame_period, offset_sec=0.0, update=self._update
        )

    # -- fsm.SequencerState <-> numbers -------------------------------------

    def _program_vector(self, program: Sequence[fsm.RobotState]) -> np.ndarray:
        return program_vector(program, self._max_steps, self._count)

    def _program_of(self, vector: np.ndarray) -> tuple[fsm.RobotState, ...]:
        rows = vector[1:].reshape(self._max_steps, self._count)[: int(vector[0])]
        return tuple(tuple(int(x) for x in row) for row in rows)

    @staticmethod
    def _machine_vector(machine: fsm.SequencerState, started: int) -> np.ndarray:
        rest = math.nan if machine.rest_since is None else machine.rest_since
        return np.array(
            [machine.phase, machine.step, machine.since, rest, machine.transitions, started], dtype=float
        )

    def _fault_flags(self, faults: Sequence[str], program_length: int) -> np.ndarray:
        flags = np.zeros(self._max_steps + 1)
        for fault in faults:
            if fault == "rest_timeout":
                flags[-1] = 1.0
            else:
                label = fault.split(":", 1)[1]
                flags[program_length - 1 if label == "HOME" else int(label[1:]) - 1] = 1.0
        return flags

    def _faults_of(self, flags: np.ndarray, program_length: int) -> tuple[str, ...]:
        faults = tuple(
            f"timeout:{fsm.step_label(i, program_length)}" for i in range(program_length) if flags[i]
        )
        return faults + (("rest_timeout",) if flags[-1] else ())

    def _read(self, context: Context) -> tuple[fsm.SequencerState, tuple[fsm.RobotState, ...]]:
        program = self._program_of(context.get_discrete_state(self._program).value())
        m = context.get_discrete_state(self._machine).value()
        faults = self._faults_of(context.get_discrete_state(self._faults).value(), len(program))
        machine = fsm.SequencerState(
            phase=fsm.SequencerPhase(int(m[_PHASE])),
            step=int(m[_STEP]),
            since=float(m[_SINCE]),
            rest_since=None if math.isnan(m[_REST_SINCE]) else float(m[_REST_SINCE]),
            faults=faults,
            transitions=int(m[_TRANSITIONS]),
        )
        return machine, program

    def _write(self, state: State, machine: fsm.SequencerState, program, started: int) -> None:
        state.get_mutable_discrete_state(self._machine).set_value(self._machine_vector(machine, started))
        state.get_mutable_discrete_state(self._faults).set_value(
            self._fault_flags(machine.faults, len(program))
        )
        command = fsm.sequencer_command(machine, program)
        state.get_mutable_discrete_state(self._command).set_value(np.asarray(command, dtype=float))
        state.get_mutable_discrete_state(self._status).set_value(
            np.array(
                [float(machine.phase), float(machine.transitions), float(len(machine.faults)), float(started)]
            )
        )

    # -- used by the evaluator between runs ---------------------------------

    def load_program(self, context: Context, chromosome: Sequence[fsm.RobotState]) -> None:
        """Start playing `chromosome` (R^1..R^q) from the context's time."""
        if not 1 <= len(chromosome) < self._max_steps:
            raise ValueError(f"program of {len(chromosome)} states; at most {self._max_steps - 1}")
        program = fsm.played_program(chromosome)
        state = context.get_mutable_state()
        state.get_mutable_discrete_state(self._program).set_value(self._program_vector(program))
        started = int(context.get_discrete_state(self._machine).value()[_STARTED])
        self._write(state, fsm.sequencer_start(context.get_time()), program, started)
        state.get_mutable_discrete_state(self._unsettled).set_value(np.zeros(self._count))

    def machine(self, context: Context) -> fsm.SequencerState:
        return self._read(context)[0]

    # -- the decision step --------------------------------------------------

    def _start_requested(self, context: Context, state: State) -> EventStatus:
        """IDLE or DONE: start a program the selector asks for, if any."""
        if not self._request_port.HasValue(context):
            return EventStatus.DidNothing()
        request = self._request_port.Eval(context)
        started = int(context.get_discrete_state(self._machine).value()[_STARTED])
        if int(request[0]) <= started:
            return EventStatus.DidNothing()
        machine, _ = self._read(context)
        program = fsm.played_program(self._program_of(request[1:]))
        state.get_mutable_discrete_state(self._program).set_value(self._program_vector(program))
        self._write(state, fsm.sequencer_start(context.get_time(), machine), program, int(request[0]))
        state.get_mutable_discrete_state(self._unsettled).set_value(np.zeros(self._count))
        return EventStatus.Succeeded()

    def _update(self, context: Context, state: State) -> EventStatus:
        m = context.get_discrete_state(self._machine).value()
        phase = fsm.SequencerPhase(int(m[_PHASE]))
        if phase in (fsm.SequencerPhase.IDLE, fsm.SequencerPhase.DONE):
            return self._start_requested(context, state)
        machine, program = self._read(context)
        command = fsm.sequencer_command(machine, program)
        modes = self.get_input_port(0).Eval(context)
        targets = self.get_input_port(1).Eval(context)
        unsettled = fsm.unsettled_modules(modes, targets, command)
        v = self.get_input_port(2).Eval(context)[self._body_v]
        at_rest = bool(math.hypot(v[3], v[4]) < self._rest_linear and abs(v[2]) < self._rest_angular)
        updated = fsm.sequencer_transition(
            machine, program, not unsettled, at_rest, context.get_time(), self._timing
        )
        self._write(state, updated, program, int(m[_STARTED]))
        step_ended = (updated.phase, updated.step) != (machine.phase, machine.step)
        if unsettled and step_ended and machine.phase is fsm.SequencerPhase.STEPPING:
            # The step timed out: these modules did not get there.
            counts = context.get_discrete_state(self._unsettled).value().copy()
            counts[unsettled] += 1.0
            state.get_mutable_discrete_state(self._unsettled).set_value(counts)
        if updated.phase is fsm.SequencerPhase.DONE and self._stop_when_done:
            return EventStatus.ReachedTermination(self, "program done")
        return EventStatus.Succeeded()
