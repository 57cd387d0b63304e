"""The goal state is reached from the start state through the transitions the grasp rules leave (and that
have a probability above 0, as pruning counts them), and each object the goal moves is held on some such
way: an object moved on the surface it stands on ends in the start's own state, which the start reaches by
standing still, but it only leaves its leaf held."""

from __future__ import annotations

from ..errors import CompileError
from ..graph.data import GraphData
from ..graph.prune import closure, links
from ..parse import syntax as st
from .locate import statement_of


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


def check_held_on_the_way(
    task: st.TaskFile, data: GraphData, start: str, goal: str, moved: list[str], handles: dict[str, str]
) -> None:
    """A CompileError at the goal statement of the first object in `moved` that no state on a way from
    `start` to `goal` holds (`handles`: handle -> its object; probabilities of 0 close ways)."""
    forward, backward = links(data)
    on_the_way = closure(forward, start) & closure(backward, goal)
    held = {handles.get(h) for s in data.states if s.name in on_the_way for _, h in s.grasps}
    for obj in moved:
        if obj not in held:
            raise CompileError(
                f"the goal moves {obj}, but no way from the start state to the goal state the probabilities "
                f"allow grasps it",
                statement_of(task, "goal", obj),
                f"give a grasp of {obj} a probability above 0 in the `probabilities` block (`plan graph` lists "
                "the transitions)",
            )
