"""The constraint graph as the recording's graph view draws it: node ids, labels, colours, radii, places."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .shapes import hashed_color


@dataclass(frozen=True)
class GraphView:
    """Parallel lists, one entry per drawn node, and the directed edges between node ids."""

    ids: list[str]
    labels: list[str]
    colors: list[tuple[int, int, int]]
    radii: list[float]
    positions: list[list[float]]  # (n, 2) in the view's units
    edges: list[tuple[str, str]]


def graph_view(graph, first: str) -> GraphView:
    """States as nodes (waypoints small), one small node per transition labelled with its probability."""
    layout = graph_layout(graph, first)
    ids, labels, colors, radii, edges = [], [], [], [], []
    for s in graph.states:
        ids.append(s.name)
        labels.append(s.name.split(" | ")[0] if s.waypoint else s.name)
        colors.append((150, 150, 160) if s.waypoint else hashed_color(s.name))
        radii.append(5.0 if s.waypoint else 12.0)
    for state, transitions in graph.transitions.items():
        for t in transitions:
            ids.append(_label_id(state, t))
            labels.append(f"{t.kind} {t.probability:.2f}")
            colors.append((90, 90, 90))
            radii.append(2.0)
            edges += [(state, _label_id(state, t)), (_label_id(state, t), t.edges[0].target.name)]
            edges += [(e.source.name, e.target.name) for e in t.edges[1:]]
    return GraphView(ids, labels, colors, radii, [layout[i] for i in ids], edges)


def _label_id(state: str, transition) -> str:
    return f"{state} -> {transition.name}"


def graph_layout(graph, first: str) -> dict[str, list[float]]:
    """Graph view positions: main states on a circle (`first` on top: long labels stack best vertically),
    waypoints evenly along the chains between them, each transition's label beside its first edge (loops'
    labels outside the circle)."""
    mains = sorted(graph.main_states(), key=lambda s: s.name != first)
    radius = 0.0 if len(mains) == 1 else 200.0 * max(1.0, len(mains) / 2)
    angles = [2 * np.pi * i / len(mains) for i in range(len(mains))]
    pos = {
        s.name: radius * np.array([np.sin(a), -0.5 * np.cos(a)]) for s, a in zip(mains, angles, strict=True)
    }
    labels = {}
    for state, transitions in graph.transitions.items():
        for t in transitions:
            a, b = pos[state], pos[t.target.name]
            chain = [e.target.name for e in t.edges[:-1]]
            for k, name in enumerate(chain):
                pos.setdefault(name, a + (b - a) * (k + 1) / (len(chain) + 1))
            if t.edges[0].target.name == state:  # a loop: outside the circle
                out = a / np.linalg.norm(a) if np.linalg.norm(a) > 0 else np.array([0.0, -1.0])
                labels[_label_id(state, t)] = a + 30.0 * out
            else:
                d = pos[t.edges[0].target.name] - a
                normal = np.array([-d[1], d[0]]) / max(float(np.linalg.norm(d)), 1e-9)
                labels[_label_id(state, t)] = a + d / 2 + 90.0 * normal
    pos.update(labels)
    return {k: [float(v[0]), float(v[1])] for k, v in pos.items()}
