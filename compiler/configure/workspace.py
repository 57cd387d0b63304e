"""Bounds of the moving roots (free-flying objects, mobile bases): the box around the surfaces that stay
where the scene puts them, the fixed robots' bases and where the mobile bases start and end, plus a margin."""

from __future__ import annotations

import numpy as np

from leafwise.runtime.model.scene import Scene

from ..resolve.resolved import Surface

WORKSPACE_MARGIN = 1.0  # [m] around the surfaces and robot bases, for free-flying objects


def moving_roots(kinematics: Scene):
    """(model spec, root joint, freeflyer | planar) for every model whose root moves."""
    model = kinematics.model
    return [
        (spec, model.joints[kinematics.joint_id(f"{spec.prefix}root_joint")], spec.root_joint)
        for spec in kinematics.specs
        if spec.root_joint != "fixed"
    ]


def bounds(kinematics: Scene, q: np.ndarray, goal: np.ndarray, surfaces: dict[str, Surface]) -> dict:
    """Root joint name → (lower, upper) coordinates: translations in the workspace of the start `q` (the
    mobile bases at `goal` too), rotation coordinates in [-1, 1]."""
    data = kinematics.forest.data()
    data.update(q)
    roots = moving_roots(kinematics)
    moving = {spec.name for spec, _, _ in roots}
    points = [
        data.frame_placement(kinematics.frame_id(s.frame)).act(np.array([x, y, 0.0]))
        for s in surfaces.values()
        if s.owner not in moving  # not a free object's own faces (placed later) nor a mobile base's
        for x, y in s.polygon
    ]  # the corners of the surfaces that stay where the scene puts them
    points += [
        np.asarray(s.placement[:3]) for s in kinematics.specs if s.kind == "robot" and s.root_joint == "fixed"
    ]
    for spec, j, kind in roots:  # where mobile bases start and end; objects rest on the surfaces above
        if spec.kind == "robot":
            for at in (q, goal):
                points.append(
                    at[j.idx_q : j.idx_q + 3]
                    if kind == "freeflyer"
                    else np.append(at[j.idx_q : j.idx_q + 2], 0)
                )
    lo = np.min(points, axis=0) - WORKSPACE_MARGIN
    hi = np.max(points, axis=0) + WORKSPACE_MARGIN
    out = {}
    for spec, j, kind in roots:
        n = 3 if kind == "freeflyer" else 2  # translation coordinates, then a quaternion or (cos, sin)
        rotation = np.ones(j.nq - n)
        out[f"{spec.prefix}root_joint"] = (
            np.concatenate([lo[:n], -rotation]),
            np.concatenate([hi[:n], rotation]),
        )
    return out
