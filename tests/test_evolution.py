"""Evolution runs on the real plant: determinism across back ends, resume,
Ctrl-C/SIGTERM, a killed worker, Dask, and bad input (docs/ga.md)."""

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from bsdrake.core.scenario import load_scenario
from bsdrake.search.executors import ProcessPoolBackend, SerialBackend
from bsdrake.search.runs import CHECKPOINT, EvolutionRun
from tests.conftest import run_bsdrake

# Its tests share module fixtures (the reference runs): one test process runs them all.
pytestmark = pytest.mark.xdist_group("evolution")

TINY = """\
fitness:
  n_max: 3
ga:
  population: 4
  generations: 3
  crossover_probability: 0.8
  mutation_probability: 0.01
  resize_probability: 0.3
  fitness_offset: 60.0
"""
RESULT_FILES = ("best.json", "history.csv")


def bsdrake(*args, **kwargs):
    return run_bsdrake(*args, **kwargs)


def start(*args):
    return subprocess.Popen(
        [sys.executable, "-m", "bsdrake", *args], stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True
    )


def results(run_dir: Path) -> dict[str, bytes]:
    return {name: (run_dir / name).read_bytes() for name in RESULT_FILES}


@pytest.fixture(scope="module")
def tiny_profile(tmp_path_factory):
    path = tmp_path_factory.mktemp("profile") / "tiny.yaml"
    path.write_text(TINY)
    return path


def tiny_run(profile: Path, out: Path) -> Path:
    """A profile's run at 90 deg, seed 5, serial and uninterrupted."""
    scenario = load_scenario(profile)
    EvolutionRun.create(out, scenario, 90.0, 5).evolve(SerialBackend(scenario), progress=lambda s: None)
    return out


@pytest.fixture(scope="module")
def reference_dir(tiny_profile, tmp_path_factory):
    """The uninterrupted serial run every other run must reproduce byte for byte."""
    return tiny_run(tiny_profile, tmp_path_factory.mktemp("reference") / "run")


@pytest.fixture(scope="module")
def reference(reference_dir):
    return results(reference_dir)


def copy_run(run_dir: Path, out: Path) -> Path:
    """A finished run's folder copied, to change without running it again."""
    shutil.copytree(run_dir, out)
    return out


def wait_for(predicate, timeout=240.0):
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        if predicate():
            return True
        time.sleep(0.1)
    return False


def completed(run_dir: Path) -> int:
    try:
        return json.loads((run_dir / CHECKPOINT).read_text())["completed_generations"]
    except (OSError, ValueError):
        return 0


def test_two_workers_give_the_serial_result(tiny_profile, reference, tmp_path):
    scenario = load_scenario(tiny_profile)
    backend = ProcessPoolBackend(scenario, 2)
    try:
        EvolutionRun.create(tmp_path, scenario, 90.0, 5).evolve(backend, progress=lambda s: None)
    finally:
        backend.close()
    assert results(tmp_path) == reference
    history = (tmp_path / "history.csv").read_text().splitlines()
    assert history[0].split(",") == [
        "generation",
        "best_fitness",
        "mean_fitness",
        "worst_fitness",
        "mean_q",
        "evaluations",
        "cache_hits",
        "best_so_far",
    ]
    assert len(history) == 4
    best = json.loads(reference["best.json"])
    assert set(best["record"]) >= {"fitness", "d_path_mm", "d_target_mm", "chromosome", "faults"}
    keys = set(best) | set(best["record"])
    assert [k for k in keys if "time" in k] == ["sim_time_s"]  # results only, no wall time


@pytest.mark.parametrize("signum", [signal.SIGINT, signal.SIGTERM])
def test_interrupt_writes_the_checkpoint_and_resume_is_bit_identical(
    tiny_profile, reference, tmp_path, signum
):
    out = tmp_path / "run"
    proc = start(
        "evolve", "--direction", "90", "--config", str(tiny_profile), "--seed", "5", "--out", str(out)
    )
    assert wait_for(lambda: completed(out) >= 1), "no checkpoint appeared"
    proc.send_signal(signum)
    _, stderr = proc.communicate(timeout=120)
    # Two generations were still to run when the signal was sent.
    assert proc.returncode == 130, stderr
    assert "Traceback" not in stderr
    assert f"Resume with: bsdrake evolve --resume {out}" in stderr
    assert 1 <= completed(out) < 3
    resumed = bsdrake("evolve", "--resume", str(out))
    assert resumed.returncode == 0, resumed.stderr
    assert results(out) == reference


