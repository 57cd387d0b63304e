"""What any planner offers: built from a Problem, its settings and an observer, `solve()` plans once and
returns a PlanResult. The constrained RRT (rrt.py) is one implementation."""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Protocol

from .observer import Observer
from .problem import PlannerSettings, Problem
from .roadmap import Segment, Tree


@dataclass(frozen=True)
class PlanResult:
    """What one planning run found.

    `solved`: whether `segments` lead from the start to the goal; `segments`: the motion, one per edge
    followed, each starting where the one before ends (empty when unsolved); `stats`: the run's statistics
    (exploration estimators, counters, times; the plan file's `stats`); `trees`: the search trees (start,
    goal) for observers, not part of the plan; `diagnosis`: when unsolved, the failure report."""

    solved: bool
    segments: list[Segment]
    stats: dict
    trees: tuple[Tree, Tree] | None = field(repr=False, default=None)
    diagnosis: dict | None = None  # unsolved: why (diagnosis.py), the plan file's `diagnosis`


class Planner(Protocol):
    """A planner for one problem: it is built once and asked once."""

    def __init__(self, problem: Problem, settings: PlannerSettings, observer: Observer | None = None) -> None:
        """Prepare to plan `problem` with `settings`, calling `observer`'s hooks as the search goes (none: no
        observer)."""

    def solve(self) -> PlanResult:
        """Plan: a solved result within the settings' time and iteration budget, else an unsolved one."""
        ...
