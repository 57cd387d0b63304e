"""The composite scene: robots, objects and environments merged into one pinocchio model with coal geometry."""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from leafwise.errors import UnknownName

from .collision_pairs import PairReport, apply_policy
from .forest import Forest
from .urdf import load_checked

IDENTITY_POSE = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)


@dataclass(frozen=True)
class ModelSpec:
    """One model of the scene, as the plan file records it (`scene.models`)."""

    name: str
    kind: str  # robot | object | environment
    urdf: str  # absolute path
    srdf: str | None
    root_joint: str  # fixed | freeflyer | planar
    placement: tuple[float, ...] = IDENTITY_POSE  # [x, y, z, qx, qy, qz, qw] of the root in the world
    prefix: str = ""
    # the affordance file's collision-pair overrides: link pairs (unprefixed) never checked, always checked
    disable: tuple[tuple[str, str], ...] = ()
    check: tuple[tuple[str, str], ...] = ()

    def to_json(self) -> dict:
        d = {
            "name": self.name,
            "kind": self.kind,
            "urdf": self.urdf,
            "srdf": self.srdf,
            "root_joint": self.root_joint,
            "placement": list(self.placement),
            "prefix": self.prefix,
        }
        if self.disable or self.check:  # only then: plan files without overrides stay as they were
            d["collisions"] = {
                "disable": [list(p) for p in self.disable],
                "check": [list(p) for p in self.check],
            }
        return d

    @staticmethod
    def from_json(d: dict) -> ModelSpec:
        pairs = d.get("collisions", {})
        return ModelSpec(
            d["name"],
            d["kind"],
            d["urdf"],
            d["srdf"],
            d["root_joint"],
            tuple(d["placement"]),
            d["prefix"],
            tuple(tuple(p) for p in pairs.get("disable", ())),
            tuple(tuple(p) for p in pairs.get("check", ())),
        )


@dataclass(frozen=True)
class FrameSpec:
    """An operational frame the compiler adds: `name` at `pose` [XYZQUAT] in frame `parent` (prefixed name)."""

    name: str
    parent: str
    pose: tuple[float, ...]


def pose_to_se3(pose: Sequence[float]) -> pin.SE3:
    """[x, y, z, qx, qy, qz, qw] → SE3, the quaternion normalised: poses written with 8 digits
    (0.70710678) would otherwise give rotations off orthonormal by 1e-8, which explicit constraints turn into
    1e-9 errors and quaternion conversions into kinks."""
    v = np.asarray(pose, dtype=float).copy()
    v[3:] /= np.linalg.norm(v[3:])
    return pin.XYZQUATToSE3(v)


def se3_to_pose(m: pin.SE3) -> tuple[float, ...]:
    return tuple(float(v) for v in pin.SE3ToXYZQUAT(m))


def _root_joint(kind: str):
    return {"fixed": None, "freeflyer": pin.JointModelFreeFlyer(), "planar": pin.JointModelPlanar()}[kind]


def _load(spec: ModelSpec, package_dirs: Sequence[str], visuals: bool, geometry: bool = True):
    """Load one URDF with its root joint, the self-collision pairs its policy checks (collision_pairs.py)
    and prefixed names: (model, collision, visual, the pairs' report); its visual meshes only when asked
    (they cost most of the loading and only a recording shows them), no geometry at all without
    `geometry` (the kinematics alone)."""
    root = _root_joint(spec.root_joint)
    kwargs = {"package_dirs": list(package_dirs)}
    if root is not None:
        kwargs["root_joint"] = root
        kwargs["root_joint_name"] = "root_joint"
    if not geometry:
        (model,) = load_checked(
            spec.urdf, lambda: pin.buildModelsFromUrdf(spec.urdf, geometry_types=[], **kwargs)
        )
        coll, vis = pin.GeometryModel(), pin.GeometryModel()
        _prefix(model, coll, vis, spec.prefix)
        return model, coll, vis, None
    if visuals:
        model, coll, vis = load_checked(spec.urdf, lambda: pin.buildModelsFromUrdf(spec.urdf, **kwargs), 1)
    else:
        types = [pin.GeometryType.COLLISION]
        build = lambda: pin.buildModelsFromUrdf(spec.urdf, geometry_types=types, **kwargs)  # noqa: E731
        model, coll = load_checked(spec.urdf, build, 1)
        vis = pin.GeometryModel()
    for g in coll.geometryObjects:
        if isinstance(g.geometry, pin.coal.BVHModelBase):
            g.geometry.buildConvexHull(True, "Qt")  # a real hull, see DESIGN facts
            g.geometry = g.geometry.convex
    report = apply_policy(model, coll, spec.srdf, spec.disable, spec.check)
    _prefix(model, coll, vis, spec.prefix)
    return model, coll, vis, report


