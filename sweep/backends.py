"""Where a sweep's runs execute: a local process pool or a Dask cluster, yielding (task, row) as runs end."""

from __future__ import annotations

from collections import deque
from concurrent.futures import FIRST_COMPLETED, ProcessPoolExecutor, wait
from concurrent.futures.process import BrokenProcessPool

from leafwise.errors import UsageError

from .worker import WORKER_DIED, error_text, worker_signals


class LocalBackend:
    """`jobs` worker processes; at most `jobs` runs in flight, so a dead pool names few suspects.

    A worker that dies breaks the whole pool: the runs in flight then are suspects. Each is retried once,
    alone in a pool of its own, so that a death there is its own: that run is recorded as 'worker died'."""

    def __init__(self, jobs: int):
        self.jobs = jobs

    def run(self, runner, tasks):
        suspects: list = []
        queue = deque(tasks)
        while queue:
            yield from self._pool_pass(runner, queue, suspects)
        for task in suspects:
            yield task, self._alone(runner, task)

    def _pool_pass(self, runner, queue: deque, suspects: list):
        """Run tasks from `queue` until it is empty or the pool breaks (its runs in flight: `suspects`)."""
        pool = _pool(min(self.jobs, len(queue)))  # no more processes than runs
        running: dict = {}
        try:
            while queue or running:
                broken = _refill(pool, runner, queue, running, self.jobs)
                done, _ = wait(running, return_when=FIRST_COMPLETED)
                for fut in done:
                    task = running.pop(fut)
                    if isinstance(fut.exception(), BrokenProcessPool):
                        suspects.append(task)
                        broken = True
                    else:
                        yield task, _row(fut, task)
                if broken:  # every run still in flight fails with the pool: wait for them, then a new pool
                    for fut in wait(running).done:
                        task = running.pop(fut)
                        if isinstance(fut.exception(), BrokenProcessPool):
                            suspects.append(task)
                        else:
                            yield task, _row(fut, task)
                    return
        except BaseException:  # Ctrl-C, SIGTERM, the sweep closed: the runs in flight end with it
            _terminate(pool)
            raise
        finally:
            pool.shutdown(wait=False, cancel_futures=True)

    def _alone(self, runner, task) -> dict:
        pool = _pool(1)
        try:
            fut = pool.submit(runner, task)
            wait([fut])
            if isinstance(fut.exception(), BrokenProcessPool):
                return task.row(error=WORKER_DIED)
            return _row(fut, task)
        except BaseException:
            _terminate(pool)
            raise
        finally:
            pool.shutdown(wait=False, cancel_futures=True)


def _pool(workers: int) -> ProcessPoolExecutor:
    """`workers` processes, each deaf to Ctrl-C and ended by SIGTERM or its parent's death (worker_signals)."""
    return ProcessPoolExecutor(max_workers=max(1, workers), initializer=worker_signals)


def _terminate(pool: ProcessPoolExecutor) -> None:
    """End the pool's worker processes now, their runs with them (shutdown alone lets each finish its run,
    up to its time limit, after the sweep has exited)."""
    terminate = getattr(pool, "terminate_workers", None)  # Python 3.14
    if terminate is not None:
        terminate()
        return
    procs = list((getattr(pool, "_processes", None) or {}).values())
    for proc in procs:
        if proc.is_alive():
            proc.terminate()
    for proc in procs:
        proc.join(timeout=2)


def _refill(pool, runner, queue: deque, running: dict, jobs: int) -> bool:
    """Submit from `queue` until `jobs` runs are in flight; True if the pool is already broken."""
    while queue and len(running) < jobs:
        task = queue.popleft()
        try:
            running[pool.submit(runner, task)] = task
        except BrokenProcessPool:
            queue.appendleft(task)
            return True
    return False


def _row(fut, task) -> dict:
    """The future's row, or the task's row with the error that escaped the runner."""
    err = fut.exception()
    if isinstance(err, KeyboardInterrupt):  # Ctrl-C reached the worker too: an interruption, not a result
        raise KeyboardInterrupt
    return fut.result() if err is None else task.row(error=error_text(err))


class DaskBackend:
    """The same tasks on a Dask scheduler: `retries=1` for a runner that raises; a task whose workers died
    more often than the scheduler's `distributed.scheduler.allowed-failures` is recorded as 'worker died'."""

    def __init__(self, address: str):
        self.address = address

    def run(self, runner, tasks):
        _, as_completed, killed = _distributed()
        with dask_client(self.address) as client:
            futures = {client.submit(runner, task, pure=False, retries=1): task for task in tasks}
            try:
                for fut in as_completed(futures):
                    task = futures.pop(fut)
                    yield task, _dask_row(fut, task, killed)
            finally:
                client.cancel(list(futures))


def _dask_row(fut, task, killed) -> dict:
    if fut.status == "finished":
        return fut.result()
    if fut.status == "cancelled":
        return task.row(error="cancelled on the cluster")
    err = fut.exception()
    return task.row(error=WORKER_DIED if isinstance(err, killed) else error_text(err))


def dask_client(address: str):
    """A Client of the Dask scheduler at `address`; one that cannot be reached, or an address Dask refuses, is
    a UsageError with a hint."""
    Client = _distributed()[0]
    try:
        return Client(address, timeout="10s")
    except (OSError, TimeoutError) as err:
        raise UsageError(
            f"cannot reach the Dask scheduler at {address}: {err}",
            None,
            "is a scheduler running there? `dask scheduler` starts one and prints its address (tcp://HOST:8786); "
            "`dask worker ADDRESS` gives it workers",
        ) from err
    except ValueError as err:  # an address Dask cannot parse: `unknown address scheme`
        raise UsageError(
            f"--cluster {address}: {err}",
            None,
            "e.g. --cluster tcp://127.0.0.1:8786, the address `dask scheduler` prints",
        ) from err


def _distributed():
    """(Client, as_completed, KilledWorker), imported only when a sweep runs on a cluster."""
    try:
        from distributed import Client, as_completed
        from distributed.scheduler import KilledWorker
    except ImportError as err:
        raise UsageError(
            "--cluster needs dask[distributed], which is not installed", None, "pip install 'leafwise[sweep]'"
        ) from err
    return Client, as_completed, KilledWorker
