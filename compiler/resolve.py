"""Name resolution: a parsed task and its affordance files become a ResolvedTask on the composite model."""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np

from leafwise.runtime.model.scene import FrameSpec, ModelSpec, Scene, pose_to_se3

from . import syntax as st
from .affordance_loader import LoadedAffordance, check_names, load_affordance
from .errors import CompileError, Span
from .packages import package_dirs
from .placements import objects, placements
from .resolve_scene import ConfigurationBuilder
from .resolved import GripperInfo, HandleInfo, ResolvedTask, SurfaceInfo
from .robot_constraints import global_constraints, locked_joints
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
    files: dict[Path, st.Import] = {}
    for imp in task.imports:
        path = (base / imp.path).resolve()
        if path in files:
            first = files[path]
            spelt = f" as {first.path!r}" if first.path != imp.path else ""
            raise CompileError(
                f"{imp.path!r} is imported twice",
                imp.span,
                f"it is first imported{spelt} at line {first.span.line}, column {first.span.column}; "
                "remove one",
            )
        files[path] = imp
        item = load_affordance(base / imp.path, imp.span)
        name = item.affordance.name
        if name in loaded:
            raise CompileError(
                f"two imported files define a model named {name!r}",
                imp.span,
                f"the first is {loaded[name].path}; rename one with `name:`",
            )
        loaded[name] = item
    return dict(sorted(loaded.items(), key=lambda kv: KIND_ORDER[kv[1].affordance.kind]))


def _model_specs(loaded, placements) -> list[ModelSpec]:
    specs = []
    for name, item in loaded.items():
        a = item.affordance
        specs.append(
            ModelSpec(
                name,
                a.kind,
                str(item.urdf),
                str(item.srdf) if item.srdf else None,
                getattr(a, "root_joint", "fixed"),
                placements.get(name, (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)),
                f"{name}/",
            )
        )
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
    return tuple(
        g.name for g in scene.collision.geometryObjects if scene.model.frames[g.parentFrame].name in links
    )


def _catalogue(loaded, scene: Scene) -> Catalogue:
    grippers, handles, surfaces = {}, {}, {}
    for name, item in loaded.items():
        a, p = item.affordance, f"{name}/"
        check_names(item, scene.model, p)
        for g in getattr(a, "grippers", ()):
            links = {p + link for link in g.contact_links}
            grippers[f"{name}.{g.name}"] = GripperInfo(
                f"{name}.{g.name}",
                name,
                f"{p}gripper:{g.name}",
                p + g.frame,
                g.pose,
                g.clearance,
                _geometries_on(scene, links),
            )
        for h in getattr(a, "handles", ()):
            handles[f"{name}.{h.name}"] = HandleInfo(
                f"{name}.{h.name}",
                name,
                f"{p}handle:{h.name}",
                p + h.frame,
                h.pose,
                h.clearance,
                h.approach,
                h.mask,
                h.offset,
            )
        for c in a.contacts:
            frame = pose_to_se3(c.frame())
            polygon = tuple(tuple(frame.actInv(np.array(v))[:2]) for v in c.polygon)
            surfaces[f"{name}.{c.name}"] = SurfaceInfo(
                f"{name}.{c.name}", name, f"{p}contact:{c.name}", _geometries_on(scene, {p + c.link}), polygon
            )
    return Catalogue(loaded, grippers, handles, surfaces)


def _section_span(task: st.TaskFile, keyword: str):
    return next((s.span for s in task.sections if s.keyword == keyword), None)


def _check_goal(task: st.TaskFile) -> None:
    """A task says where things should end up: an empty or missing `goal` block is a mistake."""
    if task.goal:
        return
    goal, scene = _section_span(task, "goal"), _section_span(task, "scene")
    if goal is not None:
        span = Span(goal.path, goal.line, goal.column, goal.line, goal.column + len("goal"))
    elif scene is not None and scene.end_line is not None:
        span = Span(scene.path, scene.end_line, scene.end_column)  # just after the scene block
    else:
        span = Span(task.path, 1, 1)
    raise CompileError(
        "the task has no goal", span, "add e.g. `goal { box on table.top at (x, y) }`", source=task.text
    )


def resolve(task: st.TaskFile, visuals: bool = True) -> ResolvedTask:
    """Check every name of `task` against its affordance files and the models they load (`visuals`: load
    the visual meshes too, for a recording)."""
    loaded = _load_imports(task)
    if not loaded:
        raise CompileError(
            "the task imports no affordance file",
            Span(task.path, 1, 1),
            'start with `import "affordances/<robot>.yaml", ...`',
            source=task.text,
        )
    specs = _model_specs(loaded, placements(task, loaded))
    scene = _build_scene(specs, _frames(loaded), task, visuals)
    cat = _catalogue(loaded, scene)
    objs = objects(task, cat, scene, _section_span(task, "scene"))
    spec = graph_spec(task, cat, objs)
    configs = ConfigurationBuilder(task, cat, scene, objs)
    q_start = configs.start()
    _check_goal(task)
    template, free = configs.goal(q_start)
    robot_wide = global_constraints(loaded, scene, q_start) + locked_joints(scene, configs.locked(), q_start)
    return ResolvedTask(
        task.path,
        task.text,
        tuple(specs),
        tuple(_frames(loaded)),
        tuple(package_dirs()),
        spec,
        q_start,
        template,
        free,
        planner_settings(task),
        scene,
        configs.start_rests,
        configs.goal_rests,
        robot_wide,
    )


def _build_scene(specs, frames, task, visuals: bool = True) -> Scene:
    try:
        return Scene(specs, package_dirs(), frames, visuals)
    except KeyError as err:  # a frame's parent missing: check_names reports it with a span below
        scene = Scene(specs, package_dirs())
        for name, item in _load_imports(task).items():
            check_names(item, scene.model, f"{name}/")
        raise CompileError(f"unknown frame {err}", None) from err
    except (ValueError, RuntimeError) as err:
        raise CompileError(f"cannot load the scene's models: {err}", _section_span(task, "scene")) from err
