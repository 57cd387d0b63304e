"""Numerical constraints f(q) = rhs with analytic Jacobians: relative pose (grasp), placement, locked joint."""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence

import numpy as np
import pinocchio as pin

from leafwise.errors import ModelError

from .polygon import ConvexPolygon

FLIP = pin.SE3(pin.utils.rotate("x", np.pi), np.zeros(3))  # turns an outward contact normal inward


class Kinematics:
    """Forward kinematics and frame Jacobians of one configuration, computed once for every constraint."""

    def __init__(self, model: pin.Model):
        self.model = model
        self.data = model.createData()
        self.q: np.ndarray | None = None
        self._jacobians = False
        self.memo: dict = {}

    def update(self, q: np.ndarray, jacobians: bool) -> None:
        if jacobians:
            pin.computeJointJacobians(self.model, self.data, q)  # also forward kinematics
        else:
            pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        self.q, self._jacobians = q, jacobians
        self.memo: dict = {}  # results shared by constraints at this configuration (a placement and its complement)

    def placement(self, frame: int) -> pin.SE3:
        return self.data.oMf[frame]

    def local_jacobian(self, frame: int) -> np.ndarray:
        """Body Jacobian (6, nv) of `frame`: [linear; angular] velocity in the frame itself."""
        return pin.getFrameJacobian(self.model, self.data, frame, pin.LOCAL)


class Constraint(ABC):
    """f(q) of `dim` rows. Fixed constraints hold `rhs`; leaf-parameterised ones read it from a configuration."""

    name: str
    dim: int
    leaf: bool = False
    angular_rows: tuple[int, ...] = ()  # rows compared modulo 2*pi

    def __init__(self, name: str, leaf: bool = False, rhs: Sequence[float] | None = None):
        self.name = name
        self.leaf = leaf
        self.rhs = np.zeros(self.dim) if rhs is None else np.asarray(rhs, dtype=float)

    @abstractmethod
    def value(self, kin: Kinematics) -> np.ndarray:
        """f(q), shape (dim,)."""

    @abstractmethod
    def jacobian(self, kin: Kinematics) -> np.ndarray:
        """df/dq on the tangent space, shape (dim, nv)."""

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        """Both at once; subclasses share the work between them."""
        return self.value(kin), self.jacobian(kin)

    def error(self, value: np.ndarray, rhs: np.ndarray) -> np.ndarray:
        e = value - rhs
        for r in self.angular_rows:
            e[r] = (e[r] + np.pi) % (2 * np.pi) - np.pi
        return e

    def __repr__(self) -> str:
        return f"{type(self).__name__}({self.name!r}{', leaf' if self.leaf else ''})"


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


def _rotation_derivatives(r: np.ndarray, jac: np.ndarray):
    """d(position), d(x axis), d(z axis) of a frame of rotation r, from its body Jacobian; each (3, nv)."""
    jv, jw = jac[:3], jac[3:]
    dp = r @ jv
    dx = r[:, 1:2] * jw[2] - r[:, 2:3] * jw[1]
    dz = r[:, 0:1] * jw[1] - r[:, 1:2] * jw[0]
    return dp, dx, dz


class _SurfaceRelative(Constraint):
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


class Placement(_SurfaceRelative):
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
        _SurfaceRelative.__init__(self, name, frame, reference, False)
        self.rhs = np.asarray(rhs, dtype=float)[self.rows]

    def value(self, kin: Kinematics) -> np.ndarray:
        return super().value(kin)[self.rows]

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        value, jac = super().value_and_jacobian(kin)
        return value[self.rows], jac[self.rows]

    def full_value(self, kin: Kinematics) -> np.ndarray:
        return super().value(kin)


class PlacementComplement(_SurfaceRelative):
    """Where on the surface the object rests: [x, y, yaw] in the surface frame (3 leaf-parameterised rows)."""

    dim = 3
    angular_rows = (2,)

    def __init__(self, name: str, object_frame: int, surface_frame: int):
        super().__init__(name, object_frame, surface_frame, leaf=True)

    def value(self, kin: Kinematics) -> np.ndarray:
        m = self._relative(kin)
        r = m.rotation
        return np.array([m.translation[0], m.translation[1], np.arctan2(r[1, 0], r[0, 0])])

    def jacobian(self, kin: Kinematics) -> np.ndarray:
        return self.value_and_jacobian(kin)[1]

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        m, (dp, dx, _) = self._derivatives(kin)
        r = m.rotation
        n2 = r[0, 0] ** 2 + r[1, 0] ** 2
        dyaw = (r[0, 0] * dx[1] - r[1, 0] * dx[0]) / n2
        value = np.array([m.translation[0], m.translation[1], np.arctan2(r[1, 0], r[0, 0])])
        return value, np.vstack([dp[0], dp[1], dyaw])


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

    def value(self, kin: Kinematics) -> np.ndarray:
        q = kin.q
        if self.nq == 2:
            return np.array([np.arctan2(q[self.idx_q + 1], q[self.idx_q])])
        return q[self.idx_q : self.idx_q + 1].copy()

    def jacobian(self, kin: Kinematics) -> np.ndarray:
        jac = np.zeros((1, self.nv))
        jac[0, self.idx_v] = 1.0
        return jac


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
        jc = pin.jacobianSubtreeCenterOfMass(self.model, kin.data, kin.q, self.root_joint)  # (3, nv) world
        c = kin.data.com[self.root_joint]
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