def test_a_killed_worker_is_replaced_and_the_result_is_unchanged(tiny_profile, reference, tmp_path):
    out = tmp_path / "run"
    proc = start(
        "evolve",
        "--direction",
        "90",
        "--config",
        str(tiny_profile),
        "--seed",
        "5",
        "--out",
        str(out),
        "--workers",
        "2",
    )

    def workers():
        try:
            children = Path(f"/proc/{proc.pid}/task/{proc.pid}/children").read_text().split()
        except OSError:
            return []
        return [
            int(pid)
            for pid in children
            if "multiprocessing" in Path(f"/proc/{pid}/cmdline").read_text(errors="ignore")
            and "resource_tracker" not in Path(f"/proc/{pid}/cmdline").read_text(errors="ignore")
        ]

    assert wait_for(lambda: len(workers()) >= 2 and completed(out) >= 1)
    os.kill(workers()[0], signal.SIGKILL)
    stdout, stderr = proc.communicate(timeout=300)
    assert proc.returncode == 0, stderr
    assert results(out) == reference


def test_a_worker_killed_between_generations_is_replaced(scenario, demo_chromosome):
    """The pool breaks while idle, so the next submit (not a result) raises."""
    backend = ProcessPoolBackend(scenario, 2)
    try:
        first = backend.evaluate_many([demo_chromosome] * 2, 0.0)
        os.kill(backend.worker_pids()[0], signal.SIGKILL)
        assert wait_for(lambda: backend._pool._broken, timeout=30), "the pool never noticed"
        again = backend.evaluate_many([demo_chromosome] * 2, 0.0)
    finally:
        backend.close()
    assert backend.restarts == 1
    assert [r.to_json() for r in again] == [r.to_json() for r in first]


POOL_THEN_SLEEP = """
import time
from bsdrake.core.scenario import load_scenario
from bsdrake.evaluation.goals import Translation
from bsdrake.search.executors import ProcessPoolBackend, evaluate_task
backend = ProcessPoolBackend(load_scenario(), 2)
backend.map(evaluate_task, [([[7] * 30], Translation(0.0))] * 2)
print(*backend.worker_pids(), flush=True)
time.sleep(600)
"""


def test_pool_workers_exit_when_their_parent_is_killed():
    """SIGKILL leaves the parent no time to close its pool: the workers see
    it gone and exit, instead of holding their memory forever."""
    parent = subprocess.Popen([sys.executable, "-c", POOL_THEN_SLEEP], stdout=subprocess.PIPE, text=True)
    try:
        pids = [int(p) for p in parent.stdout.readline().split()]
        assert len(pids) == 2 and all(Path(f"/proc/{pid}").exists() for pid in pids)
    finally:
        parent.kill()
        parent.wait()
    assert wait_for(lambda: not any(Path(f"/proc/{pid}").exists() for pid in pids), timeout=30)


def test_dask_cluster_gives_the_local_result(tiny_profile, reference, tmp_path):
    distributed = pytest.importorskip("distributed")
    with distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    ) as cluster:
        result = bsdrake(
            "evolve",
            "--direction",
            "90",
            "--config",
            str(tiny_profile),
            "--seed",
            "5",
            "--out",
            str(tmp_path / "run"),
            "--dask-scheduler",
            cluster.scheduler_address,
        )
    assert result.returncode == 0, result.stderr
    assert results(tmp_path / "run") == reference


def test_a_corrupt_checkpoint_is_an_error_and_left_untouched(reference_dir, tmp_path):
    out = copy_run(reference_dir, tmp_path / "run")
    for garbage in (
        b'{"format": "bsdrake-checkpoint/1", "completed_generations": "x"',
        b"\x00\xff",
        b'{"format": "bsdrake-checkpoint/1", "population": [["zz"]]}',
    ):
        (out / CHECKPOINT).write_bytes(garbage)
        result = bsdrake("evolve", "--resume", str(out))
        assert result.returncode == 2
        assert "Traceback" not in result.stderr and len(result.stderr.strip().splitlines()) == 1
        assert str(out / CHECKPOINT) in result.stderr and "corrupt" in result.stderr
        assert (out / CHECKPOINT).read_bytes() == garbage


def test_resume_of_a_folder_without_a_run_is_an_error(tmp_path):
    result = bsdrake("evolve", "--resume", str(tmp_path))
    assert result.returncode == 2 and "missing" in result.stderr and "Traceback" not in result.stderr


def test_a_new_run_never_overwrites_an_existing_one(tiny_profile, reference_dir, tmp_path):
    out = copy_run(reference_dir, tmp_path / "run")
    before = (out / CHECKPOINT).read_bytes()
    again = bsdrake("evolve", "--direction", "0", "--config", str(tiny_profile), "--out", str(out))
    assert again.returncode == 2 and "--resume" in again.stderr
    assert (out / CHECKPOINT).read_bytes() == before


