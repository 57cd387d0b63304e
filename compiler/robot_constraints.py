"""Robot-wide constraints of affordance files (a humanoid's balance) as runtime constraints kept from the start."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from leafwise.runtime.constraints.base import Constraint, Kinematics
from leafwise.runtime.constraints.com import CenterOfMass
from leafwise.runtime.constraints.grasp import RelativePose
from leafwise.runtime.constraints.locked import LockedJoint
from leafwise.runtime.constraints.placement import Level

from .affordances import Robot
from .errors import CompileError, names_hint

LEVEL_ROWS = {"z", "rx", "ry"}  # a pose in the world on these rows only: a Level constraint


def _frame(scene, loaded, robot: str, name: str, key: tuple) -> int:
    if name == "world":
        return 0
    frames = [f.name[len(robot) + 1 :] for f in scene.model.frames if f.name.startswith(f"{robot}/")]
    if name not in frames:
        raise CompileError(
            f"robot {robot!r} has no frame {name!r}", loaded.span(*key), names_hint("frame", name, frames)
        )
    return scene.frame_id(f"{robot}/{name}")


def _root_joint(scene, robot: str) -> int:
    joints = [j for j, *_ in scene.joints() if j.startswith(f"{robot}/")]
    return scene.joint_id(joints[0])


def global_constraints(loaded: dict, scene, q_start: np.ndarray) -> tuple[Constraint, ...]:
    """One runtime constraint per `constraints:` entry of every robot, its right-hand side read at q_start."""
    kin = Kinematics(scene.model)
    kin.update(q_start, jacobians=True)
    out: list[Constraint] = []
    for robot, item in loaded.items():
        a = item.affordance
        if not isinstance(a, Robot):
            continue
        for i, c in enumerate(a.constraints):
            ref = _frame(scene, item, robot, c.relative_to, ("constraints", i, "relative_to"))
            name = f"{robot}.{c.name}"
            if c.type == "pose":
                frame = _frame(scene, item, robot, c.frame, ("constraints", i, "frame"))
                if ref == 0 and set(c.rows) <= LEVEL_ROWS:  # height and tilt in world axes: sliding is free
                    level = Level(name, frame, 0, [r in c.rows for r in ("z", "rx", "ry")], np.zeros(3))
                    level.rhs = level.full_value(kin)[level.rows]
                    out.append(level)
                    continue
                target = kin.placement(ref).actInv(kin.placement(frame))
                out.append(RelativePose(name, ref, frame, pin.SE3(target), c.mask()))
            else:
                com = CenterOfMass(name, scene.model, _root_joint(scene, robot), ref, c.mask())
                com.rhs = com.value(kin)
                out.append(com)
    return tuple(out)


def locked_joints(scene, joints, q_start: np.ndarray) -> tuple[LockedJoint, ...]:
    """A fixed LockedJoint per joint the task locks (`lock baxter.head_pan`), at its start value."""
    kin = Kinematics(scene.model)
    kin.update(q_start, jacobians=False)
    out = []
    for jid in sorted(joints):
        lock = LockedJoint(
            f"locked {scene.model.names[jid].replace('/', '.', 1)}", scene.model, jid, leaf=False
        )
        lock.rhs = lock.value(kin)
        out.append(lock)
    return tuple(out)
