"""Affordance file models: what a robot, object or environment offers: grippers, handles, surfaces."""

from __future__ import annotations

import json
import math
from typing import Annotated, Literal

import numpy as np
from pydantic import (
    AfterValidator,
    BaseModel,
    BeforeValidator,
    ConfigDict,
    Field,
    TypeAdapter,
    field_validator,
    model_validator,
)
from pydantic_core import PydanticCustomError

from ..language import MAX_LENGTH

IDENTITY: tuple[float, ...] = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)  # [x, y, z, qx, qy, qz, qw]
QUATERNION_TOLERANCE = 1e-3  # accepted |‖q‖ - 1| before normalising
PLANARITY_TOLERANCE = 1e-6  # accepted distance to the polygon's plane, relative to the polygon's size


def _normalised_pose(pose: tuple[float, ...]) -> tuple[float, ...]:
    # sqrt of the sum, not hypot: hypot differs in the last bit, and grasp poses are written to plan files
    norm = math.sqrt(sum(c * c for c in pose[3:]))
    if not 0.0 < norm < math.inf:
        norm = math.hypot(*pose[3:])  # the squares under- or overflowed: the true norm, for the message
    if abs(norm - 1.0) > QUATERNION_TOLERANCE:
        raise ValueError(f"quaternion is not normalised (norm {norm:.6g})")
    return tuple(pose[:3]) + tuple(c / norm for c in pose[3:])


def _unit_direction(vector: tuple[float, float, float]) -> tuple[float, float, float]:
    norm = math.hypot(*vector)
    if norm < 1e-9:
        raise ValueError("direction must not be zero")
    return tuple(c / norm for c in vector)


def _not_a_boolean(value):
    """YAML's `true` and `false` are no numbers (pydantic would read `clearance: true` as 1 m)."""
    if isinstance(value, bool):
        raise PydanticCustomError("bool_number", "should be a number, got {given}", {"given": value})
    return value


NotBool = BeforeValidator(_not_a_boolean)
Finite = Annotated[float, Field(allow_inf_nan=False), NotBool]  # `.nan`, `.inf`, `1e400`: an error
# [m] a coordinate: finite and within MAX_LENGTH (1e308 m overflows the geometry's squares)
Length = Annotated[float, Field(allow_inf_nan=False, ge=-MAX_LENGTH, le=MAX_LENGTH), NotBool]
Pose = Annotated[
    tuple[Length, Length, Length, Finite, Finite, Finite, Finite],
    AfterValidator(_normalised_pose),
    Field(description="[x, y, z, qx, qy, qz, qw]: translation [m] then unit quaternion (pinocchio XYZQUAT)"),
]
Direction = Annotated[tuple[Finite, Finite, Finite], AfterValidator(_unit_direction)]


def _some_row(mask: tuple[bool, ...]) -> tuple[bool, ...]:
    if not any(mask):
        raise ValueError("no row of the mask is true, so the grasp constrains nothing")
    return mask


# constrained rows: translation x y z, rotation x y z; one at least (a ball held by its centre: the first three)
Mask = Annotated[tuple[bool, bool, bool, bool, bool, bool], AfterValidator(_some_row)]
Point = tuple[Length, Length, Length]  # [m]
Name = Annotated[str, Field(pattern=r"^[A-Za-z_][A-Za-z0-9_\-]*$", description="an identifier")]
Clearance = Annotated[
    float,
    Field(
        ge=0.0, le=MAX_LENGTH, allow_inf_nan=False, description="[m] distance kept at pregrasp or preplace"
    ),
    NotBool,
]

_FROZEN = ConfigDict(extra="forbid", frozen=True)


class Gripper(BaseModel):
    """A frame of a robot that can hold a handle: gripper frame == handle frame when grasped."""

    model_config = _FROZEN

    name: Name
    frame: str = Field(description="link or frame of the robot's URDF the gripper is fixed to")
    pose: Pose = Field(default=IDENTITY, description="gripper frame in `frame`")
    clearance: Clearance = 0.0
    contact_links: tuple[str, ...] = Field(default=(), description="links allowed to touch what is held")


class Handle(BaseModel):
    """A frame of an object a gripper can hold, with the direction the gripper comes from."""

    model_config = _FROZEN

    name: Name
    frame: str = Field(description="link or frame of the object's URDF the handle is fixed to")
    pose: Pose = Field(default=IDENTITY, description="handle frame in `frame`")
    clearance: Clearance = 0.0
    approach: Direction = Field(
        description="unit direction, in the handle frame, the gripper moves along to grasp"
    )
    mask: Mask = Field(default=(True,) * 6, description="constrained rows: translation xyz, rotation xyz")
    offset: Length = Field(
        default=0.0, description="[m] gripper held this far before the handle along approach"
    )


