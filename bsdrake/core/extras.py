"""The optional extras (pyproject's [project.optional-dependencies]): a command
or study that needs one checks for it before it starts, so a missing package
is one line at the start, not a traceback after minutes of work."""

from __future__ import annotations

import importlib.util

from bsdrake.core.errors import UserError


def require_extra(module: str, extra: str, needed_by: str) -> None:
    """Raise a one-line UserError naming the extra to install when `module` is missing."""
    if importlib.util.find_spec(module) is None:
        raise UserError(
            f"{needed_by} needs the '{extra}' extra (the {module} package): pip install -e '.[{extra}]'"
        )
