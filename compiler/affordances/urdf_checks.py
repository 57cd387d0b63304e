"""What pinocchio's URDF parser accepts but no model means: a joint's limits the wrong way round or
negative, a moving joint's zero axis, a box, sphere or cylinder of no size; each a CompileError at the
attribute that says it, in the URDF."""

from __future__ import annotations

import math
import re
from pathlib import Path

from leafwise.errors import ModelFileError
from leafwise.runtime.model.urdf import Element, elements

from ..errors import CompileError, Span

MOVING = ("revolute", "continuous", "prismatic")
# per shape, its size attributes; a collision shape of size 0 is refused too (it encloses nothing)
SHAPES = {"box": ("size",), "sphere": ("radius",), "cylinder": ("radius", "length")}
LIMIT_HINT = "a joint's <limit> has lower <= upper, and effort and velocity >= 0 (in N or N m, m/s or rad/s)"


def check_urdf(path: Path) -> None:
    """Raise a CompileError at the first degenerate value of the URDF `path`; a file that is not XML, or
    a value that is not a number, is left to the loader, which reports it."""
    try:
        tree = elements(str(path))
    except (ModelFileError, OSError):
        return
    text = None
    for element in tree:
        problem = _problem(tree, element)
        if problem is not None:
            if text is None:
                text = path.read_text(encoding="utf-8", errors="replace").split("\n")
            attribute, message, hint = problem
            raise CompileError(message, _attribute_span(str(path), text, element, attribute), hint)


def _problem(tree: list[Element], element: Element) -> tuple[str, str, str] | None:
    """(attribute, message, hint) of what is wrong with `element`, or None."""
    parent = tree[element.parent] if element.parent is not None else None
    if element.tag == "limit" and parent is not None and parent.tag == "joint":
        return _limit_problem(element, parent)
    if element.tag == "axis" and parent is not None and parent.attributes.get("type") in MOVING:
        xyz = _numbers(element.attributes.get("xyz"))
        if xyz is not None and len(xyz) == 3 and math.hypot(*xyz) < 1e-9:
            joint = parent.attributes.get("name", "?")
            return (
                "xyz",
                f"joint {joint!r} has a zero axis",
                "an <axis xyz> is a non-zero direction: 1 0 0 ...",
            )
    if element.tag in SHAPES:
        return _shape_problem(tree, element)
    return None


def _limit_problem(limit: Element, joint: Element) -> tuple[str, str, str] | None:
    name = joint.attributes.get("name", "?")
    values = {key: _number(limit.attributes.get(key)) for key in ("lower", "upper", "effort", "velocity")}
    lower, upper = values["lower"], values["upper"]
    if (
        joint.attributes.get("type") in ("revolute", "prismatic")
        and None not in (lower, upper)
        and lower > upper
    ):
        message = f"joint {name!r}: its lower limit {lower:g} is above its upper limit {upper:g}"
        return "lower", message, LIMIT_HINT
    for key in ("effort", "velocity"):
        if values[key] is not None and values[key] < 0:
            return key, f"joint {name!r}: its {key} limit is negative ({values[key]:g})", LIMIT_HINT
    return None


def _shape_problem(tree: list[Element], shape: Element) -> tuple[str, str, str] | None:
    owner = _ancestor(tree, shape, ("collision", "visual"))
    if owner is None:
        return None
    link = _ancestor(tree, shape, ("link",))
    where = f"link {link.attributes.get('name', '?')!r}" if link is not None else "a link"
    for attribute in SHAPES[shape.tag]:
        sizes = _numbers(shape.attributes.get(attribute))
        if sizes is None:
            continue
        smallest = min(sizes, default=1.0)
        if smallest < 0 or (smallest == 0 and owner.tag == "collision"):
            return (
                attribute,
                f"{where}: the <{shape.tag}> of its <{owner.tag}> has a {attribute} of {smallest:g}",
                f"a <{shape.tag}>'s {attribute} is a length above 0 [m]",
            )
    return None


def _ancestor(tree: list[Element], element: Element, tags: tuple[str, ...]) -> Element | None:
    index = element.parent
    while index is not None:
        if tree[index].tag in tags:
            return tree[index]
        index = tree[index].parent
    return None


def _number(text: str | None) -> float | None:
    values = _numbers(text)
    return values[0] if values is not None and len(values) == 1 else None


def _numbers(text: str | None) -> list[float] | None:
    """The finite numbers of an attribute's value; None when there is none or one is not a number."""
    if text is None:
        return None
    try:
        values = [float(word) for word in text.split()]
    except ValueError:
        return None
    return values if values and all(math.isfinite(v) for v in values) else None


def _attribute_span(path: str, lines: list[str], element: Element, attribute: str) -> Span:
    """The span of `attribute`'s value in `element` (written within a few lines of its start), else the
    element's start."""
    pattern = re.compile(rf"""\b{re.escape(attribute)}\s*=\s*(["'])([^"']*)\1""")
    for number in range(element.line, min(len(lines), element.line + 8) + 1):
        start = element.column - 1 if number == element.line else 0
        found = pattern.search(lines[number - 1], start)
        if found is not None:
            column = found.start(2) + 1
            return Span(path, number, column, number, column + max(1, len(found.group(2))))
    return Span(path, element.line, element.column)
