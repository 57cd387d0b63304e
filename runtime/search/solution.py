"""The solution once the trees join: the start tree's path to the join, the joining segments, the goal tree's
path run backwards along the reverse edges, then shortcut inside each leaf."""

from __future__ import annotations

import numpy as np

from ..graph import ConstraintGraph
from .roadmap import Segment, Tree
from .shortcut import shortcut
from .steering import Steering


def solution(
    trees: tuple[Tree, Tree],
    graph: ConstraintGraph,
    found: tuple[int, int, list[Segment]],
    steer: Steering,
    rng: np.random.Generator,
    shortcut_iterations: int,
) -> list[Segment]:
    """The motion from the start to the goal through `found` (start node, goal node, segments between)."""
    a, b, joining = found
    start, goal = trees
    forward = start.path_to_root(a) + joining
    reverse = {e.name: e for e in graph.edges}
    for seg in reversed(goal.path_to_root(b)):
        forward.append(Segment(reverse[seg.edge.reverse], seg.configurations[::-1].copy()))
    return shortcut(steer, graph, forward, rng, shortcut_iterations)
