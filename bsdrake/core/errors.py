"""User-facing errors: each prints as one line and exits with code 2."""

from __future__ import annotations

import contextlib
import signal
from typing import Any


class UserError(Exception):
    """A mistake in what the user gave us (not a bug): one line, exit code 2."""

    exit_code = 2


MISSING = object()  # the value of a key that is not there


class ConfigError(UserError):
    """A bad value in a YAML file: names the file, the dotted key and the value."""

    def __init__(self, source: str, key: str, value: Any, problem: str):
        self.source, self.key, self.value, self.problem = source, key, value, problem
        where = f"{source}: {key}" if key else source
        shown = "" if value is MISSING or (value is None and not key) else f" = {value!r}"
        super().__init__(f"{where}{shown}: {problem}")


class EncodingError(UserError):
    """A chromosome or robot state that is not what the encoding defines (docs/ga.md)."""


class Interrupted(Exception):
    """Ctrl-C or SIGTERM stopped a long run after it saved its state; the
    message says how to resume.  Entry points exit 130 with that message."""


@contextlib.contextmanager
def interrupts_as_keyboard_interrupt():
    """SIGTERM raises KeyboardInterrupt, as Ctrl-C does, while in the block:
    a killed command closes its worker pool and keeps what it saved."""
    previous_handler = signal.getsignal(signal.SIGTERM)

    def on_sigterm(signum, frame):
        raise KeyboardInterrupt

    signal.signal(signal.SIGTERM, on_sigterm)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, previous_handler)
