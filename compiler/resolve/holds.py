"""`<robot>.<gripper> grasps <object>.<handle>` in the goal: the task ends with the handle held (a handover,
a tool kept in hand). Each gripper holds one handle, each handle is held by one gripper, by a pair the grasp
rules allow, and an object held is not also put on a surface."""

from __future__ import annotations

from ..errors import CompileError, names_hint
from ..parse import syntax as st
from .catalogue import Catalogue


def goal_grasps(
    scene: list[st.Holding],
    goal: list[st.Holding],
    goal_rests: list[st.OnSurface],
    cat: Catalogue,
    allowed: tuple[tuple[str, str], ...],
    text: str,
) -> tuple[tuple[str, str], ...]:
    """The (gripper, handle) pairs the goal holds, in the grippers' declaration order."""
    for item in scene:
        raise CompileError(
            f"`{item.gripper.text} grasps {item.handle.text}` belongs in the goal: a task starts with nothing held",
            item.span,
            "put the object on a surface in the scene; the goal may say which gripper holds it at the end",
        )
    by_gripper: dict[str, st.Holding] = {}
    by_handle: dict[str, st.Holding] = {}
    resting = {r.object.text: r for r in goal_rests}
    for item in goal:
        g, h = item.gripper.text, item.handle.text
        if g not in cat.grippers:
            raise CompileError(
                f"unknown gripper {g!r}", item.gripper.span, names_hint("gripper", g, cat.grippers)
            )
        if h not in cat.handles:
            raise CompileError(
                f"unknown handle {h!r}", item.handle.span, names_hint("handle", h, cat.handles)
            )
        if (g, h) not in allowed:
            raise CompileError(
                f"the grasp rules do not let {g} grasp {h}",
                item.span,
                f"add `allow {g} grasps {h}` to the `grasps` block, or remove the `forbid` rule that names it",
            )
        for seen, key, what in (
            (by_gripper, g, f"{g} holds two handles"),
            (by_handle, h, f"{h} is held twice"),
        ):
            if key in seen:
                first = seen[key].span
                raise CompileError(
                    f"{what} in the goal",
                    item.span,
                    f"it is first held at line {first.line}: `{text.splitlines()[first.line - 1].strip()}`; keep one",
                )
            seen[key] = item
        obj = cat.handles[h]
        if obj in resting:
            first = resting[obj].span
            raise CompileError(
                f"{obj} is both held and put on a surface in the goal",
                item.span,
                f"line {first.line} puts it on {resting[obj].surface.text}: keep one of the two",
            )
    order = list(cat.grippers)
    return tuple(sorted(((g, i.handle.text) for g, i in by_gripper.items()), key=lambda p: order.index(p[0])))