def _prefix(model, coll, vis, prefix: str) -> None:
    if not prefix:
        return
    for i in range(1, model.njoints):
        model.names[i] = prefix + model.names[i]
    for i in range(len(model.frames)):
        model.frames[i].name = prefix + model.frames[i].name
    for g in coll.geometryObjects:
        g.name = prefix + g.name
    for g in vis.geometryObjects:
        g.name = prefix + g.name


class Scene:
    """A composite model: `model` (pin.Model), `collision` and `visual` (pin.GeometryModel), model ranges.
    `bounds` (joint name → lower, upper coordinates) replace the URDFs' position limits of those joints;
    without `geometry`, the kinematics alone (no collision or visual geometry)."""

    def __init__(
        self,
        specs: Sequence[ModelSpec],
        package_dirs: Sequence[str],
        frames: Sequence[FrameSpec] = (),
        visuals: bool = True,
        bounds: Mapping[str, tuple[Sequence[float], Sequence[float]]] | None = None,
        geometry: bool = True,
    ):
        self.specs = tuple(specs)
        self.package_dirs = tuple(package_dirs)
        model = pin.buildModelFromXML('<robot name="world"><link name="world"/></robot>')
        coll, vis = pin.GeometryModel(), pin.GeometryModel()
        self.geometry_owner: dict[str, str] = {}  # geometry name -> model name
        self.pairs: dict[str, PairReport] = {}  # model name -> its self-collision pairs (with geometry)
        for spec in self.specs:
            m, c, v, report = _load(spec, package_dirs, visuals, geometry)
            if report is not None:
                self.pairs[spec.name] = report
            for g in c.geometryObjects:
                self.geometry_owner[g.name] = spec.name
            placement = pose_to_se3(spec.placement) if spec.root_joint == "fixed" else pin.SE3.Identity()
            previous = model
            model, coll = pin.appendModel(previous, m, coll, c, 0, placement)
            _, vis = pin.appendModel(previous, m, vis, v, 0, placement)
        self.model, self.collision, self.visual = model, coll, vis
        self._forest: Forest | None = None
        for f in frames:
            self.add_frame(f)
        if bounds:
            lower, upper = self.model.lowerPositionLimit.copy(), self.model.upperPositionLimit.copy()
            for name, (lo, hi) in bounds.items():
                j = self.model.joints[self.joint_id(name)]
                lower[j.idx_q : j.idx_q + j.nq], upper[j.idx_q : j.idx_q + j.nq] = lo, hi
            self.model.lowerPositionLimit, self.model.upperPositionLimit = lower, upper

    @property
    def forest(self) -> Forest:
        """The model's kinematics tree by tree (forest.py), made at the first use, after every frame is added;
        a consumer takes its own Datas with `forest.data()`. No Data of the composite model is made: its size
        grows as nv³."""
        if self._forest is None:
            self._forest = Forest(self.model)
        return self._forest

    # -- construction helpers ------------------------------------------------------------------------------
    def add_frame(self, f: FrameSpec) -> int:
        parent = self.frame_id(f.parent)
        pf = self.model.frames[parent]
        placement = pf.placement * pose_to_se3(f.pose)
        self._forest = None  # made again with the new frame
        return self.model.addFrame(
            pin.Frame(f.name, pf.parentJoint, parent, placement, pin.FrameType.OP_FRAME)
        )

    def frame_id(self, name: str) -> int:
        fid = self.model.getFrameId(name)
        if fid >= self.model.nframes:  # pinocchio returns nframes for unknown names
            raise UnknownName("frame", name)
        return fid

    def joint_id(self, name: str) -> int:
        jid = self.model.getJointId(name)
        if jid >= self.model.njoints:
            raise UnknownName("joint", name)
        return jid

    # -- queries -------------------------------------------------------------------------------------------
    def joints(self) -> list[tuple[str, int, int, int]]:
        """(name, idx_q, nq, idx_v) for every joint but the universe, in configuration order."""
        m = self.model
        return [
            (m.names[j], m.joints[j].idx_q, m.joints[j].nq, m.joints[j].idx_v) for j in range(1, m.njoints)
        ]

    def owner_kind(self, joint_name: str) -> str | None:
        """robot | object | environment: the kind of the model a (prefixed) joint belongs to."""
        return next((s.kind for s in self.specs if s.prefix and joint_name.startswith(s.prefix)), None)

    def neutral(self) -> np.ndarray:
        return pin.neutral(self.model)