@pytest.mark.parametrize(
    "text, fragment",
    [
        ("fitness:\n  n_min: 4\n  n_max: 2\n", "fitness.n_max = 2: must be >= fitness.n_min (4)"),
        ("ga:\n  crossover_probability: 1.5\n", "ga.crossover_probability = 1.5: must be in [0, 1]"),
        ("ga:\n  mutation_probability: -0.1\n", "ga.mutation_probability = -0.1: must be in [0, 1]"),
        ("ga:\n  population: 1\n", "ga.population = 1: must be >= 2"),
        ("ga:\n  popsize: 10\n", "ga.popsize = 10: unknown key"),
    ],
)
def test_bad_profiles_are_one_line_errors(tmp_path, text, fragment):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    result = bsdrake("evolve", "--direction", "0", "--config", str(path), "--out", str(tmp_path / "o"))
    assert result.returncode == 2 and fragment in result.stderr and str(path) in result.stderr
    assert "Traceback" not in result.stderr
    assert not (tmp_path / "o" / CHECKPOINT).exists()


def test_unknown_profile_lists_the_known_ones(tmp_path):
    result = bsdrake("table2", "--profile", "fast", "--out", str(tmp_path))
    assert result.returncode == 2
    assert "unknown profile 'fast' (available: " in result.stderr
    assert all(name in result.stderr for name in ("paper", "quick", "line200"))


RUN_FILES = ("config.yaml", "run.json", CHECKPOINT, "evaluations.jsonl", "history.csv", "best.json")


def every_file(run_dir: Path) -> dict[str, bytes]:
    return {name: (run_dir / name).read_bytes() for name in RUN_FILES}


@pytest.fixture(scope="module")
def longer_dir(tmp_path_factory):
    """The tiny profile run for 5 generations instead of 3, uninterrupted."""
    path = tmp_path_factory.mktemp("profile5") / "tiny5.yaml"
    path.write_text(TINY.replace("generations: 3", "generations: 5"))
    return tiny_run(path, tmp_path_factory.mktemp("longer") / "run")


@pytest.fixture(scope="module")
def longer_run(longer_dir):
    return every_file(longer_dir)


def test_a_finished_run_extended_ends_byte_identical_to_a_longer_run(reference_dir, longer_run, tmp_path):
    out = copy_run(reference_dir, tmp_path / "run")
    logged = (out / "evaluations.jsonl").read_bytes()
    extended = bsdrake("extend", "--generations", "5", str(out))
    assert extended.returncode == 0, extended.stderr
    assert "3 -> 5 generations" in extended.stdout
    assert (out / "evaluations.jsonl").read_bytes() == logged  # nothing was simulated
    resumed = bsdrake("evolve", "--resume", str(out))
    assert resumed.returncode == 0, resumed.stderr
    assert every_file(out) == longer_run


def test_an_extension_cut_short_is_refused_by_resume_and_finished_by_extend(
    reference_dir, longer_run, tmp_path, monkeypatch
):
    from bsdrake.search import runs

    out = copy_run(reference_dir, tmp_path / "run")
    real_write = runs.write_text_atomic

    def killed_before_the_config(path, text):
        if Path(path).name == "config.yaml":
            raise KeyboardInterrupt
        real_write(path, text)

    monkeypatch.setattr(runs, "write_text_atomic", killed_before_the_config)
    with pytest.raises(KeyboardInterrupt):
        EvolutionRun.open(out).extend(5)
    monkeypatch.undo()
    refused = bsdrake("evolve", "--resume", str(out))
    assert refused.returncode == 2 and "Traceback" not in refused.stderr
    assert "cut short" in refused.stderr and f"bsdrake extend --generations 5 {out}" in refused.stderr
    other = bsdrake("extend", "--generations", "7", str(out))
    assert other.returncode == 2 and "finish it with --generations 5" in other.stderr
    assert bsdrake("extend", "--generations", "5", str(out)).returncode == 0
    assert bsdrake("evolve", "--resume", str(out)).returncode == 0
    assert every_file(out) == longer_run


@pytest.mark.parametrize("generations, fragment", [("3", "must be more than the 3"), ("0", "must be >= 1")])
def test_extend_to_no_more_generations_is_an_error_and_changes_nothing(
    reference_dir, tmp_path, generations, fragment
):
    out = copy_run(reference_dir, tmp_path / "run")
    before = every_file(out)
    result = bsdrake("extend", "--generations", generations, str(out))
    if generations == "3":  # the run already has 3: nothing to do, said as no error
        assert result.returncode == 0 and every_file(out) == before
        result = bsdrake("extend", "--generations", "2", str(out))
        fragment = "--generations 2: must be more than the 3 generations"
    assert result.returncode == 2 and fragment in result.stderr, result.stderr
    assert len(result.stderr.strip().splitlines()) == 1 and "Traceback" not in result.stderr
    assert every_file(out) == before


