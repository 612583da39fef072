"""Where simulations run: in process, on a local process pool, or on a Dask
distributed cluster, behind one `map` (and `evaluate_many`, the GA's use of
it), plus the cache that makes sure an identical chromosome is never
simulated twice in a run.

Every back end runs the same `Evaluator`, built once per worker process and
reset per task, so results are identical whichever one is used.  A task is
a module-level function `task(evaluator, *args)` returning plain data.
"""

from __future__ import annotations

import concurrent.futures
import dataclasses
import multiprocessing
import os
import signal
import threading
import time
from collections.abc import Callable, Sequence

from bsdrake.core.scenario import Scenario, scenario_to_dict
from bsdrake.evaluation.evaluator import Evaluator, evaluator_for
from bsdrake.evaluation.goals import Goal
from bsdrake.evaluation.record import EvaluationRecord, chromosome_key


def _run_task(scenario_data: dict, task: Callable, args: tuple):
    return task(evaluator_for(scenario_data), *args)


def evaluate_task(evaluator: Evaluator, chromosome, goal: Goal) -> dict:
    """One GA evaluation, as plain data."""
    return evaluator.evaluate(chromosome, goal).to_json()


# How often a pool worker checks that the process that started it is alive [s].
PARENT_CHECK_S = 1.0
# How long a stopped worker is given to exit [s].
STOP_TIMEOUT_S = 5.0


def _exit_with_parent(parent_pid: int) -> None:
    """A worker whose parent died (killed with SIGKILL, say) exits: nothing
    would ever collect its results, and it would hold its memory forever."""
    while os.getppid() == parent_pid:
        time.sleep(PARENT_CHECK_S)
    os._exit(0)


def _pool_initializer(scenario_data: dict) -> None:
    # Ctrl-C is the parent's to handle: it writes the checkpoint and stops us.
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    threading.Thread(target=_exit_with_parent, args=(os.getppid(),), daemon=True).start()
    evaluator_for(scenario_data)


class Backend:
    """What every back end offers: `map` a task over argument tuples (in
    order), `queue` for tasks that finish in any order (campaigns), and the
    GA's evaluations on top of them."""

    workers = 1

    def map(self, task: Callable, arg_tuples: Sequence[tuple]) -> list:
        raise NotImplementedError

    def queue(self) -> TaskQueue:
        return TaskQueue(self)

    # The three hooks a TaskQueue uses: start a task, wait for one, get its result.
    def submit(self, task: Callable, args: tuple):
        raise NotImplementedError

    def first_done(self, handles: list):
        raise NotImplementedError

    def result(self, handle):
        raise NotImplementedError

    def evaluate_many(self, chromosomes: Sequence, goal: Goal) -> list[EvaluationRecord]:
        results = self.map(evaluate_task, [(c, goal) for c in chromosomes])
        return [EvaluationRecord.from_json(r) for r in results]

    def close(self) -> None:
        pass

    def stop(self) -> None:
        """Stop what runs now (Ctrl-C): its tasks are lost, and a resumed run redoes them."""


class SerialBackend(Backend):
    """Evaluations in this process, on one Evaluator."""

    workers = 1

    def __init__(self, scenario: Scenario, evaluator: Evaluator | None = None):
        self._evaluator = evaluator or Evaluator(scenario)

    def map(self, task: Callable, arg_tuples: Sequence[tuple]) -> list:
        return [task(self._evaluator, *args) for args in arg_tuples]

    def submit(self, task: Callable, args: tuple):
        return _Deferred(task, args)  # run when its result is asked for

    def first_done(self, handles: list):
        return handles[0]

    def result(self, handle):
        return handle.task(self._evaluator, *handle.args)


@dataclasses.dataclass(eq=False)
class _Deferred:
    task: Callable
    args: tuple


class ProcessPoolBackend(Backend):
    """A local pool of worker processes, each building its diagram once.

    A worker that dies (killed, out of memory) breaks the pool; the pool is
    then replaced and the evaluations that had not returned are run again,
    so the result does not change.  A worker whose parent dies exits.
    """

    def __init__(self, scenario: Scenario, workers: int):
        self.workers = workers
        self._scenario_data = scenario_to_dict(scenario)
        self.restarts = 0
        self._pool = self._new_pool()

    def _new_pool(self) -> concurrent.futures.ProcessPoolExecutor:
        return concurrent.futures.ProcessPoolExecutor(
            max_workers=self.workers,
            mp_context=multiprocessing.get_context("spawn"),
            initializer=_pool_initializer,
            initargs=(self._scenario_data,),
        )

    def worker_pids(self) -> list[int]:
        return [p.pid for p in getattr(self._pool, "_processes", {}).values()]

    def map(self, task: Callable, arg_tuples: Sequence[tuple]) -> list:
        results: dict[int, object] = {}
        pending = list(range(len(arg_tuples)))
        while pending:
            try:
                # A worker that died between calls breaks the pool at submit.
                futures = {
                    self._pool.submit(_run_task, self._scenario_data, task, arg_tuples[i]): i for i in pending
                }
                for future in concurrent.futures.as_completed(futures):
                    results[futures[future]] = future.result()
            except concurrent.futures.process.BrokenProcessPool:
                self.restarts += 1
                self._pool.shutdown(wait=False, cancel_futures=True)
                self._pool = self._new_pool()
            pending = [i for i in range(len(arg_tuples)) if i not in results]
        return [results[i] for i in range(len(arg_tuples))]

    def submit(self, task: Callable, args: tuple):
        return self._pool.submit(_run_task, self._scenario_data, task, args)

    def first_done(self, handles: list):
        done, _ = concurrent.futures.wait(handles, return_when=concurrent.futures.FIRST_COMPLETED)
        return next(iter(done))

    def result(self, handle):
        try:
            return handle.result()
        except concurrent.futures.process.BrokenProcessPool:
            self.restarts += 1
            self._pool.shutdown(wait=False, cancel_futures=True)
            self._pool = self._new_pool()
            raise PoolRestarted from None

    def close(self) -> None:
        self._pool.shutdown(wait=True, cancel_futures=True)

    def stop(self) -> None:
        """Kill the workers mid-task (a path follow can take a minute) and
        leave a fresh pool (its workers start on first use), so that `close`
        has nothing to wait for and the backend stays usable."""
        processes = list(getattr(self._pool, "_processes", {}).values())
        self._pool.shutdown(wait=False, cancel_futures=True)
        for process in processes:
            process.terminate()
        for process in processes:
            process.join(timeout=STOP_TIMEOUT_S)
        self._pool = self._new_pool()


