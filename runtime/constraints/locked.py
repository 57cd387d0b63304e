"""Locked joint: a 1-dof joint's value kept (an articulated object's joint while nothing holds it, or a
robot joint the task locks)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from leafwise.errors import ModelError

from .base import Constraint, Kinematics


class LockedJoint(Constraint):
    """A joint's value kept: 1-dof revolute/prismatic, or the angle of a continuous joint. Leaf-parameterised
    (an articulated object's joint while nothing holds it) or, with leaf=False, fixed at `rhs` (a robot
    joint the task locks)."""

    def __init__(self, name: str, model: pin.Model, joint: int, leaf: bool = True):
        j = model.joints[joint]
        self.idx_q, self.idx_v, self.nq = j.idx_q, j.idx_v, j.nq
        if j.nv != 1 or j.nq not in (1, 2):
            raise ModelError(f"joint {model.names[joint]!r}: only 1-dof joints can be locked")
        self.dim = 1
        if self.nq == 2:
            self.angular_rows = (0,)
        super().__init__(name, leaf=leaf)
        self.nv = model.nv

    @property
    def locked_q(self) -> slice | None:
        return None if self.leaf else slice(self.idx_q, self.idx_q + self.nq)

    def value(self, kin: Kinematics) -> np.ndarray:
        q = kin.q
        if self.nq == 2:
            return np.array([np.arctan2(q[self.idx_q + 1], q[self.idx_q])])
        return q[self.idx_q : self.idx_q + 1].copy()

    def jacobian(self, kin: Kinematics) -> np.ndarray:
        jac = np.zeros((1, self.nv))
        jac[0, self.idx_v] = 1.0
        return jac
