"""What the model says about its coordinates: which form unit vectors, which joints move each object."""

from __future__ import annotations

import pinocchio as pin

from .scene import Scene


def unit_ranges(model: pin.Model) -> list[tuple[str, int, int]]:
    """(joint name, first, end) of the coordinates that must form a unit vector (quaternions, cos/sin)."""
    out = []
    for j in range(1, model.njoints):
        joint, kind = model.joints[j], model.joints[j].shortname()
        offset = {
            "JointModelFreeFlyer": (3, 7),
            "JointModelSpherical": (0, 4),
            "JointModelPlanar": (2, 4),
        }.get(kind)
        if offset is None and joint.nq == 2 and joint.nv == 1:
            offset = (0, 2)
        if offset is not None:
            out.append((model.names[j], joint.idx_q + offset[0], joint.idx_q + offset[1]))
    return out


def object_joints(scene: Scene) -> dict[str, list[int]]:
    """Joint ids of every object model: by name prefix, or by its geometries' joints when unprefixed."""
    model, out = scene.model, {}
    for spec in scene.specs:
        if spec.kind != "object":
            continue
        if spec.prefix:
            joints = [j for j in range(1, model.njoints) if model.names[j].startswith(spec.prefix)]
        else:
            joints = sorted(
                {
                    g.parentJoint
                    for g in scene.collision.geometryObjects
                    if scene.geometry_owner.get(g.name) == spec.name and g.parentJoint > 0
                }
            )
        out[spec.name] = joints
    return out
