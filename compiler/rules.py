"""Grasp rules and transition probabilities of a task: which gripper may hold which handle, and how often."""

from __future__ import annotations

from fnmatch import fnmatchcase

from . import syntax as st
from .errors import CompileError, names_hint
from .resolved import GraphSpec, Weight


def _matches(pattern: st.Name, names, kind: str) -> list[str]:
    found = [n for n in names if fnmatchcase(n, pattern.text)]
    if not found:
        raise CompileError(
            f"no {kind} matches {pattern.text!r}", pattern.span, names_hint(kind, pattern.text, names)
        )
    return found


def allowed_pairs(task: st.TaskFile, grippers, handles) -> tuple[tuple[str, str], ...]:
    """All pairs when no rule allows any; otherwise what `allow` rules add, in order, minus what `forbid`
    rules remove (a later rule overrides an earlier one)."""
    rules = task.rules
    allowed = set() if any(r.allow for r in rules) else {(g, h) for g in grippers for h in handles}
    for rule in rules:
        pairs = {
            (g, h)
            for g in _matches(rule.gripper, grippers, "gripper")
            for h in _matches(rule.handle, handles, "handle")
        }
        allowed = allowed | pairs if rule.allow else allowed - pairs
    return tuple((g, h) for g in grippers for h in handles if (g, h) in allowed)


def _models_hint(cat) -> str:
    models = ", ".join(f"{name} ({item.affordance.kind})" for name, item in cat.loaded.items())
    return f"imported models are: {models}; import a robot whose affordance file has `grippers:`"


def graph_spec(task: st.TaskFile, cat, objects) -> GraphSpec:
    grippers = list(cat.grippers)
    handles = [h for h, info in cat.handles.items() if any(o.name == info.object for o in objects)]
    if not grippers:
        raise CompileError(
            "no robot of the task has a gripper",
            task.imports[0].span if task.imports else None,
            _models_hint(cat),
        )
    allowed = allowed_pairs(task, grippers, handles)
    if not allowed and handles:
        span = task.rules[-1].span if task.rules else None
        raise CompileError(
            "the grasp rules allow no gripper to hold any handle",
            span,
            f"grippers are: {', '.join(grippers)}; handles are: {', '.join(handles)}",
        )
    kinds = {p.kind: Weight(p.value.value, p.span) for p in task.probabilities if p.kind}
    edges = {p.edge: Weight(p.value.value, p.span) for p in task.probabilities if p.edge}
    return GraphSpec(
        tuple(cat.grippers[g] for g in grippers),
        tuple(cat.handles[h] for h in handles),
        tuple(objects),
        allowed,
        kinds,
        edges,
    )
