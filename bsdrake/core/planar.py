"""Planar poses (x [m], y [m], heading [rad]) and moves between them, in the robot's frame.

A primitive's move is measured, predicted and compared in the frame of the
robot at its start: (dx [mm], dy [mm], dyaw [deg]).  The library, the
chaining matrix and the selection rules all use these, so they live below
all three.  Portable to the last bit (bsdrake.core.portable_math).
"""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from bsdrake.core import portable_math


def yaw_of_quaternion(wxyz: np.ndarray) -> np.ndarray:
    """Heading (rotation about z) of unit quaternions given as (..., 4) w, x, y, z."""
    w, x, y, z = np.moveaxis(np.asarray(wxyz, dtype=float), -1, 0)
    return portable_math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def predicted_pose(xy, heading_rad: float, move: Sequence[float]) -> tuple[np.ndarray, float]:
    """Where a move (dx_mm, dy_mm, dyaw_deg in the robot's frame) takes the robot."""
    c, s = math.cos(heading_rad), math.sin(heading_rad)
    dx, dy = move[0] / 1000.0, move[1] / 1000.0
    xy_next = np.asarray(xy, dtype=float) + np.array([c * dx - s * dy, s * dx + c * dy])
    return xy_next, heading_rad + math.radians(move[2])


def move_in_frame(start: Sequence[float], end: Sequence[float]) -> tuple[float, float, float]:
    """The move from pose `start` to pose `end` (x [m], y [m], yaw [rad]) in
    the frame of `start`: (dx [mm], dy [mm], dyaw [deg]); the inverse of predicted_pose."""
    c, s = math.cos(start[2]), math.sin(start[2])
    dx, dy = end[0] - start[0], end[1] - start[1]
    dyaw = math.remainder(end[2] - start[2], 2 * math.pi)
    return (c * dx + s * dy) * 1000.0, (-s * dx + c * dy) * 1000.0, math.degrees(dyaw)


def move_error(expected: Sequence[float], observed: Sequence[float]) -> tuple[float, float]:
    """(position error [mm], heading error [deg]) of an observed move."""
    return math.hypot(observed[0] - expected[0], observed[1] - expected[1]), abs(observed[2] - expected[2])
