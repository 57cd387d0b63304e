"""The solution once the trees join: the start tree's path to the join, the joining segments, the goal tree's
path run backwards along the reverse edges, then shortcut inside each leaf, shortened (optimize.py) and timed
(runtime/timing.py)."""

from __future__ import annotations

import numpy as np

from .. import timing
from .optimize import optimize
from .problem import PlannerSettings, Problem
from .roadmap import Segment, Tree
from .shortcut import shortcut
from .steering import Steering


def solution(
    trees: tuple[Tree, Tree],
    problem: Problem,
    found: tuple[int, int | None, list[Segment]],
    steer: Steering,
    rng: np.random.Generator,
    settings: PlannerSettings,
) -> tuple[list[Segment], dict]:
    """The timed motion from the start to the goal through `found` (start node, goal node or None, segments
    between) and its statistics."""
    return finish(problem, raw_path(trees, problem, found), steer, rng, settings)


def raw_path(
    trees: tuple[Tree, Tree], problem: Problem, found: tuple[int, int | None, list[Segment]]
) -> list[Segment]:
    """The motion through `found` as the trees hold it: the start tree's path to the join, the joining
    segments, the goal tree's path run backwards along the reverse edges. A goal node None: start node a
    meets the goal itself (goal_check.py), and the motion is the start tree's path to it."""
    a, b, joining = found
    start, goal = trees
    forward = start.path_to_root(a) + joining
    if b is None:
        return forward
    reverse = {e.name: e for e in problem.graph.edges}
    for seg in reversed(goal.path_to_root(b)):
        forward.append(Segment(reverse[seg.edge.reverse], seg.configurations[::-1].copy()))
    return forward


def finish(
    problem: Problem,
    segments: list[Segment],
    steer: Steering,
    rng: np.random.Generator,
    settings: PlannerSettings,
) -> tuple[list[Segment], dict]:
    """A raw motion from the start to the goal shortcut inside each leaf, shortened and timed, and its
    statistics."""
    segments = shortcut(steer, problem.graph, segments, rng, settings.shortcut_iterations)
    timing.load()
    segments, stats = optimize(problem, segments, steer, rng, settings)
    limits = timing.limits(problem.scene, problem.max_acceleration)
    timed = timing.time_plan(problem.scene.model, segments, limits)
    stats["execution_time_s"] = float(timed[-1].times[-1]) if timed else 0.0
    return timed, stats