class ContactSurface(BaseModel):
    """A planar convex polygon on a link; the vertex order gives its outward normal (right-hand rule). Its
    frame has the link's axes turned onto the face (x the link's x projected), whatever its first vertex."""

    model_config = _FROZEN

    name: Name
    link: str = Field(description="link of the URDF the polygon is expressed in")
    polygon: tuple[Point, ...] = Field(
        description="(n >= 3, 3) vertices [m], counter-clockwise seen from outside"
    )

    @field_validator("polygon")
    @classmethod
    def _check_polygon(cls, polygon: tuple[Point, ...]) -> tuple[Point, ...]:
        _check_polygon(np.asarray(polygon, dtype=float).reshape(-1, 3))
        return polygon

    def centroid(self) -> np.ndarray:
        """(3,) area centroid of the polygon in the link frame [m]."""
        points = np.asarray(self.polygon, dtype=float)
        origin = points[0]
        weights, centres = [], []
        for a, b in zip(points[1:-1], points[2:], strict=True):
            weights.append(np.linalg.norm(np.cross(a - origin, b - origin)))
            centres.append((origin + a + b) / 3.0)
        return np.average(np.asarray(centres), axis=0, weights=np.asarray(weights))

    def normal(self) -> np.ndarray:
        """(3,) unit outward normal, by the right-hand rule of the vertex order."""
        return _vector_area(np.asarray(self.polygon, dtype=float)) / (2.0 * self.area())

    def area(self) -> float:
        """Area of the polygon [m²]."""
        return float(np.linalg.norm(_vector_area(np.asarray(self.polygon, dtype=float)))) / 2.0

    def frame(self) -> tuple[float, ...]:
        """Surface frame in the link frame (XYZQUAT): origin at the area centroid, z the outward normal, x the
        link's x axis projected onto the polygon's plane (its y axis for a face whose normal is the link's
        ±x): the link's own axes, whatever vertex the polygon starts at. A `yaw` and an `at (x, y)` are
        measured in it, so `yaw 0` lines an object's x up with its support's."""
        z = self.normal()
        x = next(x for x in (_in_plane(np.eye(3)[0], z), _in_plane(np.eye(3)[1], z)) if x is not None)
        rotation = np.column_stack([x, np.cross(z, x), z])  # (3, 3)
        return tuple(float(c) for c in self.centroid()) + _quaternion_xyzw(rotation)


def _in_plane(axis: np.ndarray, normal: np.ndarray) -> np.ndarray | None:
    """(3,) the unit `axis` projected onto the plane of unit `normal`, normalised; None when `axis` is (within
    1e-6 rad) along the normal."""
    projected = axis - axis.dot(normal) * normal
    length = float(np.linalg.norm(projected))
    return projected / length if length > 1e-6 else None


def _vector_area(points: np.ndarray) -> np.ndarray:
    """(3,) Newell's vector: twice the area times the unit normal of the polygon `points` (n, 3)."""
    return np.cross(points, np.roll(points, -1, axis=0)).sum(axis=0)


def _check_polygon(points: np.ndarray) -> None:
    if len(points) < 3:
        raise PydanticCustomError("polygon", "a polygon needs at least 3 points, got {n}", {"n": len(points)})
    size = float(np.max(np.linalg.norm(points - points.mean(axis=0), axis=1))) * 2.0
    twice_area = float(np.linalg.norm(_vector_area(points)))
    if size == 0.0 or twice_area <= 1e-9 * size * size:
        raise PydanticCustomError("polygon", "polygon is degenerate (its points are aligned or equal)")
    normal = _vector_area(points) / twice_area
    distance = float(np.max(np.abs((points - points.mean(axis=0)) @ normal)))
    if distance > PLANARITY_TOLERANCE * size:
        raise PydanticCustomError(
            "polygon", "polygon is not planar (a point is {d} m off its plane)", {"d": f"{distance:.3g}"}
        )
    edges = np.roll(points, -1, axis=0) - points
    turns = np.cross(edges, np.roll(edges, -1, axis=0)) @ normal
    if np.any(np.linalg.norm(edges, axis=1) <= 1e-9 * size):
        raise PydanticCustomError("polygon", "polygon has two equal consecutive points")
    if np.any(turns < -1e-9 * size * size):
        raise PydanticCustomError("polygon", "polygon is not convex (or its points are not in order)")


def _quaternion_xyzw(rotation: np.ndarray) -> tuple[float, float, float, float]:
    """Unit quaternion (qx, qy, qz, qw), qw >= 0, of a (3, 3) rotation matrix."""
    m = rotation
    w = math.sqrt(max(0.0, 1.0 + m[0, 0] + m[1, 1] + m[2, 2])) / 2.0
    x = math.sqrt(max(0.0, 1.0 + m[0, 0] - m[1, 1] - m[2, 2])) / 2.0
    y = math.sqrt(max(0.0, 1.0 - m[0, 0] + m[1, 1] - m[2, 2])) / 2.0
    z = math.sqrt(max(0.0, 1.0 - m[0, 0] - m[1, 1] + m[2, 2])) / 2.0
    x = math.copysign(x, m[2, 1] - m[1, 2])
    y = math.copysign(y, m[0, 2] - m[2, 0])
    z = math.copysign(z, m[1, 0] - m[0, 1])
    norm = math.sqrt(w * w + x * x + y * y + z * z)
    return (x / norm, y / norm, z / norm, w / norm)


