"""Joining the start tree to the goal tree: in one leaf of one state, or through one transition whose
waypoints read each kept leaf where its run of edges starts or ends."""

from __future__ import annotations

import numpy as np

from ..graph import ConstraintGraph, Transition
from .roadmap import GOAL, START, Segment, Tree
from .steering import Steering


class TreeJoiner:
    """`connect(tree, new)` → (start node, goal node, segments between them) or None."""

    def __init__(
        self, graph: ConstraintGraph, steer: Steering, trees: tuple[Tree, Tree], counters: dict, grow=None
    ):
        """`grow(parent, segment)`, when given, adds what a failed join reached inside the start node's leaf
        as a node of the start tree (RRT-Connect's partial extension: a door swung part of the way)."""
        self.graph, self.steer, self.trees, self.counters = graph, steer, trees, counters
        self.grow = grow
        # (start node, leaf constraints, their wanted values) -> the lead Segment or None: goal nodes of one
        # leaf share the wanted values to the bit (explicit outputs), and half the leads asked are repeats
        self._leads: dict[tuple, Segment | None] = {}

    def connect(self, tree: Tree, new: int):
        """Try to join node `new` to the other tree: in the same leaf, or through one transition."""
        graph = self.graph
        other = self.trees[1 - tree.index]
        node = tree.nodes[new]
        for other_name in other.states():
            other_state = graph.by_name[other_name]
            if tree.index == START:
                candidates = self._transitions_between(node.state, other_state)
            else:
                candidates = self._transitions_between(other_state, node.state)
            for transition in candidates:
                j = other.nearest(other_name, node.q, self._leaf_filter(transition, node), np.inf)
                if j is None:
                    continue
                found = (
                    self._try_join(new, j, transition)
                    if tree.index == START
                    else self._try_join(j, new, transition)
                )
                if found:
                    return found
        return None

    @staticmethod
    def _leaf_filter(transition, node):
        """Loops join only nodes of the same leaf; transitions may join any leaf of the target state."""
        return node.leaf if transition.edges[0].source is transition.edges[-1].target else None

    def _transitions_between(self, a_state, b_state) -> list[Transition]:
        """The transitions from a_state to b_state a join may take: not those of probability 0 (never)."""
        return [t for t in self.graph.transitions[a_state.name] if t.target is b_state and t.probability > 0]

    def _try_join(self, a: int, b: int, transition: Transition):
        """Build the transition's path from node a of the start tree exactly to node b of the goal tree."""
        self.counters["connections"] += 1
        qa, qb = self.trees[START].nodes[a].q, self.trees[GOAL].nodes[b].q
        edges = transition.edges
        segments = []
        if len(edges) > 1 or edges[0].source is not edges[0].target:
            lead = self._into_leaf_of(a, edges, qa, qb)
            if lead is None:
                return None
            if lead.configurations.shape[0] > 1:
                segments.append(lead)
                qa = lead.configurations[-1]
        points = [qa]
        for k in range(len(edges) - 1):
            q = self._join_waypoint(edges, k, points, qb)
            if q is None:
                return None
            points.append(q)
        points.append(qb)
        for k, edge in enumerate(edges):
            configs, complete = self.steer.path(points[k], points[k + 1], edge)
            if not complete:
                if not segments and edge.source is edge.target:  # a loop inside a's leaf: keep the way made
                    self._grow(a, Segment(edge, configs))
                return None
            segments.append(Segment(edge, configs))
        return a, b, segments

    def _grow(self, a: int, segment: Segment) -> None:
        if self.grow is not None and segment.configurations.shape[0] > 1:
            self.grow(a, segment)

    def _into_leaf_of(self, a: int, edges, qa: np.ndarray, qb: np.ndarray) -> Segment | None:
        """Before a transition that must end at qb, move qa inside its own leaf to where the leaves the
        transition keeps up to qb take qb's values (a door held open to the goal's angle before letting go,
        a box carried above its goal spot): the foliation connects the trees, not luck. A one-configuration
        segment when nothing needs to move; the part of a blocked motion that was made is grown into the
        start tree."""
        loop = self.graph.loop_edge(self.trees[START].nodes[a].state)
        last = len(edges) - 1
        holds = [{id(c) for c in e.path_constraints} for e in edges]
        to_end = [
            c for c in edges[0].path_constraints if c.leaf and all(id(c) in holds[j] for j in range(last + 1))
        ]
        if loop is None or not to_end:
            return Segment(edges[0], qa[None, :])
        want = self.steer.constraint_set(to_end).rhs_from(qb)
        key = (a, tuple(id(c) for c in to_end), b"".join(w.tobytes() for w in want))
        if key not in self._leads:
            self._leads[key] = self._lead(a, loop, edges, to_end, want)
        return self._leads[key]

    def _lead(self, a: int, loop, edges, to_end, want) -> Segment | None:
        qa = self.trees[START].nodes[a].q
        have = self.steer.constraint_set(to_end).rhs_from(qa)
        if all(np.allclose(w, h, atol=1e-6) for w, h in zip(want, have, strict=True)):
            return Segment(edges[0], qa[None, :])
        cs = self.steer.constraint_set(loop.path_constraints + tuple(to_end))
        rhs = self.steer.constraint_set(loop.path_constraints).rhs_from(qa) + want
        target = cs.project(qa, rhs)
        if target is None:
            return None
        configs, complete = self.steer.path(qa, target, loop)
        if not complete:
            self._grow(a, Segment(loop, configs))
            return None
        return Segment(loop, configs)

    def _join_waypoint(self, edges, k: int, points: list, qb: np.ndarray):
        """The waypoint between edges k and k+1. A leaf constraint keeps one value along the consecutive edges
        whose paths hold it: read at qb when that run reaches the last edge, else where the run starts; a run
        that starts at this waypoint is left free (this waypoint sets it)."""
        constraints, seen = [], set()
        for c in edges[k].target_constraints + edges[k + 1].path_constraints:
            if id(c) not in seen:
                seen.add(id(c))
                constraints.append(c)
        holds = [{id(c) for c in e.path_constraints} for e in edges]
        kept, sources = [], []
        for c in constraints:
            if not c.leaf:
                kept.append(c)
                sources.append(None)
                continue
            at = k if id(c) in holds[k] else k + 1
            lo, hi = at, at
            while lo > 0 and id(c) in holds[lo - 1]:
                lo -= 1
            while hi < len(edges) - 1 and id(c) in holds[hi + 1]:
                hi += 1
            if hi == len(edges) - 1:
                kept.append(c)
                sources.append(qb)
            elif lo <= k:
                kept.append(c)
                sources.append(points[lo])
        rhs = tuple(
            c.rhs if src is None else self.steer.constraint_set((c,)).rhs_from(src)[0]
            for c, src in zip(kept, sources, strict=True)
        )
        return self.steer.constraint_set(kept).project(points[-1], rhs)
