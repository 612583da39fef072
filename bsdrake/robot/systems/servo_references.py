"""Rate-limited servo references built from Drake's C++ primitives (docs/model.md).

An RC servo moves toward its set point at a bounded speed.  The reference
r[n+1] = r[n] + h * sat((s - r[n]) / h, +-speed) and its velocity are fed
to the plant's implicit PD as the desired state.  Built from C++ systems so
that no Python callback runs at every plant step.
"""

from __future__ import annotations

import numpy as np
from pydrake.systems.framework import Diagram, DiagramBuilder
from pydrake.systems.primitives import Adder, DiscreteTimeIntegrator, Gain, Multiplexer, Saturation


def make_servo_references(size: int, time_step: float, max_speed: float, name: str) -> Diagram:
    """A Diagram with input `setpoint` (size) and output `desired_state` (2 size).

    Its integrator's state is the reference angle; the diagram's default
    context starts it at 0, and callers set it to the home posture.
    """
    builder = DiagramBuilder()
    setpoint_gain = builder.AddNamedSystem("setpoint_over_h", Gain(1.0 / time_step, size))
    reference_gain = builder.AddNamedSystem("minus_reference_over_h", Gain(-1.0 / time_step, size))
    error = builder.AddNamedSystem("error_rate", Adder(2, size))
    limit = builder.AddNamedSystem(
        "speed_limit", Saturation(np.full(size, -max_speed), np.full(size, max_speed))
    )
    integrator = builder.AddNamedSystem("reference", DiscreteTimeIntegrator(size, time_step))
    desired = builder.AddNamedSystem("desired_state", Multiplexer([size, size]))
    builder.Connect(setpoint_gain.get_output_port(), error.get_input_port(0))
    builder.Connect(integrator.get_output_port(), reference_gain.get_input_port())
    builder.Connect(reference_gain.get_output_port(), error.get_input_port(1))
    builder.Connect(error.get_output_port(), limit.get_input_port())
    builder.Connect(limit.get_output_port(), integrator.get_input_port())
    builder.Connect(integrator.get_output_port(), desired.get_input_port(0))
    builder.Connect(limit.get_output_port(), desired.get_input_port(1))
    builder.ExportInput(setpoint_gain.get_input_port(), "setpoint")
    builder.ExportOutput(desired.get_output_port(), "desired_state")
    diagram = builder.Build()
    diagram.set_name(name)
    return diagram


def set_reference(diagram: Diagram, context, angles: np.ndarray) -> None:
    """Set the reference angles of a `make_servo_references` diagram."""
    integrator = diagram.GetSubsystemByName("reference")
    integrator_context = integrator.GetMyMutableContextFromRoot(context)
    integrator.set_integral_value(integrator_context, np.asarray(angles, dtype=float))
