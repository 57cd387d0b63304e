"""Where a model is stated in a task: the statement a check's message points at."""

from __future__ import annotations

from ..errors import Span
from ..parse import syntax as st


def statement_of(task: st.TaskFile, block: str, model: str, placement: bool = False) -> Span | None:
    """The span of the last statement of `block` ("scene" or "goal") that places or sets `model` (its pose,
    a surface spot, one of its joints; with `placement`, its pose first), else the block's span."""
    found = None
    if placement:
        placed = [i for i in getattr(task, block) if isinstance(i, st.Placed) and i.model.text == model]
        if placed:
            return placed[-1].span
    for item in getattr(task, block):
        if isinstance(item, st.OnSurface) and item.object.text == model:
            found = item.span
        elif isinstance(item, st.Placed) and item.model.text == model:
            found = item.span
        elif isinstance(item, st.JointValue) and item.joint.text.split(".", 1)[0] == model:
            found = item.span
        elif isinstance(item, st.RobotConfig) and item.robot.text == model:
            found = item.span
    return found or task.section(block)
