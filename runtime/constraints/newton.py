"""The projector's iteration (Algorithm 4.1): damped Gauss-Newton on the Lie group over a constraint set's
implicit constraints, with a backtracking line search and an active set at the joint limits. A numerical
breakdown (a NaN or infinity in the error or the Jacobian, normal equations that cannot be factored) is a
failed projection like any other ("singular"), not an exception: the planner draws again."""

from __future__ import annotations

import eigenpy
import numpy as np
import pinocchio as pin

from ..model.sampling import canonical

LINE_SEARCH_STEPS = 4  # trials along a step, each half the one before


class GaussNewton:
    """`solve(q, rhs, e, jac)` for the ConstraintSet `cs` (its settings, bounds, outputs and errors)."""

    def __init__(self, cs):
        self.cs, self.settings, self.model = cs, cs.settings, cs.model

    def solve(self, q: np.ndarray, rhs, e: np.ndarray, jac: np.ndarray):
        """From q, off the set by e (its Jacobian jac), to within the tolerance: (q, None); or (None, (reason,
        error)) when no step lowers the error, it stalls, the iterations run out or the step is singular."""
        s = self.settings
        norm = _squared(e)
        if not np.isfinite(norm):
            return None, ("singular", e)
        norms = [norm]
        for k in range(s.max_iterations):
            dq = self._step(jac, e)
            if dq is None:
                return None, ("singular", e)
            blocked = self.cs.bounds.blocked(q, dq)
            if blocked.size:  # active set: joints at a limit pushing outwards leave the Newton system
                free = jac.copy()
                free[:, blocked] = 0.0
                dq = self._step(free, e)
                if dq is None:
                    return None, ("singular", e)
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

    def _step(self, jac: np.ndarray, e: np.ndarray) -> np.ndarray | None:
        """Damped Gauss-Newton step (nv,), scaled down to at most `max_step` on every coordinate; None when
        the normal equations cannot be factored or the step is not finite."""
        with np.errstate(all="ignore"):  # an overflow shows as a non-finite step, checked below
            jjt = jac @ jac.T
        jjt.flat[:: jjt.shape[0] + 1] += self.settings.damping  # damped: symmetric positive definite
        # Eigen's Cholesky: 1.5 µs against np.linalg.solve's 7 µs (its wrappers); a 1-row system comes back 2-D.
        # It reports rather than raises a matrix it cannot factor (not positive definite: NaN in the Jacobian)
        llt = eigenpy.LLT(jjt)
        if llt.info() != eigenpy.ComputationInfo.Success:
            return None
        with np.errstate(all="ignore"):
            dq = -jac.T @ llt.solve(e).reshape(-1)
        big = float(np.abs(dq).max())
        if not np.isfinite(big):
            return None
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
            trial_norm = _squared(e)
            if trial_norm < norm:
                return trial, e, jac, trial_norm
            alpha *= 0.5
        return None, None, None, norm


def _squared(e: np.ndarray) -> float:
    """e @ e, infinite (not a warning) when it overflows: a breakdown `solve` reports as "singular"."""
    with np.errstate(over="ignore", invalid="ignore"):
        return float(e @ e)
