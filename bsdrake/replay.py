"""Meshcat replays saved as one self-contained HTML file (D11).

Meshcat serves on localhost only while we record; the saved page holds the
whole animation and opens in a browser with no server.
"""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path

from pydrake.geometry import Meshcat

from bsdrake.atomic import write_text_atomic


class Replay:
    """Start Meshcat, hand it to a diagram, record a run, save the page."""

    def __init__(self):
        self.meshcat = Meshcat()

    def record(self, run: Callable[[], object]) -> object:
        self.meshcat.Delete()
        self.meshcat.StartRecording(frames_per_second=30.0)
        try:
            return run()
        finally:
            self.meshcat.StopRecording()
            self.meshcat.PublishRecording()

    def save(self, path: Path) -> Path:
        write_text_atomic(Path(path), self.meshcat.StaticHtml())
        return Path(path)
