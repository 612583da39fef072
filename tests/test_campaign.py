"""Campaigns on the real plant: 1 direction x 2 seeds of a tiny GA (4
individuals of 1-2 states, 2 generations: enough to check that runs interleave, not to
evolve anything), run concurrently, give the run folders of 2 separate
`evolve` runs byte for byte, with the process pool (as `table2 --trial-seeds`),
with a Dask LocalCluster, after a SIGINT and --resume, and with a worker killed; and bad input is refused in
one line with nothing written."""

import json
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.goals import Translation
from bsdrake.search.executors import SerialBackend
from bsdrake.search.runs import CHECKPOINT, EvolutionRun
from tests.conftest import run_bsdrake

# Its tests share module fixtures (the reference runs): one test process runs them all.
pytestmark = pytest.mark.xdist_group("campaign")

# Seed 3 beats seed 1 at 90 deg, so a library chosen over both seeds names seed 3.
GOALS, SEEDS = (90.0,), (1, 3)
TINY = """\
fitness: {n_max: 2}
ga: {population: 4, generations: 2, resize_probability: 0.3, fitness_offset: 60.0, elitism: 1}
library: {candidates: 3, max_swaps: 2}
"""
RUN_FILES = ("best.json", "history.csv", "evaluations.jsonl", CHECKPOINT, "config.yaml", "run.json")


def bsdrake(*args, **kwargs):
    return run_bsdrake(*args, **kwargs)


@pytest.fixture(scope="module")
def profile(tmp_path_factory) -> Path:
    path = tmp_path_factory.mktemp("profile") / "tiny.yaml"
    path.write_text(TINY)
    return path


def campaign_args(out: Path, profile: Path, *extra: str) -> list[str]:
    return [
        "campaign",
        "--config",
        str(profile),
        "--directions",
        *(f"{d:g}" for d in GOALS),
        "--seeds",
        *(str(s) for s in SEEDS),
        "--out",
        str(out),
        *extra,
    ]


def folder(out: Path, direction: float, seed: int) -> Path:
    return out / f"seed_{seed}" / Translation(direction).folder


def files(run_dir: Path) -> dict[str, bytes]:
    return {name: (run_dir / name).read_bytes() for name in RUN_FILES}


@pytest.fixture(scope="module")
def separate_runs(tmp_path_factory, profile):
    """The 2 runs one after another, as `bsdrake evolve` makes them."""
    out = tmp_path_factory.mktemp("evolve")
    scenario = load_scenario(profile)
    backend = SerialBackend(scenario)
    refs = {}
    for seed in SEEDS:
        for d in GOALS:
            run = EvolutionRun.create(out / f"{d:g}_{seed}", scenario, d, seed)
            run.evolve(backend, progress=lambda line: None)
            refs[(d, seed)] = files(out / f"{d:g}_{seed}")
    return refs


def assert_identical(out: Path, separate_runs):
    for (d, seed), expected in separate_runs.items():
        assert files(folder(out, d, seed)) == expected, (d, seed)


def test_a_campaign_on_a_dask_cluster_equals_separate_runs(separate_runs, profile, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, dashboard_address=None
    ) as cluster:
        result = bsdrake(
            *campaign_args(tmp_path / "c", profile, "--dask-scheduler", cluster.scheduler_address)
        )
    assert result.returncode == 0, result.stderr
    assert_identical(tmp_path / "c", separate_runs)


