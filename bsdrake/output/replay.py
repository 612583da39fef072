"""Meshcat replays saved as one self-contained HTML file.

Meshcat serves on localhost only while we record; the saved page holds the
whole animation and opens in a browser with no server.
"""

from __future__ import annotations

import math
from collections.abc import Callable
from pathlib import Path

import numpy as np
from pydrake.geometry import Box, Meshcat, Rgba
from pydrake.math import RigidTransform, RotationMatrix

from bsdrake.core.atomic import write_text_atomic

ROBOT_SPAN_M = 1.4  # the robot's legs reach 0.64 m from its centre


class Replay:
    """Start Meshcat, hand it to a diagram, record a run, save the page."""

    def __init__(self):
        self.meshcat = Meshcat()

    def record(self, run: Callable[[], object], path=None) -> object:
        """Record `run` (which simulates the diagram given our meshcat); with a
        PathSpec `path`, draw it on the ground and frame the camera on it."""
        self.meshcat.Delete()
        if path is not None:
            self.draw_path(path)
        self.meshcat.StartRecording(frames_per_second=30.0)
        try:
            return run()
        finally:
            self.meshcat.StopRecording()
            self.meshcat.PublishRecording()

    def save(self, path: Path) -> Path:
        write_text_atomic(Path(path), self.meshcat.StaticHtml())
        return Path(path)

    def draw_path(self, path) -> None:
        """The desired path as a red ribbon on the ground (WebGL draws lines
        one pixel wide, so it is made of thin boxes, one per centimetre), and
        the camera looking at it and the robot from the south-west, above."""
        count = max(1, int(math.ceil(path.length / 0.01)))
        points = [path.point_at(path.length * k / count) for k in range(count + 1)]
        red = Rgba(0.85, 0.1, 0.1, 1.0)
        for k, (a, b) in enumerate(zip(points, points[1:], strict=False)):
            d = b - a
            length = math.hypot(d[0], d[1])
            centre = (a + b) / 2
            pose = RigidTransform(
                RotationMatrix.MakeZRotation(math.atan2(d[1], d[0])), [centre[0], centre[1], 0.001]
            )
            self.meshcat.SetObject(f"desired_path/{k:04d}", Box(length + 0.002, 0.02, 0.002), red)
            self.meshcat.SetTransform(f"desired_path/{k:04d}", pose)
        xy = np.asarray(path.points)
        low, high = xy.min(axis=0), xy.max(axis=0)
        centre = (low + high) / 2
        span = float(max(high - low)) + ROBOT_SPAN_M
        self.meshcat.SetCameraPose(
            [centre[0] - 0.15 * span, centre[1] - 0.45 * span, 0.7 * span], [centre[0], centre[1], 0.0]
        )
