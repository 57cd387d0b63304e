"""Small scenes built by hand (no .task file): UR5 + boxes + table, two UR5 arms, UR5 + door.

Each builder returns `(scene, GraphSpec)`; the numbers mirror `specs/affordances/*.yaml`. Scenes are
cached (loading the UR5 meshes and their hulls costs ~0.3 s): treat them as read-only.
"""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin

from leafwise.compiler.affordances.models import ContactSurface
from leafwise.compiler.affordances.packages import share_dir
from leafwise.compiler.graph.spec import GraphSpec, GripperInfo, HandleInfo, ObjectInfo, SurfaceInfo
from leafwise.runtime.model.sampling import sample_configuration
from leafwise.runtime.model.scene import FrameSpec, ModelSpec, Scene

MODELS = Path(__file__).resolve().parents[1] / "specs" / "models"
UR5 = share_dir() / "example-robot-data" / "robots" / "ur_description"

GRIPPER_POSE = (0.0, 0.0, 0.055, -0.5, -0.5, -0.5, 0.5)  # in tool0 (ur5.yaml)
HANDLE_POSES = {  # in the box link (box.yaml's `top`; `side` is a test-only second handle)
    "top": (0.0, 0.0, 0.0, 0.0, 0.70710678, 0.0, 0.70710678),  # approach: the box's -z (from above)
    "side": (0.0, 0.0, 0.0, 0.0, 0.0, 0.70710678, 0.70710678),  # approach: the box's +y
}
DOOR_HANDLE_POSE = (0.0, 0.0, 0.0, 0.0, 0.0, -0.70710678, 0.70710678)  # in the bar link (door.yaml)
BOX_BOTTOM = ((-0.02, -0.02, -0.02), (-0.02, 0.02, -0.02), (0.02, 0.02, -0.02), (0.02, -0.02, -0.02))
TABLE_TOP = ((-0.38, -0.58, 0.75), (0.38, -0.58, 0.75), (0.38, 0.58, 0.75), (-0.38, 0.58, 0.75))
TABLE_POSE = (0.5, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)  # the table's origin is on the floor under its top
WORKSPACE = (np.array([-1.0, -1.0, 0.0]), np.array([1.0, 1.0, 1.7]))  # free-flyer translation bounds [m]
ARM_POSES = {  # robot bases in the world [XYZQUAT]
    "ur5": (0.0, 0.0, 0.75, 0.0, 0.0, 0.0, 1.0),
    "left": (0.0, 0.35, 0.75, 0.0, 0.0, 0.0, 1.0),
    "right": (0.0, -0.35, 0.75, 0.0, 0.0, 0.0, 1.0),
}
BOX_SPOTS = {"box": (0.45, 0.0), "box1": (0.45, -0.15), "box2": (0.45, 0.0), "box3": (0.45, 0.15)}


def _ur5(name: str, placement) -> ModelSpec:
    return ModelSpec(
        name,
        "robot",
        str(UR5 / "urdf" / "ur5_gripper.urdf"),
        str(UR5 / "srdf" / "ur5_gripper.srdf"),
        "fixed",
        tuple(placement),
        f"{name}/",
    )


def _surface_frame(polygon) -> tuple[tuple[float, ...], tuple[tuple[float, float], ...]]:
    """(frame pose in the link [XYZQUAT], polygon vertices in that frame's xy plane) of a contact polygon."""
    pose = ContactSurface(name="s", link="l", polygon=polygon).frame()
    frame = pin.XYZQUATToSE3(np.asarray(pose))
    flat = tuple(tuple(float(c) for c in frame.actInv(np.asarray(p))[:2]) for p in polygon)
    return pose, flat


def _geometries(scene: Scene, frame: str) -> tuple[str, ...]:
    fid = scene.frame_id(frame)
    return tuple(g.name for g in scene.collision.geometryObjects if g.parentFrame == fid)


def _owned(scene: Scene, owner: str) -> tuple[str, ...]:
    return tuple(g for g, o in scene.geometry_owner.items() if o == owner)


def _bound_free_flyers(scene: Scene) -> None:
    """Free-flyer translations inside WORKSPACE (pinocchio's default bounds are ±1.8e308)."""
    model = scene.model
    lower, upper = model.lowerPositionLimit.copy(), model.upperPositionLimit.copy()
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.shortname() == "JointModelFreeFlyer":
            lower[joint.idx_q : joint.idx_q + 3], upper[joint.idx_q : joint.idx_q + 3] = WORKSPACE
            lower[joint.idx_q + 3 : joint.idx_q + 7], upper[joint.idx_q + 3 : joint.idx_q + 7] = -1.0, 1.0
    model.lowerPositionLimit, model.upperPositionLimit = lower, upper


def _gripper(scene: Scene, robot: str) -> GripperInfo:
    return GripperInfo(
        f"{robot}.gripper",
        robot,
        f"{robot}/gripper",
        f"{robot}/tool0",
        GRIPPER_POSE,
        0.03,
        _geometries(scene, f"{robot}/tool0"),
    )


