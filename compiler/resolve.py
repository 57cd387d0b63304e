"""Name resolution: a parsed task and its affordance files become a ResolvedTask bound to the composite model."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pinocchio as pin

from leafwise.runtime.scene import FrameSpec, ModelSpec, Scene

from . import syntax as st
from .affordance_loader import LoadedAffordance, check_names, load_affordance
from .affordances import Environment, Object, Robot
from .errors import CompileError, names_hint
from .packages import package_dirs
from .resolved import GripperInfo, HandleInfo, ObjectInfo, ResolvedTask, SurfaceInfo
from .resolve_scene import ConfigurationBuilder
from .rules import graph_spec
from .settings import planner_settings

KIND_ORDER = {"robot": 0, "object": 1, "environment": 2}


@dataclass
class Catalogue:
    """Everything the imports declare, by full name (`ur5`, `ur5.gripper`, `box.top`, `table.top`)."""

    loaded: dict[str, LoadedAffordance]
    grippers: dict[str, GripperInfo]
    handles: dict[str, HandleInfo]
    surfaces: dict[str, SurfaceInfo]


def _load_imports(task: st.TaskFile) -> dict[str, LoadedAffordance]:
    base = Path(task.path).parent
    loaded: dict[str, LoadedAffordance] = {}
    for imp in task.imports:
        item = load_affordance(base / imp.path, imp.span)
        name = item.affordance.name
        if name in loaded:
            raise CompileError(f"two imported files define a model named {name!r}", imp.span,
                               f"the first is {loaded[name].path}; rename one with `name:`")
        loaded[name] = item
    return dict(sorted(loaded.items(), key=lambda kv: KIND_ORDER[kv[1].affordance.kind]))


def _placements(task: st.TaskFile, loaded: dict[str, LoadedAffordance]) -> dict[str, tuple[float, ...]]:
    """World placements [XYZQUAT] of fixed-root models from `<model> at ...` in the scene."""
    out = {}
    for item in task.scene:
        if isinstance(item, st.Placed):
            name = item.model.text
            if name not in loaded:
                raise CompileError(f"unknown model {name!r}", item.model.span, names_hint("model", name, loaded))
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


def _model_specs(loaded, placements) -> list[ModelSpec]:
    specs = []
    for name, item in loaded.items():
        a = item.affordance
        specs.append(ModelSpec(name, a.kind, str(item.urdf), str(item.srdf) if item.srdf else None, getattr(a, "root_joint", "fixed"),
                               placements.get(name, (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)), f"{name}/"))
    return specs


def _frames(loaded) -> list[FrameSpec]:
    frames = []
    for name, item in loaded.items():
        a = item.affordance
        for g in getattr(a, "grippers", ()):
            frames.append(FrameSpec(f"{name}/gripper:{g.name}", f"{name}/{g.frame}", g.pose))
        for h in getattr(a, "handles", ()):
            frames.append(FrameSpec(f"{name}/handle:{h.name}", f"{name}/{h.frame}", h.pose))
        for c in a.contacts:
            frames.append(FrameSpec(f"{name}/contact:{c.name}", f"{name}/{c.link}", c.frame()))
    return frames


def _geometries_on(scene: Scene, links: set[str]) -> tuple[str, ...]:
    return tuple(g.name for g in scene.collision.geometryObjects if scene.model.frames[g.parentFrame].name in links)


def _catalogue(loaded, scene: Scene) -> Catalogue:
    grippers, handles, surfaces = {}, {}, {}
    for name, item in loaded.items():
        a, p = item.affordance, f"{name}/"
        check_names(item, scene.model, p)
        for g in getattr(a, "grippers", ()):
            links = {p + link for link in g.contact_links}
            grippers[f"{name}.{g.name}"] = GripperInfo(
                f"{name}.{g.name}", name, f"{p}gripper:{g.name}", p + g.frame, g.pose, g.clearance,
                _geometries_on(scene, links))
        for h in getattr(a, "handles", ()):
            handles[f"{name}.{h.name}"] = HandleInfo(
                f"{name}.{h.name}", name, f"{p}handle:{h.name}", p + h.frame, h.pose, h.clearance,
                h.approach, h.mask, h.offset)
        for c in a.contacts:
            frame = pin.XYZQUATToSE3(np.array(c.frame()))
            polygon = tuple(tuple(frame.actInv(np.array(v))[:2]) for v in c.polygon)
            surfaces[f"{name}.{c.name}"] = SurfaceInfo(
                f"{name}.{c.name}", name, f"{p}contact:{c.name}", _geometries_on(scene, {p + c.link}), polygon)
    return Catalogue(loaded, grippers, handles, surfaces)


def _objects(task: st.TaskFile, cat: Catalogue, scene: Scene) -> tuple[ObjectInfo, ...]:
    rests = {i.object.text: i for i in task.scene if isinstance(i, st.OnSurface)}
    out = []
    for name, item in cat.loaded.items():
        a = item.affordance
        if not isinstance(a, Object):
            continue
        geoms = tuple(g for g, owner in scene.geometry_owner.items() if owner == name)
        joints = tuple(j for j, *_ in scene.joints() if j.startswith(f"{name}/"))
        if a.root_joint == "fixed":
            out.append(ObjectInfo(name, True, joints, geoms, None, None))
            continue
        if name not in rests:
            raise CompileError(f"object {name!r} must rest on a surface in the scene",
                               _section_span(task, "scene"), f"write `{name} on <environment>.<surface> at (x, y)`")
        item_on = rests[name]
        contact = next((s for s in cat.surfaces.values() if s.owner == name), None)
        if contact is None:
            raise CompileError(f"object {name!r} has no contact surface to rest on", item_on.span,
                               f"add a `contacts:` polygon to {item.path.name}")
        out.append(ObjectInfo(name, False, joints, geoms, contact, _surface(cat, item_on.surface)))
    return tuple(out)


def _surface(cat: Catalogue, name: st.Name) -> SurfaceInfo:
    surfaces = {k: v for k, v in cat.surfaces.items()
                if isinstance(cat.loaded[v.owner].affordance, (Environment, Object, Robot))}
    if name.text not in surfaces:
        raise CompileError(f"unknown surface {name.text!r}", name.span, names_hint("surface", name.text, surfaces))
    return surfaces[name.text]


def _section_span(task: st.TaskFile, keyword: str):
    return next((s.span for s in task.sections if s.keyword == keyword), None)


def resolve(task: st.TaskFile) -> ResolvedTask:
    """Check every name of `task` against its affordance files and the models they load."""
    loaded = _load_imports(task)
    if not loaded:
        raise CompileError("the task imports no affordance file", None,
                           'start with `import "affordances/<robot>.yaml", ...`')
    specs = _model_specs(loaded, _placements(task, loaded))
    scene = _build_scene(specs, _frames(loaded), task)
    cat = _catalogue(loaded, scene)
    objects = _objects(task, cat, scene)
    spec = graph_spec(task, cat, objects)
    configs = ConfigurationBuilder(task, cat, scene, objects)
    q_start = configs.start()
    template, free = configs.goal(q_start)
    return ResolvedTask(task.path, task.text, tuple(specs), tuple(_frames(loaded)), tuple(package_dirs()), spec,
                        q_start, template, free, planner_settings(task), scene)


def _build_scene(specs, frames, task) -> Scene:
    try:
        return Scene(specs, package_dirs(), frames)
    except KeyError as err:  # a frame's parent missing: check_names reports it with a span below
        scene = Scene(specs, package_dirs())
        for name, item in _load_imports(task).items():
            check_names(item, scene.model, f"{name}/")
        raise CompileError(f"unknown frame {err}", None) from err
    except (ValueError, RuntimeError) as err:
        raise CompileError(f"cannot load the scene's models: {err}", _section_span(task, "scene")) from err
