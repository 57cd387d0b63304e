"""The constrained RRT through the constraint graph (Algorithm 6.2 with the extension of Algorithm 4.2)."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np
import pinocchio as pin

from ..graph import Transition
from ..model.collision import CollisionChecker
from ..model.sampling import canonical, quaternion_slices, sample_configuration
from .adaptive import AdaptiveProbabilities
from .joining import GOAL, START, TreeJoiner
from .observer import Observer
from .problem import PlannerSettings, Problem
from .roadmap import Node, Segment, Tree
from .shortcut import shortcut
from .statistics import exploration_stats
from .steering import Steering


@dataclass
class PlanResult:
    solved: bool
    segments: list[Segment]
    stats: dict
    trees: tuple[Tree, Tree] = field(repr=False, default=None)


class Planner:
    """Grows a tree from the start and one from the goal, per state, along transitions drawn by probability."""

    def __init__(self, problem: Problem, settings: PlannerSettings, observer: Observer | None = None):
        self.problem = problem
        self.settings = settings
        self.observer = observer or Observer()
        self.rng = np.random.default_rng(settings.seed)
        self.model = problem.scene.model
        self.checker = CollisionChecker(problem.scene)
        self.steer = Steering(self.model, self.checker)
        self.trees = (Tree(START, problem.weights), Tree(GOAL, problem.weights))
        # objects move only when held: projections start from q_near's object coordinates
        self.object_mask = np.zeros(self.model.nq, dtype=bool)
        for name, iq, nq, _ in problem.scene.joints():
            if problem.scene.owner_kind(name) == "object":
                self.object_mask[iq : iq + nq] = True
        self.robot_roots = [
            problem.scene.model.joints[problem.scene.joint_id(f"{s.prefix}root_joint")].idx_q
            for s in problem.scene.specs
            if s.kind == "robot" and s.root_joint == "freeflyer"
        ]
        self.adaptive = AdaptiveProbabilities(problem.graph) if settings.adaptive else None
        self.leaf_counts: tuple[dict, dict] = ({}, {})  # per tree: nodes per (state, leaf)
        self.counters = {
            "extensions": 0,
            "extension_failures": 0,
            "projection_failures": 0,
            "connections": 0,
            "join_progress": 0,
        }
        self.joiner = TreeJoiner(problem.graph, self.steer, self.trees, self.counters, self._grow_start)
        self._prepare()

    def _prepare(self) -> None:
        """Build every edge's and state's constraint set and every broadphase before the search, as HPP's
        graph initialize builds its solvers: solve() then times the search alone."""
        graph = self.problem.graph
        for edge in graph.edges:
            for constraints in (edge.path_constraints, edge.target_constraints):
                self.steer.constraint_set(constraints)
            self.checker.prepare(edge.allowed_contacts)
        for state in graph.states:
            self.steer.constraint_set(state.leaf_constraints)
            self.steer.constraint_set(state.constraints + state.leaf_constraints)
            self.checker.prepare(state.allowed_contacts)

    # -- the loop ----------------------------------------------------------------------------------------
    def solve(self) -> PlanResult:
        self.observer.on_start(self.problem)
        t0 = time.perf_counter()
        self._add_root(START, self.problem.q_start, self.problem.start_state)
        self._add_goal_roots()
        found = self._connect_roots()
        iteration = 0
        while found is None and iteration < self.settings.max_iterations:
            if time.perf_counter() - t0 > self.settings.time_limit:
                break
            iteration += 1
            found = self._one_step(iteration) or self._more_goal_roots(iteration)
            self.observer.on_iteration(iteration, self.trees)
        planning_time = time.perf_counter() - t0
        segments = self._solution(*found) if found else []
        if found:
            segments = shortcut(
                self.steer, self.problem.graph, segments, self.rng, self.settings.shortcut_iterations
            )
        stats = exploration_stats(self.trees)
        if self.adaptive:
            stats["adaptive_probabilities"] = self.adaptive.snapshot()
        stats.update(
            self.counters,
            planning_time_s=planning_time,
            iterations=iteration,
            total_time_s=time.perf_counter() - t0,
            collision_checks=self.checker.checks,
        )
        result = PlanResult(found is not None, segments, stats, self.trees)
        self.observer.on_finish(result)
        return result

    def _one_step(self, iteration: int):
        """Both trees extend towards one q_rand, and from a state both reach they draw the same transition:
        a motion whose end depends on q_rand alone (a box put down wherever the arm is) then ends in the
        same leaf in both trees, the bridge their join needs (common random numbers; each tree alone
        still draws by the state's probabilities)."""
        q_rand = sample_configuration(self.model, self.rng)
        drawn: dict[str, int] = {}
        for tree in self.trees:
            for state_name in tree.states():
                state = self.problem.graph.by_name[state_name]
                near = tree.nearest(state_name, q_rand)
                transitions = self.problem.graph.transitions[state_name]
                if state_name not in drawn:
                    p = (
                        self.adaptive.probabilities(state_name)
                        if self.adaptive
                        else self.problem.graph.probabilities(state)
                    )
                    drawn[state_name] = self.rng.choice(len(transitions), p=p)
                k = drawn[state_name]
                new = self._extend(tree, near, transitions[k], q_rand)
                if self.adaptive:
                    node = tree.nodes[new] if new is not None else None
                    reached = node is not None and node.state is transitions[k].target
                    crowd = self.leaf_counts[tree.index].get(node.leaf_id, 1) - 1 if reached else 0
                    self.adaptive.record(state_name, k, reached, crowd)
                if new is not None:
                    self.observer.on_extend(iteration, tree, new)
                    found = self.joiner.connect(tree, new)
                    if found:
                        return found
        return None

    # -- roots ---------------------------------------------------------------------------------------------
    def _add_root(self, tree_index: int, q: np.ndarray, state) -> int:
        tree = self.trees[tree_index]
        idx = self._add(tree, None, canonical(q.copy(), quaternion_slices(self.model)), state, ())
        self.observer.on_extend(0, tree, idx)
        return idx

    def _add_goal_roots(self) -> None:
        """Goal configurations: the template when it is complete; otherwise the robot where it starts (when
        that is valid at the goal: the robot comes back), then `goal_samples` drawn ones."""
        goal = self.problem.goal
        if goal.fully_specified:
            self._add_root(GOAL, goal.template.copy(), goal.state)
            return
        self._goal_root(goal.template.copy())
        added = 0
        for _ in range(200 * self.settings.goal_samples):
            if added == self.settings.goal_samples:
                return
            added += self._goal_root(self._goal_sample())

    def _goal_sample(self) -> np.ndarray:
        """The goal template with its free coordinates drawn (a robot base turned, not tumbled)."""
        goal = self.problem.goal
        q = np.where(goal.free, sample_configuration(self.model, self.rng), goal.template)
        return np.where(goal.free, self._projection_start(goal.template, q), q)

    def _goal_root(self, q: np.ndarray) -> bool:
        """Project q on the goal state (its leaf read from the template) and add it if collision-free."""
        goal = self.problem.goal
        cs = self.steer.constraint_set(goal.state.constraints + goal.state.leaf_constraints)
        q = cs.project(q, cs.rhs_from(goal.template))
        if q is None or not self.checker.free(q, goal.state.allowed_contacts):
            return False
        self._add_root(GOAL, q, goal.state)
        return True

    def _more_goal_roots(self, iteration: int):
        """A search that stalls may hold unlucky goal configurations: draw another every 50 iterations."""
        goal = self.problem.goal
        if goal.fully_specified or iteration % 50:
            return None
        if self._goal_root(self._goal_sample()):
            return self.joiner.connect(self.trees[GOAL], len(self.trees[GOAL].nodes) - 1)
        return None

    def _connect_roots(self):
        for j in range(len(self.trees[GOAL].nodes)):
            found = self.joiner.connect(self.trees[GOAL], j)
            if found:
                return found
        return None

    # -- extension (Algorithm 4.2 along a transition) -----------------------------------------------------
    def _extend(self, tree: Tree, near: int, transition: Transition, q_rand: np.ndarray) -> int | None:
        self.counters["extensions"] += 1
        node = tree.nodes[near]
        q_prev, segments = node.q, []
        start = self._projection_start(node.q, q_rand)
        for k, edge in enumerate(transition.edges):
            cs = self.steer.constraint_set(edge.target_constraints)
            q_target = cs.project(start if k == 0 else q_prev, cs.rhs_from(q_prev))
            if q_target is None:
                self.counters["projection_failures"] += 1
                return None
            loop = edge.source is edge.target
            if loop and self.steer.max_motion(q_prev, q_target) > self.settings.step:
                q_target = self._towards(q_prev, q_target, edge)
                if q_target is None:
                    return None
            configs, complete = self.steer.path(q_prev, q_target, edge)
            if not complete:
                if k == 0 and len(configs) > 1 and self._stays_in_source(edge):  # partial progress
                    return self._add(tree, near, configs[-1], edge.source, [self._in_leaf(edge, configs)])
                self.counters["extension_failures"] += 1
                return None
            segments.append(Segment(edge, configs))
            q_prev = q_target
        return self._add(tree, near, q_prev, transition.target, segments)

    def _projection_start(self, q_near: np.ndarray, q_rand: np.ndarray) -> np.ndarray:
        """Where projection starts: q_rand, but objects where q_near has them, and a free-flying robot base
        (a humanoid) at q_near's height and tilt, turned about the vertical by q_rand's heading."""
        start = np.where(self.object_mask, q_near, q_rand)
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

    @staticmethod
    def _stays_in_source(edge) -> bool:
        """An edge whose path keeps all of its source state's constraints: a motion cut short along it is a
        node of the source state (not so for a release that lets go of the handle from the first step)."""
        kept = {id(c) for c in edge.path_constraints}
        return all(id(c) in kept for c in edge.source.constraints + edge.source.leaf_constraints)

    def _in_leaf(self, edge, configs) -> Segment:
        """A motion that did not leave its source state, labelled with that state's loop edge when it keeps
        the same constraints."""
        loop = self.problem.graph.loop_edge(edge.source)
        if loop is not None and {id(c) for c in loop.path_constraints} == {
            id(c) for c in edge.path_constraints
        }:
            edge = loop
        return Segment(edge, configs)

    def _towards(self, q0: np.ndarray, q1: np.ndarray, edge):
        """The point at `step` from q0 towards q1, projected back on the edge's path constraints."""
        t = self.settings.step / self.steer.max_motion(q0, q1)
        cs = self.steer.constraint_set(edge.path_constraints)
        return cs.project(pin.interpolate(self.model, q0, q1, t), cs.rhs_from(q0))

    def _grow_start(self, parent: int, segment: Segment) -> None:
        """What a failed join made inside a leaf of the start tree, kept as a node (see TreeJoiner)."""
        tree = self.trees[START]
        self.counters["join_progress"] += 1
        self._add(tree, parent, segment.configurations[-1], tree.nodes[parent].state, [segment])

    def _add(self, tree: Tree, parent: int | None, q: np.ndarray, state, segments) -> int:
        node = Node(q, state, self.steer.leaf_key(state, q), parent, tuple(segments))
        idx = tree.add(node)
        counts = self.leaf_counts[tree.index]
        counts[node.leaf_id] = counts.get(node.leaf_id, 0) + 1
        return idx

    # -- solution -----------------------------------------------------------------------------------------
    def _solution(self, a: int, b: int, joining: list[Segment]) -> list[Segment]:
        start, goal = self.trees
        forward = start.path_to_root(a) + joining
        backward = goal.path_to_root(b)
        reverse = {e.name: e for e in self.problem.graph.edges}
        for seg in reversed(backward):
            forward.append(Segment(reverse[seg.edge.reverse], seg.configurations[::-1].copy()))
        return forward
