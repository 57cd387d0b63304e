"""Contacts at one configuration of a plan: collisions beyond the graph's allowed contacts (which may
overlap by CONTACT_DEPTH at most) and the grasps an edge holds."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..constraints.base import Kinematics
from ..model.collision import CollisionChecker
from ..model.scene import Scene
from .format import CONTACT_DEPTH, GRASP_TOL
from .verify_report import Problems


class ContactChecks:
    """Collision and grasp checks at the kinematics' configuration; `checked` counts them."""

    def __init__(self, scene: Scene, kin: Kinematics, problems: Problems, checked: dict[str, int]):
        self.model, self.geom, self.kin = scene.model, scene.collision, kin
        self.problems, self.checked = problems, checked
        self._checker = CollisionChecker(scene)  # its GeometryData per allowed set: the planner's rule

    def geometry_data(self, allowed: frozenset) -> pin.GeometryData:
        """Every pair active: those allowed to touch collide only beyond CONTACT_DEPTH, the others at any
        overlap (the planner's collision checker's rule, from the same code)."""
        return self._checker.geometry_data(allowed)

    def collisions(self, at: str, gd: pin.GeometryData) -> None:
        """Every colliding pair at the kinematics' configuration (frames already placed)."""
        pin.updateGeometryPlacements(self.model, self.kin.data, self.geom, gd)
        pin.computeCollisions(self.geom, gd, False)
        self.checked["collision_checks"] += 1
        for k, res in enumerate(gd.collisionResults):
            if res.isCollision():
                cp = self.geom.collisionPairs[k]
                a, b = self.geom.geometryObjects[cp.first].name, self.geom.geometryObjects[cp.second].name
                if gd.collisionRequests[k].security_margin < 0:
                    self.problems.add(
                        "penetration",
                        f"{at}: {a!r} and {b!r} may touch but overlap by more than {CONTACT_DEPTH} m",
                    )
                else:
                    self.problems.add("collision", f"{at}: {a!r} and {b!r} collide")

    def grasp_frames(self, grasp):
        name = f"{grasp.gripper} grasps {grasp.handle}"
        return (
            name,
            self.model.getFrameId(grasp.gripper_frame),
            pin.XYZQUATToSE3(np.asarray(grasp.gripper_pose)),
            self.model.getFrameId(grasp.handle_frame),
            pin.XYZQUATToSE3(np.asarray(grasp.handle_pose)),
            np.asarray(grasp.mask, dtype=bool),
        )

    def grasps(self, at: str, grasps: list) -> None:
        data = self.kin.data
        for name, gf, gp, hf, hp, mask in grasps:
            error = pin.log6((data.oMf[gf] * gp).actInv(data.oMf[hf] * hp)).vector[mask]
            self.checked["grasp_checks"] += 1
            if error.size and float(np.max(np.abs(error))) > GRASP_TOL:
                self.problems.add(
                    "grasp",
                    f"{at}: {name} is off by {float(np.max(np.abs(error))):.4g} (log6, at most {GRASP_TOL})",
                )
