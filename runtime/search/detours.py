"""Detours removed from a solution (the optimiser's first step, optimize.py): where the plan is twice in the
same leaf of a state with a loop edge (a box picked, put down and picked again with the same grasp; a grasp
and a release achieving nothing), the motion between is replaced by one inside that leaf (leaf_connect.py),
or the second grasp moved back to replace the first cycle (regrasp.py: another branch of a UR5's inverse
kinematics); where the two leaves differ in a symmetric grasp's turn only (a level set), one grasp with a
turn between the two replaces both. The farthest pair first; every pair first with straight motions only,
then with short RRT-Connects in the leaf, then longer ones; where all fail, the original stays."""

from __future__ import annotations

import functools
from collections.abc import Callable

import numpy as np

from ..graph import ConstraintGraph
from ..model.scene import Scene
from .regrasp import Turner, move_chain
from .resequence import MovedObjects
from .roadmap import Segment
from .steering import Steering

# Where between a symmetric grasp's two turns (0: the first, 1: the second) one grasp is tried (_one_leaf):
# the way round the axis from one to the other (False: the short way, True: the long way), its fraction.
TURNS = tuple(
    (way, t) for ts in ((0.5, 0.25, 0.75), (0.125, 0.375, 0.625, 0.875)) for way in (False, True) for t in ts
)


Motion = Callable[
    ..., "np.ndarray | None"
]  # (edge, rhs, qa, qb, extensions=...): a motion in a leaf, or None


def plan_places(steer: Steering, segments: list[Segment]) -> list[tuple]:
    """(configuration, state, leaf key) before the first segment and after each one."""
    out = [(segments[0].configurations[0], segments[0].edge.source)]
    out += [(s.configurations[-1], s.edge.target) for s in segments]
    return [(q, state, steer.leaf_key(state, q)) for q, state in out]


def in_leaf(steer: Steering, loop, qa: np.ndarray, qb: np.ndarray, connect) -> np.ndarray | None:
    """A motion along `loop` from `qa` to `qb` in `qa`'s leaf (`connect(edge, rhs, qa, qb)`), or None (also
    where `qb` lies in another leaf)."""
    cs = steer.constraint_set(loop.path_constraints)
    rhs = cs.rhs_from(qa)
    if not cs.satisfied(qb, rhs):
        return None  # the same leaf to the key's rounding, not to the solver's tolerance
    return connect(loop, rhs, qa, qb)


