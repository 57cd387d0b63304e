"""Explicit constraints: coordinates computed, not searched for.

A set of constraints often fixes some joints outright: a locked joint holds its value; an object resting on
a surface (its placement and placement complement together, 6 rows) has its root pose fixed in the surface
frame; an object in a full grasp (6 rows, or a partial grasp and its complement) has its root pose fixed in
the gripper frame. Such a group is *explicit* (HPP's explicit constraints, Mirabel & Lamiraux 2018): the
output joint is a function of the input joints, out = parent(q) · C(rhs). The projector writes the outputs
and runs Newton only on the other constraints, over the other coordinates, with the chain rule through the
outputs that move with the Newton variables (a held object). Along a transit or transfer path every
constraint is usually explicit, and projection is one forward kinematics pass instead of Newton iterations.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from .base import Constraint, Kinematics
from .complement import PlacementComplement
from .grasp import RelativePose
from .locked import LockedJoint
from .placement import Placement
from .surface import FLIP


@dataclass
class ExplicitForm:
    """Constraints `indices` (of the set) that fix joint `joint` (its q and v slices).

    `kind` is "locked" (the joint's value is the rhs) or "pose" (a free-flyer root at parent_frame · C(rhs)).
    `inputs` are the tangent indices the parent frame moves with."""

    indices: tuple[int, ...]
    kind: str
    joint: int
    q_slice: slice
    v_slice: slice
    parent_frame: int = 0
    inputs: frozenset = frozenset()
    offset: object = None  # rhs parts → C (pose forms)
    valid: object = None  # rhs parts → whether the output satisfies the group (a resting spot on its polygon)
    constant: bool = False  # depends on no Newton variable (decided by the set)
    round: int = 0  # forms of round k read outputs of rounds < k (forward kinematics in between)
    _c_key: bytes | None = None  # C and validity of the last rhs (the same all along a path)
    _c: object = None
    _valid: bool = True

    def c(self, rhs: Sequence[np.ndarray]) -> pin.SE3:
        self._read(rhs)
        return self._c

    def on_leaf(self, rhs: Sequence[np.ndarray]) -> bool:
        """Whether the rhs is a leaf the group can hold (a pose form's resting spot on its polygon)."""
        if self.valid is None:
            return True
        self._read(rhs)
        return self._valid

    def _read(self, rhs: Sequence[np.ndarray]) -> None:
        key = b"".join(rhs[i].tobytes() for i in self.indices)
        if key != self._c_key:
            parts = [rhs[i] for i in self.indices]
            self._c_key, self._c = key, self.offset(parts)
            self._valid = self.valid is None or self.valid(parts)

    def apply(self, q: np.ndarray, kin: Kinematics, rhs: Sequence[np.ndarray]) -> None:
        """Write the output coordinates into q; kin holds forward kinematics at q for the parent frame."""
        if self.kind == "locked":
            value = float(rhs[self.indices[0]][0])
            if self.q_slice.stop - self.q_slice.start == 2:
                q[self.q_slice] = (np.cos(value), np.sin(value))
            else:
                q[self.q_slice] = value
            return
        root = self.parent_pose(kin) * self.c(rhs)
        xyzquat = pin.SE3ToXYZQUAT(root)
        if xyzquat[6] < 0:
            xyzquat[3:] = -xyzquat[3:]
        q[self.q_slice] = xyzquat

    def parent_pose(self, kin: Kinematics) -> pin.SE3:
        return kin.placement(self.parent_frame)

    def jacobian(self, kin: Kinematics, rhs: Sequence[np.ndarray]) -> np.ndarray:
        """d(output)/dq (6, nv): the root's body velocity, Ad(C⁻¹) times the parent frame's body velocity."""
        if not self.inputs:
            return np.zeros((6, kin.model.nv))
        return self.c(rhs).inverse().action @ kin.local_jacobian(self.parent_frame)


def _free_root(model: pin.Model, frame: int) -> int | None:
    """The joint carrying `frame` when it is a free-flyer attached to the world (a free object), else None."""
    j = model.frames[frame].parentJoint
    if j and model.parents[j] == 0 and model.joints[j].shortname() == "JointModelFreeFlyer":
        return j
    return None


def _support_inputs(model: pin.Model, frame: int) -> frozenset:
    j = model.frames[frame].parentJoint
    out = set()
    for k in model.supports[j][1:]:
        joint = model.joints[k]
        out.update(range(joint.idx_v, joint.idx_v + joint.nv))
    return frozenset(out)


def surface_offset(frame_offset: pin.SE3):
    """C(placement rhs, complement rhs): the root in the surface frame, from [height, swing_x, swing_y] and
    [x, y, yaw] (see Placement and PlacementComplement), frame_offset the contact frame in the root."""
    tail = FLIP.inverse() * frame_offset.inverse()

    def offset(parts) -> pin.SE3:
        placement, (x, y, yaw) = parts
        height, sx, sy = placement[:3]  # rows beyond: the offset outside the polygon, zero when valid
        swing = pin.exp3(np.array([sx, sy, 0.0]))
        # turn about the tilted normal so that the x axis, seen from above, points at yaw
        (a, b), (c, d) = swing[:2, :2]
        cy, sy_ = np.cos(yaw), np.sin(yaw)
        sign = 1.0 if a * d - b * c > 0 else -1.0  # cos(tilt): negative for a box tilted beyond 90 deg
        psi = np.arctan2(sign * (a * sy_ - c * cy), sign * (d * cy - b * sy_))  # the block's inverse applied
        rotation = swing @ pin.utils.rotate("z", psi)
        return pin.SE3(rotation, np.array([x, y, height])) * tail

    return offset


ON_POLYGON_TOL = 1e-5  # [m] a resting spot's distance outside its polygon (the projector's tolerance)


def _on_polygon(polygon):
    """Whether the rhs parts (placement, complement) put the contact centre on the polygon."""

    def valid(parts) -> bool:
        return polygon.distance_outside(parts[1]) <= ON_POLYGON_TOL

    return valid


def grasp_offset(target: pin.SE3, rows: Sequence[np.ndarray], frame_offset: pin.SE3, object_is_b: bool):
    """C(grasp rhs parts): the root in the other frame, from log6(target⁻¹ · a⁻¹ · b) = v (rows merged)."""

    def offset(parts) -> pin.SE3:
        v = np.zeros(6)
        for r, part in zip(rows, parts, strict=True):
            v[r] = part
        relative = target * pin.exp6(pin.Motion(v))  # b in a
        return (relative if object_is_b else relative.inverse()) * frame_offset.inverse()

    return offset


def _joint_form(model: pin.Model, i, kind: str, joint: int, **kw) -> ExplicitForm:
    """The form of constraints `i` (an index or a tuple of them) whose output is joint `joint`."""
    j = model.joints[joint]
    return ExplicitForm(
        (i,) if isinstance(i, int) else i,
        kind,
        joint,
        slice(j.idx_q, j.idx_q + j.nq),
        slice(j.idx_v, j.idx_v + j.nv),
        **kw,
    )


def _locked_forms(model: pin.Model, constraints: Sequence[Constraint]) -> list[ExplicitForm]:
    out = []
    for i, c in enumerate(constraints):
        if type(c) is LockedJoint:
            joint = next(k for k in range(1, model.njoints) if model.joints[k].idx_q == c.idx_q)
            out.append(_joint_form(model, i, "locked", joint))
    return out


def _placement_forms(model: pin.Model, constraints: Sequence[Constraint]) -> list[ExplicitForm]:
    """A free object's root from its placement and complement on one surface (not one of its own)."""
    placements = {}
    for i, c in enumerate(constraints):
        if type(c) in (Placement, PlacementComplement):
            placements.setdefault((c.object_frame, c.surface_frame), {})[type(c)] = i
    out = []
    for (obj_frame, surf_frame), found in placements.items():
        root = _free_root(model, obj_frame)
        if len(found) < 2 or root is None or model.frames[surf_frame].parentJoint == root:
            continue
        polygon = constraints[found[Placement]].polygon
        out.append(
            _joint_form(
                model,
                (found[Placement], found[PlacementComplement]),
                "pose",
                root,
                parent_frame=surf_frame,
                inputs=_support_inputs(model, surf_frame),
                offset=surface_offset(model.frames[obj_frame].placement),
                valid=None if polygon is None else _on_polygon(polygon),
            )
        )
    return out


def _grasp_forms(model: pin.Model, constraints: Sequence[Constraint]) -> list[ExplicitForm]:
    """A free object's root from relative poses on all six rows between one pair of frames (the object's
    frame b, else a)."""
    grasps = {}
    for i, c in enumerate(constraints):
        if type(c) is RelativePose:
            grasps.setdefault((c.frame_a, c.frame_b, tuple(c.target_inv.homogeneous.ravel())), []).append(i)
    out = []
    for (fa, fb, _), indices in grasps.items():
        rows = [constraints[i].rows for i in indices]
        if sorted(np.concatenate(rows).tolist()) != list(range(6)):
            continue  # not all six rows: the object keeps some freedom
        for object_frame, other, object_is_b in ((fb, fa, True), (fa, fb, False)):
            root = _free_root(model, object_frame)
            if root is None or model.frames[other].parentJoint == root:
                continue
            target = constraints[indices[0]].target_inv.inverse()
            offset = grasp_offset(target, rows, model.frames[object_frame].placement, object_is_b)
            inputs = _support_inputs(model, other)
            out.append(
                _joint_form(
                    model, tuple(indices), "pose", root, parent_frame=other, inputs=inputs, offset=offset
                )
            )
            break
    return out


def _candidates(model: pin.Model, constraints: Sequence[Constraint]) -> list[ExplicitForm]:
    """Every group that could be explicit, locked joints and placements first (their inputs rarely move)."""
    return (
        _locked_forms(model, constraints)
        + _placement_forms(model, constraints)
        + _grasp_forms(model, constraints)
    )


def explicit_forms(model: pin.Model, constraints: Sequence[Constraint]) -> list[ExplicitForm]:
    """The explicit groups of a set, each output joint fixed by one group, in the order to apply them.

    Forms whose inputs are all outputs of constant forms (or none) are constant, applied in rounds, each
    reading the outputs of the rounds before it (an object resting in a drawer whose joint is locked). The
    others move with the Newton variables and are applied last; one that reads the output of another moving
    form (a chain) is left implicit."""
    chosen: list[ExplicitForm] = []
    for form in _candidates(model, constraints):
        own = set(range(form.v_slice.start, form.v_slice.stop))
        if all(f.joint != form.joint for f in chosen) and not form.inputs & own:
            chosen.append(form)
    while True:
        outputs = {f.joint: frozenset(range(f.v_slice.start, f.v_slice.stop)) for f in chosen}
        rounds: dict[int, int] = {}
        constant_v: set[int] = set()
        changed = True
        while changed:  # fixpoint: constant when every input is an output of a constant form
            changed = False
            for f in chosen:
                if f.joint not in rounds and f.inputs <= constant_v:
                    deps = [r for j, r in rounds.items() if f.inputs & outputs[j]]
                    rounds[f.joint] = 1 + max(deps, default=-1)
                    constant_v |= outputs[f.joint]
                    changed = True
        moving = [f for f in chosen if f.joint not in rounds]
        moving_v = set().union(*(outputs[f.joint] for f in moving))
        chained = [f for f in moving if f.inputs & moving_v]
        if not chained:
            break
        chosen.remove(chained[-1])
    last = max(rounds.values(), default=-1) + 1
    for f in chosen:
        f.constant = f.joint in rounds
        f.round = rounds.get(f.joint, last)
    return sorted(chosen, key=lambda f: f.round)
