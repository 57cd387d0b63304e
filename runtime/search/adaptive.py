"""Adaptive transition probabilities (the thesis' §8.2 future work): learn, per state, which transitions pay off."""

from __future__ import annotations

import math

import numpy as np

from ..graph import ConstraintGraph

FLOOR = 0.05  # [0, 1] share of the probability spread uniformly over a state's transitions (of weight > 0)
KIND_MAX = 0.9  # [0, 1] most of a state's draws (before the floor) one kind of transition may take
PSEUDO = 0.5  # rates are (hits + PSEUDO) / (tries + 2 PSEUDO), the Krichevsky-Trofimov estimate


class AdaptiveProbabilities:
    """A TransitionPolicy (policy.py) that learns, per state, which transitions pay off.

    The compiled probabilities say how a tree's growth out of a state should divide among the kinds of
    transitions (transit against grasps, transfer against releases). A kind whose extensions rarely reach
    their target (a grasp from a random arm: one in 5-25 on the thesis' problems) would get a far smaller
    share of the growth than the spec asks, so each kind is drawn in proportion to its prior divided by its
    success rate: its *successes*, not its attempts, then follow the prior. That is the allocation that needs
    the fewest draws until every kind has had its share of successes (N draws give N·p_k·r_k successes of kind
    k; the slowest kind sets N unless p_k ∝ prior_k / r_k).

    A kind that never succeeds (no hand reaches) cannot be told from a rare one in its first tens of attempts,
    and would take nearly every draw of its state; no kind takes more than KIND_MAX of them while another
    kind is there (the thesis' problems learn 0.85-0.9 for their grasps; the best fixed setting of the grid
    draws 0.875). Within a kind the share goes to the transitions whose extensions achieve most: the prior
    times a reward rate, reaching the target earning 1/sqrt(1 + n), n the nodes the tree already has in the
    leaf reached (a new leaf pays most), so a hand that never reaches is starved while another hand does.
    Rates are smoothed by PSEUDO (half Laplace's: the thesis' problems solve in tens of iterations, and
    (s + 1/2) / (n + 1) learns faster than (s + 1) / (n + 2); on 300 seeds of the PR2 door 1.00 against 1.06
    of the best fixed setting's median); FLOOR is spread over the transitions (each one at least FLOOR / n).

    The counts are lists of floats indexed like the state's transitions: with a handful of them plain Python is
    several times faster than numpy, and the planner asks once per state per iteration."""

    def __init__(self, graph: ConstraintGraph):
        self.graph = graph
        ts = graph.transitions
        self.prior = {s: [t.probability for t in tr] for s, tr in ts.items()}
        self.attempts = {s: [0.0] * len(tr) for s, tr in ts.items()}
        self.successes = {s: [0.0] * len(tr) for s, tr in ts.items()}
        self.rewards = {s: [0.0] * len(tr) for s, tr in ts.items()}
        self.kinds = {  # per state: the transitions' indices by kind, in order of first appearance
            s: [tuple(i for i, t in enumerate(tr) if t.kind == k) for k in dict.fromkeys(t.kind for t in tr)]
            for s, tr in ts.items()
        }

    def probabilities(self, state: str) -> np.ndarray:
        prior, attempts = self.prior[state], self.attempts[state]
        successes, rewards = self.successes[state], self.rewards[state]
        kinds = []  # (indices, the kind's weight, its transitions' shares of it)
        for idx in self.kinds[state]:
            within = [prior[i] * (rewards[i] + PSEUDO) / (attempts[i] + 2.0 * PSEUDO) for i in idx]
            total = sum(within)
            if total == 0.0:  # a kind the spec gives no weight
                continue
            tries = sum(attempts[i] for i in idx)
            success_rate = (sum(successes[i] for i in idx) + PSEUDO) / (tries + 2.0 * PSEUDO)
            kinds.append((idx, sum(prior[i] for i in idx) / success_rate, [w / total for w in within]))
        n = len(prior)
        total = sum(weight for _, weight, _ in kinds)
        if total == 0.0:
            return np.full(n, 1.0 / n)
        scales = [1.0 / total] * len(kinds)
        top = max(range(len(kinds)), key=lambda k: kinds[k][1])
        if len(kinds) > 1 and kinds[top][1] > KIND_MAX * total:  # the others share the rest as they were
            scales = [(1.0 - KIND_MAX) / (total - kinds[top][1])] * len(kinds)
            scales[top] = KIND_MAX / kinds[top][1]
        p = [0.0] * n
        for (idx, weight, shares), scale in zip(kinds, scales, strict=True):
            for i, share in zip(idx, shares, strict=True):
                p[i] = weight * scale * share
        drawn = [i for i in range(n) if prior[i] > 0]  # a transition of probability 0 is never drawn
        return np.array(
            [(1.0 - FLOOR) * x + (FLOOR / len(drawn) if prior[i] > 0 else 0.0) for i, x in enumerate(p)]
        )

    def record(self, state: str, index: int, reached: bool, crowd: int) -> None:
        """One extension along transition `index` out of `state`; `crowd`: nodes already in the leaf reached."""
        self.attempts[state][index] += 1.0
        if reached:
            self.successes[state][index] += 1.0
            self.rewards[state][index] += 1.0 / math.sqrt(1.0 + crowd)

    def stats(self) -> dict:
        """`adaptive_probabilities`: the probabilities learnt (the plan file's stats)."""
        return {"adaptive_probabilities": self.snapshot()}

    def snapshot(self) -> dict[str, dict[str, float]]:
        """The current probabilities by state and transition name (for the plan file's stats)."""
        return {
            s: {t.name: round(float(p), 4) for t, p in zip(ts, self.probabilities(s), strict=True)}
            for s, ts in self.graph.transitions.items()
        }
