"""The GA sequencer: a LeafSystem that plays a chromosome on the robot (D2).

It commands R^1..R^q and then HOME, advancing when every module machine
reports settled at the commanded target (or on a timeout, a fault), then
waits for the body to come to rest.  The rules are ``fsm.sequencer_*``;
this system only reads its inputs, calls them, and writes state.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.common.value import AbstractValue
from pydrake.systems.framework import Context, EventStatus, LeafSystem, State

from bsdrake import fsm


class Sequencer(LeafSystem):
    """Plays the program held in its abstract state.

    Input ports:
      module_modes, module_targets: the module machines' outputs, concatenated.
      plant_state: the plant's full state [q; v] (for the body's velocity).
    Output ports (read state only):
      command: target code per module.
      status: [phase, transitions, fault count].
    With `stop_when_done`, the update that reaches DONE ends the simulation
    (EventStatus.ReachedTermination), so an evaluation lasts as long as the
    robot needs and no longer.
    """

    def __init__(
        self,
        module_count: int,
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
        self._body_v = np.asarray(body_velocity_indices, dtype=int)  # [wx wy wz vx vy vz]
        self._timing = timing
        self._rest_linear, self._rest_angular = rest_linear_speed, rest_angular_speed
        self._stop_when_done = stop_when_done
        self.DeclareVectorInputPort(name="module_modes", size=module_count)
        self.DeclareVectorInputPort(name="module_targets", size=module_count)
        self.DeclareVectorInputPort(name="plant_state", size=plant_state_size)
        self._machine = self.DeclareAbstractState(AbstractValue.Make(fsm.SequencerState()))
        empty: tuple[fsm.RobotState, ...] = (fsm.home_robot_state(module_count),)
        self._program = self.DeclareAbstractState(AbstractValue.Make(empty))
        self._command = self.DeclareDiscreteState(np.full(module_count, float(fsm.HOME_TARGET)))
        self._status = self.DeclareDiscreteState(np.zeros(3))
        self.DeclareStateOutputPort("command", self._command)
        self.DeclareStateOutputPort("status", self._status)
        self.DeclarePeriodicUnrestrictedUpdateEvent(
            period_sec=frame_period, offset_sec=frame_period, update=self._update
        )

    # -- used by the evaluator between runs ---------------------------------

    def load_program(self, context: Context, chromosome: Sequence[fsm.RobotState]) -> None:
        """Start playing `chromosome` (R^1..R^q) from the context's time."""
        program = fsm.played_program(chromosome)
        machine = fsm.sequencer_start(context.get_time())
        context.SetAbstractState(int(self._program), program)
        context.SetAbstractState(int(self._machine), machine)
        self._write(context.get_mutable_state(), machine, program)

    def machine(self, context: Context) -> fsm.SequencerState:
        return context.get_abstract_state(self._machine).get_value()

    # -- the decision step --------------------------------------------------

    def _write(self, state: State, machine: fsm.SequencerState, program) -> None:
        command = fsm.sequencer_command(machine, program)
        state.get_mutable_discrete_state(self._command).set_value(np.asarray(command, dtype=float))
        state.get_mutable_discrete_state(self._status).set_value(
            np.array([float(machine.phase), float(machine.transitions), float(len(machine.faults))])
        )

    def _update(self, context: Context, state: State) -> EventStatus:
        machine = context.get_abstract_state(self._machine).get_value()
        if machine.phase in (fsm.SequencerPhase.IDLE, fsm.SequencerPhase.DONE):
            return EventStatus.DidNothing()
        program = context.get_abstract_state(self._program).get_value()
        command = fsm.sequencer_command(machine, program)
        modes = self.get_input_port(0).Eval(context)
        targets = self.get_input_port(1).Eval(context)
        all_settled = all(
            int(modes[i]) != fsm.ModuleMode.MOVING and int(round(targets[i])) == command[i]
            for i in range(self._count)
        )
        v = self.get_input_port(2).Eval(context)[self._body_v]
        at_rest = bool(
            np.hypot(v[3], v[4]) < self._rest_linear and abs(v[2]) < self._rest_angular
        )
        updated = fsm.sequencer_transition(
            machine, program, all_settled, at_rest, context.get_time(), self._timing
        )
        state.get_mutable_abstract_state(self._machine).set_value(updated)
        self._write(state, updated, program)
        if updated.phase is fsm.SequencerPhase.DONE and self._stop_when_done:
            return EventStatus.ReachedTermination(self, "program done")
        return EventStatus.Succeeded()
