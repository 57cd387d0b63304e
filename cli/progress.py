"""One-line progress displays on a terminal: of a planning run (Progress, an observer of the planner) and of
a sweep's runs (SweepProgress); silent when stderr is not a terminal or --quiet is given."""

from __future__ import annotations

import math
import sys
import time

from leafwise.runtime.search.observer import Observer


class Progress(Observer):
    """Elapsed time, iterations and tree sizes of the planning run, refreshed every `period` seconds."""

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


class SweepProgress:
    """One line on a terminal: runs done / total, timeouts and errors so far, time left; silent otherwise."""

    def __init__(self, total: int, enabled: bool, stream=None, period: float = 0.5):
        self.total, self.enabled, self.period = total, enabled, period
        self.stream = stream or sys.stderr
        self.done = self.before = self.timeouts = self.errors = 0
        self._t0 = self._last = 0.0

    def start(self, already_done: int) -> None:
        self.done = self.before = already_done
        self._t0 = time.perf_counter()
        if self.enabled and already_done:
            self.stream.write(f"resuming: {already_done} of {self.total} runs already done\n")
        self._show(force=True)

    def update(self, row: dict) -> None:
        self.done += 1
        self.errors += bool(row["error"])
        self.timeouts += not row["error"] and row["solved"] != "true"
        self._show(force=self.done == self.total)

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()

    def _show(self, force: bool = False) -> None:
        now = time.perf_counter()
        if not self.enabled or (not force and now - self._last < self.period):
            return
        self._last = now
        ran = self.done - self.before
        eta = (now - self._t0) / ran * (self.total - self.done) if ran else math.nan
        errors = f"  {self.errors} errors" if self.errors else ""
        self.stream.write(
            f"\r  sweep: {self.done}/{self.total} runs  {self.timeouts} timeouts{errors}  "
            f"ETA {_duration(eta)}   "
        )
        self.stream.flush()


def _duration(seconds: float) -> str:
    if math.isnan(seconds):
        return "?"
    minutes, s = divmod(int(round(seconds)), 60)
    hours, m = divmod(minutes, 60)
    return f"{hours} h {m:02d} min" if hours else f"{m} min {s:02d} s" if m else f"{s} s"
