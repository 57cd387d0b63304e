"""Rerun-free 3D data for the recording: colours, geometry names, the end-effector point and the camera."""

from __future__ import annotations

import colorsys
import hashlib

import numpy as np
import pinocchio as pin

TREE_VALUE = (0.85, 0.5)  # HSV value: the goal tree is drawn darker than the start tree
AZIMUTHS = 12  # directions the camera may look from, around the vertical
ELEVATION = 0.6  # the camera's height over its horizontal distance to the target
DISTANCE = 2.0  # the camera's distance to the target over the robot's size
SIGHT_RADIUS = 0.05  # [m] the line of sight's thickness when finding what hides the robot


def hashed_color(
    key: str, value: float = 0.85, saturation: float = 0.75, hues: tuple[float, float] = (0.0, 1.0)
) -> tuple[int, int, int]:
    """A colour that depends only on `key` (stable across runs and machines), its hue within `hues`."""
    fraction = int.from_bytes(hashlib.sha1(key.encode("utf-8")).digest()[:4], "big") / 2**32
    hue = hues[0] + (hues[1] - hues[0]) * fraction
    return tuple(int(255 * c) for c in colorsys.hsv_to_rgb(hue, saturation, value))


def leaf_color(state: str, leaf, tree_index: int) -> tuple[int, int, int]:
    """The colour of a tree node: one per (state, leaf), darker in the goal tree, never red (the colour
    of failures)."""
    return hashed_color(f"{state}|{leaf!r}", TREE_VALUE[tree_index], hues=(0.1, 0.85))


def geometry_names(scene) -> list[tuple[str, str, pin.GeometryObject]]:
    """(model name, geometry name without the model's prefix, geometry) for every collision geometry (the
    recording draws what the planner checks)."""
    specs, out = scene.specs, []
    by_name = {s.name: s for s in specs}
    for g in scene.collision.geometryObjects:
        spec = next((s for s in specs if s.prefix and g.name.startswith(s.prefix)), None)
        spec = spec or by_name.get(scene.geometry_owner.get(g.name, ""))
        if spec is None:
            out.append(("scene", g.name, g))
        else:
            out.append((spec.name, _strip_prefix(g.name, spec.prefix), g))
    return out


def _strip_prefix(name: str, prefix: str) -> str:
    return name[len(prefix) :] if prefix and name.startswith(prefix) else name


def end_effector(problem) -> tuple[int, pin.SE3]:
    """(frame id, offset in it) of the point drawn for tree nodes: the first grasp's gripper point, else the
    last frame of the first robot."""
    model = problem.scene.model
    grasps = [g for s in problem.graph.states for g in s.grasps] + [
        g for e in problem.graph.edges for g in e.grasps
    ]
    for g in grasps:
        fid = model.getFrameId(g.gripper_frame)
        if fid < model.nframes:
            return fid, pin.XYZQUATToSE3(np.asarray(g.gripper_pose, dtype=float))
    robot = next((s for s in problem.scene.specs if s.kind == "robot"), None)
    names = [f.name for f in model.frames]
    ids = [i for i, n in enumerate(names) if robot is not None and n.startswith(robot.prefix)]
    return (ids[-1] if ids else model.nframes - 1), pin.SE3.Identity()


def camera(
    placements: list[pin.SE3], geometries: list[pin.GeometryObject], robot: list[bool], goal: np.ndarray
) -> tuple[np.ndarray, np.ndarray, list[int]]:
    """(eye position, look target, indices of the fixed geometries in the way): the robot (its moving
    parts, `robot` telling which geometries are the robot's; else all moving geometry) and the points
    `goal` (m, 3: the objects' goal places) framed, seen from above at the distance their size asks, from
    the side (of AZIMUTHS, the front right first) where the fewest fixed bodies (walls) stand in the line
    of sight; those that still do are listed, for the view to hide."""
    every = np.array([m.translation for m in placements])  # (ngeoms, 3)
    moving = [g.parentJoint != 0 for g in geometries]
    arm = [k for k in range(len(geometries)) if moving[k] and robot[k]]
    focus = every[arm or [k for k in range(len(geometries)) if moving[k]] or list(range(len(geometries)))]
    focus = np.vstack([focus, np.asarray(goal).reshape(-1, 3)])
    target = (focus.min(axis=0) + focus.max(axis=0)) / 2
    size = max(float(np.linalg.norm(focus.max(axis=0) - focus.min(axis=0))), 0.5)  # [m]
    fixed = [k for k, g in enumerate(geometries) if g.parentJoint == 0]
    best = None
    for i in range(AZIMUTHS):
        turn = np.arctan2(-1.2, 1.0) + 2 * np.pi * i / AZIMUTHS
        direction = np.array([np.cos(turn), np.sin(turn), ELEVATION])
        eye = target + DISTANCE * size * direction / np.linalg.norm(direction)
        hiding = [k for k in fixed if _in_sight(geometries[k].geometry, placements[k], eye, target, size)]
        if best is None or len(hiding) < len(best[2]):
            best = (eye, target, hiding)
    return best


def _in_sight(shape, placement: pin.SE3, eye: np.ndarray, target: np.ndarray, size: float) -> bool:
    """Whether `shape` at `placement` crosses the line of sight from `eye` to `target`, stopped short of the
    target by a quarter of the focus' size (a table under the robot is not in the way)."""
    coal = pin.coal
    axis = target - eye
    length = float(np.linalg.norm(axis)) - 0.25 * size
    if length <= 0:
        return False
    z = axis / np.linalg.norm(axis)
    centre = eye + z * length / 2
    rotation = pin.Quaternion.FromTwoVectors(np.array([0.0, 0.0, 1.0]), z).matrix()
    result = coal.CollisionResult()
    coal.collide(
        shape,
        coal.Transform3s(placement.rotation, placement.translation),
        coal.Capsule(SIGHT_RADIUS, length),
        coal.Transform3s(rotation, centre),
        coal.CollisionRequest(),
        result,
    )
    return result.isCollision()
