"""The resolved task: names checked against affordances and models, everything the graph builder needs."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from leafwise.runtime.model.scene import FrameSpec, ModelSpec
from leafwise.runtime.search.problem import PlannerSettings

from .errors import Span


@dataclass(frozen=True)
class GripperInfo:
    name: str  # "ur5.gripper"
    robot: str
    frame: str  # the operational frame the compiler adds
    parent_frame: str  # prefixed URDF frame the gripper is attached to
    pose: tuple[float, ...]  # [XYZQUAT] in parent_frame
    clearance: float  # [m]
    contact_geometries: tuple[str, ...]  # may touch what the gripper holds


@dataclass(frozen=True)
class HandleInfo:
    name: str  # "box.top"
    object: str
    frame: str
    parent_frame: str
    pose: tuple[float, ...]
    clearance: float  # [m]
    approach: tuple[float, float, float]  # unit, in the handle frame
    mask: tuple[bool, ...]  # 6 rows: translation xyz, rotation xyz
    offset: float = 0.0  # [m] gripper held this far before the handle along the approach


@dataclass(frozen=True)
class SurfaceInfo:
    name: str  # "table.top"
    owner: str  # the model it belongs to
    frame: str  # operational frame: origin at the polygon's centroid, z the outward normal
    geometries: tuple[str, ...]  # geometries of the link carrying the surface
    polygon: tuple[tuple[float, float], ...]  # vertices in the surface frame's xy plane [m]


@dataclass(frozen=True)
class ObjectInfo:
    name: str
    articulated: bool  # bolted to the world (door, drawer) rather than free-flying
    joints: tuple[str, ...]  # prefixed names of the joints a state locks when the object is not held
    geometries: tuple[str, ...]
    contact: SurfaceInfo | None  # the object's face that rests on a surface (free-flying objects)
    surfaces: tuple[SurfaceInfo, ...]  # where it may rest while not held: the scene's first, then the goal's

    def surface(self, name: str) -> SurfaceInfo:
        return next(s for s in self.surfaces if s.name == name)


@dataclass(frozen=True)
class Weight:
    value: float
    span: Span | None = None


@dataclass(frozen=True)
class GraphSpec:
    """Input of the graph builder."""

    grippers: tuple[GripperInfo, ...]
    handles: tuple[HandleInfo, ...]
    objects: tuple[ObjectInfo, ...]
    allowed: tuple[tuple[str, str], ...]  # (gripper, handle) pairs the rules allow, in declaration order
    kind_weights: dict[str, Weight] = field(default_factory=dict)  # transit | transfer | grasp | release
    edge_weights: dict[str, Weight] = field(default_factory=dict)  # by transition name


@dataclass(frozen=True, eq=False)
class ResolvedTask:
    path: str
    text: str
    models: tuple[ModelSpec, ...]
    frames: tuple[FrameSpec, ...]
    package_dirs: tuple[str, ...]
    graph: GraphSpec
    q_start: np.ndarray
    goal_template: np.ndarray
    goal_free: np.ndarray  # bool (nq,)
    settings: PlannerSettings
    scene: object  # runtime.scene.Scene built for resolution, reused by the compiler
    start_rests: dict[str, str] = field(default_factory=dict)  # free-flying object -> surface at the start
    goal_rests: dict[str, str] = field(default_factory=dict)  # ... and at the goal
    global_constraints: tuple = ()  # runtime constraints that hold in every state (robot-wide)
    summary: str = ""
