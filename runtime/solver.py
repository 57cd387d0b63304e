"""Projection onto a constraint set (Algorithm 4.1): damped Gauss-Newton on the Lie group with line search."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .constraints import Constraint, Kinematics
from .sampling import canonical, quaternion_slices


@dataclass(frozen=True)
class SolverSettings:
    tolerance: float = 1e-5  # on the infinity norm of the error
    max_iterations: int = 40
    damping: float = 1e-6
    max_step: float = 0.5  # [rad or m] largest tangent step per iteration (infinity norm)


class ConstraintSet:
    """Constraints solved together; the right-hand side is one array per constraint."""

    def __init__(
        self, kin: Kinematics, constraints: Sequence[Constraint], settings: SolverSettings | None = None
    ):
        self.kin = kin
        self.model = kin.model
        self.constraints = tuple(constraints)
        self.dim = sum(c.dim for c in self.constraints)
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
        return e.size == 0 or float(np.max(np.abs(e))) <= tol

    # -- projection --------------------------------------------------------------------------------------
    def project(self, q0: np.ndarray, rhs: Sequence[np.ndarray]) -> np.ndarray | None:
        """A configuration near q0 satisfying the set, or None when Newton does not converge."""
        s = self.settings
        q = q0.copy()
        if self.dim == 0:
            return q
        e, _ = self.error(q, rhs)
        if float(np.max(np.abs(e))) <= s.tolerance:
            return q  # often so along a path that keeps an object still: no Jacobian needed
        e, jac = self.error(q, rhs, jacobians=True)
        norm = float(e @ e)
        for _ in range(s.max_iterations):
            if float(np.max(np.abs(e))) <= s.tolerance:
                return q
            dq = self._step(jac, e)
            blocked = self._blocked(q, dq)
            if blocked.size:  # active set: joints at a limit pushing outwards leave the Newton system
                free = jac.copy()
                free[:, blocked] = 0.0
                dq = self._step(free, e)
            q, e, jac, norm = self._line_search(q, dq, rhs, norm)
            if q is None:
                return None
        return q if float(np.max(np.abs(e))) <= s.tolerance else None

    def _step(self, jac: np.ndarray, e: np.ndarray) -> np.ndarray:
        """Damped Gauss-Newton step (nv,), scaled down to at most `max_step` on every coordinate."""
        jjt = jac @ jac.T
        jjt.flat[:: jjt.shape[0] + 1] += self.settings.damping
        dq = -jac.T @ np.linalg.solve(jjt, e)
        big = float(np.max(np.abs(dq)))
        return dq * (self.settings.max_step / big) if big > self.settings.max_step else dq

    def _blocked(self, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
        """Tangent indices of 1-dof joints sitting on a limit that the step would push beyond it."""
        if not self._iq.size:
            return self._iv
        qj, dj = q[self._iq], dq[self._iv]
        out = ((qj <= self.lower[self._iq] + 1e-9) & (dj < 0)) | (
            (qj >= self.upper[self._iq] - 1e-9) & (dj > 0)
        )
        return self._iv[out]

    def _line_search(self, q, dq, rhs, norm):
        alpha = 1.0
        for _ in range(4):
            trial = canonical(
                np.clip(pin.integrate(self.model, q, alpha * dq), self.lower, self.upper), self.quaternions
            )
            e, jac = self.error(trial, rhs, jacobians=True)
            trial_norm = float(e @ e)
            if trial_norm < norm:
                return trial, e, jac, trial_norm
            alpha *= 0.5
        return None, None, None, norm
