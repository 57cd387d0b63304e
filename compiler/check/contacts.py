"""Contact polygons that do not lie on their link's geometry.

- Written clockwise seen from outside: its normal (the right-hand rule of its points) then points into the
  link's geometry, so an object resting on it is put down inside what it rests on (or the object stands on
  its own face turned inwards), and the task fails later with a collision at the start that says nothing
  of the polygon. Judged where it can be told: a point just in front of the polygon's centre is inside the
  link's collision geometry and a point just behind it is not (a solid primitive; a mesh, whose inside coal
  does not tell, is never judged).
- Off the geometry: the polygon's centre more than OFF from the link's collision geometry, outside it (what
  rests through it rests in mid-air, and `plan verify`, which checks resting against the polygon, would
  accept it) or inside a solid primitive (what rests through it sinks into its support)."""

from __future__ import annotations

import coal
import numpy as np

from leafwise.runtime.model.scene import Scene

from ..errors import CompileError
from .facts import Facts

PROBE = 0.003  # [m] how far in front of and behind the polygon's centre the points are
PROBE_RADIUS = 1e-4  # [m] the points, as spheres
OFF = 0.002  # [m] a polygon's centre farther than this from its link's geometry is off it


def check_contact_sides(facts: Facts) -> None:
    """A CompileError at the polygon of the first contact whose normal points into its link's geometry or
    that lies off it."""
    for surface in facts.resolved.surfaces.values():
        off = _off(facts.scene, surface.frame, surface.owner)
        if off is not None:
            side, then = ("outside", "in mid-air") if off > 0 else ("inside", "sunk into one another")
            raise CompileError(
                f"contact {surface.name!r}: its polygon's centre is {abs(off) * 100:.1f} cm {side} "
                f"{surface.owner}'s collision geometry on its link, so what rests through it would rest "
                f"{abs(off) * 100:.1f} cm {then}",
                surface.polygon_span or surface.span,
                "give the polygon's points on the face they stand for (its height in the link's frame: the "
                "URDF's collision origin plus half the box's size, for a box)",
            )
        if _inwards(facts.scene, surface.frame, surface.owner):
            raise CompileError(
                f"contact {surface.name!r}: its polygon's normal points into {surface.owner}'s geometry (its "
                "points run clockwise seen from outside), so what rests on it would rest inside it",
                surface.polygon_span or surface.span,
                "list the polygon's points the other way round: counter-clockwise seen from outside, the "
                "right-hand rule giving the outward normal",
            )


def _inwards(scene: Scene, frame_name: str, owner: str) -> bool:
    in_joint, geometries = _frame_and_geometries(scene, frame_name, owner)
    front, behind = (in_joint.act(np.array([0.0, 0.0, z])) for z in (PROBE, -PROBE))
    return _inside(front, geometries) and not _inside(behind, geometries)


def _off(scene: Scene, frame_name: str, owner: str) -> float | None:
    """The signed distance [m] from the polygon's centre to its link's collision geometry (negative: inside a
    primitive) when it is farther than OFF; None when it is on it, or the link has no geometry to tell."""
    in_joint, geometries = _frame_and_geometries(scene, frame_name, owner)
    if not geometries:
        return None
    centre = in_joint.translation
    nearest = _distance(centre, geometries)
    if nearest > OFF:
        return nearest
    solid = [
        g for g in geometries if not isinstance(g.geometry, coal.BVHModelBase)
    ]  # a mesh's inside: untold
    depth = _distance(centre, solid) if solid and nearest < -OFF else 0.0
    return depth if depth < -OFF else None


def _distance(point: np.ndarray, geometries) -> float:
    """The signed distance [m] from `point` to the nearest of `geometries` (negative inside a primitive)."""
    probe, at = coal.Sphere(PROBE_RADIUS), coal.Transform3s(np.eye(3), point)
    request = coal.DistanceRequest()
    return (
        min(
            coal.distance(probe, at, g.geometry, _transform(g), request, coal.DistanceResult())
            for g in geometries
        )
        + PROBE_RADIUS
    )


def _frame_and_geometries(scene: Scene, frame_name: str, owner: str):
    """The surface frame (z: the normal) in its joint's frame, and the owner's geometries on that joint."""
    frame = scene.model.frames[scene.frame_id(frame_name)]
    geometries = [
        g
        for g in scene.collision.geometryObjects
        if g.parentJoint == frame.parentJoint and scene.geometry_owner.get(g.name) == owner
    ]
    return frame.placement, geometries


def _transform(g) -> coal.Transform3s:
    return coal.Transform3s(g.placement.rotation, g.placement.translation)


def _inside(point: np.ndarray, geometries) -> bool:
    solid = [g for g in geometries if not isinstance(g.geometry, coal.BVHModelBase)]  # a mesh's: untold
    return bool(solid) and _distance(point, solid) - PROBE_RADIUS < 0.0
