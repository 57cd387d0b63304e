"""The imports of a task: its affordance files loaded (each once, each model named once), and what they
make the scene load: one model per file, the operational frames of its grippers, handles and surfaces."""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

from leafwise.runtime.model.scene import FrameSpec, ModelSpec

from ..affordances.loader import LoadedAffordance, load_affordance
from ..errors import CompileError, resolved
from ..language import MAX_MODELS
from ..parse import syntax as st

KIND_ORDER = {"robot": 0, "object": 1, "environment": 2}
IDENTITY = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0)


def load_imports(imports: tuple[st.Import, ...], task_path: str) -> dict[str, LoadedAffordance]:
    """The imported files by model name: robots first, then objects, then environments."""
    base = Path(task_path).parent
    loaded: dict[str, LoadedAffordance] = {}
    files: dict[tuple, st.Import] = {}
    read: dict[Path, LoadedAffordance] = {}  # a file imported under several names is read once
    for imp in imports:
        path = resolved(base / imp.path, "affordance file", imp.span)
        key = (path, imp.alias.text if imp.alias else None)
        if key in files:
            first = files[key]
            spelt = f" as {first.path!r}" if first.path != imp.path else ""
            raise CompileError(
                f"{imp.path!r} is imported twice" + (f" as {imp.alias.text}" if imp.alias else ""),
                imp.span,
                f"it is first imported{spelt} at line {first.span.line}, column {first.span.column}; "
                + (
                    "remove one" if imp.alias else "remove one, or name each instance: `as box_a`, `as box_b`"
                ),
            )
        files[key] = imp
        if len(files) > MAX_MODELS:
            raise CompileError(
                f"a task imports at most {MAX_MODELS} models: this is model {len(files)}",
                imp.span,
                "every model adds collision pairs with all the others; "
                "split the task, or merge fixed objects into one URDF",
            )
        if path not in read:
            read[path] = load_affordance(base / imp.path, imp.span)
        item = read[path]
        if imp.alias is not None:  # another instance of the file's model, under its own name
            item = replace(item, affordance=item.affordance.model_copy(update={"name": imp.alias.text}))
        name = item.affordance.name
        if name in loaded:
            raise CompileError(
                f"two imports define a model named {name!r}",
                imp.alias.span if imp.alias else imp.span,
                f"the first is {loaded[name].path}; name this one with `as <name>` (or rename one with `name:`)",
            )
        loaded[name] = item
    return dict(sorted(loaded.items(), key=lambda kv: KIND_ORDER[kv[1].affordance.kind]))


def model_specs(loaded: dict[str, LoadedAffordance], placements: dict[str, tuple]) -> tuple[ModelSpec, ...]:
    """One model per file, its root where `placements` (model name → XYZQUAT) puts it."""
    return tuple(
        ModelSpec(
            name,
            item.affordance.kind,
            str(item.urdf),
            str(item.srdf) if item.srdf else None,
            getattr(item.affordance, "root_joint", "fixed"),
            placements.get(name, IDENTITY),
            f"{name}/",
            item.affordance.collisions.disable,
            item.affordance.collisions.check,
        )
        for name, item in loaded.items()
    )


def frame_name(model: str, kind: str, entry: str) -> str:
    """The operational frame the compiler adds for a model's gripper, handle or contact surface."""
    return f"{model}/{kind}:{entry}"


def frame_specs(loaded: dict[str, LoadedAffordance]) -> tuple[FrameSpec, ...]:
    frames = []
    for name, item in loaded.items():
        a = item.affordance
        for g in getattr(a, "grippers", ()):
            frames.append(FrameSpec(frame_name(name, "gripper", g.name), f"{name}/{g.frame}", g.pose))
        for h in getattr(a, "handles", ()):
            frames.append(FrameSpec(frame_name(name, "handle", h.name), f"{name}/{h.frame}", h.pose))
        for c in a.contacts:
            frames.append(FrameSpec(frame_name(name, "contact", c.name), f"{name}/{c.link}", c.frame()))
    return tuple(frames)