class Detours:
    """Removes a solution's detours with the optimiser's motions (`along`), within its cap (`more`), counted in
    its `counts` (detours_removed, detours_kept)."""

    def __init__(
        self,
        steer: Steering,
        graph: ConstraintGraph,
        scene: Scene,
        along: Motion,
        more: Callable[[], bool],
        counts: dict,
    ):
        self.steer, self.graph, self.along, self.more, self.counts = steer, graph, along, more, counts
        self.moved = MovedObjects(scene)
        self.turner = Turner(steer, scene)
        self._turned: dict[tuple, tuple | None] = {}  # _one_leaf's ends, by the segments they replace
        self.turns = {id(c) for e in graph.edges for c in e.level_set}  # symmetric grasps' turns

    def remove(self, segments: list[Segment], attempts: int) -> list[Segment]:
        """Detours removed with straight motions only (cheap: the moved regrasp mostly needs no more), then
        with RRT-Connect in the leaf of a quarter of `attempts` extensions, then of `attempts`, for the pairs
        that are left (a failing one costs the most: a UR5's leaf holding the door handle is a curve per
        branch of its inverse kinematics, and 16 extensions that cannot join two branches took 0.6-1 s of
        the door's 1 s cap; seeds 10 and 14's moved regrasp needs a short RRT-Connect, found within 1 s of
        work with 4 extensions tried first, not with 16)."""
        for extensions in (0, attempts // 4, attempts):
            segments = self._pass(segments, extensions)
        return segments

    def _pass(self, segments: list[Segment], extensions: int) -> list[Segment]:
        connect = functools.partial(self.along, extensions=extensions)
        p, tried, apart = 0, set(), set()
        while p < len(segments) and self.more():
            places = plan_places(self.steer, segments)
            for r in range(len(segments), p + 1, -1):
                if (p, r, len(segments)) in tried or not self._pair(segments, places, p, r):
                    continue
                tried.add((p, r, len(segments)))
                shorter = self._detour(segments, places, p, r, connect, apart)
                if shorter is not None:
                    segments = shorter
                    self.counts["detours_removed"] += 1
                    break
                self.counts["detours_kept"] += extensions > 0
            else:
                p += 1
        return segments

    def _pair(self, segments: list[Segment], places: list[tuple], p: int, r: int) -> bool:
        """Whether the plan is at places p and r in one state with a loop edge and in one leaf, or in leaves
        that differ in a level set only (a symmetric handle grasped with another turn about its axis), with
        a detour between (not only loop motions: those are the shortcut's business)."""
        (q_p, state, key), (q_r, state_r, key_r) = places[p], places[r]
        if state_r is not state or (key_r != key and not self._but_turns(state, q_p, q_r)):
            return False
        loop = self.graph.loop_edge(state)
        return loop is not None and not all(s.edge is loop for s in segments[p:r])

    def _but_turns(self, state, qa: np.ndarray, qb: np.ndarray) -> bool:
        """Whether `state`'s leaf has level-set rows and `qa` and `qb` lie in one leaf but for those."""
        rest = tuple(c for c in state.leaf_constraints if id(c) not in self.turns)
        if len(rest) == len(state.leaf_constraints):
            return False
        cs = self.steer.constraint_set(rest)
        return cs.satisfied(qb, cs.rhs_from(qa))

    def _detour(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, connect, apart: set
    ) -> list[Segment] | None:
        """The plan with the detour between places p and r replaced by a motion inside their leaf, else by
        the second grasp moved back (`_regrasp`); None where both fail. `apart`: the (p, first place of a
        run of loop motions) that did not connect (a motion to another place of the run would be one to
        r), to which no motion is tried again."""
        loop = self.graph.loop_edge(places[p][1])
        joined = (p, _joined(segments, r, loop), len(segments))
        if places[p][2] == places[r][2] and joined not in apart:
            motion = in_leaf(self.steer, loop, places[p][0], places[r][0], connect)
            if motion is not None:
                return segments[:p] + [Segment(loop, motion)] + segments[r:]
            apart.add(joined)
            return self._regrasp(segments, places, p, r, connect)
        return self._regrasp(segments, places, p, r, connect) or self._one_leaf(
            segments, places, p, r, connect, apart
        )

    def _one_leaf(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, connect, apart: set
    ) -> list[Segment] | None:
        """Where the plan grasps an object (the chain a..p from the main place a), lets go and grasps it again
        in a leaf of the same state that differs in a level set only (a symmetric handle held with another
        turn about its axis: p and r), then lets go for good (the chain s..e from the state's last place s),
        the two holding periods made one: the first grasp made again with a turn between the two, and the
        last release with that turn, the object set down where the plan set it (each turn reached one end,
        a turn between may reach both: the Panda's cylinder grasped at its start, released at its goal).
        The turns tried: `TURNS` of the way from p's to r's, the motions made for the first whose ends all
        project, free. None where it fails (and for a, e tried already: `apart`)."""
        state = places[p][1]
        a = max((i for i in range(p) if not places[i][1].waypoint), default=None)
        e = next(
            (i for i in range(r, len(places)) if not places[i][1].waypoint and places[i][1] is not state),
            None,
        )
        if a is None or e is None or any(places[i][1] is state for i in range(a, p)) or (a, e) in apart:
            return None
        apart.add((a, e))  # the same for every pair between
        if not self.moved(places[a][0], places[e][0]) <= {g.object for g in state.grasps}:
            return None  # the plan moves another object meanwhile (a ball put down to free another's spot)
        s = max(i for i in range(r, e) if places[i][1] is state)
        key = tuple(id(seg) for seg in segments[a:e])  # the scan's ends, kept for the pass with RRT-Connect
        if key not in self._turned:
            self._turned[key] = self._turned_ends(segments, places, (a, p, r, s, e))
        if self._turned[key] is None:
            return None
        grasp, release = self._turned[key]
        made = self.turner.motions(segments[a:p], places[a][0], grasp, connect)
        rest = None if made is None else self.turner.motions(segments[s:e], grasp[-1], release, connect)
        if rest is None:
            return None
        out = segments[:a] + made + rest
        if not np.allclose(release[-1], places[e][0]):  # the release ends elsewhere in e's leaf
            loop_e = self.graph.loop_edge(places[e][1])
            join = in_leaf(self.steer, loop_e, release[-1], places[e][0], connect)
            if join is None:
                return None
            out.append(Segment(loop_e, join))
        return out + segments[e:]

    def _turned_ends(self, segments: list[Segment], places: list[tuple], at: tuple) -> tuple | None:
        """The ends of the grasp a..p and of the release s..e made again with the first of `TURNS` (between
        p's turn and r's) for which they all project, free: (grasp ends, release ends), or None."""
        a, p, r, s, e = at
        level = tuple(c for c in places[p][1].leaf_constraints if id(c) in self.turns)
        cs = self.steer.constraint_set(level)
        first, second = cs.rhs_from(places[p][0]), cs.rhs_from(places[r][0])
        for way, t in TURNS if level else TURNS[:1]:  # no level set (the same grasp twice): one try
            if not self.more():
                return None
            turns = {id(c): x + t * _way(y - x, way) for c, x, y in zip(level, first, second, strict=True)}
            grasp = self.turner.ends(segments[a:p], places[a][0], turns)
            release = None if grasp is None else self.turner.ends(segments[s:e], grasp[-1], turns)
            if release is not None:
                return grasp, release
        return None

    def _regrasp(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, connect
    ) -> list[Segment] | None:
        """Where the plan is at p and r in one state but the leaf does not connect them (another branch of
        the arm's inverse kinematics), the chain of waypoint segments into r moved back to the leaf of the
        last place a <= p in the chain's source state: segments a..r become a loop motion to the moved
        chain, the chain, and a loop motion to r. None where a loop motion leads into r (no grasp to move:
        the pair's other places joined to r by loop motions have their own try)."""
        if segments[r - 1].edge.source is segments[r - 1].edge.target:
            return None
        b = r
        while b > p and segments[b - 1].edge.source.waypoint:
            b -= 1  # b: where the chain into r starts
        b -= 1
        if b <= p or places[b][1].waypoint or segments[b].edge.source is not places[b][1]:
            return None
        a = next((i for i in range(p, -1, -1) if places[i][1] is places[b][1]), None)
        loop_a, loop_r = self.graph.loop_edge(places[b][1]), self.graph.loop_edge(places[r][1])
        if a is None or loop_a is None or loop_r is None:
            return None
        chain = move_chain(self.steer, segments[b:r], places[a][0], connect, _earlier(segments, b, r))
        if chain is None:
            return None
        before = in_leaf(self.steer, loop_a, places[a][0], chain[0].configurations[0], connect)
        after = None
        if before is not None:
            after = in_leaf(self.steer, loop_r, chain[-1].configurations[-1], places[r][0], connect)
        if after is None:
            return None
        return segments[:a] + [Segment(loop_a, before), *chain, Segment(loop_r, after)] + segments[r:]


def _way(d: np.ndarray, long: bool) -> np.ndarray:
    """The turn [rad] from one angle to another `d` apart: the short way (d wrapped into [-pi, pi]), or the
    long way round."""
    short = (d + np.pi) % (2 * np.pi) - np.pi
    return short - np.sign(short) * 2 * np.pi if long else short


def _joined(segments: list[Segment], r: int, loop) -> int:
    """The first place of the run of `loop` motions that ends at place r (r itself if none ends there)."""
    while r > 0 and segments[r - 1].edge is loop:
        r -= 1
    return r


def _earlier(segments: list[Segment], b: int, r: int) -> list[np.ndarray] | None:
    """Where the plan's latest run of segments before b along the same edges as segments b..r ends, segment by
    segment (None if it has none)."""
    edges = [s.edge for s in segments[b:r]]
    for k in range(b - len(edges), -1, -1):
        if all(s.edge is e for s, e in zip(segments[k : k + len(edges)], edges, strict=True)):
            return [s.configurations[-1] for s in segments[k : k + len(edges)]]
    return None
