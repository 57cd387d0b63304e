"""The constrained RRT through the constraint graph (Algorithm 6.2 with the extension of Algorithm 4.2): the
search loop, one Planner (planner.py). Its parts: the trees (forest.py), extension (extension.py), the goal's
roots (roots.py), joining (joining.py), the goal met by the start tree alone (goal_check.py), the transition
policy (policy.py) and the solution (solution.py)."""

from __future__ import annotations

import time

import numpy as np

from ..graph import ConstraintGraph, Transition
from ..model.collision import CollisionChecker
from ..model.sampling import sample_configuration
from .diagnosis import Attempts, diagnose
from .extension import Extender, ProjectionStart
from .focus import StateFocus
from .forest import Forest
from .goal_check import GoalCheck
from .joining import TreeJoiner
from .observer import Observer
from .placements import PlacementBias
from .planner import PlanResult
from .policy import transition_policy
from .problem import PlannerSettings, Problem
from .roadmap import START, Segment, Tree
from .roots import GoalRoots
from .solution import raw_path, solution
from .statistics import exploration_stats
from .steering import Steering

PREPARE_EDGES = 400  # a larger graph builds its constraint sets and broadphases lazily (see _prepare)


class ConstrainedRRT:
    """Grows a tree from the start and one from the goal, per state, along transitions drawn by the policy."""

    def __init__(
        self,
        problem: Problem,
        settings: PlannerSettings,
        observer: Observer | None = None,
        steer: Steering | None = None,
        goal_check: bool = True,
    ):
        """`steer`: a steering (and its collision checker) on the problem's scene to share with other runs
        on it, whose constraint sets and broadphases are then built once (sequence.py); None: new ones.
        `goal_check`: a start-tree node that meets the goal ends the search (goal_check.py); off, only the
        trees' joining does (a move of the sequence, whose goal root is the robot where the move started:
        joining it is the retreat the next move needs)."""
        self.problem = problem
        self.settings = settings
        self.observer = observer or Observer()
        self.rng = np.random.default_rng(settings.seed)
        self.model = problem.scene.model
        self.checker = steer.checker if steer is not None else CollisionChecker(problem.scene)
        self.steer = steer if steer is not None else Steering(self.model, self.checker)
        self.forest = Forest(problem.weights, self.steer, self.observer)
        self.trees = self.forest.trees
        self.policy = transition_policy(problem.graph, settings.adaptive)
        self.counters = {
            "extensions": 0,
            "extension_failures": 0,
            "projection_failures": 0,
            "connections": 0,
            "join_progress": 0,
            "level_set": 0,
        }
        self.joiner = TreeJoiner(problem.graph, self.steer, self.trees, self.counters, self._grow_start)
        start = ProjectionStart(problem.scene)
        self.attempts = Attempts(self.checker)
        self.focus = StateFocus(
            problem.graph, problem.start_state, problem.goal.state, self.rng, settings.focus_states
        )
        self.placements = PlacementBias(problem, self.steer, self.rng, settings.placement_bias)
        self.extender = Extender(
            problem.graph,
            settings.step,
            self.steer,
            start,
            self.forest,
            self.counters,
            self.attempts,
            self.rng,
            self.placements,
        )
        self.goal_roots = GoalRoots(
            problem.goal,
            settings.goal_samples,
            self.steer,
            self.checker,
            self.rng,
            start,
            self.forest,
            self.joiner,
            self.attempts,
        )
        self.goal_check = GoalCheck(problem.goal, self.steer) if goal_check else None
        self._reached = None  # (start node, None, []) once a node _grow_start added meets the goal
        self._prepare()

    def _prepare(self) -> None:
        prepare(self.problem.graph, self.steer)

    # -- the loop ----------------------------------------------------------------------------------------
    def solve(self) -> PlanResult:
        self.observer.on_start(self.problem)
        result = self.search(polish=True)
        self.observer.on_finish(result)
        return result

    def search(self, polish: bool = False) -> PlanResult:
        """Search the trees until they join, or the start tree reaches a goal configuration (the goal leaving
        coordinates free: goal_check.py), or the budget ends; `polish`: the solution shortcut, shortened
        and timed (solution.py), else its segments as the trees hold them (a part of a longer plan that is
        polished whole: sequence.py). The observer's on_start and on_finish are the caller's."""
        t0 = time.perf_counter()
        self.forest.add_root(START, self.problem.q_start, self.problem.start_state)
        self.goal_roots.add()
        found = self.goal_roots.connect() or self._reached
        iteration = 0
        while found is None and iteration < self.settings.max_iterations:
            if time.perf_counter() - t0 > self.settings.time_limit:
                break
            iteration += 1
            found = self._one_step(iteration) or self.goal_roots.more(iteration) or self._reached
            self.observer.on_iteration(iteration, self.trees)
        planning_time = time.perf_counter() - t0
        segments, found_stats = [], {}
        if found and polish:
            segments, found_stats = solution(
                self.trees, self.problem, found, self.steer, self.rng, self.settings
            )
        elif found:
            segments = raw_path(self.trees, self.problem, found)
        stats = exploration_stats(self.trees)
        stats.update(found_stats)
        stats.update(self.policy.stats())
        stats.update(
            self.counters,
            planning_time_s=planning_time,
            iterations=iteration,
            total_time_s=time.perf_counter() - t0,
            collision_checks=self.checker.checks,
            goal_checks=self.goal_check.checked if self.goal_check is not None else 0,
            placements_biased=self.placements.biased,
            grasps_redirected=self.placements.redirected,
            focused_iterations=self.focus.focused,
        )
        diagnosis = None if found else diagnose(self.problem, self.trees, self.attempts, self.steer)
        return PlanResult(found is not None, segments, stats, self.trees, diagnosis)

    def _one_step(self, iteration: int):
        """Both trees extend towards one q_rand, and from a state both reach they draw the same transition:
        a motion whose end depends on q_rand alone (a box put down wherever the arm is) then ends in the
        same leaf in both trees, the bridge their join needs (common random numbers; each tree alone
        still draws by the state's probabilities)."""
        q_rand = sample_configuration(self.model, self.rng)
        drawn: dict[str, int] = {}
        for tree in self.trees:
            for state_name in self.focus.states(tree):
                near = tree.nearest(state_name, q_rand)
                transitions = self.problem.graph.transitions[state_name]
                if state_name not in drawn:
                    p = self.policy.probabilities(state_name)
                    drawn[state_name] = self.rng.choice(len(transitions), p=p)
                k = self.placements.choose_grasp(
                    tree.index, transitions, drawn[state_name], tree.nodes[near].q
                )
                new = self.extender.extend(tree, near, transitions[k], q_rand)
                self._record(tree, state_name, k, transitions[k], new)
                if new is not None:
                    self.observer.on_extend(iteration, tree, new)
                    found = self._meets_goal(tree, new) or self.joiner.connect(tree, new) or self._reached
                    if found:
                        return found
        return None

    def _meets_goal(self, tree: Tree, new: int):
        """(new, None, []) when node `new` of the start tree is a goal configuration: the solution is the
        start tree's path to it, no goal tree part (solution.raw_path); else None."""
        node = tree.nodes[new]
        if self.goal_check is not None and tree.index == START and self.goal_check.met(node.q, node.state):
            return new, None, []
        return None

    def _record(self, tree: Tree, state_name: str, k: int, transition: Transition, new: int | None) -> None:
        """Tell the policy what extending along transition k out of `state_name` achieved."""
        node = tree.nodes[new] if new is not None else None
        reached = node is not None and node.state is transition.target
        crowd = self.forest.crowd(tree, node.leaf_id) if reached else 0
        self.policy.record(state_name, k, reached, crowd)
        self.observer.on_attempt(
            tree, state_name, transition, reached, None if reached else self.attempts.last_reason
        )

    def _grow_start(self, parent: int, segment: Segment) -> None:
        """What a failed join made inside a leaf of the start tree, kept as a node (see TreeJoiner)."""
        tree = self.trees[START]
        self.counters["join_progress"] += 1
        new = self.forest.add(tree, parent, segment.configurations[-1], tree.nodes[parent].state, [segment])
        self._reached = self._reached or self._meets_goal(tree, new)


def prepare(graph: ConstraintGraph, steer: Steering) -> None:
    """Build every edge's and state's constraint set and every broadphase of `graph` before the search, as
    HPP's graph initialize builds its solvers: the search is then timed alone. A graph of more than
    PREPARE_EDGES edges is left to build them when first used: most of a large graph is never visited
    (Baxter with 10 boxes: 1711 edges, 4.7 s to prepare them all, 0.5 s for 30 iterations)."""
    if len(graph.edges) > PREPARE_EDGES:
        return
    for edge in graph.edges:
        for constraints in (edge.path_constraints, edge.target_constraints):
            steer.constraint_set(constraints)
        steer.checker.prepare(edge.allowed_contacts)
    for state in graph.states:
        steer.constraint_set(state.leaf_constraints)
        steer.constraint_set(state.constraints + state.leaf_constraints)
        steer.checker.prepare(state.allowed_contacts)
