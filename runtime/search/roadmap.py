"""Search trees: nodes grouped by state for nearest-neighbour queries, each with the leaf it lies in."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..graph import Edge, State

START, GOAL = 0, 1  # the trees' indices: grown from the start, grown from the goal


@dataclass(frozen=True)
class Segment:
    """A motion along one edge: `configurations` (k, nq) from its start to its end; once timed (timing.py),
    `times` (k,) [s] from the plan's start and tangent `velocities` (k, nv)."""

    edge: Edge
    configurations: np.ndarray
    times: np.ndarray | None = None
    velocities: np.ndarray | None = None


@dataclass(frozen=True)
class Node:
    q: np.ndarray
    state: State
    leaf: tuple
    parent: int | None
    segments: tuple[Segment, ...]  # how the parent reached this node (empty for a root)

    @property
    def leaf_id(self) -> tuple:
        """(state name, leaf key): one leaf of one state's foliation."""
        return (self.state.name, self.leaf)


class Tree:
    """One RRT tree; `weights` scale configuration coordinates in the distance."""

    def __init__(self, index: int, weights: np.ndarray):
        self.index = index
        self.weights = weights
        self.nodes: list[Node] = []
        self._members: dict[str, list[int]] = {}
        self._arrays: dict[str, np.ndarray] = {}
        self._counts: dict[str, int] = {}

    def add(self, node: Node) -> int:
        idx = len(self.nodes)
        self.nodes.append(node)
        name = node.state.name
        members = self._members.setdefault(name, [])
        members.append(idx)
        arr = self._arrays.get(name)
        n = self._counts.get(name, 0)
        if arr is None or n == len(arr):
            grown = np.empty((max(16, 2 * n), len(node.q)))
            if arr is not None:
                grown[:n] = arr[:n]
            arr = self._arrays[name] = grown
        arr[n] = node.q * self.weights
        self._counts[name] = n + 1
        return idx

    def states(self) -> list[str]:
        return list(self._members)

    def count(self, state: str) -> int:
        return self._counts.get(state, 0)

    def nearest(
        self, state: str, q: np.ndarray, leaf: tuple | None = None, penalty: float = 0.0
    ) -> int | None:
        """Nearest node of `state`; with `leaf`, nodes of other leaves get `penalty` added (§6.3)."""
        n = self._counts.get(state, 0)
        if n == 0:
            return None
        d = np.linalg.norm(self._arrays[state][:n] - q * self.weights, axis=1)
        members = self._members[state]
        if leaf is not None:
            if penalty == np.inf:
                same = np.array([self.nodes[i].leaf == leaf for i in members])
                if not same.any():
                    return None
                d = np.where(same, d, np.inf)
            elif penalty:
                d = d + penalty * np.array([self.nodes[i].leaf != leaf for i in members])
        return members[int(np.argmin(d))]

    def path_to_root(self, idx: int) -> list[Segment]:
        """Segments from the root to node `idx`, in order."""
        out: list[Segment] = []
        while self.nodes[idx].parent is not None:
            out[:0] = self.nodes[idx].segments
            idx = self.nodes[idx].parent
        return out

    def leaves(self) -> dict[tuple[str, tuple], int]:
        """Node count per explored leaf (state name, leaf key)."""
        counts: dict[tuple[str, tuple], int] = {}
        for node in self.nodes:
            key = (node.state.name, node.leaf)
            counts[key] = counts.get(key, 0) + 1
        return counts
