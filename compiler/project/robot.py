"""Robot-wide constraints as runtime constraints kept from the start: the affordance files' `constraints:`
(a humanoid's balance) and the task's locked joints, their right-hand sides read at the start."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from leafwise.runtime.constraints.base import Constraint, Kinematics
from leafwise.runtime.constraints.com import CenterOfMass
from leafwise.runtime.constraints.grasp import RelativePose
from leafwise.runtime.constraints.locked import LockedJoint
from leafwise.runtime.constraints.placement import Level
from leafwise.runtime.model.scene import Scene

from ..resolve.resolved import RobotWide

LEVEL_ROWS = {"z", "rx", "ry"}  # a pose in the world on these rows only: a Level constraint


def global_constraints(
    constraints: tuple[RobotWide, ...], scene: Scene, q_start: np.ndarray
) -> tuple[Constraint, ...]:
    """One runtime constraint per `constraints:` entry of every robot, its right-hand side read at q_start."""
    kin = Kinematics(scene.model, scene.forest)
    kin.update(q_start, jacobians=True)
    out: list[Constraint] = []
    for c in constraints:
        ref = _frame_id(scene, c.relative_to)
        if c.type == "pose":
            frame = _frame_id(scene, c.frame)
            if ref == 0 and set(c.rows) <= LEVEL_ROWS:  # height and tilt in world axes: sliding is free
                level = Level(c.name, frame, 0, [r in c.rows for r in ("z", "rx", "ry")], np.zeros(3))
                level.rhs = level.full_value(kin)[level.rows]
                out.append(level)
                continue
            target = kin.placement(ref).actInv(kin.placement(frame))
            out.append(RelativePose(c.name, ref, frame, pin.SE3(target), c.mask))
        else:
            com = CenterOfMass(c.name, scene.model, scene.joint_id(c.root_joint), ref, c.mask)
            com.rhs = com.value(kin)
            out.append(com)
    return tuple(out)


def _frame_id(scene: Scene, name: str | None) -> int:
    return scene.frame_id(name) if name is not None else 0  # None: the world


def locked_joints(scene: Scene, joints, q_start: np.ndarray) -> tuple[LockedJoint, ...]:
    """A fixed LockedJoint per joint the task locks (`lock baxter.head_pan`, prefixed names), at its start
    value, in configuration order."""
    kin = Kinematics(scene.model, scene.forest)
    kin.update(q_start, jacobians=False)
    out = []
    for jid in sorted(scene.joint_id(j) for j in joints):
        lock = LockedJoint(
            f"locked {scene.model.names[jid].replace('/', '.', 1)}", scene.model, jid, leaf=False
        )
        lock.rhs = lock.value(kin)
        out.append(lock)
    return tuple(out)
