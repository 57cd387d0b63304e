"""One run of the sweep, in a worker process: plan a RunTask and return its runs.csv row; whatever the run
raises becomes the row's error, so a run's failure is data, never an exception in the sweep."""

from __future__ import annotations

from .grid import RunTask

WORKER_DIED = "worker died"  # the error of a run whose worker process kept dying (see backends.py)

_COMPILED: dict = {}  # spec path → CompiledTask, compiled once per worker process


def _compiled(spec: str):
    if spec not in _COMPILED:
        from leafwise.compiler.compile import compile_task

        _COMPILED[spec] = compile_task(spec, visuals=False)
    return _COMPILED[spec]


def run_task(task: RunTask) -> dict:
    """Plan `task` and return its row; an exception becomes the row's error, never escapes."""
    try:
        from leafwise.api import plan
        from leafwise.compiler.variants import with_kind_weights

        compiled = _compiled(task.spec)
        if not task.adaptive:
            compiled = with_kind_weights(
                compiled,
                {
                    "release": task.p_h_nh,
                    "transfer": 1.0 - task.p_h_nh,
                    "grasp": task.p_nh_h,
                    "transit": 1.0 - task.p_nh_h,
                },
            )
        result = plan(compiled, seed=task.seed, time_limit=task.time_limit, adaptive=task.adaptive)
        return task.row(result.stats, result.solved)
    except Exception as err:  # noqa: BLE001 -- a run's failure is data: recorded in its row
        return task.row(error=error_text(err))


def error_text(err: BaseException) -> str:
    """An exception as a row's error: its type, then its message (a UserError's formatted one)."""
    text = err.format() if hasattr(err, "format") and callable(err.format) else str(err)
    return f"{type(err).__name__}: {text}" if text else type(err).__name__
