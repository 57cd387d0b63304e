"""The resolve stage's output: every name of a task checked against its affordance files and models, every
written value against what it may be, and what the later stages need of it, as plain data (prefixed names
as the composite model has them, spans for the mistakes only configurations reveal)."""

from __future__ import annotations

from dataclasses import dataclass, field

from leafwise.runtime.model.scene import FrameSpec, ModelSpec

from ..affordances.models import Environment, Object, Robot
from ..errors import Span


@dataclass(frozen=True)
class Surface:
    """A contact surface of an imported model: `table.top` of model `table`, on link `link`, with the
    operational frame the compiler adds (origin at the centroid, z the outward normal) and its polygon."""

    name: str
    owner: str
    link: str  # prefixed
    frame: str
    polygon: tuple[tuple[float, float], ...]  # vertices in the frame's xy plane [m]
    span: Span | None = field(default=None, compare=False)  # its `link:` in the affordance file
    polygon_span: Span | None = field(default=None, compare=False)  # its `polygon:` there


@dataclass(frozen=True)
class SetJoints:
    """What a statement sets: joint coordinates (`door.hinge = 70 deg`, `ur5 config home`, a mobile base's
    pose), by prefixed joint name, each joint's coordinates whole."""

    span: Span
    values: tuple[tuple[str, tuple[float, ...]], ...]

    @property
    def joints(self) -> tuple[str, ...]:
        return tuple(name for name, _ in self.values)


@dataclass(frozen=True)
class Rest:
    """`<object> on <surface> at (x, y) [yaw a]`: the object's root set so its contact face lies on the
    surface's frame at (x, y) [m], turned by yaw [rad]. In a goal, a region: within `radius` [m] of (x, y),
    anywhere on the surface (`anywhere`: x, y are then its centre), turned any way (`any_yaw`) or by yaw ±
    `yaw_tolerance`."""

    object: str
    surface: str
    root: str  # the object's root joint
    contact: str  # the object's contact frame
    frame: str  # the surface's frame
    x: float
    y: float
    yaw: float
    radius: float = 0.0  # [m] 0: at (x, y)
    anywhere: bool = False
    any_yaw: bool = False
    yaw_tolerance: float = 0.0  # [rad] `yaw a within t`: turned by yaw ± t

    @property
    def region(self) -> bool:
        """The goal lets the object end anywhere in a region, not at one spot."""
        return self.radius > 0.0 or self.anywhere or self.any_yaw or self.yaw_tolerance > 0.0


@dataclass(frozen=True)
class Block:
    """The scene's or the goal's statements as they change a configuration: joints set (in the order they
    apply), then objects put on surfaces (in the order written)."""

    sets: tuple[SetJoints, ...] = ()
    rests: tuple[Rest, ...] = ()


@dataclass(frozen=True)
class Lock:
    """A `lock` statement that locks a joint (the last one, when several match it)."""

    pattern: str  # as written: `baxter.*_finger_joint`
    span: Span


@dataclass(frozen=True)
class JointBound:
    """A `<robot>.<joint> in (lower, upper)` statement: the joint's range for the task [rad or m]."""

    lower: float
    upper: float
    span: Span


@dataclass(frozen=True)
class RobotWide:
    """A robot's `constraints:` entry with its frames found: `frame` relative to `relative_to` (None: the
    world) on `rows` (`pose`), or the robot's centre of mass below `root_joint` (`com`)."""

    name: str  # "talos.balance"
    type: str  # pose | com
    frame: str | None  # prefixed (None: the world)
    relative_to: str | None  # prefixed (None: the world)
    rows: tuple[str, ...]
    mask: tuple[bool, ...]
    root_joint: str | None  # the robot's first joint (com)


@dataclass(frozen=True)
class Weight:
    """A transition weight as written in `probabilities` (`span` None: not written)."""

    value: float
    span: Span | None = None


@dataclass(frozen=True, eq=False)
class ResolvedTask:
    """A task with its names resolved. `models` and `frames` are what to load (roots placed, operational
    frames for grippers, handles and surfaces), `affordances` what each model offers (robots, then objects,
    then environments); `resting` the surfaces each free-flying object may rest on (the scene's first, then
    the goal's); `start` and `goal` the statements that make the two configurations; `locks` the joints the
    task locks; `allowed` the (gripper, handle) pairs the grasp rules allow; the written weights; the
    joints' bounds; `goal_grasps` the pairs held at the goal (`goal_rests` then leaves their objects out);
    `upright` the objects the `motion` block keeps upright while held, with the tilt allowed."""

    path: str
    text: str
    models: tuple[ModelSpec, ...]
    frames: tuple[FrameSpec, ...]
    package_dirs: tuple[str, ...]
    affordances: dict[str, Robot | Object | Environment]
    surfaces: dict[str, Surface]
    resting: dict[str, tuple[str, ...]]
    start: Block
    goal: Block
    start_rests: dict[str, str]  # free-flying object -> surface at the start
    goal_rests: dict[str, str]  # ... and at the goal
    locks: dict[str, Lock]  # prefixed joint name -> the statement locking it
    robot_wide: tuple[RobotWide, ...]
    allowed: tuple[tuple[str, str], ...]
    kind_weights: dict[str, Weight] = field(default_factory=dict)
    edge_weights: dict[str, Weight] = field(default_factory=dict)
    scene_span: Span | None = None  # the scene block, for a model that fails to load
    joint_bounds: dict[str, JointBound] = field(default_factory=dict)  # prefixed joint -> its task range
    goal_grasps: tuple[tuple[str, str], ...] = ()  # (gripper, handle) the goal holds, in gripper order
    upright: dict[str, float] = field(default_factory=dict)  # object -> tilt kept within while held [rad]
    approaches: dict[str, Span] = field(default_factory=dict)  # handle -> where its `approach` is written
