"""Centre of mass: a robot's (the subtree of a root joint) in a frame, a humanoid's quasi-static balance."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from .base import Constraint, Kinematics


class CenterOfMass(Constraint):
    """A robot's centre of mass (the subtree of `root_joint`) in `frame` (0: the world), on the rows of `mask`
    (x, y, z): a humanoid's quasi-static balance (thesis §3.2) keeps it over the support foot."""

    def __init__(
        self,
        name: str,
        model: pin.Model,
        root_joint: int,
        frame: int,
        mask: Sequence[bool],
        rhs: Sequence[float] | None = None,
    ):
        self.rows = np.flatnonzero(np.asarray(mask, dtype=bool))
        self.dim = len(self.rows)
        super().__init__(name, False, rhs)
        self.model, self.root_joint, self.frame = model, root_joint, frame

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        c, jc = kin.data.subtree_com(self.root_joint)  # (3,) [m] and (3, nv), in the world
        if self.frame == 0:
            return c[self.rows].copy(), jc[self.rows]
        f = kin.placement(self.frame)
        p = f.rotation.T @ (c - f.translation)  # (3,) the centre of mass in the frame [m]
        jf = kin.local_jacobian(self.frame)  # (6, nv)
        jac = f.rotation.T @ jc - jf[:3] + pin.skew(p) @ jf[3:]
        return p[self.rows], jac[self.rows]

    def value(self, kin: Kinematics) -> np.ndarray:
        return self.value_and_jacobian(kin)[0]

    def jacobian(self, kin: Kinematics) -> np.ndarray:
        return self.value_and_jacobian(kin)[1]
