"""Child processes forked by leafwise (the recording's writer, a portfolio's members) start with the signal
dispositions they need, not their parent's handlers: a SIGTERM ends them at once (the parent's handler would
raise in a child that has not set its own yet, printing a traceback or leaving it stuck) and Ctrl-C, which
the terminal sends to the whole group, is their parent's to handle."""

from __future__ import annotations

import signal
import threading
from contextlib import contextmanager


@contextmanager
def child_signals():
    """While forking: SIGTERM to its default and SIGINT ignored, so that the child inherits those; the
    parent's handlers are back as soon as the block ends (a no-op outside the main thread)."""
    if threading.current_thread() is not threading.main_thread():
        yield
        return
    term = signal.signal(signal.SIGTERM, signal.SIG_DFL)
    interrupt = signal.signal(signal.SIGINT, signal.SIG_IGN)
    try:
        yield
    finally:
        signal.signal(signal.SIGTERM, term)
        signal.signal(signal.SIGINT, interrupt)
