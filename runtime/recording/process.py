"""The recording's writer process, forked as early as the caller knows it will record: `start_writer()`
at the command line's start lets rerun import (~0.4 s) while the task compiles; the next RerunRecorder
takes that process (`take_writer`), or forks its own. Light: nothing heavy is imported before the fork."""

from __future__ import annotations

import multiprocessing
import signal

from ..processes import child_signals

_started: tuple | None = None  # (process, its queue) started and not taken yet


def start_writer() -> None:
    """Fork the writer process now, unless one waits already (a daemon: it dies with its parent)."""
    global _started
    if _started is None:
        import numpy  # noqa: F401  both processes need it: imported once, before the fork

        context = multiprocessing.get_context("fork")  # no pickled modules: it starts at once
        events = context.Queue()  # put() returns at once: a feeder thread writes the pipe
        process = context.Process(target=_run, args=(events,), name="leafwise-recording", daemon=True)
        with child_signals():
            process.start()
        _started = (process, events)


def take_writer() -> tuple:
    """(process, queue) of the writer started by `start_writer`, else of a new one: each is taken once."""
    global _started
    start_writer()
    taken, _started = _started, None
    return taken


def _run(events) -> None:
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the planner's to handle: it discards us
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    from .writer import write_recording  # in the writer process: rerun, and no pinocchio

    write_recording(events)