@cache
def arms_and_boxes(
    arms: tuple[str, ...] = ("ur5",), boxes: tuple[str, ...] = ("box",), handles: tuple[str, ...] = ("top",)
) -> tuple[Scene, GraphSpec]:
    """UR5 arms (names from ARM_POSES) and 4 cm boxes resting on one table; every box has `handles`.
    Every gripper is allowed on every handle (gripper-major order)."""
    box_frame, box_polygon = _surface_frame(BOX_BOTTOM)
    top_frame, top_polygon = _surface_frame(TABLE_TOP)
    specs = [_ur5(a, ARM_POSES[a]) for a in arms]
    specs += [
        ModelSpec(b, "object", str(MODELS / "box.urdf"), None, "freeflyer", prefix=f"{b}/") for b in boxes
    ]
    specs.append(
        ModelSpec("table", "environment", str(MODELS / "table.urdf"), None, "fixed", TABLE_POSE, "table/")
    )
    frames = [FrameSpec(f"{a}/gripper", f"{a}/tool0", GRIPPER_POSE) for a in arms]
    frames += [FrameSpec(f"{b}/{h}", f"{b}/box", HANDLE_POSES[h]) for b in boxes for h in handles]
    frames += [FrameSpec(f"{b}/bottom", f"{b}/box", box_frame) for b in boxes]
    frames.append(FrameSpec("table/top", "table/table", top_frame))
    scene = Scene(specs, [str(share_dir())], frames)
    _bound_free_flyers(scene)
    table = SurfaceInfo("table.top", "table", "table/top", _owned(scene, "table"), top_polygon)
    objects = tuple(
        ObjectInfo(
            b,
            False,
            (),
            _owned(scene, b),
            SurfaceInfo(f"{b}.bottom", b, f"{b}/bottom", _owned(scene, b), box_polygon),
            (table,),
        )
        for b in boxes
    )
    handle_infos = tuple(
        HandleInfo(f"{b}.{h}", b, f"{b}/{h}", f"{b}/box", HANDLE_POSES[h], 0.05, (1.0, 0.0, 0.0), (True,) * 6)
        for b in boxes
        for h in handles
    )
    grippers = tuple(_gripper(scene, a) for a in arms)
    allowed = tuple((g.name, h.name) for g in grippers for h in handle_infos)
    return scene, GraphSpec(grippers, handle_infos, objects, allowed)


def ur5_box_table() -> tuple[Scene, GraphSpec]:
    """(a) One UR5 (base at table height, beside the table), one box `box` with handle `box.top`, a table."""
    return arms_and_boxes(("ur5",), ("box",), ("top",))


def two_arms(n_boxes: int = 1, handles: tuple[str, ...] = ("top",)) -> tuple[Scene, GraphSpec]:
    """(b) UR5 arms `left/` and `right/` 0.7 m apart, boxes `box1`..`box<n>` (up to 3), a table."""
    if not 1 <= n_boxes <= 3:
        raise ValueError(f"1 to 3 boxes, not {n_boxes}")
    return arms_and_boxes(("left", "right"), tuple(f"box{i}" for i in range(1, n_boxes + 1)), handles)


DOOR_POSE = (
    -0.1,
    -0.5,
    0.0,
    0.0,
    0.0,
    0.0,
    1.0,
)  # the door frame in the world: its handle side faces the UR5
DOOR_ROBOT_POSE = (0.0, 0.0, 0.4, 0.0, 0.0, 0.0, 1.0)


@cache
def ur5_door() -> tuple[Scene, GraphSpec]:
    """(c) One UR5 and the door of specs/models/door.urdf (root fixed, hinge `door/hinge` in [0, 1.7])."""
    specs = [
        _ur5("ur5", DOOR_ROBOT_POSE),
        ModelSpec("door", "object", str(MODELS / "door.urdf"), None, "fixed", DOOR_POSE, "door/"),
    ]
    frames = [
        FrameSpec("ur5/gripper", "ur5/tool0", GRIPPER_POSE),
        FrameSpec("door/handle", "door/bar", DOOR_HANDLE_POSE),
    ]
    scene = Scene(specs, [str(share_dir())], frames)
    door = ObjectInfo("door", True, ("door/hinge",), _owned(scene, "door"), None, ())
    handle = HandleInfo(
        "door.handle", "door", "door/handle", "door/bar", DOOR_HANDLE_POSE, 0.05, (1.0, 0.0, 0.0), (True,) * 6
    )
    gripper = _gripper(scene, "ur5")
    return scene, GraphSpec((gripper,), (handle,), (door,), ((gripper.name, handle.name),))


# -- configurations ------------------------------------------------------------------------------------------


def box_pose_on_table(x: float, y: float, yaw: float) -> pin.SE3:
    """The box link's placement in the world when it rests on the table top at (x, y) [m] turned by yaw."""
    top = 0.75 + 0.02  # the box's centre is 2 cm above the top
    return pin.SE3(pin.utils.rotate("z", yaw), np.array([x, y, top]))


def set_free_flyer(scene: Scene, q: np.ndarray, joint: str, pose: pin.SE3) -> None:
    j = scene.model.joints[scene.joint_id(joint)]
    q[j.idx_q : j.idx_q + 7] = pin.SE3ToXYZQUAT(pose)


def resting_configuration(scene: Scene, spec: GraphSpec, rng: np.random.Generator) -> np.ndarray:
    """Robots uniform in their limits, every box resting on the table near its spot (±5 cm, any yaw)."""
    q = sample_configuration(scene.model, rng)
    for o in spec.objects:
        if o.articulated:
            continue
        x, y = BOX_SPOTS[o.name]
        dx, dy = rng.uniform(-0.05, 0.05, size=2)
        set_free_flyer(
            scene, q, f"{o.name}/root_joint", box_pose_on_table(x + dx, y + dy, rng.uniform(-np.pi, np.pi))
        )
    return q
