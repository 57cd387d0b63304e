"""`<model> at <pose>` statements: in the scene, where a fixed root stands (each model once) or where a
mobile robot's base starts; in the goal, where a mobile robot's base ends. And the hint for an object."""

from __future__ import annotations

import math

import numpy as np
import pinocchio as pin

from leafwise.runtime.model.scene import pose_to_se3

from ..affordances.models import Object
from ..errors import CompileError, names_hint
from ..parse import syntax as st
from .resolved import SetJoints


def free_flying(loaded, name: str) -> bool:
    """`name` is an object with a free-flying root (it rests on a surface, a grasp carries it)."""
    a = loaded[name].affordance
    return isinstance(a, Object) and a.root_joint != "fixed"


def resting_surfaces(loaded, obj: str | None = None) -> list[str]:
    """The surfaces an object (`obj`, or any) may rest on: those of models that are not free-flying, and a
    free-flying object's faces but the first (the one it rests with itself: a block's top), not its own."""
    return [
        f"{n}.{c.name}"
        for n, item in loaded.items()
        if n != obj
        for k, c in enumerate(item.affordance.contacts)
        if k > 0 or not free_flying(loaded, n)
    ]


def place_hint(loaded, name: str) -> str:
    surfaces = resting_surfaces(loaded, name)
    return f"write `{name} on <surface> at (x, y)`; " + names_hint("surface", name, surfaces)


def once(first: dict, name: str, item, text: str, block: str = "scene") -> None:
    """Record where `name` is placed in `block`; a second placement is a mistake (which one would win?)."""
    if name in first:
        span = first[name].span
        written = text.splitlines()[span.line - 1].strip()
        raise CompileError(
            f"{name!r} is placed twice in the {block}",
            item.span,
            f"it is first placed at line {span.line}: `{written}`; keep one",
        )
    first[name] = item


def root_placements(placed, loaded, text: str) -> dict[str, tuple[float, ...]]:
    """World placements [XYZQUAT] of fixed-root models from the scene's `<model> at ...`."""
    out: dict[str, tuple[float, ...]] = {}
    first: dict[str, st.Placed] = {}
    for item in placed:
        name = item.model.text
        if name not in loaded:
            raise CompileError(f"unknown model {name!r}", item.model.span, names_hint("model", name, loaded))
        if free_flying(loaded, name):
            raise CompileError(
                f"{name!r} is a free-flying object: the scene puts it on a surface, not at a pose",
                item.span,
                place_hint(loaded, name),
            )
        once(first, name, item, text)
        if getattr(loaded[name].affordance, "root_joint", "fixed") == "fixed":
            out[name] = pose_of(item.pose)
    return out


def mobile_bases(specs) -> dict[str, str]:
    """Robot name → the kind of its moving root (freeflyer | planar), for the robots whose root moves."""
    return {s.name: s.root_joint for s in specs if s.kind == "robot" and s.root_joint != "fixed"}


def base_pose(item: st.Placed, kind: str) -> SetJoints:
    """A mobile base `at` a pose: its root's coordinates (a planar base takes x, y and the yaw)."""
    pose = pose_to_se3(pose_of(item.pose))
    if kind == "freeflyer":
        values = tuple(float(v) for v in pin.SE3ToXYZQUAT(pose))
    else:
        yaw = float(np.arctan2(pose.rotation[1, 0], pose.rotation[0, 0]))
        values = (
            float(pose.translation[0]),
            float(pose.translation[1]),
            float(np.cos(yaw)),
            float(np.sin(yaw)),
        )
    return SetJoints(item.span, ((f"{item.model.text}/root_joint", values),))


def goal_pose(item: st.Placed, mobile: dict[str, str], kinds: dict[str, str]) -> SetJoints:
    """A pose in the goal: only a mobile robot's base can be given one (`kinds`: model name -> its kind)."""
    name = item.model.text
    if name not in mobile:
        kind = kinds.get(name)
        if kind == "robot":
            hint = (
                f"a robot on a fixed base stays where the scene puts it: give its joints values "
                f"(`{name}.<joint> = 90 deg`), or leave it `{name} free`"
            )
        elif kind == "environment":
            hint = "an environment stays where the scene puts it: remove this line"
        else:
            hint = (
                f"an object rests on a surface: `{name} on <model>.<surface> at (x, y) [yaw a]`; "
                "a joint takes a value: `door.hinge = 70 deg`"
            )
        raise CompileError(
            f"{name!r} cannot be given a pose in the goal: only a mobile robot's base can",
            item.span,
            hint,
        )
    return base_pose(item, mobile[name])


def pose_of(pose: st.Pose) -> tuple[float, ...]:
    xyz = np.array([n.value for n in pose.xyz])
    if pose.quat is not None:
        q = [n.value for n in pose.quat]
        norm = math.hypot(*q)  # the parser refused a norm near zero; hypot cannot overflow on (1e200, ...)
        quat = pin.Quaternion(q[3] / norm, q[0] / norm, q[1] / norm, q[2] / norm)
        rotation = quat.matrix()
    elif pose.rpy is not None:
        rotation = pin.rpy.rpyToMatrix(*(n.value for n in pose.rpy))
    else:
        rotation = np.eye(3)
    return tuple(float(v) for v in pin.SE3ToXYZQUAT(pin.SE3(rotation, xyz)))
