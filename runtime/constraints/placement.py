"""Placement: an object's contact frame on a surface plane, normals opposed (and inside a support polygon);
Level, a frame's height and tilt in a reference frame, the same rows."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from .base import Kinematics
from .polygon import ConvexPolygon
from .surface import SurfaceRelative


class Placement(SurfaceRelative):
    """Contact frame on the surface plane, normals opposed: [height, swing_x, swing_y] = rhs (3 fixed rows);
    with a support `polygon` (vertices in the surface frame) 2 more rows, the contact centre's offset outside
    the polygon (zero inside it: HPP's convex-shape contact), so the object rests *on* the surface, not on
    its plane.

    The swing is the rotation vector θ·(e_z × z)/|e_z × z| that tilts the surface normal e_z onto the object's
    inward normal z; it vanishes only when they are aligned, never for an object lying upside down."""

    dim = 3

    def __init__(
        self,
        name: str,
        object_frame: int,
        surface_frame: int,
        leaf: bool,
        rhs: Sequence[float] | None = None,
        polygon: ConvexPolygon | None = None,
    ):
        self.polygon = polygon
        if polygon is not None:
            self.dim = 5
            if rhs is not None and len(rhs) == 3:
                rhs = (*rhs, 0.0, 0.0)  # the centre inside the polygon: no offset outside it
        super().__init__(name, object_frame, surface_frame, leaf, rhs)

    @staticmethod
    def _swing(z: np.ndarray):
        """(g, dg/ds, dg/dz_z, s) with the swing = g·(-z_y, z_x), g = θ/s, θ = atan2(s, z_z), s = |(z_x, z_y)|."""
        s = float(np.hypot(z[0], z[1]))
        theta = float(np.arctan2(s, z[2]))
        if s < 1e-8:  # g = θ/s → 1/z_z when z_z > 0 (value() handles z_z < 0)
            return 1.0 / max(z[2], 1e-8), 0.0, 0.0, s
        g = theta / s
        # dθ = z_z ds − s dz_z (|z| = 1); dg = (s dθ − θ ds)/s²
        return g, (z[2] * s - theta) / (s * s), -1.0, s

    def value(self, kin: Kinematics) -> np.ndarray:
        m = self._relative(kin)
        z = m.rotation[:, 2]
        if z[2] < 0 and np.hypot(z[0], z[1]) < 1e-8:  # exactly upside down: any tilt axis, angle π
            value = np.array([m.translation[2], np.pi, 0.0])
        else:
            g = self._swing(z)[0]
            value = np.array([m.translation[2], -g * z[1], g * z[0]])
        if self.polygon is None:
            return value
        return np.concatenate([value, self.polygon.outside(m.translation)[0]])

    def jacobian(self, kin: Kinematics) -> np.ndarray:
        return self.value_and_jacobian(kin)[1]

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        m, (dp, _, dz) = self._derivatives(kin)
        z = m.rotation[:, 2]
        g, dg_ds, dg_dzz, s = self._swing(z)
        ds = (z[0] * dz[0] + z[1] * dz[1]) / s if s >= 1e-8 else np.zeros_like(dz[0])
        dg = dg_ds * ds + dg_dzz * dz[2]
        jac = np.vstack([dp[2], -(dg * z[1] + g * dz[1]), dg * z[0] + g * dz[0]])
        if z[2] < 0 and s < 1e-8:
            value = np.array([m.translation[2], np.pi, 0.0])
        else:
            value = np.array([m.translation[2], -g * z[1], g * z[0]])
        if self.polygon is None:
            return value, jac
        offset, d_offset = self.polygon.outside(m.translation)
        return np.concatenate([value, offset]), np.vstack([jac, d_offset @ dp[:2]])


class Level(Placement):
    """A frame's height and tilt in a reference frame (the world): [z, swing_x, swing_y] of its z axis, on the
    rows of `mask`, kept at `rhs` — a foot parallel to the floor at constant height, a waist kept vertical;
    the frame may still slide and turn about the vertical."""

    flip = False

    def __init__(self, name: str, frame: int, reference: int, mask: Sequence[bool], rhs: Sequence[float]):
        self.rows = np.flatnonzero(np.asarray(mask, dtype=bool))
        self.dim = len(self.rows)
        self.polygon = None
        SurfaceRelative.__init__(self, name, frame, reference, False)
        self.rhs = np.asarray(rhs, dtype=float)[self.rows]

    def value(self, kin: Kinematics) -> np.ndarray:
        return super().value(kin)[self.rows]

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        value, jac = super().value_and_jacobian(kin)
        return value[self.rows], jac[self.rows]

    def full_value(self, kin: Kinematics) -> np.ndarray:
        return super().value(kin)
