"""Placement rules (`placements { allow box on shelf.* ; forbid * on table.top }`): where each free-flying
object may be put down on the way. An object may always rest where it starts and where it ends; `allow`
rules add surfaces, `forbid` rules take them away again (a later rule overrides an earlier one, as grasp
rules do), and no rule may take away a start's or a goal's surface."""

from __future__ import annotations

from fnmatch import fnmatchcase

from ..errors import CompileError, names_hint
from ..parse import syntax as st


def rest_rules(
    rules: tuple[st.RestRule, ...],
    resting: dict[str, tuple[str, ...]],
    candidates: dict[str, list[str]],
    surfaces: list[str],
) -> dict[str, tuple[str, ...]]:
    """`resting` (each free-flying object's start and goal surfaces) with what the rules allow and forbid;
    `candidates`: the surfaces each object could rest on at all; `surfaces`: every surface's name."""
    out = {obj: list(names) for obj, names in resting.items()}
    for rule in rules:
        objects = [o for o in resting if fnmatchcase(o, rule.object.text)]
        if not objects:
            hint = names_hint("free-flying object", rule.object.text, list(resting))
            raise CompileError(f"no free-flying object matches {rule.object.text!r}", rule.object.span, hint)
        named = [s for s in surfaces if fnmatchcase(s, rule.surface.text)]
        if not named:
            carriers = [s for s in surfaces if any(s in c for c in candidates.values())]  # no resting faces
            hint = names_hint("surface", rule.surface.text, carriers or surfaces)
            raise CompileError(f"no surface matches {rule.surface.text!r}", rule.surface.span, hint)
        pairs = [(o, s) for o in objects for s in named if s in candidates[o]]
        if not pairs:
            raise CompileError(
                f"{rule.surface.text!r} cannot carry {' or '.join(objects)}",
                rule.surface.span,
                _why_not(objects[0], named[0], candidates[objects[0]]),
            )
        for obj, surface in pairs:
            if rule.allow and surface not in out[obj]:
                out[obj].append(surface)
            elif not rule.allow and surface in resting[obj]:
                raise CompileError(
                    f"{obj!r} {'starts' if surface == resting[obj][0] else 'ends'} on {surface}: "
                    "a rule cannot forbid it to rest there",
                    rule.span,
                    f"forbid only surfaces {obj} neither starts nor ends on"
                    + (" (a pattern matches them too: narrow it)" if "*" in rule.surface.text else ""),
                )
            elif not rule.allow and surface in out[obj]:
                out[obj].remove(surface)
    return {obj: tuple(names) for obj, names in out.items()}


def _why_not(obj: str, surface: str, candidates: list[str]) -> str:
    """Why `surface` cannot carry `obj`, and what can."""
    if surface.split(".", 1)[0] == obj:
        reason = f"{surface} is {obj}'s own"
    else:
        reason = f"{surface} is the face its object rests on"
    return f"{reason}; " + names_hint("surface", surface, candidates)
