"""A motion between two configurations of one leaf, along the state's loop edge: the straight one if it is
free, else a small bidirectional RRT-Connect inside the leaf (every step projected on the edge's path
constraints with the leaf's rhs), bounded by a number of extensions; the objects nobody holds kept still
(still.py). The optimiser (optimize.py) uses it to replace a detour through other states."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np
import pinocchio as pin

from ..graph import Edge
from ..model.sampling import sample_configuration
from .steering import Steering
from .still import held_objects, keeps, still_columns


class _Tree:
    """Configurations of one leaf, each with its parent and the configurations from the parent to it."""

    def __init__(self, q: np.ndarray, weights: np.ndarray):
        self.qs, self.parents, self.pieces = [q], [-1], [q[None]]
        self.weights = weights

    def nearest(self, q: np.ndarray) -> int:
        d = np.linalg.norm((np.array(self.qs) - q) * self.weights, axis=1)
        return int(np.argmin(d))

    def add(self, parent: int, piece: np.ndarray) -> int:
        self.qs.append(piece[-1])
        self.parents.append(parent)
        self.pieces.append(piece)
        return len(self.qs) - 1

    def from_root(self, i: int) -> np.ndarray:
        """(k, nq): the configurations from the root to node i."""
        pieces = []
        while i > 0:
            pieces.append(self.pieces[i][1:])
            i = self.parents[i]
        return np.vstack([self.qs[0][None], *reversed(pieces)])


def leaf_connect(
    steer: Steering,
    edge: Edge,
    rhs,
    qa: np.ndarray,
    qb: np.ndarray,
    rng: np.random.Generator,
    extensions: int,
    step: float,
    weights: np.ndarray,
    more: Callable[[], bool],
) -> np.ndarray | None:
    """(k, nq) from `qa` to `qb` along `edge` in the leaf `rhs`, or None within `extensions` (and while
    `more()`, the optimiser's time cap, checked before every step of every motion). The objects `edge` does
    not hold and `qa` and `qb` agree on stay as at `qa` (still.py): a motion or piece that moves them is
    refused."""
    still = still_columns(steer, held_objects(edge), np.stack([qa, qb]))
    straight, done = steer.path(qa, qb, edge, rhs, more)
    if done and keeps(steer, straight, still, qa):
        return straight
    trees = (_Tree(qa, weights), _Tree(qb, weights))
    model = steer.model
    for k in range(extensions):
        if not more():
            return None
        grow, other = trees[k % 2], trees[1 - k % 2]
        q_rand = sample_configuration(model, rng)
        near = grow.nearest(q_rand)
        q_near = grow.qs[near]
        distance = steer.max_motion(q_near, q_rand)
        target = pin.interpolate(model, q_near, q_rand, min(1.0, step / max(distance, 1e-12)))
        piece, _ = steer.path(q_near, target, edge, rhs, more)
        if len(piece) < 2 or not keeps(steer, piece, still, qa):
            continue
        new = grow.add(near, piece)
        meet = other.nearest(piece[-1])
        bridge, joined = steer.path(piece[-1], other.qs[meet], edge, rhs, more)
        if joined and keeps(steer, bridge, still, qa):
            a = grow.from_root(new)
            b = other.from_root(meet)[::-1]
            path = np.vstack([a, bridge[1:-1], b])
            return path if k % 2 == 0 else path[::-1].copy()
    return None
