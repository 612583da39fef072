"""A faster malloc, when one is installed.

In a profile of one plant step glibc's malloc/free/memset take about 20% of
the time; preloading tcmalloc measured 1.18-1.20x faster here with
bit-identical results (jemalloc 1.14-1.17x).  Neither is on PyPI, so a
plain `pip install` runs with glibc's; with Debian's `libtcmalloc-minimal4`
(or `libjemalloc2`) installed, the `bsdrake` command re-executes itself
once with the library in LD_PRELOAD, and every worker process it spawns
inherits it.  BSDRAKE_ALLOCATOR=none turns this off; BSDRAKE_ALLOCATOR=PATH
names a library.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

CANDIDATES = {
    "tcmalloc": ("libtcmalloc_minimal.so.4", "libtcmalloc.so.4"),
    "jemalloc": ("libjemalloc.so.2",),
}
LIBRARY_DIRS = (
    "/usr/lib/x86_64-linux-gnu",
    "/usr/lib/aarch64-linux-gnu",
    "/usr/lib64",
    "/usr/lib",
    "/usr/local/lib",
)
_MARK = "BSDRAKE_ALLOCATOR_ACTIVE"


def find_allocator() -> tuple[str, str] | None:
    """(name, path) of the allocator to preload, or None (glibc's malloc)."""
    choice = os.environ.get("BSDRAKE_ALLOCATOR", "")
    if choice == "none":
        return None
    if choice:
        return (Path(choice).name, choice) if Path(choice).exists() else None
    for name, files in CANDIDATES.items():
        for directory in LIBRARY_DIRS:
            for file in files:
                path = Path(directory) / file
                if path.exists():
                    return name, str(path)
    return None


def active_allocator() -> str:
    """What this process runs with, for the first progress line."""
    preloaded = os.environ.get(_MARK)
    return preloaded if preloaded else "glibc malloc (no tcmalloc or jemalloc found)"


def preload_and_reexec(argv: list[str]) -> None:
    """Re-execute `python -m bsdrake argv` with the allocator preloaded,
    unless it already is (or none is installed, or it is turned off)."""
    if os.environ.get(_MARK):
        return
    found = find_allocator()
    if found is None:
        return
    name, path = found
    env = dict(os.environ)
    env["LD_PRELOAD"] = " ".join(x for x in (path, env.get("LD_PRELOAD", "")) if x)
    env[_MARK] = f"{name} ({path})"
    sys.stdout.flush()
    sys.stderr.flush()
    os.execve(sys.executable, [sys.executable, "-m", "bsdrake", *argv], env)
