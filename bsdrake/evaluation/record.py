"""The evaluation record, its cache key, and the evaluation log (`evaluations.jsonl`).

A run folder's log holds one JSON line per simulated chromosome,
{"key": ..., "record": {...}}, in the order they were simulated; it is the
run's cache, and what the library builder and rescoring choose from.  This
module is its one writer and its one reader.

A committed log may be kept compressed, as `evaluations.jsonl.gz` beside
where the plain one would be: `read_log` reads either (`log_file` says
which is there), and `append_log` first makes a compressed log plain again,
so a run extended from a committed folder appends as usual.
"""

from __future__ import annotations

import dataclasses
import gzip
import json
import zlib
from collections.abc import Iterable, Iterator, Sequence
from pathlib import Path

from bsdrake.core.errors import UserError
from bsdrake.robot.encoding import chromosome_to_hex

LOG_FILE = "evaluations.jsonl"
COMPRESSED_SUFFIX = ".gz"


def log_file(path: Path) -> Path:
    """The log that stands for `path` (a plain log's name): `path` itself,
    or its compressed form when only that exists."""
    path = Path(path)
    packed = path.with_name(path.name + COMPRESSED_SUFFIX)
    return packed if not path.exists() and packed.exists() else path


def has_log(folder: Path) -> bool:
    """Whether a run folder holds an evaluation log, plain or compressed."""
    return log_file(Path(folder) / LOG_FILE).exists()


def _open_log(path: Path):
    return gzip.open(path, "rt") if path.name.endswith(COMPRESSED_SUFFIX) else open(path)


def log_bytes(path: Path) -> bytes:
    """The bytes of the log that stands for `path`, as written (unpacked)."""
    packed = log_file(path)
    return gzip.decompress(packed.read_bytes()) if packed != Path(path) else packed.read_bytes()


def _unpack(path: Path) -> None:
    """Make a compressed log plain again (atomically), so it can be appended to."""
    from bsdrake.core.atomic import write_bytes_atomic

    packed = log_file(path)
    if packed != path:
        write_bytes_atomic(path, log_bytes(path))
        packed.unlink()


@dataclasses.dataclass
class EvaluationRecord:
    """One evaluation's full result; nothing is silently dropped.

    A translation's record names its `direction_deg`; a rotation's has
    direction_deg None and names its `rotation` ("ccw" or "cw"), which a
    translation's JSON leaves out (so records keep their earlier format).
    `fitness` is always F of eq. (4) (with the off-HOME term); `objective`,
    written only when a swing term makes it differ, is what the search
    minimised.  Records older than the swing measure have d_swing_mm None."""

    direction_deg: float | None
    chromosome: list[str]
    n_states: int
    fitness: float
    d_path_mm: float
    d_target_mm: float
    n_excess: int
    # Modules more than the settle tolerance from HOME at the end (all, if the run failed).
    n_off_home: int
    dx_mm: float
    dy_mm: float
    yaw_deg: float
    transitions: int
    sim_time_s: float
    faults: list[str]
    failed: bool
    rotation: str | None = None
    # The centre's largest distance from the segment start -> target [mm]
    # (evaluation.fitness.swing_mm); NaN if the run failed.
    d_swing_mm: float | None = None
    # F plus the swing term, when fitness.swing_weight > 0 (else None: F itself).
    objective: float | None = None

    def to_json(self) -> dict:
        data = dataclasses.asdict(self)
        for key in ("rotation", "d_swing_mm", "objective"):
            if data[key] is None:
                del data[key]
        return data

    @property
    def score(self) -> float:
        """What the search minimises: the objective, or F when there is no swing term."""
        return self.fitness if self.objective is None else self.objective

    @classmethod
    def from_json(cls, data: dict) -> EvaluationRecord:
        return cls(**data)


def hex_key(hex_states: Sequence[str]) -> str:
    """The cache key of a chromosome written as hex robot states."""
    return " ".join(hex_states)


def chromosome_key(chromosome) -> str:
    return hex_key(chromosome_to_hex(chromosome))


def log_line(record: EvaluationRecord) -> str:
    return json.dumps({"key": hex_key(record.chromosome), "record": record.to_json()}, sort_keys=True) + "\n"


def append_log(path: Path, records: Iterable[EvaluationRecord], keep_lines: int | None = None) -> int:
    """Append records to a log, flushed to disk; with `keep_lines`, first drop
    any lines after the first `keep_lines` (an interrupted generation's).
    Returns how many records were written."""
    from bsdrake.core.atomic import append_lines

    path = Path(path)
    _unpack(path)
    return append_lines(path, [log_line(r) for r in records], keep_lines)


def read_log(path: Path, count: int | None = None) -> Iterator[tuple[str, EvaluationRecord]]:
    """(key, record) for each line of a log, in order; with `count`, exactly
    that many lines (a shorter log is corrupt).  A line that is not a record
    is one UserError naming the file and the line."""
    path = log_file(path)
    number = 0
    try:
        with _open_log(path) as f:
            for number, line in enumerate(f, start=1):
                if count is not None and number > count:
                    return
                item = json.loads(line)
                key, record = item["key"], EvaluationRecord.from_json(item["record"])
                if not isinstance(key, str):
                    raise TypeError
                float(record.fitness)
                yield key, record
    except (ValueError, KeyError, TypeError, EOFError, gzip.BadGzipFile, zlib.error):
        # (a damaged compressed log too: BadGzipFile is an OSError, so it goes first)
        raise UserError(f"{path}: corrupt evaluation log (line {number}); left untouched") from None
    except OSError as e:
        raise UserError(f"{path}: cannot read ({e.strerror})") from None
    if count is not None and number < count:
        raise UserError(
            f"{path}: short evaluation log ({number} lines, the checkpoint counts {count}); left untouched"
        )
