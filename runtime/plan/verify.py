"""Check a `leafwise.plan/3` plan against the task it claims to solve (`problem`, compiled from the task):
the task's scene, start and goal, the task's graph and its constraints, collisions beyond the graph's
allowed contacts, objects resting on their supports, limits, continuity, finite numbers, and (version 3)
the timing within the robots' velocity and acceleration limits (verify_timing.py).

Nothing the file says about itself is trusted: a segment's grasps, allowed contacts and rests are compared
with what the task's graph says of its edge, and the checks use the graph's."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from leafwise.errors import PlanFileError

from ..constraints.base import Kinematics
from ..model.coordinates import object_joints
from ..search.problem import Problem
from .format import FORMAT, STILL_TOL, check_format
from .verify_contacts import ContactChecks
from .verify_coordinates import CoordinateChecks, finite
from .verify_report import Problems, VerifyReport
from .verify_rest import Supports
from .verify_task import TaskChecks, non_finite
from .verify_timing import TimingChecks


class _Verifier:
    """Checks segment after segment against the task's scene and graph."""

    def __init__(self, problem: Problem, problems: Problems):
        self.problem, self.problems = problem, problems
        self.model = problem.scene.model
        self.kin = Kinematics(self.model, problem.scene.forest)
        self.task = TaskChecks(problem, problems)
        self.supports = Supports(problem)
        self.objects = object_joints(problem.scene)
        self.checked = {"segments": 0, "configurations": 0, "collision_checks": 0, "grasp_checks": 0}
        self.coordinates = CoordinateChecks(problem, problems)
        self.contacts = ContactChecks(problem.scene, self.kin, problems, self.checked)

    # -- the plan ------------------------------------------------------------------------------------------
    def segments(self, segments: list, timed: bool) -> None:
        previous = None
        timing = TimingChecks(self.problem, self.problems) if timed else None
        self.task.chain(segments)
        for i, seg in enumerate(segments):
            try:
                qs = np.asarray(seg["configurations"], dtype=float)  # (k, nq)
                if qs.ndim != 2 or qs.shape[0] == 0 or qs.shape[1] != self.model.nq:
                    raise ValueError(f"configurations of shape {qs.shape}, expected (k, {self.model.nq})")
            except (KeyError, TypeError, ValueError) as err:
                self.problems.add("format", f"segment {i}: {type(err).__name__}: {err}")
                previous = None
                continue
            if i == 0:
                self.task.start(qs[0])
            if previous is not None:
                self.coordinates.join(i, previous, qs[0])
            if timing is not None:
                timing.segment(i, seg, qs)
            edge = self.task.edge(i, seg)
            if edge is not None:
                self.segment(i, edge, qs)
            previous = qs[-1]
        if previous is not None and finite(previous):
            self.task.goal(previous)

    def segment(self, i: int, edge, qs: np.ndarray) -> None:
        where = f"segment {i} ({edge.name})"
        grasps = [self.contacts.grasp_frames(g) for g in edge.grasps]
        held = {g.object for g in edge.grasps}
        resting = [n for n in self.supports.objects() if n not in held]
        path = self.task.constraint_set(edge.path_constraints)
        rhs = None
        for k, q in enumerate(qs):
            at = f"{where} configuration {k}"
            if not self.coordinates.limits(at, q):
                continue  # FK on a non-finite or unnormalised configuration says nothing useful
            if k:
                self.coordinates.continuity(at, qs[k - 1], q)
            self.kin.update(q, jacobians=False)
            self.contacts.collisions(at, q, edge.allowed_contacts)
            self.contacts.grasps(at, grasps)
            self.coordinates.kept_locked(at, q)
            for message in self.supports.problems(self.kin, resting, held):
                self.problems.add("support", f"{at}: {message}")
            if rhs is None:
                rhs = path.rhs_from(q)  # the leaf the motion keeps: read where it starts
            self.task.rows("constraint", at, path, q, rhs)
        self.end_states(where, edge, qs)
        self.still(where, held, qs)
        self.checked["segments"] += 1
        self.checked["configurations"] += len(qs)

    def end_states(self, where: str, edge, qs: np.ndarray) -> None:
        """The motion leaves its source state's manifold and arrives on its target's."""
        for state, q, end in ((edge.source, qs[0], "first"), (edge.target, qs[-1], "last")):
            if finite(q):
                cs = self.task.constraint_set(state.constraints)
                at = f"{where} {end} configuration, state {state.name!r}"
                self.task.rows("constraint", at, cs, q, cs.rhs_from(q))

    # -- per segment ---------------------------------------------------------------------------------------
    def still(self, where: str, held: set[str], qs: np.ndarray) -> None:
        """Articulated objects nobody holds keep their joints (free-flying ones keep their leaf: the path
        constraints, checked per configuration)."""
        moving = [
            (name, j)
            for name, joints in self.objects.items()
            if name not in held and name not in self.supports.by_object
            for j in joints
        ]
        if not moving or not all(finite(q) for q in qs):
            return
        tangents = np.array([pin.difference(self.model, qs[0], q) for q in qs])  # (k, nv)
        for name, j in moving:
            a, n = self.model.joints[j].idx_v, self.model.joints[j].nv
            moved = np.max(np.abs(tangents[:, a : a + n]), axis=1)  # (k,)
            bad = np.flatnonzero(moved > STILL_TOL)
            if bad.size:
                self.problems.add(
                    "still",
                    f"{where} configuration {int(bad[0])}: {name!r} is not held but "
                    f"joint {self.model.names[j]!r} moved {float(moved[bad[0]]):.4g}",
                )


def verify_plan(data: dict, problem: Problem) -> VerifyReport:
    """Every problem of the plan `data` (as read_plan returns it) against the task compiled to `problem`,
    the first few of each kind."""
    problems = Problems()
    try:
        check_format(data, "the plan")
    except PlanFileError as err:
        problems.add("format", str(err))
        return problems.report({})
    for message in non_finite(data):
        problems.add("finite", message)
    verifier = _Verifier(problem, problems)
    if not verifier.task.scene(data):
        return problems.report(verifier.checked)
    segments = data.get("segments", [])
    if not isinstance(segments, list):
        problems.add("format", "`segments` is not a list")
        return problems.report(verifier.checked)
    if data.get("solved") and not segments:
        problems.add("format", "the plan says solved but has no segments")
    if segments and not data.get("solved"):
        problems.add("format", "the plan says unsolved but has segments")
    verifier.segments(segments, timed=data.get("format") == FORMAT)  # /2 plans have no timing
    return problems.report(verifier.checked)
