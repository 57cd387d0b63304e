"""The constraint graph as the recording's graph view draws it: the main states (waypoint states folded into
the transitions that pass through them), one small node per transition between two states, and per state
and transition the counts of the search so far: nodes and leaves per tree, attempts and successes. Plain
data (no graph objects): it is sent to the recording's writer process."""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .shapes import hashed_color

UNVISITED = (170, 170, 178)  # a state no tree reached yet
TRANSITION = (110, 110, 110)  # a transition never taken
TAKEN = (40, 150, 60)  # a transition that reached its target at least once
SOLUTION = (220, 30, 30)  # the states and transitions the solution goes through
WIDE = 2.2  # the layout's width over its height
PLACES = (0.4, 0.33, 0.47, 0.27, 0.53, 0.6, 0.2, 0.67)  # where along its chord a transition's node may go
CHAR, LINE = 5.8, 19.0  # the graph view's label font: a character's width, a line's height (view units)


@dataclass(frozen=True)
class TransitionView:
    state: str  # the source
    name: str
    kind: str
    probability: float
    target: str

    @property
    def id(self) -> str:
        return f"{self.state} -> {self.name}"

    @property
    def loop(self) -> bool:
        return self.target == self.state


@dataclass(frozen=True)
class GraphView:
    """The drawn nodes (states first, then the transitions between two states), their places, the directed
    edges between ids, every transition (loops included) and each state's leaf constraints (name, rows)."""

    states: list[str]
    transitions: list[TransitionView]
    positions: dict[str, list[float]]  # id -> (2,) in the view's units
    edges: list[tuple[str, str]]
    leaf_rows: dict[str, list[tuple[str, int]]]

    @property
    def ids(self) -> list[str]:
        return self.states + [t.id for t in self.transitions if not t.loop]


@dataclass
class GraphCounts:
    """What the search did so far, per state and transition, as the graph view's labels tell it."""

    nodes: dict[str, list[int]] = field(default_factory=dict)  # state -> [start tree, goal tree]
    leaves: dict[str, int] = field(default_factory=dict)  # state -> leaves explored (both trees)
    attempts: dict[tuple[str, str], list[int]] = field(default_factory=dict)  # (state, transition) -> [n, ok]
    solution: set[str] = field(default_factory=set)  # ids of states and transitions the solution uses
    reasons: dict[tuple[str, str], dict[str, int]] = field(default_factory=dict)  # failures by reason

    def node(self, tree_index: int, state: str) -> None:
        self.nodes.setdefault(state, [0, 0])[tree_index] += 1

    def attempt(self, state: str, transition: str, reached: bool, reason: str | None = None) -> None:
        """One more attempt along `transition` out of `state`; `reason`: why it failed, when known."""
        counts = self.attempts.setdefault((state, transition), [0, 0])
        counts[0] += 1
        counts[1] += int(reached)
        if not reached and reason:
            why = self.reasons.setdefault((state, transition), {})
            why[reason] = why.get(reason, 0) + 1


def graph_view(graph, first: str) -> GraphView:
    """Main states on an ellipse (`first` on top), each transition between two of them as a small node on
    the chord it follows, near its source where its label overlaps no other; loops are told in their
    state's label."""
    mains = sorted((s.name for s in graph.main_states()), key=lambda name: name != first)
    radius = 0.0 if len(mains) == 1 else 50.0 * max(2.4, len(mains) / 2)
    angles = [2 * np.pi * i / len(mains) for i in range(len(mains))]
    pos = {  # an ellipse wider than high: labels are wide, views too
        name: radius * np.array([WIDE * np.sin(a), -np.cos(a)]) for name, a in zip(mains, angles, strict=True)
    }
    loops: dict[str, list[str]] = {}
    transitions, edges = [], []
    for state, ts in graph.transitions.items():
        for t in ts:
            view = TransitionView(state, t.name, t.kind, float(t.probability), t.target.name)
            transitions.append(view)
            if view.loop:
                loops.setdefault(state, []).append(t.kind)
    counts = "999 + 999 nodes, 99 leaves"  # the widest counts line
    boxes = [_box(pos[name], ["START", *name.split(", "), counts, *loops.get(name, [])]) for name in mains]
    for view in transitions:
        if view.loop:
            continue
        pos[view.id] = _free_place(pos[view.state], pos[view.target], [view.kind + " 9999/9999"], boxes)
        boxes.append(_box(pos[view.id], [view.kind + " 9999/9999"]))
        edges += [(view.state, view.id), (view.id, view.target)]
    positions = {k: [float(v[0]), float(v[1])] for k, v in pos.items()}
    leaf_rows = {s.name: [(c.name, len(c.rhs)) for c in s.leaf_constraints] for s in graph.states}
    return GraphView(mains, transitions, positions, edges, leaf_rows)


def _box(centre: np.ndarray, lines: list[str]) -> tuple[np.ndarray, np.ndarray]:
    """(centre, half size) of a label of `lines` in the view's units (the viewer's font, measured)."""
    half = np.array([CHAR * max(len(line) for line in lines) / 2 + 5.0, LINE * len(lines) / 2 + 3.0])
    return centre, half


def _free_place(a: np.ndarray, b: np.ndarray, lines: list[str], boxes) -> np.ndarray:
    """A place on the chord from a to b (near a first, either side of it: a -> b and b -> a apart) where a
    label of `lines` overlaps the fewest of `boxes`, by area."""
    d = b - a
    normal = np.array([-d[1], d[0]]) / max(float(np.linalg.norm(d)), 1e-9)
    best, least = None, np.inf
    for along in PLACES:
        for side in (20.0, 45.0, 70.0):
            centre = a + d * along + side * normal
            _, half = _box(centre, lines)
            overlap = sum(float(np.prod(np.clip(half + h - np.abs(centre - c), 0.0, None))) for c, h in boxes)
            if overlap < least:
                best, least = centre, overlap
            if least == 0.0:
                return best
    return best


def graph_nodes(view: GraphView, counts: GraphCounts, roles: dict[str, str]):
    """(labels, colours, radii) of the view's nodes, in `view.ids` order."""
    labels, colors, radii = [], [], []
    loops: dict[str, list[TransitionView]] = {}
    for t in view.transitions:
        if t.loop:
            loops.setdefault(t.state, []).append(t)
    for name in view.states:
        start, goal = counts.nodes.get(name, (0, 0))
        lines = ([roles[name].upper()] if name in roles else []) + name.split(", ")
        lines.append(f"{start} + {goal} nodes, {counts.leaves.get(name, 0)} leaves")
        lines += [f"{t.kind} {_reached(counts, t)}" for t in loops.get(name, [])]
        labels.append("\n".join(lines))
        on_path = name in counts.solution
        colors.append(SOLUTION if on_path else hashed_color(name) if start + goal else UNVISITED)
        radii.append(16.0 if on_path or name in roles else 12.0)
    for t in view.transitions:
        if t.loop:
            continue
        n, ok = counts.attempts.get((t.state, t.name), (0, 0))
        labels.append(f"{t.kind} {ok}/{n}")
        on_path = t.id in counts.solution
        colors.append(SOLUTION if on_path else TAKEN if ok else TRANSITION)
        radii.append(6.0 if on_path else 3.0 + min(3.0, float(np.log10(1 + n))))
    return labels, colors, radii


def _reached(counts: GraphCounts, t: TransitionView) -> str:
    n, ok = counts.attempts.get((t.state, t.name), (0, 0))
    return f"{ok}/{n} reached"
