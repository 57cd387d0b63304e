"""The recording's 3D world, computed where the planner runs (pinocchio and coal, no rerun): the scene's
collision geometry described for drawing (primitives, or the mesh files its hulls were made of, which the
viewer reads itself: no mesh is parsed here), posed at a configuration; the point tree nodes are drawn at;
the camera; the solution's poses and the gripper's trace."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from .colors import hashed_color
from .messages import Drawn, Poses
from .shapes import camera, end_effector, geometry_names

MESH_FILES = (".stl", ".obj", ".glb", ".gltf")  # mesh files the Rerun viewer reads itself
ROBOT_COLOR = (140, 148, 166, 255)
OBJECT_COLOR = (235, 140, 40, 255)
MOVED = 0.01  # [m] an object the goal moves further (or turns) is drawn at its goal and framed there


class World:
    """The drawn geometry of `problem`'s scene and its placements at configurations."""

    def __init__(self, problem):
        self.scene, self.model = problem.scene, problem.scene.model
        self.data = self.scene.forest.data()  # no Data of the composite model (forest.py)
        self.geometry_data = pin.GeometryData(self.scene.collision)
        self.ee_frame, self.ee_offset = end_effector(problem)
        kinds = {s.name: s.kind for s in self.scene.specs}
        self.drawn, self.indices = [], []  # what is drawn, and its index among the collision geometry
        for k, (model, name, g) in enumerate(geometry_names(self.scene)):
            shape = _shape(g)
            if shape is not None:
                kind = kinds.get(model, "environment")
                self.drawn.append(Drawn(model, name, kind, shape, _color(kind, model), g.parentJoint == 0))
                self.indices.append(k)

    def placements(self, q: np.ndarray) -> list[pin.SE3]:
        """The drawn geometries' placements at q (copies)."""
        self._place(q)
        return [pin.SE3(self.geometry_data.oMg[k]) for k in self.indices]

    def poses(self, q: np.ndarray, which: list[int] | None = None) -> Poses:
        """The poses of the drawn geometries at q (of those in `which` only, when given)."""
        self._place(q)
        oMg = self.geometry_data.oMg
        indices = self.indices if which is None else [self.indices[i] for i in which]
        xyzquat = np.array([pin.SE3ToXYZQUAT(oMg[k]) for k in indices]).reshape(-1, 7)
        return Poses(xyzquat[:, :3], xyzquat[:, 3:])

    def camera(self, q: np.ndarray, goal: np.ndarray) -> tuple[np.ndarray, np.ndarray, list[int]]:
        """(eye, look target, indices of the drawn geometries hiding the robot from there): the robot at q
        and the objects the goal moves, where it puts them, framed."""
        geometries = [self.scene.collision.geometryObjects[k] for k in self.indices]
        robot = [d.kind == "robot" for d in self.drawn]
        moved = self.moved(q, goal)
        return camera(self.placements(q), geometries, robot, self.poses(goal, moved).translations)

    def moved(self, q: np.ndarray, goal: np.ndarray) -> list[int]:
        """The drawn geometries of objects that `goal` places elsewhere than q (by more than MOVED)."""
        objects = [i for i, d in enumerate(self.drawn) if d.kind == "object"]
        start, end = self.poses(q, objects), self.poses(goal, objects)
        apart = np.linalg.norm(end.translations - start.translations, axis=1) > MOVED
        turned = 1 - np.abs(np.sum(end.quaternions * start.quaternions, axis=1)) > MOVED**2
        return [i for i, a, t in zip(objects, apart, turned, strict=True) if a or t]

    def _place(self, q: np.ndarray) -> None:
        self.data.place_geometry(self.scene.collision, self.geometry_data, q)

    def ee_position(self, q: np.ndarray) -> np.ndarray:
        self.data.update(q)
        return (self.data.frame_placement(self.ee_frame) * self.ee_offset).translation.copy()

    def plan(self, segments) -> dict:
        """The solution, one step per configuration: the moving geometries' poses (k, n_moving, 3 and 4),
        the gripper's trace (k, 3), each step's time [s], where each segment starts, its edge's name, states
        and colour."""
        steps, starts, stamps = [], [], []
        for seg in segments:
            starts.append(len(steps))
            first = 1 if steps else 0
            steps += list(seg.configurations[first:])
            if getattr(seg, "times", None) is not None:
                stamps += [float(t) for t in seg.times[first:]]
        moving = [i for i, d in enumerate(self.drawn) if not d.fixed]
        poses = [self.poses(q, moving) for q in steps]
        return {
            "moving": moving,
            "translations": np.array([p.translations for p in poses]),
            "quaternions": np.array([p.quaternions for p in poses]),
            "trace": np.array([self.ee_position(q) for q in steps]).reshape(-1, 3),
            "starts": starts,
            # [s] of robot time per step (the plan's TOPP-RA times); untimed: one step per second
            "stamps": stamps if len(stamps) == len(steps) else [float(i) for i in range(len(steps))],
            "names": [f"{s.edge.name}  ({s.edge.source.name} → {s.edge.target.name})" for s in segments],
            "colors": [hashed_color(s.edge.main_state.name, 0.75) for s in segments],
        }


def _shape(g: pin.GeometryObject) -> tuple | None:
    shape = g.geometry
    if isinstance(shape, pin.coal.Box):
        return ("box", tuple(float(v) for v in shape.halfSide))
    if isinstance(shape, pin.coal.Cylinder):
        return ("cylinder", 2 * float(shape.halfLength), float(shape.radius))
    if isinstance(shape, pin.coal.Sphere):
        return ("sphere", float(shape.radius))
    if g.meshPath and Path(g.meshPath).suffix.lower() in MESH_FILES and Path(g.meshPath).is_file():
        return ("mesh", g.meshPath, tuple(float(v) for v in g.meshScale))
    return None


def _color(kind: str, model: str) -> tuple[int, int, int, int]:
    """Robots grey, objects orange, the environment beige (each model its own shade)."""
    if kind == "robot":
        return ROBOT_COLOR
    if kind == "object":
        return OBJECT_COLOR
    return (*hashed_color(model, 0.8, 0.3, hues=(0.07, 0.13)), 255)
