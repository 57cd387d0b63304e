"""The goal state is reached from the start state through the transitions the grasp rules leave."""

from __future__ import annotations

from ..errors import CompileError
from ..graph.data import GraphData
from ..parse import syntax as st


def reachable(data: GraphData, start: str) -> set[str]:
    """The main states some sequence of transitions leads to from `start` (itself included)."""
    seen, todo = {start}, [start]
    while todo:
        for t in data.transitions.get(todo.pop(), ()):
            target = data.states[data.edges[t.edges[-1]].target].name
            if target not in seen:
                seen.add(target)
                todo.append(target)
    return seen


def check_reachable(task: st.TaskFile, data: GraphData, start: str, goal: str) -> None:
    if goal in reachable(data, start):
        return
    raise CompileError(
        f"no sequence of grasps and releases the rules allow leads from the start state ({start!r}) to the "
        f"goal state ({goal!r})",
        task.section("goal"),
        "allow the grasps the goal needs in the `grasps` block (`plan graph` lists the transitions)",
    )