class DaskBackend(Backend):
    """The same evaluator on a Dask distributed cluster.

    Each Dask worker process keeps one Evaluator per scenario in a module
    global, so diagrams are built once per worker, as with the local pool.
    """

    def __init__(self, scenario: Scenario, address: str):
        from bsdrake.core.extras import require_extra

        require_extra("distributed", "dask", "--dask-scheduler")
        from distributed import Client

        self._scenario_data = scenario_to_dict(scenario)
        self._client = Client(address, timeout=30)
        self.workers = max(1, sum(self._client.nthreads().values()))

    def map(self, task: Callable, arg_tuples: Sequence[tuple]) -> list:
        count = len(arg_tuples)
        futures = self._client.map(
            _run_task, [self._scenario_data] * count, [task] * count, list(arg_tuples), pure=False
        )
        return self._client.gather(futures)

    def submit(self, task: Callable, args: tuple):
        return self._client.submit(_run_task, self._scenario_data, task, args, pure=False)

    def first_done(self, handles: list):
        from distributed import wait

        return next(iter(wait(handles, return_when="FIRST_COMPLETED").done))

    def result(self, handle):
        return handle.result()

    def close(self) -> None:
        self._client.close()


def make_backend(scenario: Scenario, workers: int = 1, dask_scheduler: str | None = None):
    if dask_scheduler:
        return DaskBackend(scenario, dask_scheduler)
    if workers <= 1:
        return SerialBackend(scenario)
    return ProcessPoolBackend(scenario, workers)


class EvaluationCache:
    """Records by chromosome for one run (one goal): a chromosome seen
    before, in this generation or an earlier one, is never simulated again."""

    def __init__(self, records: dict[str, EvaluationRecord] | None = None):
        self.records: dict[str, EvaluationRecord] = dict(records or {})

    def missing(self, population: Sequence) -> dict[str, object]:
        """The chromosomes of a population not simulated yet, by key, in order."""
        missing: dict[str, object] = {}
        for chromosome in population:
            key = chromosome_key(chromosome)
            if key not in self.records and key not in missing:
                missing[key] = chromosome
        return missing

    def seen(self) -> _Seen:
        """The chromosomes simulated so far, as a container to test candidates against."""
        return _Seen(self.records)

    def lookup(self, population: Sequence) -> list[EvaluationRecord]:
        return [self.records[chromosome_key(c)] for c in population]

    def evaluate(
        self, backend, population: Sequence, goal: Goal
    ) -> tuple[list[EvaluationRecord], list[EvaluationRecord], int]:
        """Returns (records in population order, newly simulated records, cache hits)."""
        missing = self.missing(population)
        fresh = backend.evaluate_many(list(missing.values()), goal) if missing else []
        self.records.update(zip(missing, fresh, strict=True))
        return self.lookup(population), fresh, len(population) - len(fresh)


@dataclasses.dataclass(frozen=True)
class _Seen:
    records: dict

    def __contains__(self, chromosome) -> bool:
        return chromosome_key(chromosome) in self.records


class PoolRestarted(Exception):
    """A worker died and its pool was replaced: every pending task must be submitted again."""


class TaskQueue:
    """Tasks put in with a tag, results got back as they finish, in any order.

    On a process pool, a worker that dies breaks the pool: the pool is
    replaced and every task that had not returned is submitted again (tasks
    are deterministic, so nothing changes).  Dask reschedules the tasks of
    a lost worker itself.  In process (serial), `get` runs the oldest task.
    """

    def __init__(self, backend: Backend):
        self.backend = backend
        self.pending: dict[object, tuple] = {}  # handle -> (tag, task, args)

    def put(self, tag, task: Callable, args: tuple) -> None:
        self.pending[self.backend.submit(task, args)] = (tag, task, args)

    def __len__(self) -> int:
        return len(self.pending)

    def get(self) -> tuple[object, object]:
        """(tag, result) of a finished task; blocks until one finishes."""
        while True:
            handle = self.backend.first_done(list(self.pending))
            try:
                result = self.backend.result(handle)
            except PoolRestarted:
                self.pending = {
                    self.backend.submit(task, args): (tag, task, args)
                    for tag, task, args in self.pending.values()
                }
                continue
            tag, _, _ = self.pending.pop(handle)
            return tag, result

    def cancel(self) -> None:
        """Drop every pending task and stop those running (Ctrl-C)."""
        for handle in self.pending:
            if hasattr(handle, "cancel"):
                handle.cancel()
        self.pending.clear()
        self.backend.stop()
