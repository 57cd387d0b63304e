"""Projection onto a constraint set (Algorithm 4.1): damped Gauss-Newton on the Lie group with line search."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import eigenpy
import numpy as np
import pinocchio as pin

from leafwise.errors import ProjectionError, ProjectionFailure, SettingsError

from ..model.sampling import canonical, quaternion_slices
from .base import Constraint, Kinematics
from .explicit import explicit_forms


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
        self.forms = explicit_forms(self.model, self.constraints) if explicit else []
        done = {i for f in self.forms for i in f.indices}
        self.implicit = tuple(i for i in range(len(self.constraints)) if i not in done)
        self._constant = [f for f in self.forms if f.constant]
        self._constant_rhs = [i for f in self._constant for i in f.indices]  # what their outputs depend on
        self._moving = [f for f in self.forms if not f.constant]
        # only constant outputs (objects at rest, locked joints) or nothing: projecting an interpolated
        # configuration moves no coordinate, so a path's steps keep the interpolation's spacing
        self.rigid = not self.implicit and not self._moving
        self._constant_q = np.array(
            sorted(i for f in self._constant for i in range(f.q_slice.start, f.q_slice.stop)), dtype=int
        )
        self._constant_key: bytes | None = None
        self._constant_refused: tuple | None = (
            None  # (reason, form) when the constant outputs cannot be written
        )
        self._refused: tuple | None = None  # the last form _write could not write
        self._failure: tuple | None = None  # (reason, error, constraint names) of the last failed projection
        self._constant_out: np.ndarray | None = None
        self._outputs_v = np.array(
            sorted(v for f in self.forms for v in range(f.v_slice.start, f.v_slice.stop)), dtype=int
        )
        self.settings = settings or SolverSettings()
        self.lower = self.model.lowerPositionLimit.copy()
        self.upper = self.model.upperPositionLimit.copy()
        self.quaternions = quaternion_slices(self.model)
        bounded = [
            j
            for j in self.model.joints[1:]
            if j.nq == 1
            and j.nv == 1
            and np.isfinite(self.lower[j.idx_q])
            and np.isfinite(self.upper[j.idx_q])
        ]
        self._iq = np.array([j.idx_q for j in bounded], dtype=int)  # 1-dof joints with limits
        self._iv = np.array([j.idx_v for j in bounded], dtype=int)
        self._at_lower = self.lower[self._iq] + 1e-9  # a coordinate at or below sits on its lower limit
        self._at_upper = self.upper[self._iq] - 1e-9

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
        s = self.settings
        self._failure = None
        if self.dim == 0:
            return q
        if self.forms:
            q = self._apply(q, rhs)
            if q is None or not self.implicit:
                return q
        e, _ = self._implicit_error(q, rhs)
        if float(np.abs(e).max()) <= s.tolerance:
            return q  # often so along a path that keeps an object still: no Jacobian needed
        e, jac = self._implicit_error(q, rhs, jacobians=True)  # q is not on the set: checked just above
        norm = float(e @ e)
        norms = [norm]
        for k in range(s.max_iterations):
            dq = self._step(jac, e)
            blocked = self._blocked(q, dq)
            if blocked.size:  # active set: joints at a limit pushing outwards leave the Newton system
                free = jac.copy()
                free[:, blocked] = 0.0
                dq = self._step(free, e)
            trial, e_trial, jac, norm = self._line_search(q, dq, rhs, norm)
            if trial is None:
                return self._fail("diverged", e)  # no step along dq lowers the error
            q, e = trial, e_trial
            if float(np.abs(e).max()) <= s.tolerance:
                return q
            norms.append(norm)
            if k + 1 >= s.stall and norm > s.stall_ratio * norms[-1 - s.stall]:
                return self._fail("stalled", e)
        return self._fail("iterations", e)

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
        return ProjectionFailure(reason, *worst)

    def _apply(self, q: np.ndarray, rhs) -> np.ndarray | None:
        """q with every explicit output written, None when one leaves its joint's bounds. The constant
        outputs depend on the rhs alone: kept from the last call with the same rhs (every step of a path)."""
        if self._constant:
            key = b"".join(rhs[i].tobytes() for i in self._constant_rhs)
            if key != self._constant_key:
                self._constant_key = key
                written = self._write(q, rhs, self._constant)
                self._constant_out = None if written is None else q[self._constant_q].copy()
                self._constant_refused = None if written is not None else self._refused
            if self._constant_out is None:
                return self._refuse(self._constant_refused)
            q[self._constant_q] = self._constant_out
        if self._write(q, rhs, self._moving) is None:
            return self._refuse(self._refused)
        return q

    def _refuse(self, refused: tuple) -> None:
        """An explicit form could not be written: which one and why."""
        reason, form = refused
        return self._fail(reason, None, tuple(self.constraints[i].name for i in form.indices))

    def _write(self, q: np.ndarray, rhs, forms) -> np.ndarray | None:
        """q with the outputs of `forms` written (forward kinematics before each round of pose forms)."""
        current = None
        for f in forms:
            if f.valid is not None and not f.valid([rhs[i] for i in f.indices]):
                self._refused = ("leaf", f)  # a resting spot off its polygon
                return None
            if f.kind == "pose" and f.round != current:
                self.kin.update(q, jacobians=False)
                current = f.round
            f.apply(q, self.kin, rhs)
            out = q[f.q_slice]
            if (out < self.lower[f.q_slice] - 1e-9).any() or (out > self.upper[f.q_slice] + 1e-9).any():
                self._refused = ("bounds", f)  # an output beyond its joint's bounds
                return None
        return q

    def _implicit_error(self, q: np.ndarray, rhs: Sequence[np.ndarray], jacobians: bool = False):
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
        for f in self._moving:
            jac += jac[:, f.v_slice] @ f.jacobian(self.kin, rhs)
        jac[:, self._outputs_v] = 0.0
        return e, jac

    def _step(self, jac: np.ndarray, e: np.ndarray) -> np.ndarray:
        """Damped Gauss-Newton step (nv,), scaled down to at most `max_step` on every coordinate."""
        jjt = jac @ jac.T
        jjt.flat[:: jjt.shape[0] + 1] += self.settings.damping  # damped: symmetric positive definite
        # Eigen's Cholesky: 1.5 µs against np.linalg.solve's 7 µs (its wrappers); a 1-row system comes back 2-D.
        # It reports rather than raises a matrix it cannot factor (not positive definite: NaN in the Jacobian)
        llt = eigenpy.LLT(jjt)
        if llt.info() != eigenpy.ComputationInfo.Success:
            raise ProjectionError(
                "the damped normal equations are not positive definite",
                tuple(self.constraints[i].name for i in self.implicit),
            )
        dq = -jac.T @ llt.solve(e).reshape(-1)
        big = float(np.abs(dq).max())
        return dq * (self.settings.max_step / big) if big > self.settings.max_step else dq

    def _blocked(self, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
        """Tangent indices of 1-dof joints sitting on a limit that the step would push beyond it."""
        if not self._iq.size:
            return self._iv
        qj, dj = q[self._iq], dq[self._iv]
        return self._iv[((qj <= self._at_lower) & (dj < 0)) | ((qj >= self._at_upper) & (dj > 0))]

    def _line_search(self, q, dq, rhs, norm):
        alpha = 1.0
        for _ in range(4):
            trial = pin.integrate(self.model, q, alpha * dq)
            np.maximum(trial, self.lower, out=trial)  # np.clip's dispatch costs more than the two ufuncs
            np.minimum(trial, self.upper, out=trial)
            canonical(trial, self.quaternions)
            if self._write(trial, rhs, self._moving) is None:
                alpha *= 0.5
                continue
            e, jac = self._implicit_error(trial, rhs, jacobians=True)
            trial_norm = float(e @ e)
            if trial_norm < norm:
                return trial, e, jac, trial_norm
            alpha *= 0.5
        return None, None, None, norm
