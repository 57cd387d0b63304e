"""One run of the sweep, in a worker process: plan a RunTask and return its runs.csv row; whatever the run
raises becomes the row's error, so a run's failure is data, never an exception in the sweep."""

from __future__ import annotations

import os
import signal
import sys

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


PR_SET_PDEATHSIG = 1  # linux/prctl.h


def worker_signals() -> None:
    """In a worker process the sweep or a portfolio starts: SIGTERM ends it at once (the parent's handler,
    inherited through fork, would raise in it and leave it running), Ctrl-C, which the terminal sends to the
    whole group, is the parent's to handle (it terminates its workers), and on Linux the worker gets SIGTERM
    when its parent dies, even killed with SIGKILL: no run is left behind with nobody to read it."""
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    signal.signal(signal.SIGINT, signal.SIG_IGN)
    if not sys.platform.startswith("linux"):
        return
    parent = os.getppid()
    try:
        import ctypes

        ctypes.CDLL(None, use_errno=True).prctl(PR_SET_PDEATHSIG, signal.SIGTERM, 0, 0, 0)
    except (OSError, AttributeError):  # no libc to ask: the parent's own cleanup is all there is
        return
    if os.getppid() != parent:  # the parent died before the request was made
        os._exit(1)
