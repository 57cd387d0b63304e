"""The frozen syntax tree of a `.task` file: what was written, with a span for every part (numbers already
in SI units). The parse stage's output; nothing in it has been checked against another file."""

from __future__ import annotations

from dataclasses import dataclass

from leafwise.errors import CompileWarning

from ..errors import Span


@dataclass(frozen=True)
class Name:
    """A possibly dotted name (`ur5`, `table.top`, `door.hinge`, pattern `box.*`) as written."""

    parts: tuple[str, ...]
    span: Span

    @property
    def text(self) -> str:
        return ".".join(self.parts)


@dataclass(frozen=True)
class Number:
    """A number in SI units: an angle written `90 deg` is stored in radians."""

    value: float
    span: Span


@dataclass(frozen=True)
class Pose:
    """`at (x, y, z)` [m], optionally `rpy (r, p, y)` [rad] or `quat (qx, qy, qz, qw)`."""

    xyz: tuple[Number, Number, Number]
    rpy: tuple[Number, Number, Number] | None
    quat: tuple[Number, Number, Number, Number] | None
    span: Span


@dataclass(frozen=True)
class Import:
    path: str  # as written, relative to the .task file
    span: Span
    alias: Name | None = None  # `as box_b`: the model's name instead of the file's `name:`


@dataclass(frozen=True)
class Placed:
    """`<model> at <pose>`: a robot's base, an environment's or an object's full pose."""

    model: Name
    pose: Pose
    span: Span


@dataclass(frozen=True)
class OnSurface:
    """`<object> on <env>.<surface> at (x, y) [yaw a]`: x, y [m] in the surface frame, yaw [rad]. A goal may
    give a region: `within r` [m] of (x, y), no `at` (x and y None: anywhere on the surface), `yaw any`."""

    object: Name
    surface: Name
    x: Number | None
    y: Number | None
    yaw: Number | None
    span: Span
    within: Number | None = None  # [m] the radius of the disc around (x, y) the object's contact may end in
    any_yaw: Span | None = None  # where `yaw any` is written: the object may end turned any way
    yaw_within: Number | None = None  # [rad] `yaw a within t`: the object may end turned by a ± t

    @property
    def region(self) -> Span | None:
        """The first part of the statement that makes it a region rather than one spot (None: a spot)."""
        if self.within is not None:
            return self.within.span
        if self.x is None:
            return self.surface.span
        return self.any_yaw if self.yaw_within is None else self.yaw_within.span


@dataclass(frozen=True)
class JointValue:
    """`<model>.<joint> = value` (rad or m); `kind`: "angle" or "length" as its unit says, None when bare."""

    joint: Name
    value: Number
    span: Span
    kind: str | None = None


@dataclass(frozen=True)
class RobotConfig:
    """`<robot> config <name>` (an SRDF group state) or `<robot> free` (config is None)."""

    robot: Name
    config: Name | None
    span: Span


@dataclass(frozen=True)
class Locked:
    """`lock <robot>.<joint pattern>`: the joints keep their start value all through the task."""

    joint: Name
    span: Span


@dataclass(frozen=True)
class Bounded:
    """`<robot>.<joint> in (lower, upper)`: the joint stays within [lower, upper] (rad or m) all through the
    task, inside its URDF limits; `kind`: "angle" or "length" as the units say, None when bare."""

    joint: Name
    lower: Number
    upper: Number
    span: Span
    kind: str | None = None


@dataclass(frozen=True)
class Holding:
    """`<robot>.<gripper> grasps <object>.<handle>` in the goal: the task ends with the handle held."""

    gripper: Name
    handle: Name
    span: Span


SceneItem = Placed | OnSurface | JointValue | RobotConfig | Locked | Bounded | Holding


@dataclass(frozen=True)
class GraspRule:
    """`allow|forbid <gripper pattern> grasps <handle pattern>`; `*` matches any part of a name."""

    allow: bool
    gripper: Name
    handle: Name
    span: Span


@dataclass(frozen=True)
class RestRule:
    """`allow|forbid <object pattern> on <surface pattern>` in `placements`: where an object may be put down
    on the way; `*` matches any part of a name."""

    allow: bool
    object: Name
    surface: Name
    span: Span


@dataclass(frozen=True)
class Probability:
    """`<kind> <p>` (kind among `language.EDGE_KINDS`) or `"<edge name>" <p>`."""

    kind: str | None
    edge: str | None
    value: Number
    span: Span


@dataclass(frozen=True)
class Setting:
    """A planner setting, one of `language.SETTINGS`: `seed 3`, `time_limit 30 s`, ..."""

    key: Name
    value: Number
    span: Span


@dataclass(frozen=True)
class KeepUpright:
    """`keep cup upright [within 10 deg]`: while held, the object stays within `within` [rad] of standing as it
    rests (None: exactly upright)."""

    object: Name
    within: Number | None
    span: Span


@dataclass(frozen=True)
class Section:
    """Where a block (`scene { ... }`) was written, for errors about a whole block."""

    keyword: str
    span: Span


@dataclass(frozen=True)
class TaskFile:
    """A parsed `.task` file: its path and text (for spans and messages), the imported affordance files, the
    statements of each block in the order written (`language.BLOCKS` maps a block's keyword to its field
    here; a missing block is empty), and where each block was written."""

    path: str
    text: str
    imports: tuple[Import, ...]
    scene: tuple[SceneItem, ...]
    goal: tuple[SceneItem, ...]
    rules: tuple[GraspRule, ...]
    probabilities: tuple[Probability, ...]
    settings: tuple[Setting, ...]
    sections: tuple[Section, ...]
    placements: tuple[RestRule, ...] = ()
    motions: tuple[KeepUpright, ...] = ()
    warnings: tuple[CompileWarning, ...] = ()  # what parses but is likely a mistake (a bare angle of 90)

    def section(self, keyword: str) -> Span | None:
        """Where the block `keyword` was written, if it was."""
        return next((s.span for s in self.sections if s.keyword == keyword), None)
