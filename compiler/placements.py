"""Where the scene puts each model: fixed roots `at` a pose, free-flying objects `on` a surface, each once."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from . import syntax as st
from .affordances import Object
from .errors import CompileError, names_hint
from .resolved import ObjectInfo, SurfaceInfo


def free_flying(loaded, name: str) -> bool:
    """`name` is an object with a free-flying root (it rests on a surface, a grasp carries it)."""
    a = loaded[name].affordance
    return isinstance(a, Object) and a.root_joint != "fixed"


def resting_surfaces(loaded) -> list[str]:
    """The surfaces an object may rest on: those of models that are not free-flying (no stacking yet)."""
    return [
        f"{n}.{c.name}"
        for n, item in loaded.items()
        if not free_flying(loaded, n)
        for c in item.affordance.contacts
    ]


def place_hint(loaded, name: str) -> str:
    surfaces = resting_surfaces(loaded)
    return f"write `{name} on <surface> at (x, y)`; " + names_hint("surface", name, surfaces)


def _once(first: dict[str, st.Placed | st.OnSurface], name: str, item, text: str) -> None:
    """Record where `name` is placed; a second placement is a mistake (which one would win?)."""
    if name in first:
        span = first[name].span
        written = text.splitlines()[span.line - 1].strip()
        raise CompileError(
            f"{name!r} is placed twice in the scene",
            item.span,
            f"it is first placed at line {span.line}: `{written}`; keep one",
        )
    first[name] = item


def placements(task: st.TaskFile, loaded) -> dict[str, tuple[float, ...]]:
    """World placements [XYZQUAT] of fixed-root models from `<model> at ...` in the scene."""
    out: dict[str, tuple[float, ...]] = {}
    first: dict[str, st.Placed] = {}
    for item in task.scene:
        if not isinstance(item, st.Placed):
            continue
        name = item.model.text
        if name not in loaded:
            raise CompileError(f"unknown model {name!r}", item.model.span, names_hint("model", name, loaded))
        if free_flying(loaded, name):
            raise CompileError(
                f"{name!r} is a free-flying object: the scene puts it on a surface, not at a pose",
                item.span,
                place_hint(loaded, name),
            )
        _once(first, name, item, task.text)
        if getattr(loaded[name].affordance, "root_joint", "fixed") == "fixed":
            out[name] = pose_of(item.pose)
    return out


def pose_of(pose: st.Pose) -> tuple[float, ...]:
    xyz = np.array([n.value for n in pose.xyz])
    if pose.quat is not None:
        quat = pin.Quaternion(*(n.value for n in pose.quat[3:]), *(n.value for n in pose.quat[:3]))
        quat.normalize()
        rotation = quat.matrix()
    elif pose.rpy is not None:
        rotation = pin.rpy.rpyToMatrix(*(n.value for n in pose.rpy))
    else:
        rotation = np.eye(3)
    return tuple(float(v) for v in pin.SE3ToXYZQUAT(pin.SE3(rotation, xyz)))


def _rests(task: st.TaskFile) -> dict[str, st.OnSurface]:
    """`<object> on <surface> ...` of the scene by object name, each object at most once."""
    rests: dict[str, st.OnSurface] = {}
    for item in task.scene:
        if isinstance(item, st.OnSurface):
            _once(rests, item.object.text, item, task.text)
    return rests


def objects(task: st.TaskFile, cat, scene, scene_span) -> tuple[ObjectInfo, ...]:
    """Every object of the task; a free-flying one with the surface it rests on in the scene."""
    rests = _rests(task)
    out = []
    for name, item in cat.loaded.items():
        if not isinstance(item.affordance, Object):
            continue
        geoms = tuple(g for g, owner in scene.geometry_owner.items() if owner == name)
        joints = tuple(j for j, *_ in scene.joints() if j.startswith(f"{name}/"))
        if not free_flying(cat.loaded, name):
            out.append(ObjectInfo(name, True, joints, geoms, None, ()))
            continue
        if name not in rests:
            raise CompileError(
                f"object {name!r} must rest on a surface in the scene",
                scene_span,
                f"write `{name} on <environment>.<surface> at (x, y)`",
            )
        item_on = rests[name]
        contact = next((s for s in cat.surfaces.values() if s.owner == name), None)
        if contact is None:
            raise CompileError(
                f"object {name!r} has no contact surface to rest on",
                item_on.span,
                f"add a `contacts:` polygon to {item.path.name}",
            )
        names = [item_on.surface] + [
            g.surface for g in task.goal if isinstance(g, st.OnSurface) and g.object.text == name
        ]
        found: dict[str, SurfaceInfo] = {}
        for n in names:
            found.setdefault(n.text, surface(cat, n, name))
        out.append(ObjectInfo(name, False, joints, geoms, contact, tuple(found.values())))
    return tuple(out)


def surface(cat, name: st.Name, obj: str) -> SurfaceInfo:
    """The surface `name` that the free-flying object `obj` rests on: not its own, not another object's."""
    found = cat.surfaces.get(name.text)
    if found is None:
        raise CompileError(
            f"unknown surface {name.text!r}", name.span, names_hint("surface", name.text, cat.surfaces)
        )
    allowed = names_hint("surface", name.text, resting_surfaces(cat.loaded))
    if found.owner == obj:
        raise CompileError(f"{obj!r} cannot rest on its own surface {name.text!r}", name.span, allowed)
    if free_flying(cat.loaded, found.owner):
        raise CompileError(
            f"{name.text!r} belongs to the free-flying object {found.owner!r}: stacking objects "
            "is not supported yet",
            name.span,
            allowed,
        )
    return found
