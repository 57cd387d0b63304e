"""Pruning: the states and transitions on no path from the start state to the goal state are dropped before
the graph is bound (the planner would only waste draws on them), the probabilities of what remains out of each
state normalised again. A transition of probability 0 is never drawn: it is no path (a state reached only
through one is pruned)."""

from __future__ import annotations

from dataclasses import dataclass, replace

from .data import GraphData


@dataclass(frozen=True)
class Pruned:
    """Counts before and after pruning: main states, all states (with waypoints), edges, transitions."""

    before: tuple[int, int, int, int]
    after: tuple[int, int, int, int]

    @property
    def removed(self) -> bool:
        return self.before != self.after


def _counts(data: GraphData) -> tuple[int, int, int, int]:
    return (
        sum(not s.waypoint for s in data.states),
        len(data.states),
        len(data.edges),
        sum(len(ts) for ts in data.transitions.values()),
    )


def closure(links: dict[str, set[str]], seed: str) -> set[str]:
    """The states `links` (state -> the states one step on) lead to from `seed`, itself included."""
    seen, todo = {seed}, [seed]
    while todo:
        for nxt in links.get(todo.pop(), ()):
            if nxt not in seen:
                seen.add(nxt)
                todo.append(nxt)
    return seen


def targets(data: GraphData) -> dict:
    """Each transition's target state, by name."""
    return {
        t: data.states[data.edges[t.edges[-1]].target].name for ts in data.transitions.values() for t in ts
    }


def links(data: GraphData) -> tuple[dict[str, set[str]], dict[str, set[str]]]:
    """(state -> the states its transitions lead to, state -> the states whose transitions lead to it),
    through transitions of probability above 0: one of weight 0 is never drawn, so it leads nowhere."""
    target = targets(data)
    forward: dict[str, set[str]] = {}
    backward: dict[str, set[str]] = {}
    for state, ts in data.transitions.items():
        for t in ts:
            if t.probability > 0:
                forward.setdefault(state, set()).add(target[t])
                backward.setdefault(target[t], set()).add(state)
    return forward, backward


def prune(data: GraphData, start: str, goal: str) -> tuple[GraphData, Pruned]:
    """`data` without the main states that are not reached from `start` or do not lead to `goal`."""
    target = targets(data)
    forward, backward = links(data)
    keep = closure(forward, start) & closure(backward, goal)
    kept_transitions = {
        state: tuple(t for t in ts if target[t] in keep)
        for state, ts in data.transitions.items()
        if state in keep
    }
    used_edges = sorted({i for ts in kept_transitions.values() for t in ts for i in t.edges})
    used_states = sorted(
        {data.edges[i].source for i in used_edges}
        | {data.edges[i].target for i in used_edges}
        | {k for k, s in enumerate(data.states) if s.name in keep}
    )
    if len(used_edges) == len(data.edges) and len(used_states) == len(data.states):
        counts = _counts(data)
        return data, Pruned(counts, counts)
    state_at = {old: new for new, old in enumerate(used_states)}
    edge_at = {old: new for new, old in enumerate(used_edges)}
    edges = tuple(
        replace(data.edges[i], source=state_at[data.edges[i].source], target=state_at[data.edges[i].target])
        for i in used_edges
    )
    transitions = {}
    for state, ts in kept_transitions.items():
        total = sum(t.probability for t in ts)
        if total <= 0:  # only weight-0 transitions lead on: never drawn, as written
            total = 1.0
        transitions[state] = tuple(
            replace(t, edges=tuple(edge_at[i] for i in t.edges), probability=t.probability / total)
            for t in ts
        )
    pruned = GraphData(tuple(data.states[k] for k in used_states), edges, transitions)
    return pruned, Pruned(_counts(data), _counts(pruned))
