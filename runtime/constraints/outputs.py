"""Writing a constraint set's explicit outputs (explicit.py's forms) into a configuration, and their part in
the Newton variables' Jacobian. Constant outputs depend on the right-hand side alone: written once per
right-hand side (every step of a path shares one) and kept."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .base import Kinematics
from .bounds import JointBounds
from .explicit import ExplicitForm


class ExplicitOutputs:
    """The forms of a set, constant ones first; `refused`: (reason, form) of the last output not written."""

    def __init__(self, kin: Kinematics, forms: Sequence[ExplicitForm], bounds: JointBounds):
        self.kin, self.bounds = kin, bounds
        self.constant = [f for f in forms if f.constant]
        self.moving = [f for f in forms if not f.constant]
        self._constant_rhs = [i for f in self.constant for i in f.indices]  # what their outputs depend on
        self._constant_q = np.array(
            sorted(i for f in self.constant for i in range(f.q_slice.start, f.q_slice.stop)), dtype=int
        )
        self._constant_key: bytes | None = None
        self._constant_out: np.ndarray | None = None
        # (reason, form) when the constant outputs cannot be written
        self._constant_refused: tuple | None = None
        self.refused: tuple | None = None
        self.outputs_v = np.array(
            sorted(v for f in forms for v in range(f.v_slice.start, f.v_slice.stop)), dtype=int
        )

    def apply(self, q: np.ndarray, rhs) -> np.ndarray | None:
        """q with every output written, None when one leaves its joint's bounds or its leaf."""
        if self.constant:
            key = b"".join(rhs[i].tobytes() for i in self._constant_rhs)
            if key != self._constant_key:
                self._constant_key = key
                written = self.write(q, rhs, self.constant)
                self._constant_out = None if written is None else q[self._constant_q].copy()
                self._constant_refused = None if written is not None else self.refused
            if self._constant_out is None:
                self.refused = self._constant_refused
                return None
            q[self._constant_q] = self._constant_out
        return self.write(q, rhs, self.moving)

    def write(self, q: np.ndarray, rhs, forms) -> np.ndarray | None:
        """q with the outputs of `forms` written (forward kinematics before each round of pose forms)."""
        current = None
        for f in forms:
            if not f.on_leaf(rhs):
                self.refused = ("leaf", f)  # a resting spot off its polygon
                return None
            if f.kind == "pose" and f.round != current:
                self.kin.update(q, jacobians=False)
                current = f.round
            f.apply(q, self.kin, rhs)
            if self.bounds.beyond(q, f.q_slice):
                self.refused = ("bounds", f)  # an output beyond its joint's bounds
                return None
        return q

    def reduce(self, jac: np.ndarray, rhs: Sequence[np.ndarray]) -> None:
        """The implicit constraints' Jacobian (at the kinematics' configuration) reduced to the Newton
        variables, in place: the moving outputs' dependence added by the chain rule, the outputs' columns zero."""
        for f in self.moving:
            jac += jac[:, f.v_slice] @ f.jacobian(self.kin, rhs)
        jac[:, self.outputs_v] = 0.0
