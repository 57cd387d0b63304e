"""Re-planning the sequence of transitions between two places of a plan (LA-RRT's "less actions"): where the
graph holds a sequence from the state of one place to the state of a later one with fewer grasp changes than
the plan takes between them (a box put down elsewhere and picked again, a handle let go and grasped again, a
detour through another leaf), that sequence is made again from the first place, every edge's target
projected as the planner's extensions project it and every motion made along its edge (the optimiser's
`connect`: straight, else an RRT-Connect), ending in the leaf of the later place. The optimiser
(optimize.py) then joins it to the later place inside that leaf, and keeps the original where this fails."""

from __future__ import annotations

import heapq
from collections.abc import Callable
from dataclasses import dataclass

import numpy as np

from ..graph import ConstraintGraph, Edge, State, Transition
from ..model.scene import Scene
from .extension import ProjectionStart
from .roadmap import Segment
from .steering import LEAF_DIGITS, Steering
from .still import held_objects, keeps, still_columns

Connect = Callable[[Edge, tuple, np.ndarray, np.ndarray], "np.ndarray | None"]


def held(state: State) -> frozenset[tuple[str, str]]:
    """The (gripper, handle) pairs grasped in `state`."""
    return frozenset((g.gripper, g.handle) for g in state.grasps)


def changes(a: State, b: State) -> int:
    """Grasps plus releases from state `a` to state `b`."""
    return len(held(a) ^ held(b))


@dataclass(frozen=True)
class Route:
    """Transitions from one main state to another, and their grasp changes."""

    changes: int
    transitions: tuple[Transition, ...]


class Routes:
    """The routes with the fewest grasp changes (then the fewest transitions) between main states that hold
    each of some objects on the way (the objects a plan moves between two places), by Dijkstra over (state,
    objects held so far) along the transitions of probability above 0; cached."""

    def __init__(self, graph: ConstraintGraph):
        self.graph = graph
        self._from: dict[tuple[str, frozenset[str]], dict[str, Route]] = {}

    def best(self, source: State, target: State, moved: frozenset[str] = frozenset()) -> Route | None:
        """The route from `source` to `target` on which every object in `moved` is held somewhere."""
        key = (source.name, moved)
        if key not in self._from:
            self._from[key] = self._dijkstra(source, moved)
        return self._from[key].get(target.name)

    def _dijkstra(self, source: State, moved: frozenset[str]) -> dict[str, Route]:
        out: dict[str, Route] = {}
        seen: set[tuple[str, frozenset[str]]] = set()
        start = moved - objects(source)
        queue: list[tuple] = [(0, 0, 0, source, start, ())]
        pushed = 1
        while queue:
            cost, _, _, state, left, route = heapq.heappop(queue)
            if (state.name, left) in seen:
                continue
            seen.add((state.name, left))
            if not left and state.name not in out:
                out[state.name] = Route(cost, route)
            for t in self.graph.transitions.get(state.name, ()):
                if t.probability > 0 and t.target is not state:
                    after = left - objects(t.target)
                    if (t.target.name, after) not in seen:
                        step = changes(state, t.target)
                        heapq.heappush(
                            queue, (cost + step, len(route) + 1, pushed, t.target, after, (*route, t))
                        )
                        pushed += 1
        return out


def objects(state: State) -> frozenset[str]:
    """The objects held in `state`."""
    return frozenset(g.object for g in state.grasps)


