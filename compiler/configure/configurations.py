"""The start and goal configurations on the kinematic model: resolved statements applied to coordinates,
objects put on their surfaces, and which goal coordinates are left for the planner to choose."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from leafwise.runtime.model.scene import Scene

from ..errors import CompileError
from ..resolve.resolved import Lock, Rest, SetJoints

_FLIP = pin.SE3(pin.utils.rotate("x", np.pi), np.zeros(3))


class Configurations:
    """Writes resolved statements into configurations of `kinematics` (a Scene without geometry)."""

    def __init__(self, kinematics: Scene):
        self.scene, self.model = kinematics, kinematics.model
        self.data = kinematics.forest.data()

    def coordinates(self, joint: str) -> slice:
        j = self.model.joints[self.scene.joint_id(joint)]
        return slice(j.idx_q, j.idx_q + j.nq)

    def set(self, q: np.ndarray, sets: tuple[SetJoints, ...]) -> set[int]:
        """Write the joints' coordinates in order; returns the configuration indices written."""
        touched = set()
        for s in sets:
            for joint, values in s.values:
                at = self.coordinates(joint)
                q[at] = values
                touched |= set(range(at.start, at.stop))
        return touched

    def rest(self, q: np.ndarray, rest: Rest) -> None:
        """Put the object's root so its contact face lies on the surface at (x, y, yaw)."""
        self.data.update(q)
        surface = self.data.frame_placement(self.scene.frame_id(rest.frame))
        target = pin.SE3(pin.utils.rotate("z", rest.yaw), np.array([rest.x, rest.y, 0.0]))
        contact = self.model.frames[self.scene.frame_id(rest.contact)].placement  # in the root joint
        q[self.coordinates(rest.root)] = pin.SE3ToXYZQUAT(surface * target * _FLIP * contact.inverse())

    def free(self, touched: set[int]) -> np.ndarray:
        """The goal coordinates the planner chooses: robot joints the goal does not set."""
        free = np.zeros(self.model.nq, dtype=bool)
        for spec in self.scene.specs:
            if spec.kind != "robot":
                continue
            for name, iq, nq, _ in self.scene.joints():
                if name.startswith(spec.prefix):
                    for k in range(iq, iq + nq):
                        free[k] = k not in touched
        return free

    def keep_locked(self, free: np.ndarray, locks: dict[str, Lock], template, q_start, goal) -> None:
        """Locked joints are not free at the goal, and no goal statement moves one."""
        for joint, lock in locks.items():
            at = self.coordinates(joint)
            free[at] = False
            if not np.allclose(template[at], q_start[at], atol=1e-9):
                name = joint.replace("/", ".", 1)
                s = next((s for s in goal if joint in s.joints), None)
                if s is None:
                    raise AssertionError("a locked joint moved by no goal statement")
                raise CompileError(
                    f"{name} is locked (line {lock.span.line}): the goal cannot move it",
                    s.span,
                    f"remove this value, or the `lock {lock.pattern}` line",
                )
