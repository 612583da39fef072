"""Atomic file writes: a reader never sees a half-written result."""

from __future__ import annotations

import csv
import io
import json
import os
import tempfile
from collections.abc import Sequence
from pathlib import Path
from typing import Any


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_bytes_atomic(path: Path, data: bytes) -> None:
    """Write to a temporary file beside `path`, fsync, then rename over it."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.chmod(tmp, 0o666 & ~_umask())
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text_atomic(path: Path, text: str) -> None:
    write_bytes_atomic(path, text.encode())


def json_text(data: Any) -> str:
    """The one JSON layout of result files (sorted keys, indented)."""
    return json.dumps(data, indent=2, sort_keys=True) + "\n"


def write_json_atomic(path: Path, data: Any) -> None:
    write_text_atomic(path, json_text(data))


def csv_text(rows: Sequence[dict], columns: Sequence[str] | None = None) -> str:
    """Rows as CSV with a header (`columns`, default the first row's keys)."""
    buffer = io.StringIO()
    writer = csv.DictWriter(buffer, fieldnames=list(columns or rows[0]), lineterminator="\n")
    writer.writeheader()
    writer.writerows(rows)
    return buffer.getvalue()


def write_csv_atomic(path: Path, rows: Sequence[dict], columns: Sequence[str] | None = None) -> None:
    write_text_atomic(path, csv_text(rows, columns))


def append_lines(path: Path, lines: Sequence[str], keep_lines: int | None = None) -> int:
    """Append whole lines to a log, flushed to disk; with `keep_lines`, first
    drop any lines after the first `keep_lines` (what an interrupted round
    wrote after the last checkpoint). Returns how many lines were written."""
    path = Path(path)
    if keep_lines is not None and path.exists():
        with open(path, "rb+") as f:
            for _ in range(keep_lines):
                f.readline()
            f.truncate()
    with open(path, "a") as f:
        f.writelines(lines)
        f.flush()
        os.fsync(f.fileno())
    return len(lines)
