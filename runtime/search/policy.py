"""The transition policy: how a state's tree growth is shared among the transitions out of it. A strategy
chosen once when the planner is built: the graph's fixed probabilities, or adaptive ones (adaptive.py)."""

from __future__ import annotations

from typing import Protocol

import numpy as np

from ..graph import ConstraintGraph
from .adaptive import AdaptiveProbabilities


class TransitionPolicy(Protocol):
    """Probabilities to draw a state's transitions by, and what each draw's extension achieved."""

    def probabilities(self, state: str) -> np.ndarray:
        """(n,) summing to 1, indexed like the graph's transitions out of `state` (a main state's name)."""
        ...

    def record(self, state: str, index: int, reached: bool, crowd: int) -> None:
        """One extension along transition `index` out of `state`: whether it reached the transition's target,
        and `crowd`, the nodes the tree already had in the leaf reached."""
        ...

    def stats(self) -> dict:
        """What the policy adds to the run's statistics."""
        ...


class FixedProbabilities:
    """The graph's probabilities, as the task's spec sets them; nothing is learnt."""

    def __init__(self, graph: ConstraintGraph):
        self.graph = graph

    def probabilities(self, state: str) -> np.ndarray:
        return self.graph.probabilities(self.graph.by_name[state])

    def record(self, state: str, index: int, reached: bool, crowd: int) -> None:
        pass

    def stats(self) -> dict:
        return {}


def transition_policy(graph: ConstraintGraph, adaptive: bool) -> TransitionPolicy:
    """The policy PlannerSettings.adaptive asks for."""
    return AdaptiveProbabilities(graph) if adaptive else FixedProbabilities(graph)
