"""Running a sweep: what runs.csv lacks of the grid, then, with the adaptive series, the held-out
comparison of the best grid point and the adaptive mode on fresh seeds.

A progress display is given as `progress(total)`, an object with start(already_done), update(row) and
close(); by default there is none.
"""

from __future__ import annotations

from dataclasses import dataclass

from .cells import Cell, best_point, summarize
from .config import SweepConfig, check_resumable
from .grid import RunTask, row_key
from .runs_file import RunsFile
from .worker import run_task


class _Silent:
    """No progress display."""

    def __init__(self, total: int = 0):
        pass

    def start(self, already_done: int) -> None:
        pass

    def update(self, row: dict) -> None:
        pass

    def close(self) -> None:
        pass


@dataclass(frozen=True)
class Outcome:
    """A sweep's rows, read back from runs.csv: the grid's summed up by point, the held-out comparison's."""

    rows: list[dict]  # every run of this sweep: the grid's and the held-out comparison's
    cells: dict[tuple[str, str], Cell]  # the grid's (and the adaptive series'), by (p_h_nh, p_nh_h)
    held_rows: list[dict]  # the held-out comparison's ([] without the adaptive series)

    @property
    def run_errors(self) -> bool:
        return any(r["error"] for r in self.rows)


def prepare(cfg: SweepConfig, check=None) -> RunsFile:
    """Compile the spec once (a mistake in it is reported once, not in every run), `check(compiled)` it
    when given (the cli: --out among the task's files), and find runs.csv in cfg.out; a runs.csv of another
    experiment there raises a UsageError."""
    from leafwise.compiler.compile import compile_task

    compiled = compile_task(str(cfg.spec), visuals=False)
    if check is not None:
        check(compiled)
    runs = RunsFile(cfg.out / "runs.csv")
    check_resumable(runs.read(), cfg)
    return runs


def run_sweep(cfg: SweepConfig, runs: RunsFile, progress=_Silent) -> Outcome:
    """Run what runs.csv lacks of the grid, then of the held-out comparison (with cfg.adaptive)."""
    rows = _run_missing(cfg.tasks(), runs, cfg, progress)
    cells, held_rows = summarize(rows), []
    if cfg.adaptive and (best := best_point(cells)) is not None:
        held_rows = _run_missing(held_out(cfg, best), runs, cfg, progress)
        rows = rows + held_rows
    return Outcome(rows, cells, held_rows)


def _run_missing(tasks: list[RunTask], runs: RunsFile, cfg: SweepConfig, progress) -> list[dict]:
    """Run what runs.csv lacks of `tasks`; their rows, read back."""
    execute(tasks, runs, backend(cfg), progress=progress(len(tasks)))
    keys = {t.key for t in tasks}
    return [r for r in runs.read() if row_key(r) in keys]


def held_out(cfg: SweepConfig, best: Cell) -> list[RunTask]:
    """The best grid point and the adaptive mode again, on seeds after the grid's that chose neither: the
    best of 49 noisy medians is biased low (it was picked because its seeds were lucky), fresh seeds are not."""
    spec = str(cfg.spec.resolve())
    a, b = float(best.p_h_nh), float(best.p_nh_h)
    pairs = ((a, b), (None, None))
    return [RunTask(spec, p, q, s, cfg.time_limit) for s in cfg.held_out_seeds for p, q in pairs]


def backend(cfg: SweepConfig):
    """Where the runs execute: the Dask scheduler cfg.cluster, else cfg.jobs local worker processes."""
    from .backends import DaskBackend, LocalBackend

    return DaskBackend(cfg.cluster) if cfg.cluster else LocalBackend(cfg.jobs)


def execute(tasks, runs: RunsFile, backend, runner=run_task, progress=None) -> int:
    """Run the tasks runs.csv does not hold yet, appending each row as it comes; how many were started."""
    done = {row_key(r) for r in runs.read()}
    todo = [t for t in tasks if t.key not in done]
    progress = progress or _Silent()
    progress.start(len(tasks) - len(todo))
    runs.open()
    results = backend.run(runner, todo)
    try:
        for _, row in results:
            runs.append(row)
            progress.update(row)
    finally:
        if hasattr(results, "close"):  # a generator: closed now, not when the traceback is freed, so that
            results.close()  # the backend ends the runs in flight
        runs.close()
        progress.close()
    return len(todo)
