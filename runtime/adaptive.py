"""Adaptive transition probabilities (the thesis' §8.2 future work): learn, per state, which transitions pay off.

Each transition out of a state keeps how often it was tried and the reward its extensions earned: reaching the
transition's target counts 1/sqrt(1 + n), n the nodes the tree already has in the leaf reached, so opening a
new leaf pays most and piling nodes into a crowded one little. Its probability is the compiled one times a
Laplace-smoothed reward rate, mixed with a floor so that no transition is ever starved."""

from __future__ import annotations

import numpy as np

from .graph import ConstraintGraph

FLOOR = 0.05  # [0, 1] share of the probability spread uniformly over a state's transitions


class AdaptiveProbabilities:
    def __init__(self, graph: ConstraintGraph):
        self.graph = graph
        self.attempts = {s: np.zeros(len(ts)) for s, ts in graph.transitions.items()}
        self.rewards = {s: np.zeros(len(ts)) for s, ts in graph.transitions.items()}

    def probabilities(self, state: str) -> np.ndarray:
        prior = np.array([t.probability for t in self.graph.transitions[state]])
        rate = (self.rewards[state] + 1.0) / (self.attempts[state] + 2.0)
        p = prior * rate
        p = p / p.sum() if p.sum() > 0 else np.full(len(p), 1.0 / len(p))
        return (1.0 - FLOOR) * p + FLOOR / len(p)

    def record(self, state: str, index: int, reached: bool, crowd: int) -> None:
        """One extension along transition `index` out of `state`; `crowd`: nodes already in the leaf reached."""
        self.attempts[state][index] += 1.0
        if reached:
            self.rewards[state][index] += 1.0 / np.sqrt(1.0 + crowd)

    def snapshot(self) -> dict[str, dict[str, float]]:
        """The current probabilities by state and transition name (for the plan file's stats)."""
        return {
            s: {t.name: round(float(p), 4) for t, p in zip(ts, self.probabilities(s), strict=True)}
            for s, ts in self.graph.transitions.items()
        }
