"""Projection onto a constraint set (Algorithm 4.1): the explicit outputs written (outputs.py), then damped
Gauss-Newton on the Lie group with line search over the rest (newton.py)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from leafwise.errors import ProjectionFailure, SettingsError

from ..model.sampling import quaternion_slices
from .base import Constraint, Kinematics
from .bounds import JointBounds
from .explicit import explicit_forms
from .newton import GaussNewton
from .outputs import ExplicitOutputs


@dataclass(frozen=True)
class SolverSettings:
    tolerance: float = 1e-5  # on the infinity norm of the error
    max_iterations: int = 40
    damping: float = 1e-6
    max_step: float = 0.5  # [rad or m] largest tangent step per iteration (infinity norm)
    # give up when the squared error fell by less than 1 % over the last `stall` iterations: Newton is stuck
    # on a joint limit or in a local minimum (HPP's solvers stop when the error stops decreasing too). In the
    # planner on the UR5 box and the door (explicit forms, starts from q_near's objects) this saves 35-50 %
    # of the iterations spent in failing projections and stops 0.2 % of the converging ones (seeds 1-20 and
    # 1-5, 2026-12-15); Newton alone from uniform starts loses more (tests/test_solver.py: 43 -> 39 of 200)
    stall: int = 3
    stall_ratio: float = 0.99

    def __post_init__(self):
        if self.stall < 1:
            raise SettingsError(f"stall must be at least 1 iteration, not {self.stall}")


class ConstraintSet:
    """Constraints solved together; the right-hand side is one array per constraint.

    With `explicit` (the default) the groups that fix a joint outright (explicit.py) are computed and
    Newton runs on the rest only."""

    def __init__(
        self,
        kin: Kinematics,
        constraints: Sequence[Constraint],
        settings: SolverSettings | None = None,
        explicit: bool = True,
    ):
        self.kin = kin
        self.model = kin.model
        self.constraints = tuple(constraints)
        self.dim = sum(c.dim for c in self.constraints)
        self.settings = settings or SolverSettings()
        self.bounds = JointBounds(self.model)
        self.lower, self.upper = self.bounds.lower, self.bounds.upper
        self.quaternions = quaternion_slices(self.model)
        self.forms = explicit_forms(self.model, self.constraints) if explicit else []
        self.outputs = ExplicitOutputs(kin, self.forms, self.bounds)
        done = {i for f in self.forms for i in f.indices}
        self.implicit = tuple(i for i in range(len(self.constraints)) if i not in done)
        # only constant outputs (objects at rest, locked joints) or nothing: projecting an interpolated
        # configuration moves no coordinate, so a path's steps keep the interpolation's spacing
        self.rigid = not self.implicit and not self.outputs.moving
        self._failure: tuple | None = None  # (reason, error, constraint names) of the last failed projection
        self._newton = GaussNewton(self)

    # -- right-hand sides --------------------------------------------------------------------------------
    def rhs_from(self, q: np.ndarray) -> tuple[np.ndarray, ...]:
        """Fixed constraints keep their rhs; leaf ones take f(q): the leaf q lies in."""
        if not any(c.leaf for c in self.constraints):
            return tuple(c.rhs for c in self.constraints)
        self.kin.update(q, jacobians=False)
        return tuple(c.value(self.kin) if c.leaf else c.rhs for c in self.constraints)

    # -- evaluation --------------------------------------------------------------------------------------
    def error(self, q: np.ndarray, rhs: Sequence[np.ndarray], jacobians: bool = False):
        """Error (dim,) at q and, when asked, the Jacobian (dim, nv)."""
        self.kin.update(q, jacobians)
        if not jacobians:
            errs = [c.error(c.value(self.kin), r) for c, r in zip(self.constraints, rhs, strict=True)]
            return (np.concatenate(errs) if errs else np.zeros(0)), None
        pairs = [c.value_and_jacobian(self.kin) for c in self.constraints]
        e = np.concatenate([c.error(v, r) for c, (v, _), r in zip(self.constraints, pairs, rhs, strict=True)])
        return e, np.vstack([j for _, j in pairs])

    def satisfied(self, q: np.ndarray, rhs: Sequence[np.ndarray], tolerance: float | None = None) -> bool:
        e, _ = self.error(q, rhs)
        tol = 10 * self.settings.tolerance if tolerance is None else tolerance
        return e.size == 0 or float(np.abs(e).max()) <= tol

    # -- projection --------------------------------------------------------------------------------------
    def project(self, q0: np.ndarray, rhs: Sequence[np.ndarray]) -> np.ndarray | None:
        """A configuration near q0 satisfying the set, or None when Newton does not converge."""
        return self.project_in_place(q0.copy(), rhs)

    def project_in_place(self, q: np.ndarray, rhs: Sequence[np.ndarray]) -> np.ndarray | None:
        """`project` for a q of the caller's own that may be overwritten (a path's interpolated step)."""
        self._failure = None
        if self.dim == 0:
            return q
        if self.forms:
            q = self.outputs.apply(q, rhs)
            if q is None:
                return self._refuse(self.outputs.refused)
            if not self.implicit:
                return q
        e, _ = self.implicit_error(q, rhs)
        if float(np.abs(e).max()) <= self.settings.tolerance:
            return q  # often so along a path that keeps an object still: no Jacobian needed
        e, jac = self.implicit_error(q, rhs, jacobians=True)  # q is not on the set: checked just above
        q, failed = self._newton.solve(q, rhs, e, jac)
        return q if failed is None else self._fail(*failed)

    def _fail(self, reason: str, e: np.ndarray | None, names: tuple[str, ...] = ()) -> None:
        """Record why the projection gave up (read back through `failure`); always None."""
        self._failure = (reason, e, names)
        return None

    @property
    def failure(self) -> ProjectionFailure | None:
        """Why the last projection returned None: the reason and the constraint left the furthest off."""
        if self._failure is None:
            return None
        reason, e, names = self._failure
        if e is None:
            return ProjectionFailure(reason, " and ".join(names) or None, None)
        worst, start = (None, -1.0), 0
        for i in self.implicit:
            c = self.constraints[i]
            r = float(np.abs(e[start : start + c.dim]).max()) if c.dim else 0.0
            if r > worst[1]:
                worst = (c.name, r)
            start += c.dim
        return ProjectionFailure(reason, *worst) if worst[0] is not None else ProjectionFailure(reason)

    def _refuse(self, refused: tuple) -> None:
        """An explicit form could not be written: which one and why."""
        reason, form = refused
        return self._fail(reason, None, tuple(self.constraints[i].name for i in form.indices))

    def implicit_error(self, q: np.ndarray, rhs: Sequence[np.ndarray], jacobians: bool = False):
        """Error and Jacobian of the implicit constraints alone, the Jacobian reduced to the Newton variables
        (the outputs' columns zero, the moving outputs' dependence added by the chain rule)."""
        if not self.forms:
            return self.error(q, rhs, jacobians)
        self.kin.update(q, jacobians)
        if len(self.implicit) == 1:  # the usual case (a grasp to reach): no lists to stack
            i = self.implicit[0]
            c = self.constraints[i]
            if not jacobians:
                return c.error(c.value(self.kin), rhs[i]), None
            v, j = c.value_and_jacobian(self.kin)
            e, jac = c.error(v, rhs[i]), np.array(j)  # a copy: the chain rule below writes into it
        else:
            cs = [(self.constraints[i], rhs[i]) for i in self.implicit]
            if not jacobians:
                return np.concatenate([c.error(c.value(self.kin), r) for c, r in cs]), None
            pairs = [c.value_and_jacobian(self.kin) for c, _ in cs]
            e = np.concatenate([c.error(v, r) for (c, r), (v, _) in zip(cs, pairs, strict=True)])
            jac = np.vstack([j for _, j in pairs])
        self.outputs.reduce(jac, rhs)
        return e, jac