def test_extend_checks_every_folder_before_changing_any(reference_dir, longer_dir, tmp_path):
    out = copy_run(reference_dir, tmp_path / "run")
    before = every_file(out)
    result = bsdrake("extend", "--generations", "5", str(out), str(tmp_path / "nothing"))
    assert result.returncode == 2 and str(tmp_path / "nothing") in result.stderr
    assert every_file(out) == before
    # A run that already has 5 generations cannot take 4, and the first is not changed either.
    longer = copy_run(longer_dir, tmp_path / "longer")
    result = bsdrake("extend", "--generations", "4", str(out), str(longer))
    assert result.returncode == 2 and "must be more than the 5 generations" in result.stderr
    assert every_file(out) == before


def _sleeps_after_touching(evaluator, marker: str, seconds: float) -> None:
    Path(marker).touch()
    time.sleep(seconds)


def test_cancelling_a_queue_stops_its_running_tasks_at_once(scenario, tmp_path):
    """Ctrl-C must not wait for a path follow that takes a minute: the
    queue's cancel kills the workers mid-task, and the backend stays usable."""
    backend = ProcessPoolBackend(scenario, 1)
    try:
        queue = backend.queue()
        marker = tmp_path / "started"
        queue.put("long", _sleeps_after_touching, (str(marker), 600.0))
        assert wait_for(marker.exists, timeout=120), "the task never started"
        (pid,) = backend.worker_pids()
        started = time.monotonic()
        queue.cancel()
        assert time.monotonic() - started < 30
        assert not Path(f"/proc/{pid}").exists() or "Z" in Path(f"/proc/{pid}/stat").read_text().split()[2]
        assert not queue
        assert backend.map(_sleeps_after_touching, [(str(tmp_path / "again"), 0.0)]) == [None]
        queue.put("long", _sleeps_after_touching, (str(marker), 600.0))
        queue.cancel()
        started = time.monotonic()
        backend.close()
        assert time.monotonic() - started < 30
    finally:
        backend.close()


def test_reproduce_checks_a_log_that_is_not_committed_against_its_digest(reference_dir, tmp_path):
    """studies/reproduce.py --runs: a run whose log is dropped from the tree
    is checked against the digest its campaign folder keeps (logs.sha256).
    The reference run stands for the run made again (no second evolution):
    a copy without its log and with the right digest agrees with it, one
    with a wrong digest differs in the log alone, one whose digest is of the
    log without a field added since holds the same values, and one with
    neither log nor digest is one line."""
    import hashlib
    import importlib.util

    spec = importlib.util.spec_from_file_location(
        "reproduce_study", Path(__file__).resolve().parents[1] / "studies" / "reproduce.py"
    )
    reproduce = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(reproduce)
    scenario = EvolutionRun.open(reference_dir).scenario
    campaign = tmp_path / "results" / "campaign"
    runs = [copy_run(reference_dir, campaign / f"seed_{k}" / "direction_090") for k in (1, 2)]
    digest = hashlib.sha256((reference_dir / "evaluations.jsonl").read_bytes()).hexdigest()
    for run in runs:
        (run / "evaluations.jsonl").unlink()
    names = [f"seed_{k}/direction_090/evaluations.jsonl" for k in (1, 2)]
    (campaign / "logs.sha256").write_text(f"{digest}  {names[0]}\n{'0' * 64}  {names[1]}\n")
    found = [reproduce.expected_log_digest(run) for run in runs]
    assert found == [digest, "0" * 64]
    assert reproduce.compare_run(reference_dir, runs[0], found[0], scenario) == ([], [])
    assert reproduce.compare_run(reference_dir, runs[1], found[1], scenario) == (["evaluations.jsonl"], [])
    # A run stored before a record field was added: the same values, not a difference.
    lines = (reference_dir / "evaluations.jsonl").read_text().splitlines()
    assert all("d_swing_mm" in json.loads(line)["record"] for line in lines)
    older = [json.loads(line) for line in lines]
    for item in older:
        del item["record"]["d_swing_mm"]
    older_text = "".join(json.dumps(item, sort_keys=True) + "\n" for item in older).encode()
    older_digest = hashlib.sha256(older_text).hexdigest()
    newer = reproduce.compare_run(reference_dir, runs[0], older_digest, scenario)
    assert newer == ([], ["evaluations.jsonl"])
    assert reproduce.expected_log_digest(reference_dir) is None  # a committed log: compared byte for byte
    orphan = copy_run(runs[0], tmp_path / "orphan")
    script = [sys.executable, str(Path(__file__).resolve().parents[1] / "studies" / "reproduce.py")]
    missing = subprocess.run([*script, "--runs", str(orphan)], capture_output=True, text=True)
    assert missing.returncode == 2 and "no evaluation log" in missing.stderr
    assert "Traceback" not in missing.stderr and len(missing.stderr.strip().splitlines()) == 1
