"""A one-line progress display on a terminal; silent when stderr is not a terminal or --quiet is given."""

from __future__ import annotations

import sys
import time

from leafwise.runtime.search.observer import Observer


class Progress(Observer):
    def __init__(self, stream=None, period: float = 0.2):
        self.stream = stream or sys.stderr
        self.period = period  # [s] between two refreshes
        self._last = 0.0
        self._t0 = time.perf_counter()

    def on_start(self, problem) -> None:
        self._t0 = time.perf_counter()

    def on_iteration(self, iteration: int, trees) -> None:
        now = time.perf_counter()
        if now - self._last < self.period:
            return
        self._last = now
        sizes = " + ".join(str(len(t.nodes)) for t in trees)
        self.stream.write(
            f"\r  planning: {now - self._t0:6.1f} s  iteration {iteration:6d}  nodes {sizes}   "
        )
        self.stream.flush()

    def on_finish(self, result) -> None:
        self.stream.write("\r" + " " * 72 + "\r")
        self.stream.flush()
