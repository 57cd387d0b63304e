"""What a placement and its complement share: the pose of an object's contact frame in a surface frame and
its derivatives, computed once per configuration for both."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from .base import Constraint, Kinematics

FLIP = pin.SE3(pin.utils.rotate("x", np.pi), np.zeros(3))  # turns an outward contact normal inward


def _rotation_derivatives(r: np.ndarray, jac: np.ndarray):
    """d(position), d(x axis), d(z axis) of a frame of rotation r, from its body Jacobian; each (3, nv)."""
    jv, jw = jac[:3], jac[3:]
    dp = r @ jv
    dx = r[:, 1:2] * jw[2] - r[:, 2:3] * jw[1]
    dz = r[:, 0:1] * jw[1] - r[:, 1:2] * jw[0]
    return dp, dx, dz


class SurfaceRelative(Constraint):
    """Pose of an object's contact frame (normal flipped inward unless `flip` is off) in a surface frame."""

    flip = True

    def __init__(
        self, name: str, object_frame: int, surface_frame: int, leaf: bool, rhs: Sequence[float] | None = None
    ):
        super().__init__(name, leaf, rhs)
        self.object_frame, self.surface_frame = object_frame, surface_frame
        self._flip = FLIP if self.flip else pin.SE3.Identity()

    def _relative(self, kin: Kinematics) -> pin.SE3:
        return kin.placement(self.surface_frame).actInv(kin.placement(self.object_frame) * self._flip)

    def _derivatives(self, kin: Kinematics):
        key = ("surface", self.object_frame, self.surface_frame, self.flip)
        if key not in kin.memo:
            kin.memo[key] = self._compute_derivatives(kin)
        return kin.memo[key]

    def _compute_derivatives(self, kin: Kinematics):
        m = self._relative(kin)
        jo = kin.local_jacobian(self.object_frame)
        js = kin.local_jacobian(self.surface_frame)
        o_in_s = kin.placement(self.surface_frame).actInv(kin.placement(self.object_frame))
        body = self._flip.inverse().action @ (jo - o_in_s.inverse().action @ js)  # (6, nv)
        return m, _rotation_derivatives(m.rotation, body)
