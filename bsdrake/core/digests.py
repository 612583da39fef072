"""Files of digests in sha256sum's format ("<sha256>  <name>" per line).

What the repository keeps instead of a file it no longer tracks (a run's
trajectory, an evaluation log): its digest as it was written, so that the
file made again can be checked byte for byte (studies/reproduce.py).
"""

from __future__ import annotations

from pathlib import Path

from bsdrake.core.errors import UserError


def read_sha256sums(file: Path) -> dict[str, str]:
    """Name -> digest from a sha256sum file ({} when there is none); a
    malformed line is a one-line error naming the file and the line."""
    file = Path(file)
    if not file.exists():
        return {}
    digests = {}
    for number, line in enumerate(file.read_text().splitlines(), start=1):
        digest, _, name = line.partition("  ")
        if len(digest) != 64 or set(digest) - set("0123456789abcdef") or not name:
            raise UserError(f"{file}: line {number} is not '<sha256>  <name>': {line!r}")
        digests[name] = digest
    return digests
