"""A contact polygon written clockwise seen from outside: its normal (the right-hand rule of its points) then
points into the link's geometry, so an object resting on it is put down inside what it rests on (or the
object stands on its own face turned inwards), and the task fails later with a collision at the start that
says nothing of the polygon. Judged where it can be told: a point just in front of the polygon's centre is
inside the link's collision geometry and a point just behind it is not (a solid primitive; a mesh, whose
inside coal does not tell, is never judged)."""

from __future__ import annotations

import coal
import numpy as np

from leafwise.runtime.model.scene import Scene

from ..errors import CompileError
from .facts import Facts

PROBE = 0.003  # [m] how far in front of and behind the polygon's centre the points are
PROBE_RADIUS = 1e-4  # [m] the points, as spheres


def check_contact_sides(facts: Facts) -> None:
    """A CompileError at the polygon of the first contact whose normal points into its link's geometry."""
    for surface in facts.resolved.surfaces.values():
        if _inwards(facts.scene, surface.frame, surface.owner):
            raise CompileError(
                f"contact {surface.name!r}: its polygon's normal points into {surface.owner}'s geometry (its "
                "points run clockwise seen from outside), so what rests on it would rest inside it",
                surface.polygon_span or surface.span,
                "list the polygon's points the other way round: counter-clockwise seen from outside, the "
                "right-hand rule giving the outward normal",
            )


def _inwards(scene: Scene, frame_name: str, owner: str) -> bool:
    model = scene.model
    frame = model.frames[scene.frame_id(frame_name)]
    in_joint = frame.placement  # the surface frame (z: the normal) in its joint's frame
    front, behind = (in_joint.act(np.array([0.0, 0.0, z])) for z in (PROBE, -PROBE))
    geometries = [
        g
        for g in scene.collision.geometryObjects
        if g.parentJoint == frame.parentJoint and scene.geometry_owner.get(g.name) == owner
    ]
    return _inside(front, geometries) and not _inside(behind, geometries)


def _inside(point: np.ndarray, geometries) -> bool:
    probe, at = coal.Sphere(PROBE_RADIUS), coal.Transform3s(np.eye(3), point)
    for g in geometries:
        if isinstance(g.geometry, coal.BVHModelBase):
            continue  # a mesh's inside is not told
        placement = g.placement
        where = coal.Transform3s(placement.rotation, placement.translation)
        if coal.distance(probe, at, g.geometry, where, coal.DistanceRequest(), coal.DistanceResult()) < 0.0:
            return True
    return False
