"""Paths along an edge: interpolate, project every step on the path constraints, check continuity and collisions."""

from __future__ import annotations

from collections.abc import Callable, Sequence

import numpy as np
import pinocchio as pin

from ..constraints.base import Constraint, Kinematics
from ..constraints.solver import ConstraintSet, SolverSettings
from ..graph import Edge, State
from ..model.collision import CollisionChecker
from ..model.sampling import canonical, quaternion_slices
from ..plan.format import DENSITY

RESOLUTION = 0.04  # [rad or m] largest joint motion between two interpolated configurations (< DENSITY)
LEAF_DIGITS = 4  # leaf keys are right-hand sides rounded to 1e-4


class Steering:
    """Builds constraint sets once per constraint tuple and paths between configurations."""

    def __init__(self, model: pin.Model, checker: CollisionChecker, solver: SolverSettings | None = None):
        self.model = model
        self.kin = Kinematics(model, checker.scene.forest)
        self.checker = checker
        self.solver = solver or SolverSettings()
        self._sets: dict[tuple[int, ...], ConstraintSet] = {}
        self.quaternions = quaternion_slices(model)
        # why the last path() stopped short: ("projection" | "constraints" | "jump" | "collision", the
        # configuration refused, the edge); read by the failure report (diagnosis.py)
        self.last_stop: tuple | None = None

    def constraint_set(self, constraints: Sequence[Constraint]) -> ConstraintSet:
        key = tuple(id(c) for c in constraints)
        cs = self._sets.get(key)
        if cs is None:
            cs = self._sets[key] = ConstraintSet(self.kin, constraints, self.solver)
        return cs

    def leaf_key(self, state: State, q: np.ndarray) -> tuple:
        cs = self.constraint_set(state.leaf_constraints)
        if cs.dim == 0:
            return ()
        return tuple(round(float(v), LEAF_DIGITS) + 0.0 for r in cs.rhs_from(q) for v in r)

    def max_motion(self, q0: np.ndarray, q1: np.ndarray) -> float:
        return float(np.abs(pin.difference(self.model, q0, q1)).max())

    def path(
        self, q0: np.ndarray, q1: np.ndarray, edge: Edge, rhs=None, more: Callable[[], bool] | None = None
    ) -> tuple[np.ndarray, bool]:
        """Configurations from q0 towards q1 on `edge` (rhs read at q0 unless given); stops before the first
        invalid one, and before any step once `more()` is false (a time cap: the optimiser's). Returns
        (configurations (k, nq), whether q1 was reached)."""
        cs = self.constraint_set(edge.path_constraints)
        if rhs is None:
            rhs = cs.rhs_from(q0)
        steps = max(1, int(np.ceil(self.max_motion(q0, q1) / RESOLUTION)))
        jumps = not cs.rigid  # a rigid set's steps are the interpolation's (< DENSITY): nothing to check
        project = cs.project_in_place if cs.dim else None
        free, allowed = self.checker.free, edge.allowed_contacts
        out = [q0]
        for i in range(1, steps + 1):
            if more is not None and not more():
                break
            if i < steps:
                q = canonical(pin.interpolate(self.model, q0, q1, i / steps), self.quaternions)
                if project is not None:
                    q = project(q, rhs)
                    if q is None:
                        self.last_stop = ("projection", out[-1], edge)
                        break
            else:
                q = q1
                if not cs.satisfied(q, rhs):
                    self.last_stop = ("constraints", q, edge)
                    break
            if jumps and self.max_motion(out[-1], q) > DENSITY:
                self.last_stop = ("jump", q, edge)
                break
            if not free(q, allowed):
                self.last_stop = ("collision", q, edge)
                break
            out.append(q)
        return np.array(out), len(out) == steps + 1
