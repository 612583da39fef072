"""The direction selector (D6, paper section 4): a LeafSystem that chains
the evolved primitives along a path within one simulation.

At each decision point (the sequencer IDLE or DONE, the robot back at HOME
and at rest) it reads the body pose from the plant, calls
``selection.choose_primitive`` and hands the chosen chromosome to the
sequencer through its `program_request` output.  When the rule says stop
(end reached, nothing advances, step budget spent) it ends the simulation.
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np
from pydrake.systems.framework import Context, EventStatus, LeafSystem, State

from bsdrake import fsm
from bsdrake.encoding import chromosome_from_hex
from bsdrake.fitness import yaw_of_quaternion
from bsdrake.library import Primitive
from bsdrake.paths import PathSpec
from bsdrake.selection import Decision, choose_primitive
from bsdrake.systems.sequencer import program_vector

STOP_REASONS = ("advance", "reached", "no_primitive_advances", "max_primitives")


class DirectionSelector(LeafSystem):
    """Input ports: sequencer_status [phase, transitions, faults, started id],
    plant_state.  Output port: program_request [id, q, states...].

    State (numeric, so Drake copies it in C++): the request, whether the
    selector is enabled, and the log of decisions (chosen index and the
    decision-time position and heading)."""

    def __init__(
        self,
        path: PathSpec,
        library: Sequence[Primitive],
        module_count: int,
        max_states: int,
        plant_state_size: int,
        body_q_start: int,
        frame_period: float,
        levels: int,
    ):
        super().__init__()
        self._path, self._library = path, list(library)
        self._count, self._max_steps = module_count, max_states + 1
        self._programs = [chromosome_from_hex(list(p.chromosome), module_count, 1, max_states, levels)
                          for p in self._library]
        self._q0 = body_q_start
        self.DeclareVectorInputPort(name="sequencer_status", size=4)
        self.DeclareVectorInputPort(name="plant_state", size=plant_state_size)
        self._request = self.DeclareDiscreteState(np.zeros(2 + self._max_steps * module_count))
        # [enabled, finished, stop reason index, decisions made, faults seen]
        self._status = self.DeclareDiscreteState(np.zeros(5))
        self._log = self.DeclareDiscreteState(np.full(4 * (path.max_primitives + 1), np.nan))
        self.DeclareStateOutputPort("program_request", self._request)
        self.DeclareStateOutputPort("selector_status", self._status)
        self.DeclarePeriodicUnrestrictedUpdateEvent(
            period_sec=frame_period, offset_sec=0.0, update=self._update)

    def enable(self, context: Context) -> None:
        status = context.get_discrete_state(self._status).value().copy()
        status[0] = 1.0
        context.SetDiscreteState(int(self._status), status)

    def pose(self, x: np.ndarray) -> tuple[np.ndarray, float]:
        q = x[self._q0 : self._q0 + 7]
        return q[4:6].copy(), float(yaw_of_quaternion(q[:4]))

    def decisions(self, context: Context) -> list[tuple[int, float, float, float]]:
        """(primitive index, x, y, heading) at each decision point."""
        log = context.get_discrete_state(self._log).value().reshape(-1, 4)
        return [(int(r[0]), *map(float, r[1:])) for r in log if not math.isnan(r[0])]

    def outcome(self, context: Context) -> tuple[bool, str, float]:
        """(finished, stop reason, faults seen over all played primitives)."""
        s = context.get_discrete_state(self._status).value()
        return bool(s[1]), STOP_REASONS[int(s[2])], float(s[4])

    def _update(self, context: Context, state: State) -> EventStatus:
        status = context.get_discrete_state(self._status).value().copy()
        if not status[0] or status[1]:
            return EventStatus.DidNothing()
        phase, _, faults, started = self.get_input_port(0).Eval(context)
        request = context.get_discrete_state(self._request).value()
        waiting = int(started) != int(request[0])
        if waiting or int(phase) not in (fsm.SequencerPhase.IDLE, fsm.SequencerPhase.DONE):
            return EventStatus.DidNothing()
        xy, heading = self.pose(self.get_input_port(1).Eval(context))
        steps = int(status[3])
        decision: Decision = choose_primitive(xy, heading, self._path, self._library, steps)
        status[4] = faults if steps == 0 else status[4] + faults
        log = context.get_discrete_state(self._log).value().copy().reshape(-1, 4)
        log[steps] = [-1 if decision.index is None else decision.index, xy[0], xy[1], heading]
        state.get_mutable_discrete_state(self._log).set_value(log.reshape(-1))
        if decision.index is None:
            status[1], status[2] = 1.0, STOP_REASONS.index(decision.reason)
            state.get_mutable_discrete_state(self._status).set_value(status)
            return EventStatus.ReachedTermination(self, f"path following: {decision.reason}")
        program = program_vector(self._programs[decision.index], self._max_steps, self._count)
        state.get_mutable_discrete_state(self._request).set_value(
            np.concatenate([[request[0] + 1], program]))
        status[3] = steps + 1
        state.get_mutable_discrete_state(self._status).set_value(status)
        return EventStatus.Succeeded()