def test_sigint_then_resume_equals_separate_runs(separate_runs, profile, tmp_path):
    out = tmp_path / "c"
    process = subprocess.Popen(
        [sys.executable, "-m", "bsdrake", *campaign_args(out, profile, "--workers", "2")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )

    def generations_done() -> int:
        total = 0
        for path in out.glob("seed_*/direction_*/" + CHECKPOINT):
            try:
                total += json.loads(path.read_text())["completed_generations"]
            except (OSError, ValueError):
                pass
        return total

    deadline = time.monotonic() + 300
    while generations_done() < 1 and time.monotonic() < deadline:
        time.sleep(0.2)
    process.send_signal(signal.SIGINT)
    _, stderr = process.communicate(timeout=120)
    assert process.returncode == 130, stderr
    assert f"Resume with: bsdrake campaign --resume --out {out}" in stderr and "Traceback" not in stderr
    assert 1 <= generations_done() < 4
    result = bsdrake("campaign", "--resume", "--out", str(out), "--workers", "2")
    assert result.returncode == 0, result.stderr
    assert_identical(out, separate_runs)


def test_table2_with_trial_seeds_is_one_campaign_on_the_pool_of_the_same_runs(
    separate_runs, profile, tmp_path
):
    """The first seed's runs side by side (a Table 2 folder), the trial seed's in seed_3/,
    run concurrently on the process pool with the campaign's progress and trials."""
    out = tmp_path / "t"
    result = bsdrake(
        "table2", "--config", str(profile), "--directions", "90", "--trial-seeds", "3",
        "--trial-directions", "90", "--out", str(out), "--workers", "2",
    )  # fmt: skip
    assert result.returncode == 0, result.stderr
    for (d, seed), expected in separate_runs.items():
        run_dir = out / Translation(d).folder if seed == 1 else folder(out, d, seed)
        assert files(run_dir) == expected, (d, seed)
    lines = result.stdout.splitlines()
    assert any("[ 90.0 deg seed 3] gen 2/2" in line for line in lines)
    assert any(line.startswith("[campaign] 2/2 runs finished") and "eval/s" in line for line in lines)
    csv_lines = (out / "trials.csv").read_text().splitlines()
    assert csv_lines[0].startswith("goal,seeds,best_fitness,median_fitness,worst_fitness")
    assert len(csv_lines) == 2 and "1.32" in csv_lines[1]  # the paper's F at 90 deg beside ours
    assert "run: seed_3/" in (out / "primitives.yaml").read_text()  # chosen over both seeds
    trials = (out / "trials.md").read_text()
    for d in GOALS:
        fitness = [json.loads((f / "best.json").read_text())["record"]["fitness"]
                   for f in (out / Translation(d).folder, folder(out, d, 3))]  # fmt: skip
        assert f"| {d:g} deg | 2 | {min(fitness):.2f} |" in trials
    assert "Table 2 (tiny profile, seed 1)" in (out / "table2.md").read_text()

    # The same command with another config: the runs keep their own config.yaml, and say so.
    edited = tmp_path / "edited.yaml"
    edited.write_text(TINY.replace("elitism: 1}", "elitism: 1, mutation_probability: 0.01}"))
    again = bsdrake(
        "table2", "--config", str(edited), "--directions", "90", "--trial-seeds", "3",
        "--trial-directions", "90", "--out", str(out), "--workers", "2",
    )  # fmt: skip
    assert again.returncode == 0, again.stderr
    notes = [line for line in again.stderr.splitlines() if line.startswith("bsdrake: note:")]
    assert len(notes) == 2 and "ga.mutation_probability: 0.005 -> 0.01" in notes[0], again.stderr
    for (d, seed), expected in separate_runs.items():
        run_dir = out / Translation(d).folder if seed == 1 else folder(out, d, seed)
        assert files(run_dir) == expected, (d, seed)


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--trial-seeds", "1"], "--trial-seeds: 1 is the table's own --seed"),
        (["--trial-seeds", "2", "3", "2"], "--trial-seeds: seed 2 is given twice"),
        (["--trial-seeds", "2", "--trial-directions", "45"], "--trial-directions: 45 is not one of"),
        (["--trial-directions", "90"], "--trial-directions: needs --trial-seeds"),
    ],
)
def test_bad_table2_trials_are_refused_with_nothing_written(tmp_path, args, fragment):
    out = tmp_path / "t"
    result = bsdrake("table2", "--profile", "quick", "--directions", "0", "90", "--out", str(out), *args)
    assert result.returncode == 2, result.stderr
    assert fragment in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert not out.exists()


@pytest.mark.parametrize(
    "args, fragment",
    [
        (["--directions", "90", "90", "--seeds", "1"], "direction 90 is given twice"),
        (["--directions", "90", "--seeds", "1", "2", "1"], "seed 1 is given twice"),
        (["--directions", "90", "--seeds", "one"], "argument --seeds: invalid int value: 'one'"),
    ],
)
def test_bad_campaigns_are_refused_with_nothing_written(tmp_path, args, fragment):
    out = tmp_path / "c"
    result = bsdrake("campaign", "--profile", "quick", "--out", str(out), *args)
    assert result.returncode == 2, result.stderr
    assert fragment in result.stderr and len(result.stderr.strip().splitlines()) == 1
    assert not out.exists()


def test_resume_on_a_folder_that_is_not_a_campaign_changes_nothing(tmp_path):
    (tmp_path / "notes.txt").write_text("mine")
    result = bsdrake("campaign", "--resume", "--out", str(tmp_path))
    assert result.returncode == 2
    assert "not a campaign folder (no campaign.json); nothing was changed" in result.stderr
    assert [p.name for p in tmp_path.iterdir()] == ["notes.txt"]


def test_a_killed_worker_is_replaced_and_the_runs_do_not_change(separate_runs, profile, tmp_path):
    import os

    out = tmp_path / "c"
    process = subprocess.Popen(
        [sys.executable, "-m", "bsdrake", *campaign_args(out, profile, "--workers", "2")],
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
    )

    def workers() -> list[int]:
        children = Path(f"/proc/{process.pid}/task/{process.pid}/children").read_text().split()
        return [int(c) for c in children if "spawn_main" in Path(f"/proc/{c}/cmdline").read_text()]

    deadline = time.monotonic() + 120
    while not list(out.glob("seed_*/direction_*/" + CHECKPOINT)) and time.monotonic() < deadline:
        time.sleep(0.2)
    victims = workers()
    assert victims, "no worker process to kill"
    os.kill(victims[0], signal.SIGKILL)
    _, stderr = process.communicate(timeout=600)
    assert process.returncode == 0, stderr
    assert_identical(out, separate_runs)
