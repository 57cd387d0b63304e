"""Rerun-free 3D data for the recording: colours, coal mesh arrays, the end-effector point and the camera."""

from __future__ import annotations

import colorsys
import hashlib

import numpy as np
import pinocchio as pin

TREE_VALUE = (0.85, 0.5)  # HSV value: the goal tree is drawn darker than the start tree
DEFAULT_GREY = (0.9, 0.9, 0.9, 1.0)  # pinocchio's colour for visuals without a material
ROBOT_GREY = (0.55, 0.58, 0.65, 1.0)  # drawn instead: light grey vanishes on the light theme


def hashed_color(key: str, value: float = 0.85, saturation: float = 0.75) -> tuple[int, int, int]:
    """A colour that depends only on `key` (stable across runs and machines)."""
    hue = int.from_bytes(hashlib.sha1(key.encode("utf-8")).digest()[:4], "big") / 2**32
    return tuple(int(255 * c) for c in colorsys.hsv_to_rgb(hue, saturation, value))


def leaf_color(state: str, leaf, tree_index: int) -> tuple[int, int, int]:
    """The colour of a tree node: one per (state, leaf), darker in the goal tree."""
    return hashed_color(f"{state}|{leaf!r}", TREE_VALUE[tree_index])


def rgba(color) -> tuple[int, int, int, int]:
    """A visual's colour in 0-255, pinocchio's default grey replaced by a darker one."""
    c = ROBOT_GREY if tuple(np.round(color, 3)) == DEFAULT_GREY else color
    return tuple(int(round(255 * float(v))) for v in c)


def geometry_names(scene) -> list[tuple[str, str, pin.GeometryObject]]:
    """(model name, geometry name without the model's prefix, geometry) for every visual geometry."""
    specs, out = scene.specs, []
    by_name = {s.name: s for s in specs}
    for g in scene.visual.geometryObjects:
        spec = next((s for s in specs if s.prefix and g.name.startswith(s.prefix)), None)
        spec = spec or by_name.get(scene.geometry_owner.get(g.name, ""))
        if spec is None:
            out.append(("scene", g.name, g))
        else:
            out.append((spec.name, _strip_prefix(g.name, spec.prefix), g))
    return out


def _strip_prefix(name: str, prefix: str) -> str:
    return name[len(prefix) :] if prefix and name.startswith(prefix) else name


def mesh_arrays(bvh) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Vertices (n, 3), triangles (m, 3) and per-vertex normals (n, 3) of a coal BVH model."""
    vertices = np.array(bvh.vertices(), dtype=np.float32)
    tris = np.array(
        [[t[0], t[1], t[2]] for t in (bvh.tri_indices(i) for i in range(bvh.num_tris))], dtype=np.uint32
    )
    faces = np.cross(vertices[tris[:, 1]] - vertices[tris[:, 0]], vertices[tris[:, 2]] - vertices[tris[:, 0]])
    normals = np.zeros_like(vertices)
    for k in range(3):
        np.add.at(normals, tris[:, k], faces)
    normals /= np.maximum(np.linalg.norm(normals, axis=1, keepdims=True), 1e-12)
    return vertices, tris, normals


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


def camera(placements: list[pin.SE3], geometries: list[pin.GeometryObject]) -> tuple[np.ndarray, np.ndarray]:
    """(eye position, look target): the moving geometry's centre, seen from the front right and above."""
    every = np.array([m.translation for m in placements])  # (ngeoms, 3)
    moving = np.array(
        [m.translation for m, g in zip(placements, geometries, strict=True) if g.parentJoint != 0]
    ).reshape(-1, 3)
    focus = moving if len(moving) else every
    target = (focus.min(axis=0) + focus.max(axis=0)) / 2
    size = max(float(np.linalg.norm(every.max(axis=0) - every.min(axis=0))), 0.5)  # [m]
    direction = np.array([1.0, -1.2, 0.7]) / np.linalg.norm([1.0, -1.2, 0.7])
    return target + 1.3 * size * direction, target
