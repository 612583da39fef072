"""The repository stays a product, not a lab notebook: what is tracked at
HEAD stays within a budget (read through git, so it is cheap).

The budget is 150 MB and 2,000 files, none over 10 MB. The trajectories and
logs that made the tree 929 MB leave it in stages (a session's diffs may add
up to at most 256 MiB, and a removed file counts its whole text;
docs/journal/2026-12-22-repository.md): until the last stage lands, the
ceilings in force are the current stage's, lowered as each one lands.
"""

import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MB = 1_000_000
BUDGET_BYTES, BUDGET_FILES, FILE_LIMIT_BYTES = 150 * MB, 2_000, 10 * MB
# The stage in force (stage 3 of 4; the files are within the budget already): at
# most this much until the next stage lowers it; the last sets it to the budget.
STAGE_BYTES, STAGE_FILES = 285 * MB, BUDGET_FILES
assert STAGE_BYTES >= BUDGET_BYTES and STAGE_FILES >= BUDGET_FILES


def tracked() -> list[tuple[str, int]]:
    """(path, size in bytes) of every file tracked at HEAD."""
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git checkout")
    listing = subprocess.run(
        ["git", "ls-tree", "-r", "-l", "-z", "HEAD"], cwd=ROOT, capture_output=True, check=True
    ).stdout.decode()
    files = []
    for entry in filter(None, listing.split("\0")):
        meta, path = entry.split("\t", 1)
        size = meta.split()[3]
        files.append((path, 0 if size == "-" else int(size)))  # "-": a submodule
    return files


def test_no_tracked_file_is_over_10_mb():
    big = [(path, size) for path, size in tracked() if size > FILE_LIMIT_BYTES]
    assert big == [], "files over 10 MB: commit summaries, or compress the log"


def test_the_tracked_tree_stays_within_the_stage_in_force():
    files = tracked()
    total = sum(size for _, size in files)
    assert len(files) <= STAGE_FILES, f"{len(files)} files tracked"
    assert total <= STAGE_BYTES, f"{total / MB:.1f} MB tracked"


def test_per_run_trajectories_are_not_added_back():
    """runs/ is ignored: a run made again (reproduce.py --write) stays out of git."""
    ignored = subprocess.run(
        ["git", "check-ignore", "-q", "studies/results/robustness/holdout/robust+recovery/runs/x.json"],
        cwd=ROOT,
    )
    assert ignored.returncode == 0
