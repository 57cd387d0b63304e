"""Grasp rules and transition probabilities of a task: which gripper may hold which handle, and how often."""

from __future__ import annotations

from fnmatch import fnmatchcase

from ..errors import CompileError, Span, names_hint
from ..parse import syntax as st
from .catalogue import Catalogue
from .resolved import Weight


def _matches(pattern: st.Name, names, kind: str) -> list[str]:
    found = [n for n in names if fnmatchcase(n, pattern.text)]
    if not found:
        raise CompileError(
            f"no {kind} matches {pattern.text!r}", pattern.span, names_hint(kind, pattern.text, names)
        )
    return found


def allowed_pairs(rules: tuple[st.GraspRule, ...], grippers, handles) -> tuple[tuple[str, str], ...]:
    """All pairs when no rule allows any; otherwise what `allow` rules add, in order, minus what `forbid`
    rules remove (a later rule overrides an earlier one)."""
    allowed = set() if any(r.allow for r in rules) else {(g, h) for g in grippers for h in handles}
    for rule in rules:
        pairs = {
            (g, h)
            for g in _matches(rule.gripper, grippers, "gripper")
            for h in _matches(rule.handle, handles, "handle")
        }
        allowed = allowed | pairs if rule.allow else allowed - pairs
    return tuple((g, h) for g in grippers for h in handles if (g, h) in allowed)


def _models_hint(cat: Catalogue) -> str:
    models = ", ".join(f"{name} ({item.affordance.kind})" for name, item in cat.loaded.items())
    return f"imported models are: {models}; import a robot whose affordance file has `grippers:`"


def grasp_rules(rules: tuple[st.GraspRule, ...], cat: Catalogue, first_import: Span | None):
    """The (gripper, handle) pairs the rules allow, in declaration order; a task whose robots have no
    gripper, or whose rules allow nothing, is a mistake."""
    grippers, handles = list(cat.grippers), list(cat.handles)
    if not grippers:
        raise CompileError("no robot of the task has a gripper", first_import, _models_hint(cat))
    allowed = allowed_pairs(rules, grippers, handles)
    if not allowed and handles:
        raise CompileError(
            "the grasp rules allow no gripper to hold any handle",
            rules[-1].span if rules else None,
            f"grippers are: {', '.join(grippers)}; handles are: {', '.join(handles)}",
        )
    return allowed


def weights(probabilities: tuple[st.Probability, ...]) -> tuple[dict[str, Weight], dict[str, Weight]]:
    """The written weights by edge kind and by transition name."""
    kinds = {p.kind: Weight(p.value.value, p.span) for p in probabilities if p.kind}
    edges = {p.edge: Weight(p.value.value, p.span) for p in probabilities if p.edge}
    return kinds, edges
