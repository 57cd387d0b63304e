"""The goal state is reached from the start state through the transitions the grasp rules leave (and that
have a probability above 0, as pruning counts them)."""

from __future__ import annotations

from ..errors import CompileError
from ..graph.data import GraphData
from ..graph.prune import closure, links
from ..parse import syntax as st


def check_reachable(task: st.TaskFile, data: GraphData, start: str, goal: str) -> None:
    if goal in closure(links(data)[0], start):
        return
    raise CompileError(
        f"no sequence of grasps and releases the rules allow leads from the start state ({start!r}) to the "
        f"goal state ({goal!r})",
        task.section("goal"),
        "allow the grasps the goal needs in the `grasps` block, with a probability above 0 (`plan graph` lists "
        "the transitions)",
    )
