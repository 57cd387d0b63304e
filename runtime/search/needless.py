"""Moves the goal does not need, removed from a solution (LA-RRT's "less actions" where the plan's end is not
the only goal configuration): where the plan sets objects down at a place p and, with nothing else moved,
picks them up again to set them down elsewhere at a later place r of the same state (box_a put down in its
goal region, then taken by the other hand to the one pose of the region a search was rooted at), the motions
between are made again as one inside p's leaf, and the rest of the plan is kept with those objects left where
p has them: each configuration after r checked on its edge's constraints and collision-free, the plan's end
still meeting the goal. Farthest pair first; where a check fails, the original stays."""

from __future__ import annotations

from collections.abc import Callable

import numpy as np

from ..graph import ConstraintGraph
from ..model.scene import Scene
from .detours import Motion, in_leaf, plan_places
from .goal_check import GoalCheck
from .problem import Goal
from .resequence import MovedObjects, objects
from .roadmap import Segment
from .steering import Steering


class NeedlessMoves:
    """Removes the moves of a solution that its goal does not need, with the optimiser's motions (`along`),
    within its cap (`more`), counted in its `counts` (moves_dropped, moves_kept)."""

    def __init__(
        self,
        steer: Steering,
        graph: ConstraintGraph,
        scene: Scene,
        goal: Goal,
        along: Motion,
        more: Callable[[], bool],
        counts: dict,
    ):
        self.steer, self.graph, self.along, self.more, self.counts = steer, graph, along, more, counts
        self.moved = MovedObjects(scene)
        self.goal = GoalCheck(goal, steer)

    def remove(self, segments: list[Segment]) -> list[Segment]:
        """`segments` with every needless move found removed (none when the plan's end does not meet the goal
        to the goal check's tolerances: nothing to compare a changed end with)."""
        if not segments or not self.goal.met(segments[-1].configurations[-1], segments[-1].edge.target):
            return segments
        tried: set[tuple[int, int, int]] = set()
        while self.more():
            places = plan_places(self.steer, segments)
            for p, r, moved in self._pairs(segments, places):
                if (p, r, len(segments)) in tried:
                    continue
                tried.add((p, r, len(segments)))
                shorter = self._drop(segments, places, p, r, moved)
                if shorter is not None:
                    segments = shorter
                    self.counts["moves_dropped"] += 1
                    break
                self.counts["moves_kept"] += 1
                if not self.more():
                    return segments
            else:
                return segments
        return segments

    def _pairs(self, segments: list[Segment], places: list[tuple]):
        """(p, r, the coordinates of the objects moved from p to r) for each pair of main-state places p < r in
        one state with a loop edge, with a grasp change between, where the plan's objects differ between p
        and r only in some that nothing holds from r on and that stay where r has them: the farthest pair
        first."""
        main = [i for i, (_, state, _) in enumerate(places) if not state.waypoint]
        held_after = [frozenset()] * len(places)  # the objects held at some place from i on
        for i in range(len(places) - 1, -1, -1):
            later = held_after[i + 1] if i + 1 < len(places) else frozenset()
            held_after[i] = later | objects(places[i][1])
        q_end = places[-1][0]
        for p in main:
            state = places[p][1]
            loop = self.graph.loop_edge(state)
            if loop is None:
                continue
            for r in reversed(main):
                if r <= p + 1:
                    break
                if places[r][1] is not state or all(s.edge is loop for s in segments[p:r]):
                    continue
                q_p, q_r = places[p][0], places[r][0]
                names = self.moved(q_p, q_r) - objects(state)
                if not names or names & held_after[r] or names & self.moved(q_r, q_end):
                    continue
                yield p, r, np.concatenate([self.moved.coordinates[n] for n in sorted(names)])

    def _drop(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, moved: np.ndarray
    ) -> list[Segment] | None:
        """The plan with segments p..r made one motion in p's leaf and the objects at `moved` (configuration
        coordinates) left where p has them from there on, or None."""
        q_p = places[p][0]
        rest = []
        for seg in segments[r:]:
            qs = seg.configurations.copy()
            qs[:, moved] = q_p[moved]
            rest.append(Segment(seg.edge, qs))
        q_r = places[r][0].copy()
        q_r[moved] = q_p[moved]
        q_end, end = (rest[-1].configurations[-1], rest[-1].edge.target) if rest else (q_r, places[r][1])
        if not self.goal.met(q_end, end):
            return None
        if not all(self._valid(seg) for seg in rest):
            return None
        loop = self.graph.loop_edge(places[p][1])
        motion = in_leaf(self.steer, loop, q_p, q_r, self.along)
        if motion is None:
            return None
        return segments[:p] + [Segment(loop, motion)] + rest

    def _valid(self, seg: Segment) -> bool:
        """Whether each configuration of `seg` keeps its edge's path constraints (in the leaf of its first),
        is collision-free, and its ends lie on its edge's source and target states (as plan verify checks)."""
        edge, qs = seg.edge, seg.configurations
        path = self.steer.constraint_set(edge.path_constraints)
        rhs = path.rhs_from(qs[0])
        for state, q in ((edge.source, qs[0]), (edge.target, qs[-1])):
            cs = self.steer.constraint_set(state.constraints)
            if not cs.satisfied(q, cs.rhs_from(q)):
                return False
        for q in qs:
            if not self.more():
                return False
            if not path.satisfied(q, rhs) or not self.steer.checker.free(q, edge.allowed_contacts):
                return False
        return True
