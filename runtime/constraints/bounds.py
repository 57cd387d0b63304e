"""A model's position limits as the projector uses them: clipping a step, outputs beyond them, and the active
set (1-dof joints on a limit that a step would push beyond it)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

EDGE = 1e-9  # [rad or m] a coordinate this close to its limit sits on it; an output this far beyond is out


class JointBounds:
    """`lower`, `upper` (nq,): the model's position limits (copies)."""

    def __init__(self, model: pin.Model):
        self.lower = model.lowerPositionLimit.copy()
        self.upper = model.upperPositionLimit.copy()
        bounded = [
            j
            for j in model.joints[1:]
            if j.nq == 1
            and j.nv == 1
            and np.isfinite(self.lower[j.idx_q])
            and np.isfinite(self.upper[j.idx_q])
        ]
        self._iq = np.array([j.idx_q for j in bounded], dtype=int)  # 1-dof joints with limits
        self._iv = np.array([j.idx_v for j in bounded], dtype=int)
        self._at_lower = self.lower[self._iq] + EDGE  # a coordinate at or below sits on its lower limit
        self._at_upper = self.upper[self._iq] - EDGE

    def clip(self, q: np.ndarray) -> None:
        """q within the limits, in place (np.clip's dispatch costs more than the two ufuncs)."""
        np.maximum(q, self.lower, out=q)
        np.minimum(q, self.upper, out=q)

    def beyond(self, q: np.ndarray, where: slice) -> bool:
        """Whether q's coordinates `where` leave the limits by more than EDGE."""
        out = q[where]
        return (out < self.lower[where] - EDGE).any() or (out > self.upper[where] + EDGE).any()

    def blocked(self, q: np.ndarray, dq: np.ndarray) -> np.ndarray:
        """Tangent indices of 1-dof joints sitting on a limit that the step would push beyond it."""
        if not self._iq.size:
            return self._iv
        qj, dj = q[self._iq], dq[self._iv]
        return self._iv[((qj <= self._at_lower) & (dj < 0)) | ((qj >= self._at_upper) & (dj > 0))]
