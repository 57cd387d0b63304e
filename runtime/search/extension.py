"""Extending a tree along a transition (Algorithm 4.2 edge after edge): each edge's target projected from
where projection starts, the path steered to it, what a blocked first edge made inside its source leaf kept."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..graph import ConstraintGraph, Edge, Transition
from ..model.sampling import canonical
from ..model.scene import Scene
from .diagnosis import Attempts
from .forest import Forest
from .level_set import LevelSets
from .placements import PlacementBias
from .roadmap import Segment, Tree
from .steering import Steering


class ProjectionStart:
    """Where projection starts: q_rand, but objects where q_near has them, and a free-flying robot base (a
    humanoid) at q_near's height and tilt, turned about the vertical by q_rand's heading."""

    def __init__(self, scene: Scene):
        # objects move only when held: projections start from q_near's object coordinates
        self.object_mask = np.zeros(scene.model.nq, dtype=bool)
        for name, iq, nq, _ in scene.joints():
            if scene.owner_kind(name) == "object":
                self.object_mask[iq : iq + nq] = True
        self.robot_roots = [
            scene.model.joints[scene.joint_id(f"{s.prefix}root_joint")].idx_q
            for s in scene.specs
            if s.kind == "robot" and s.root_joint == "freeflyer"
        ]
        self.model = scene.model
        self._kept: dict[int, np.ndarray] = {}  # per transition (by id): kept_mask

    def kept_mask(self, transition: Transition) -> np.ndarray:
        """The coordinates a grasp or release starts from q_near: the joints that move only the grippers
        holding on through it (Baxter's left arm keeping a box while the right grasps another). Drawn at
        random, they make the projection solve the kept grasp again from anywhere (the commonest failure of
        such grasps on Baxter's boxes) and throw the object kept somewhere else; the transfer that follows
        moves them (Baxter's 2 boxes, 20 seeds: a median of 9 iterations against 26)."""
        key = id(transition)
        if key not in self._kept:
            model = self.model
            source, target = set(transition.source.grasps), set(transition.target.grasps)
            mask = np.zeros(model.nq, dtype=bool)
            if source != target:
                kept = {self._chain(g.gripper_frame) for g in source & target}
                changed = {self._chain(g.gripper_frame) for g in source ^ target}
                moving = set().union(*changed)
                for joint in set().union(*kept) - moving:
                    j = model.joints[joint]
                    mask[j.idx_q : j.idx_q + j.nq] = True
            self._kept[key] = mask
        return self._kept[key]

    def _chain(self, frame: str) -> frozenset[int]:
        """The joints (ids, but the universe) that move `frame`."""
        joint = self.model.frames[self.model.getFrameId(frame)].parentJoint
        return frozenset(j for j in self.model.supports[joint] if j > 0)

    def __call__(
        self, q_near: np.ndarray, q_rand: np.ndarray, transition: Transition | None = None
    ) -> np.ndarray:
        """Where projecting along `transition` (None: a state's leaf) starts from q_near towards q_rand."""
        start = np.where(self.object_mask, q_near, q_rand)
        if transition is not None:
            start = np.where(self.kept_mask(transition), q_near, start)
        for iq in self.robot_roots:
            near = pin.XYZQUATToSE3(q_near[iq : iq + 7])
            rand = pin.XYZQUATToSE3(q_rand[iq : iq + 7])
            turn = np.arctan2(rand.rotation[1, 0], rand.rotation[0, 0]) - np.arctan2(
                near.rotation[1, 0], near.rotation[0, 0]
            )
            pose = pin.SE3(
                pin.utils.rotate("z", turn) @ near.rotation,
                np.array([rand.translation[0], rand.translation[1], near.translation[2]]),
            )
            start[iq : iq + 7] = canonical(pin.SE3ToXYZQUAT(pose), [slice(3, 7)])
        return start


class Extender:
    """`extend(tree, near, transition, q_rand)`: the index of the node added, or None."""

    def __init__(
        self,
        graph: ConstraintGraph,
        step: float,
        steer: Steering,
        start: ProjectionStart,
        forest: Forest,
        counters: dict,
        attempts: Attempts,
        rng: np.random.Generator,
        placements: PlacementBias | None = None,
    ):
        """`step` [rad or m]: the longest extension inside a leaf; `counters` of extensions and failures;
        `attempts`: what each extension achieved, per transition (the failure report's); `rng` draws the
        leaves level-set edges take from the other tree; `placements`: where a release puts its object down
        when the other tree wants it somewhere (placements.py)."""
        self.graph, self.step, self.steer, self.start = graph, step, steer, start
        self.forest, self.counters, self.attempts = forest, counters, attempts
        self.level_sets = LevelSets(graph, steer, forest, rng)
        self.placements = placements

    def extend(self, tree: Tree, near: int, transition: Transition, q_rand: np.ndarray) -> int | None:
        self.counters["extensions"] += 1
        tally = self.attempts.tally(tree, transition)
        tally.attempts += 1
        self.attempts.last_reason = None
        node = tree.nodes[near]
        q_prev, segments = node.q, []
        start = self.start(node.q, q_rand, transition)
        wanted = self.placements.target(tree.index, transition) if self.placements is not None else None
        carried: dict[int, np.ndarray] = {}  # the level sets' values, kept exactly along the chain
        for k, edge in enumerate(transition.edges):
            cs, rhs = self._target(tree, edge, q_prev, carried)
            origin = start if k == 0 else q_prev
            if k == 0 and wanted is not None:  # the object put down where the other tree wants it: an
                cs = self.steer.constraint_set(tuple(cs.constraints) + (wanted[0],))  # inverse kinematics
                rhs, origin = rhs + (wanted[1],), q_prev  # from the arm where it is, not from q_rand
            q_target = cs.project(origin, rhs)
            if q_target is not None and edge.level_set and not carried:
                carried.update(self._read(edge.level_set, q_target))
            if q_target is None:
                self.counters["projection_failures"] += 1
                self.attempts.projection_failed(tally, cs.failure, k)
                self.forest.observer.on_projection_failure(tree, edge, start if k == 0 else q_prev)
                return None
            loop = edge.source is edge.target
            if loop and self.steer.max_motion(q_prev, q_target) > self.step:
                q_target = self._towards(q_prev, q_target, edge)
                if q_target is None:
                    self.attempts.projection_failed(
                        tally, self.steer.constraint_set(edge.path_constraints).failure
                    )
                    return None
            path = self.steer.constraint_set(edge.path_constraints)
            rhs = self._carry(path, path.rhs_from(q_prev), carried)
            configs, complete = self.steer.path(q_prev, q_target, edge, rhs)
            if not complete:
                self.forest.observer.on_blocked(tree, edge, q_prev, q_target)
                if k == 0 and len(configs) > 1 and self._stays_in_source(edge):  # partial progress
                    tally.partial += 1
                    self.attempts.last_reason = "part way, inside the source leaf"
                    segment = self._in_leaf(edge, configs)
                    return self.forest.add(tree, near, configs[-1], edge.source, [segment])
                self.counters["extension_failures"] += 1
                self.attempts.stopped(tally, self.steer.last_stop, k)
                return None
            segments.append(Segment(edge, configs))
            q_prev = q_target
        tally.reached += 1
        return self.forest.add(tree, near, q_prev, transition.target, segments)

    def _target(self, tree: Tree, edge: Edge, q_prev: np.ndarray, carried: dict):
        """The constraint set an edge's end is projected on and its rhs, read at q_prev but for the level sets'
        values carried from an edge before; with the level-set constraints too when the edge takes their
        values from a node of the other tree (then carried on, to the bit: both trees' nodes in one leaf)."""
        cs = self.steer.constraint_set(edge.target_constraints)
        rhs = self._carry(cs, cs.rhs_from(q_prev), carried)
        level = self.level_sets.rhs(tree, edge)
        if level is None:
            return cs, rhs
        self.counters["level_set"] += 1
        carried.update(zip((id(c) for c in edge.level_set), level, strict=True))
        return self.steer.constraint_set(edge.target_constraints + edge.level_set), rhs + level

    def _read(self, constraints, q: np.ndarray) -> dict:
        """{id: value at q} of `constraints`."""
        values = self.steer.constraint_set(constraints).rhs_from(q)
        return dict(zip((id(c) for c in constraints), values, strict=True))

    @staticmethod
    def _carry(cs, rhs: tuple, carried: dict) -> tuple:
        """`rhs` of `cs` with the carried values in place of what was read."""
        if not carried:
            return rhs
        return tuple(carried.get(id(c), r) for c, r in zip(cs.constraints, rhs, strict=True))

    @staticmethod
    def _stays_in_source(edge: Edge) -> bool:
        """An edge whose path keeps all of its source state's constraints: a motion cut short along it is a
        node of the source state (not so for a release that lets go of the handle from the first step)."""
        kept = {id(c) for c in edge.path_constraints}
        return all(id(c) in kept for c in edge.source.constraints + edge.source.leaf_constraints)

    def _in_leaf(self, edge: Edge, configs: np.ndarray) -> Segment:
        """A motion that did not leave its source state, labelled with that state's loop edge when it keeps
        the same constraints."""
        loop = self.graph.loop_edge(edge.source)
        if loop is not None and {id(c) for c in loop.path_constraints} == {
            id(c) for c in edge.path_constraints
        }:
            edge = loop
        return Segment(edge, configs)

    def _towards(self, q0: np.ndarray, q1: np.ndarray, edge: Edge):
        """The point at `step` from q0 towards q1, projected back on the edge's path constraints."""
        t = self.step / self.steer.max_motion(q0, q1)
        cs = self.steer.constraint_set(edge.path_constraints)
        return cs.project(pin.interpolate(self.steer.model, q0, q1, t), cs.rhs_from(q0))
