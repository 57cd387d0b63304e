"""What `plan verify` checks of a plan's timing (version 3): times from 0, never backwards, shared at segment
boundaries, the plan at rest there, and the robots' velocity and acceleration limits (runtime/timing.py),
from the file's configurations and times by finite differences, not from the velocities it claims (those
are checked against the velocity limits too)."""

from __future__ import annotations

import numpy as np

from ..search.problem import Problem
from ..timing import excess, limits
from .format import RATE_TOL, TIME_TOL
from .verify_report import Problems


class TimingChecks:
    """Segment after segment, the times and velocities of a timed plan against the task's robots."""

    def __init__(self, problem: Problem, problems: Problems):
        self.model = problem.scene.model
        self.limits = limits(problem.scene, problem.max_acceleration)
        self.problems = problems
        self.last: float | None = 0.0  # the time the next segment starts at (None: unknown)

    def segment(self, i: int, seg: dict, qs: np.ndarray) -> None:
        where = f"segment {i}"
        try:
            times = np.asarray(seg["times"], dtype=float)  # (k,)
            velocities = np.asarray(seg["velocities"], dtype=float)  # (k, nv)
            if times.shape != (len(qs),) or velocities.shape != (len(qs), self.model.nv):
                raise ValueError(
                    f"times of shape {times.shape} and velocities of shape {velocities.shape}, expected "
                    f"({len(qs)},) and ({len(qs)}, {self.model.nv})"
                )
        except (KeyError, TypeError, ValueError) as err:
            self.problems.add("timing", f"{where}: {type(err).__name__}: {err}")
            self.last = None
            return
        if not (np.isfinite(times).all() and np.isfinite(velocities).all()):
            self.last = None
            return  # said by the finite check
        if self.last is not None and abs(times[0] - self.last) > TIME_TOL:
            self.problems.add(
                "timing", f"{where} starts at {times[0]:.9g} s, not at {self.last:.9g} s where the plan was"
            )
        self.last = float(times[-1])
        back = np.flatnonzero(np.diff(times) < 0.0)
        if back.size:
            self.problems.add("timing", f"{where} configuration {int(back[0]) + 1}: time runs backwards")
            return
        self.rates(where, qs, times, velocities)

    def rates(self, where: str, qs: np.ndarray, times: np.ndarray, velocities: np.ndarray) -> None:
        lim = self.limits
        if np.abs(velocities[[0, -1]]).max(initial=0.0) > TIME_TOL:
            self.problems.add(
                "timing", f"{where}: not at rest at its ends (the plan stops at every boundary)"
            )
        claimed = float(np.max(np.abs(velocities[:, lim.dofs]) / lim.velocity, initial=0.0))
        v, a = excess(self.model, qs, times, lim)
        for what, ratio in (("a velocity it claims", claimed), ("velocity", v), ("acceleration", a)):
            if ratio > 1.0 + RATE_TOL:
                self.problems.add("timing", f"{where}: {what} at {ratio:.4g} times a robot joint's limit")
