"""What `plan verify` checks against the task rather than the file: the scene and joints are the task's,
the plan starts at the task's start and ends in its goal, and its segments follow the task's graph."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from ..constraints.base import Kinematics
from ..constraints.solver import ConstraintSet
from ..search.problem import Problem
from .format import CONSTRAINT_TOL, GOAL_TOL, START_TOL
from .verify_report import Problems
from .writer import edge_keys, goal_keys


def non_finite(value, where: str = "", out: list | None = None) -> list[str]:
    """Where in a JSON value a number is NaN or infinite (JSON itself has neither; Python's reader does)."""
    out = [] if out is None else out
    if isinstance(value, dict):
        for k, v in value.items():
            non_finite(v, f"{where}.{k}" if where else str(k), out)
    elif isinstance(value, list):
        for i, v in enumerate(value):
            non_finite(v, f"{where}[{i}]", out)
    elif isinstance(value, float) and not math.isfinite(value):
        out.append(f"{where} is {value!r}")
    return out


def joint_entries(problem: Problem) -> list[dict]:
    return [{"name": n, "nq": nq} for n, _, nq, _ in problem.scene.joints()]


class TaskChecks:
    """Checks of the plan as a whole against `problem` (the compiled task)."""

    def __init__(self, problem: Problem, problems: Problems):
        self.problem, self.problems = problem, problems
        self.model = problem.scene.model
        self.edges = {e.name: e for e in problem.graph.edges}
        self._sets: dict[tuple, ConstraintSet] = {}
        self._kin = None

    def constraint_set(self, constraints) -> ConstraintSet:
        key = tuple(id(c) for c in constraints)
        if key not in self._sets:
            self._kin = self._kin or Kinematics(self.model, self.problem.scene.forest)
            self._sets[key] = ConstraintSet(self._kin, constraints, explicit=False)
        return self._sets[key]

    # -- the file's own copy of the task -------------------------------------------------------------------
    def scene(self, data: dict) -> bool:
        """The plan's models, joints, start and goal are the task's: False when the scene differs."""
        expected = [s.to_json() for s in self.problem.scene.specs]
        found = data.get("scene", {}).get("models")
        if found != expected:
            names = [m.get("name") for m in found] if isinstance(found, list) else found
            self.problems.add(
                "scene", f"the plan's models {names} are not the task's (or not placed as it says)"
            )
            return False
        joints = [{"name": j.get("name"), "nq": j.get("nq")} for j in data.get("joints", [])]
        if joints != joint_entries(self.problem):
            self.problems.add("joints", "the plan's joint list is not the model's")
            return False
        start = data.get("start")
        if (
            not isinstance(start, list)
            or len(start) != self.model.nq
            or self._distance(start, None) > START_TOL
        ):
            self.problems.add("start", "the plan's `start` is not the task's start configuration")
        if data.get("goal") != goal_keys(self.problem.goal):
            self.problems.add("goal", "the plan's `goal` is not the task's goal")
        return True

    def _distance(self, q, reference) -> float:
        reference = self.problem.q_start if reference is None else reference
        return float(np.abs(pin.difference(self.model, reference, np.asarray(q, dtype=float))).max())

    # -- the motion ----------------------------------------------------------------------------------------
    def edge(self, i: int, seg: dict):
        """The task's edge the segment says it follows, its keys checked against the graph's; else None."""
        edge = self.edges.get(seg.get("edge"))
        if edge is None:
            self.problems.add("graph", f"segment {i}: the task's graph has no edge {seg.get('edge')!r}")
            return None
        expected = edge_keys(self.model, edge)
        for key, value in expected.items():
            if seg.get(key) != value:
                self.problems.add(
                    "graph",
                    f"segment {i} ({edge.name}): `{key}` is {_short(seg.get(key))}, the graph says "
                    f"{_short(value)}",
                )
        return edge

    def chain(self, segments: list[dict]) -> None:
        """From the start state to the goal state, each segment starting where the one before ended."""
        if not segments:
            return
        if segments[0].get("from") != self.problem.start_state.name:
            self.problems.add(
                "graph",
                f"segment 0 starts in {segments[0].get('from')!r}, the task starts in "
                f"{self.problem.start_state.name!r}",
            )
        for i in range(1, len(segments)):
            if segments[i].get("from") != segments[i - 1].get("to"):
                self.problems.add(
                    "graph",
                    f"segment {i} starts in {segments[i].get('from')!r} but segment {i - 1} ends in "
                    f"{segments[i - 1].get('to')!r}",
                )
        if segments[-1].get("to") != self.problem.goal.state.name:
            self.problems.add(
                "goal",
                f"the last segment ends in {segments[-1].get('to')!r}, the goal is in "
                f"{self.problem.goal.state.name!r}",
            )

    def start(self, q: np.ndarray) -> None:
        d = self._distance(q, None)
        if d > START_TOL:
            self.problems.add("start", f"the first configuration is {d:.3g} from the task's start")

    def goal(self, q: np.ndarray) -> None:
        """The goal state's constraints in the goal's leaf, every coordinate the goal sets, and each object
        with a goal region inside it."""
        goal = self.problem.goal
        cs = self.constraint_set(goal.state.constraints + goal.set_leaf)  # a symmetric grasp: any turn
        self.rows("goal", "the last configuration", cs, q, cs.rhs_from(goal.leaf_source(q, self.model)))
        for region in goal.regions:
            miss = region.miss(self.model, q)
            if miss is not None:
                self.problems.add("goal", f"the last configuration is outside the goal region: {miss}")
        d = np.abs(pin.difference(self.model, goal.template, q))
        for name, iq, nq, iv in self.problem.scene.joints():
            nv = self.model.joints[self.model.getJointId(name)].nv
            if not goal.free[iq : iq + nq].all() and float(d[iv : iv + nv].max()) > GOAL_TOL:
                self.problems.add(
                    "goal",
                    f"the last configuration has {name!r} {float(d[iv : iv + nv].max()):.3g} from "
                    "where the goal sets it",
                )

    def rows(self, kind: str, at: str, cs: ConstraintSet, q: np.ndarray, rhs) -> bool:
        """Every constraint of `cs` within CONSTRAINT_TOL at q; the worst one named otherwise."""
        e, _ = cs.error(q, rhs)
        if not e.size or float(np.abs(e).max()) <= CONSTRAINT_TOL:
            return True
        start, worst = 0, None
        for c in cs.constraints:
            err = float(np.abs(e[start : start + c.dim]).max()) if c.dim else 0.0
            if worst is None or err > worst[1]:
                worst = (c.name, err)
            start += c.dim
        self.problems.add(kind, f"{at}: {worst[0]} is off by {worst[1]:.3g} (at most {CONSTRAINT_TOL})")
        return False


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 120 else text[:117] + "..."
