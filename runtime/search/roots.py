"""The goal tree's roots: the goal's configuration when it sets every coordinate; otherwise the robot where it
starts (when that is valid at the goal) and configurations drawn, more while the search stalls."""

from __future__ import annotations

import weakref

import numpy as np

from ..constraints.locked import LockedJoint
from ..model.collision import CollisionChecker
from ..model.sampling import sample_configuration
from .diagnosis import Attempts
from .extension import ProjectionStart
from .forest import Forest
from .joining import TreeJoiner
from .problem import Goal
from .roadmap import GOAL
from .steering import Steering

MORE_EVERY = 50  # [iterations] between two goal configurations drawn while the search goes on
TRIES_PER_SAMPLE = 200  # draws allowed per goal configuration asked for


class GoalRoots:
    """Adds the goal tree's roots and joins them to the start tree."""

    def __init__(
        self,
        goal: Goal,
        samples: int,
        steer: Steering,
        checker: CollisionChecker,
        rng: np.random.Generator,
        start: ProjectionStart,
        forest: Forest,
        joiner: TreeJoiner,
        attempts: Attempts | None = None,
    ):
        """`samples`: the goal configurations drawn at first when the goal leaves coordinates free."""
        self.goal, self.samples, self.steer, self.checker, self.rng = goal, samples, steer, checker, rng
        self.start, self.forest, self.joiner = start, forest, joiner
        self.attempts = attempts  # the goal configurations tried, for the failure report
        self.tree = forest.trees[GOAL]

    def add(self) -> None:
        """The template when it is complete; otherwise the robot where it starts (when that is valid at the
        goal: the robot comes back), then `samples` drawn ones."""
        goal = self.goal
        if goal.fully_specified:
            self.forest.add_root(GOAL, goal.template.copy(), goal.state)
            return
        first = goal.template.copy()
        for region in goal.regions:
            region.draw(self.steer.model, first, self.rng)
        self._root(first)
        added = 0
        for _ in range(TRIES_PER_SAMPLE * self.samples):
            if added == self.samples:
                return
            added += self._root(self._sample())

    def connect(self):
        """Join each root to the start tree: (start node, goal node, segments) of the first that joins."""
        for j in range(len(self.tree.nodes)):
            found = self.joiner.connect(self.tree, j)
            if found:
                return found
        return None

    def more(self, iteration: int):
        """A search that stalls may hold unlucky goal configurations: draw another every MORE_EVERY
        iterations and join it."""
        if self.goal.fully_specified or iteration % MORE_EVERY:
            return None
        if self._root(self._sample()):
            return self.joiner.connect(self.tree, len(self.tree.nodes) - 1)
        return None

    def _sample(self) -> np.ndarray:
        return draw_goal(self.goal, self.steer.model, self.rng, self.start)

    def _root(self, q: np.ndarray) -> bool:
        """Project q on the goal state (its leaf read from the template) and add it if collision-free."""
        goal = self.goal
        q, cs = project_goal(goal, self.steer, q)
        if self.attempts is not None:
            self.attempts.goal_configuration(q, cs.failure, goal.state.allowed_contacts)
        if q is None or not self.checker.free(q, goal.state.allowed_contacts):
            return False
        self.forest.add_root(GOAL, q, goal.state)
        return True


def draw_goal(goal: Goal, model, rng: np.random.Generator, start: ProjectionStart) -> np.ndarray:
    """The goal template with its free coordinates drawn (a robot base turned, not tumbled), an object with
    a goal region put at a point of it."""
    q = np.where(goal.free, sample_configuration(model, rng), goal.template)
    q = np.where(goal.free, start(goal.template, q), q)
    for region in goal.regions:
        region.draw(model, q, rng)
    return q


def project_goal(goal: Goal, steer: Steering, q: np.ndarray):
    """(q projected on the goal state, its leaf read from the template, or from q for the objects with a
    goal region, but for what the goal leaves to any value, the joints the goal sets kept at their values;
    or None; the constraint set, whose `failure` says why when None)."""
    cs = steer.constraint_set(goal.state.constraints + goal.set_leaf + set_joints(goal, steer))
    return cs.project(q, cs.rhs_from(goal.leaf_source(q, steer.model))), cs


_SET_JOINTS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # Steering -> {goal key: locks}


def set_joints(goal: Goal, steer: Steering) -> tuple[LockedJoint, ...]:
    """A leaf lock (its value read from the template) on each 1-dof joint the goal sets that nothing in the
    goal state keeps: a robot joint the goal gives a value, a door's hinge the goal opens and a hand holds.
    Without them the projection solves a grasp or a robot-wide constraint (`keep ... upright`) by moving
    those joints too, and the goal tree's roots are off the goal (`plan verify` says so)."""
    model = steer.model
    key = (id(goal.state), goal.free.tobytes())
    cache = _SET_JOINTS.setdefault(steer, {})
    if key not in cache:
        kept = {
            c.idx_q
            for c in goal.state.constraints + goal.set_leaf
            if isinstance(c, LockedJoint)  # a hinge at rest, a joint the task locks
        }
        cache[key] = tuple(
            LockedJoint(f"goal {model.names[j]}", model, j)
            for j in range(1, model.njoints)
            if model.joints[j].nv == 1
            and model.joints[j].idx_q not in kept
            and not goal.free[model.joints[j].idx_q : model.joints[j].idx_q + model.joints[j].nq].any()
        )
    return cache[key]
