"""Reading the JSON objects bsdrake writes (run.json, checkpoints): one error per failure."""

from __future__ import annotations

import json
from pathlib import Path

from bsdrake.core.errors import UserError


def read_json_object(path: Path) -> dict:
    """A JSON file that must hold an object; every failure is one UserError naming the file."""
    try:
        raw = Path(path).read_bytes()
    except OSError as e:
        raise UserError(f"{path}: cannot read ({e.strerror})") from None
    try:
        data = json.loads(raw.decode("utf-8"))
    except UnicodeDecodeError:
        raise UserError(f"{path}: corrupt, not UTF-8 text; left untouched") from None
    except json.JSONDecodeError as e:
        raise UserError(
            f"{path}: corrupt, not valid JSON ({e.msg} at line {e.lineno}); left untouched"
        ) from None
    if not isinstance(data, dict):
        raise UserError(f"{path}: corrupt, expected a JSON object; left untouched")
    return data
