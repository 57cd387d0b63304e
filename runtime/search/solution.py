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
    found: tuple[int, int, list[Segment]],
    steer: Steering,
    rng: np.random.Generator,
    settings: PlannerSettings,
) -> tuple[list[Segment], dict]:
    """The timed motion from the start to the goal through `found` (start node, goal node, segments between)
    and its statistics."""
    a, b, joining = found
    start, goal = trees
    forward = start.path_to_root(a) + joining
    reverse = {e.name: e for e in problem.graph.edges}
    for seg in reversed(goal.path_to_root(b)):
        forward.append(Segment(reverse[seg.edge.reverse], seg.configurations[::-1].copy()))
    segments = shortcut(steer, problem.graph, forward, rng, settings.shortcut_iterations)
    timing.load()
    segments, stats = optimize(problem, segments, steer, rng, settings)
    limits = timing.limits(problem.scene, problem.max_acceleration)
    timed = timing.time_plan(problem.scene.model, segments, limits)
    stats["execution_time_s"] = float(timed[-1].times[-1]) if timed else 0.0
    return timed, stats
