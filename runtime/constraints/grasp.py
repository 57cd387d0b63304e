"""Relative pose (a grasp, a pregrasp): frame b at a target pose in frame a, on some of the six rows."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from .base import Constraint, Kinematics


class RelativePose(Constraint):
    """log6(target⁻¹ · a⁻¹ · b) on the rows of `mask`: frame b at pose `target` in frame a (grasp, pregrasp)."""

    def __init__(
        self, name: str, frame_a: int, frame_b: int, target: pin.SE3, mask: Sequence[bool], leaf: bool = False
    ):
        self.rows = np.flatnonzero(np.asarray(mask, dtype=bool))
        self.dim = len(self.rows)
        super().__init__(name, leaf)
        self.frame_a, self.frame_b, self.target_inv = frame_a, frame_b, target.inverse()

    def _relative(self, kin: Kinematics) -> pin.SE3:
        return kin.placement(self.frame_a).actInv(kin.placement(self.frame_b))

    def value(self, kin: Kinematics) -> np.ndarray:
        return pin.log6(self.target_inv * self._relative(kin)).vector[self.rows]

    def jacobian(self, kin: Kinematics) -> np.ndarray:
        return self.value_and_jacobian(kin)[1]

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        m = self._relative(kin)
        err = self.target_inv * m
        jb = kin.local_jacobian(self.frame_b)
        ja = kin.local_jacobian(self.frame_a)
        body = jb - m.inverse().action @ ja  # (6, nv) body velocity of a⁻¹·b
        return pin.log6(err).vector[self.rows], (pin.Jlog6(err) @ body)[self.rows]
