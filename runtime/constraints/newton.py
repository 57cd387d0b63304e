"""The projector's iteration (Algorithm 4.1): damped Gauss-Newton on the Lie group over a constraint set's
implicit constraints, with a backtracking line search and an active set at the joint limits."""

from __future__ import annotations

import eigenpy
import numpy as np
import pinocchio as pin

from leafwise.errors import ProjectionError

from ..model.sampling import canonical

LINE_SEARCH_STEPS = 4  # trials along a step, each half the one before


class GaussNewton:
    """`solve(q, rhs, e, jac)` for the ConstraintSet `cs` (its settings, bounds, outputs and errors)."""

    def __init__(self, cs):
        self.cs, self.settings, self.model = cs, cs.settings, cs.model

    def solve(self, q: np.ndarray, rhs, e: np.ndarray, jac: np.ndarray):
        """From q, off the set by e (its Jacobian jac), to within the tolerance: (q, None); or (None, (reason,
        error)) when no step lowers the error, it stalls or the iterations run out."""
        s = self.settings
        norm = float(e @ e)
        norms = [norm]
        for k in range(s.max_iterations):
            dq = self._step(jac, e)
            blocked = self.cs.bounds.blocked(q, dq)
            if blocked.size:  # active set: joints at a limit pushing outwards leave the Newton system
                free = jac.copy()
                free[:, blocked] = 0.0
                dq = self._step(free, e)
            trial, e_trial, jac, norm = self._line_search(q, dq, rhs, norm)
            if trial is None:
                return None, ("diverged", e)  # no step along dq lowers the error
            q, e = trial, e_trial
            if float(np.abs(e).max()) <= s.tolerance:
                return q, None
            norms.append(norm)
            if k + 1 >= s.stall and norm > s.stall_ratio * norms[-1 - s.stall]:
                return None, ("stalled", e)
        return None, ("iterations", e)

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
                tuple(self.cs.constraints[i].name for i in self.cs.implicit),
            )
        dq = -jac.T @ llt.solve(e).reshape(-1)
        big = float(np.abs(dq).max())
        return dq * (self.settings.max_step / big) if big > self.settings.max_step else dq

    def _line_search(self, q, dq, rhs, norm):
        cs, alpha = self.cs, 1.0
        for _ in range(LINE_SEARCH_STEPS):
            trial = pin.integrate(self.model, q, alpha * dq)
            cs.bounds.clip(trial)
            canonical(trial, cs.quaternions)
            if cs.outputs.write(trial, rhs, cs.outputs.moving) is None:
                alpha *= 0.5
                continue
            e, jac = cs.implicit_error(trial, rhs, jacobians=True)
            trial_norm = float(e @ e)
            if trial_norm < norm:
                return trial, e, jac, trial_norm
            alpha *= 0.5
        return None, None, None, norm
