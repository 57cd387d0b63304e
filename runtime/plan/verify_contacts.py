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
    """Collision checks at a configuration and grasp checks at the kinematics' one; `checked` counts them."""

    def __init__(self, scene: Scene, kin: Kinematics, problems: Problems, checked: dict[str, int]):
        self.model, self.geom, self.kin = scene.model, scene.collision, kin
        self.problems, self.checked = problems, checked
        self._checker = CollisionChecker(scene)  # the planner's rule, from the same code

    def collisions(self, at: str, q: np.ndarray, allowed: frozenset) -> None:
        """Every colliding pair at q: those allowed to touch collide only beyond CONTACT_DEPTH, the others at
        any overlap (the planner's collision checker's rule)."""
        self.checked["collision_checks"] += 1
        for a, b, may_touch in self._checker.collisions(q, allowed):
            if may_touch:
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
        kin = self.kin
        for name, gf, gp, hf, hp, mask in grasps:
            error = pin.log6((kin.placement(gf) * gp).actInv(kin.placement(hf) * hp)).vector[mask]
            self.checked["grasp_checks"] += 1
            if error.size and float(np.max(np.abs(error))) > GRASP_TOL:
                self.problems.add(
                    "grasp",
                    f"{at}: {name} is off by {float(np.max(np.abs(error))):.4g} (log6, at most {GRASP_TOL})",
                )