class Resequencer:
    """Makes a route again from a configuration, towards the leaf of a later configuration."""

    def __init__(self, steer: Steering, scene: Scene, connect: Connect):
        self.steer, self.connect = steer, connect
        self.start = ProjectionStart(scene)

    def realise(
        self,
        route: Route,
        q_from: np.ndarray,
        q_to: np.ndarray,
        guides: dict,
        joins: Callable[[np.ndarray], bool],
        more: Callable[[], bool],
    ) -> list[Segment] | None:
        """The route's segments from `q_from`, or None. Each transition's targets are projected from where
        the plan took a transition of the same grasp change (`guides`: grasp change -> [configurations at
        each edge's end]): first with the joints carrying the acting grippers set as there, the others
        where they are; then with every robot joint as there; then from where the motion is. Each target's
        leaf is read at `q_to` (the later place: a box released where it lies there), else left to the
        projection. The motions are made once a transition's targets are all found (free, and the last one
        where `joins` says the route can end)."""
        out: list[Segment] = []
        q = q_from
        for i, t in enumerate(route.transitions):
            last = i == len(route.transitions) - 1
            chain = None
            for starts in self._starts(t, q, guides):
                for final in (True, False):
                    if not more():
                        return None
                    targets = self._targets(t, q, q_to if final else None, starts, more)
                    if targets is not None and (not last or joins(targets[-1])):
                        chain = self._motions(t, q, targets)
                    if chain is not None:
                        break
                if chain is not None:
                    break
            if chain is None:
                return None
            out += chain
            q = chain[-1].configurations[-1]
        return out

    def _starts(self, t: Transition, q: np.ndarray, guides: dict):
        """Where each edge's target projection starts: lists of configurations per edge (None: from where
        the motion is)."""
        fitting = [g for g in guides.get(event(t), []) if len(g) == len(t.edges)]
        arm = self._arm(t)
        for ends in fitting:
            yield [self._with(q, end, arm) for end in ends]
        for ends in fitting:
            yield [self.start(q, end) for end in ends]
        yield None

    def _arm(self, t: Transition) -> list[slice]:
        """The configuration coordinates of the joints that carry the grippers grasping or letting go in
        `t` (from the root of the kinematic tree to each gripper's frame)."""
        model = self.steer.model
        acting = {g for pair in event(t) for g, _ in pair}
        frames = {g.gripper_frame for g in t.source.grasps + t.target.grasps if g.gripper in acting}
        joints = {j for f in frames for j in model.supports[model.frames[model.getFrameId(f)].parentJoint]}
        return [
            slice(model.joints[j].idx_q, model.joints[j].idx_q + model.joints[j].nq) for j in joints if j > 0
        ]

    @staticmethod
    def _with(q: np.ndarray, end: np.ndarray, arm: list[slice]) -> np.ndarray:
        """`q` with the coordinates in `arm` as at `end`."""
        out = q.copy()
        for j in arm:
            out[j] = end[j]
        return out

    def _targets(self, t: Transition, q: np.ndarray, q_leaf: np.ndarray | None, starts, more) -> list | None:
        """Each edge's target, projected from `starts` (or where the motion is), free, and with the objects the
        edge does not hold where its motion starts (within still.KEEP: a projection keeps a leaf to 1e-5
        only, and plan verify checks an unheld drawer to 1e-6), or None (also once `more()` is false)."""
        out = []
        for k, edge in enumerate(t.edges):
            if not more():
                return None
            start = q if starts is None else starts[k]
            constraints, rhs = self._target(edge, q, q_leaf)
            target = self.steer.constraint_set(constraints).project(start, rhs)
            if target is None or not self.steer.checker.free(target, edge.allowed_contacts):
                return None
            if not keeps(self.steer, target[None], still_columns(self.steer, held_objects(edge), q[None]), q):
                return None
            out.append(target)
            q = target
        return out

    def _motions(self, t: Transition, q: np.ndarray, targets: list) -> list[Segment] | None:
        """The motions along the transition's edges through `targets`, or None."""
        out = []
        for edge, q_target in zip(t.edges, targets, strict=True):
            rhs = self.steer.constraint_set(edge.path_constraints).rhs_from(q)
            motion = self.connect(edge, rhs, q, q_target)
            if motion is None:
                return None
            out.append(Segment(edge, motion))
            q = q_target
        return out

    def _target(self, edge: Edge, q: np.ndarray, q_leaf: np.ndarray | None) -> tuple[tuple, tuple]:
        """The constraints an edge's target is projected on and their rhs: the edge's target constraints
        read at `q` (where the motion starts), and, with `q_leaf`, the target state's leaf constraints that
        the path leaves free, read at `q_leaf`."""
        constraints = edge.target_constraints
        rhs = self.steer.constraint_set(constraints).rhs_from(q)
        if q_leaf is None:
            return constraints, rhs
        ids = {id(c) for c in constraints}
        extra = tuple(c for c in edge.target.leaf_constraints if id(c) not in ids)
        if not extra:
            return constraints, rhs
        return constraints + extra, rhs + self.steer.constraint_set(extra).rhs_from(q_leaf)


class MovedObjects:
    """`moved(qa, qb)`: the objects whose configuration differs between `qa` and `qb` (beyond the leaf keys'
    rounding): the objects a route between them must hold."""

    def __init__(self, scene: Scene):
        self.coordinates = {  # object name -> its configuration coordinates
            spec.name: np.concatenate(
                [np.arange(iq, iq + nq) for name, iq, nq, _ in scene.joints() if name.startswith(spec.prefix)]
            )
            for spec in scene.specs
            if spec.kind == "object" and spec.prefix
        }

    def __call__(self, qa: np.ndarray, qb: np.ndarray) -> frozenset[str]:
        tolerance = 10**-LEAF_DIGITS
        return frozenset(n for n, iq in self.coordinates.items() if np.abs(qa[iq] - qb[iq]).max() > tolerance)


def leads(
    graph: ConstraintGraph, segments: list[Segment], places: list[tuple], p: int
) -> list[list[Segment]]:
    """Where a route from place p ((configuration, state, leaf key) before segment p) may start: at p, or part
    way along the plan's motion out of p where that motion keeps p's leaf (the constraints of p's loop edge:
    a box carried clear before the grasp change that follows), as a loop motion there."""
    out: list[list[Segment]] = [[]]
    loop = graph.loop_edge(places[p][1])
    if p == len(segments) or loop is None:
        return out
    qs = segments[p].configurations
    if {id(c) for c in segments[p].edge.path_constraints} != {id(c) for c in loop.path_constraints}:
        return out
    for k in sorted({len(qs) // 2, len(qs) - 2}):
        if k > 0:
            out.append([Segment(loop, qs[: k + 1])])
    return out


def event(t: Transition) -> tuple[frozenset, frozenset]:
    """A transition's grasp change: (handles grasped, handles let go)."""
    a, b = held(t.source), held(t.target)
    return b - a, a - b


def guides(segments: list[Segment]) -> dict:
    """For each grasp change the plan makes, the configurations at each edge's end of every chain of
    segments (main state to main state) that makes it."""
    out: dict = {}
    chain: list[Segment] = []
    for seg in segments:
        chain.append(seg)
        if not seg.edge.target.waypoint:
            a, b = held(chain[0].edge.source), held(seg.edge.target)
            if a != b:
                out.setdefault((b - a, a - b), []).append([s.configurations[-1] for s in chain])
            chain = []
    return out
