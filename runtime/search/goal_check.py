"""Whether a node of the start tree meets the goal on its own: when the goal leaves coordinates free (the
robot, an object's spot in a region), the start tree may reach a goal configuration the goal tree never
joins; the criteria are `plan verify`'s (runtime/plan/verify_task.py, `TaskChecks.goal`)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..graph import State
from ..plan.format import CONSTRAINT_TOL, GOAL_TOL
from .problem import Goal
from .steering import Steering


class GoalCheck:
    """`met(q, state)`: q of `state` lies in the goal state, within GOAL_TOL of every coordinate the goal
    sets, on the goal state's constraints in the goal's leaf within CONSTRAINT_TOL, and each object with a
    goal region inside it. A node of another state costs one comparison."""

    def __init__(self, goal: Goal, steer: Steering):
        self.goal, self.model = goal, steer.model
        self.cs = steer.constraint_set(goal.state.constraints + goal.set_leaf)  # project_goal's set
        # the tangent coordinates of the joints the goal sets (any of their coordinates not free), (nv,)
        self.set_v = np.zeros(self.model.nv, dtype=bool)
        for joint in self.model.joints[1:]:
            if not goal.free[joint.idx_q : joint.idx_q + joint.nq].all():
                self.set_v[joint.idx_v : joint.idx_v + joint.nv] = True
        self.checked = 0  # configurations of the goal state tested

    def met(self, q: np.ndarray, state: State) -> bool:
        goal = self.goal
        if state is not goal.state:
            return False
        self.checked += 1
        d = np.abs(pin.difference(self.model, goal.template, q))  # (nv,)
        if self.set_v.any() and float(d[self.set_v].max()) > GOAL_TOL:
            return False
        if not self.cs.satisfied(q, self.cs.rhs_from(goal.leaf_source(q, self.model)), CONSTRAINT_TOL):
            return False
        return all(region.miss(self.model, q) is None for region in goal.regions)
