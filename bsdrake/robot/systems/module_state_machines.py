"""LeafSystem running the formal module state machines of ``bsdrake.robot.fsm``.

One system may hold one module or several (a leg, the robot): Python events
cost 20-40 us each, so the diagram factory groups modules to keep the
per-frame callbacks few (see README, "Performance").  The transition rule is
``fsm.module_transition``; nothing here re-states it.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from pydrake.systems.framework import Context, EventStatus, LeafSystem, State

from bsdrake.robot import fsm


class ModuleStateMachines(LeafSystem):
    """The machines of `len(joint_q_indices)` modules.

    Input ports:
      command: target code per module (a level, or fsm.HOME_TARGET).
      plant_state: the plant's full state [q; v].
    Output ports (read state only, so they cost no Python call):
      servo_setpoint: the set-point angle per module [rad], fed to the ramps.
      mode: fsm.ModuleMode per module.
      target: target code per module.
    """

    def __init__(
        self,
        joint_q_indices: Sequence[int],
        joint_v_indices: Sequence[int],  # indices into [q; v], i.e. offset by nq
        plant_state_size: int,
        levels: int,
        angle_max: float,
        home_angle: float,
        frame_period: float,
        angle_tolerance: float,
        speed_tolerance: float,
    ):
        super().__init__()
        self._q_indices = np.asarray(joint_q_indices, dtype=int)
        self._v_indices = np.asarray(joint_v_indices, dtype=int)
        count = len(self._q_indices)
        self._levels, self._angle_max, self._home_angle = levels, angle_max, home_angle
        self._angle_tol, self._speed_tol = angle_tolerance, speed_tolerance
        self.DeclareVectorInputPort(name="command", size=count)
        self.DeclareVectorInputPort(name="plant_state", size=plant_state_size)
        # The machines' state lives in numeric discrete state (mode, target per
        # module): Drake copies it in C++, where a Python abstract state would
        # be deep-copied at every update (measured: 12% of an evaluation).
        self._setpoint = self.DeclareDiscreteState(np.full(count, home_angle))
        self._mode = self.DeclareDiscreteState(np.full(count, float(fsm.ModuleMode.HOME)))
        self._target = self.DeclareDiscreteState(np.full(count, float(fsm.HOME_TARGET)))
        self.DeclareStateOutputPort("servo_setpoint", self._setpoint)
        self.DeclareStateOutputPort("mode", self._mode)
        self.DeclareStateOutputPort("target", self._target)
        self.DeclarePeriodicUnrestrictedUpdateEvent(
            period_sec=frame_period, offset_sec=0.0, update=self._update
        )

    def _goal(self, target: int) -> float:
        return fsm.target_angle(target, self._levels, self._angle_max, self._home_angle)

    def _update(self, context: Context, state: State) -> EventStatus:
        commands = self.get_input_port(0).Eval(context)
        x = self.get_input_port(1).Eval(context)
        q = x[self._q_indices]
        v = x[self._v_indices]
        machines = self.machines(context)
        updated = []
        for i, machine in enumerate(machines):
            command = int(round(commands[i]))
            at_target = fsm.module_at_target(
                q[i], v[i], self._goal(command), self._angle_tol, self._speed_tol
            )
            updated.append(fsm.module_transition(machine, command, at_target))
        state.get_mutable_discrete_state(self._setpoint).set_value(
            np.array([self._goal(m.target) for m in updated])
        )
        state.get_mutable_discrete_state(self._mode).set_value(np.array([float(m.mode) for m in updated]))
        state.get_mutable_discrete_state(self._target).set_value(np.array([float(m.target) for m in updated]))
        return EventStatus.Succeeded()

    def machines(self, context: Context) -> tuple[fsm.ModuleState, ...]:
        modes = context.get_discrete_state(self._mode).value()
        targets = context.get_discrete_state(self._target).value()
        return tuple(
            fsm.ModuleState(fsm.ModuleMode(int(m)), int(t)) for m, t in zip(modes, targets, strict=True)
        )