def _two_links(pair: tuple[str, str]) -> tuple[str, str]:
    if pair[0] == pair[1]:
        raise ValueError(f"'{pair[0]}' is paired with itself (a pair names two different links)")
    return pair


LinkPair = Annotated[tuple[str, str], AfterValidator(_two_links)]


class CollisionPairs(BaseModel):
    """Overrides of the computed self-collision policy (runtime/model/collision_pairs.py), by link pairs."""

    model_config = _FROZEN

    disable: tuple[LinkPair, ...] = Field(default=(), description="pairs of links never checked")
    check: tuple[LinkPair, ...] = Field(
        default=(),
        description="pairs of links checked even where the SRDF or the computed policy disables them",
    )

    @model_validator(mode="after")
    def _disjoint(self) -> CollisionPairs:
        both = {frozenset(p) for p in self.disable} & {frozenset(p) for p in self.check}
        if both:
            a, b = sorted(next(iter(both)))
            raise PydanticCustomError(
                "pair_twice", "the pair ({a}, {b}) is both disabled and checked", {"a": a, "b": b}
            )
        return self


class _Model(BaseModel):
    """What every affordance file has: a name, a URDF (and maybe an SRDF), contact surfaces, and overrides
    of the pairs of its own links checked for collision."""

    model_config = _FROZEN

    name: Name
    urdf: str = Field(description="path relative to this file, or package://<package>/<path>")
    srdf: str | None = Field(default=None, description="its <gripper>, <handle>, <contact> tags are merged")
    contacts: tuple[ContactSurface, ...] = ()
    collisions: CollisionPairs = CollisionPairs()

    @model_validator(mode="after")
    def _unique_names(self) -> _Model:
        seen: dict[str, str] = {}
        for field in ("grippers", "handles", "contacts"):
            for index, entry in enumerate(getattr(self, field, ())):
                if entry.name in seen:
                    raise PydanticCustomError(
                        "duplicate_name",
                        "name '{name}' is already used by a {first}",
                        {"name": entry.name, "first": seen[entry.name], "field": field, "index": index},
                    )
                seen[entry.name] = field[:-1]
        return self


Row = Literal["x", "y", "z", "rx", "ry", "rz"]


class RobotConstraint(BaseModel):
    """A constraint on the robot alone that holds in every state; its value is kept from the start
    configuration. `pose`: `frame` relative to `relative_to` on `rows` (translation x y z, rotation rx ry rz in
    the start pose's axes); `com`: the robot's centre of mass in `relative_to` on rows among x y z."""

    model_config = _FROZEN

    name: Name
    type: Literal["pose", "com"]
    frame: str | None = Field(default=None, description="the constrained frame (pose only)")
    relative_to: str = Field(default="world", description="a frame of the robot, or world")
    rows: tuple[Row, ...] = Field(min_length=1, description="the constrained rows")

    @model_validator(mode="after")
    def _consistent(self) -> RobotConstraint:
        if len(set(self.rows)) != len(self.rows):
            raise PydanticCustomError("rows", "rows are listed twice")
        if self.type == "pose" and self.frame is None:
            raise PydanticCustomError("pose_frame", "a pose constraint needs a `frame`")
        if self.type == "com" and (self.frame is not None or set(self.rows) - {"x", "y", "z"}):
            raise PydanticCustomError("com_rows", "a com constraint has no `frame` and rows among x, y, z")
        return self

    def mask(self) -> tuple[bool, ...]:
        names = ("x", "y", "z", "rx", "ry", "rz") if self.type == "pose" else ("x", "y", "z")
        return tuple(n in self.rows for n in names)


class Robot(_Model):
    """A robot: its grippers hold handles; its `constraints` hold in every state (a humanoid's balance)."""

    kind: Literal["robot"]
    root_joint: Literal["fixed", "freeflyer", "planar"] = "fixed"
    grippers: tuple[Gripper, ...] = ()
    constraints: tuple[RobotConstraint, ...] = ()


class Object(_Model):
    """A movable object (`freeflyer`) or an articulated one bolted to the world (`fixed`, e.g. a door)."""

    kind: Literal["object"]
    root_joint: Literal["freeflyer", "fixed"] = "freeflyer"
    handles: tuple[Handle, ...] = ()


class Environment(_Model):
    """A fixed environment: its contact surfaces support objects."""

    kind: Literal["environment"]


Affordance = Annotated[Robot | Object | Environment, Field(discriminator="kind")]
AFFORDANCE_ADAPTER: TypeAdapter = TypeAdapter(Affordance)


def affordance_schema() -> dict:
    """The JSON schema of an affordance file (docs/affordance.schema.json)."""
    schema = AFFORDANCE_ADAPTER.json_schema()
    return {
        "$schema": "https://json-schema.org/draft/2020-12/schema",
        "title": "leafwise affordance",
        **schema,
    }


def schema_text() -> str:
    """The schema as written to docs/affordance.schema.json."""
    return json.dumps(affordance_schema(), indent=2, sort_keys=True) + "\n"


if __name__ == "__main__":
    print(schema_text(), end="")
