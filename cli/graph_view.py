"""Text and Graphviz DOT renderings of a compiled constraint graph (`plan graph`)."""

from __future__ import annotations

from leafwise.runtime.graph import ConstraintGraph


def render_text(graph: ConstraintGraph) -> str:
    """States (main first) with their constraints, then the transitions out of each main state."""
    everywhere = {id(c) for c in graph.global_constraints}
    lines = []
    if graph.global_constraints:  # listed once, not in every state (a humanoid's balance, locked joints)
        lines.append("in every state: " + ", ".join(c.name for c in graph.global_constraints))
    lines.append(
        f"states ({len(graph.main_states())} main, {len(graph.states) - len(graph.main_states())} waypoints):"
    )
    for s in graph.states:
        tag = "waypoint" if s.waypoint else f"priority {s.priority}"
        lines.append(f"  {s.name}  [{tag}]")
        own = [c.name for c in s.constraints if id(c) not in everywhere]
        lines.append("      constraints: " + (", ".join(own) or "-"))
        lines.append("      leaf:        " + (", ".join(c.name for c in s.leaf_constraints) or "-"))
    lines.append(f"edges ({len(graph.edges)}), by transition:")
    for state in graph.main_states():
        for t in graph.transitions[state.name]:
            lines.append(f"  {t.probability:.3f}  {t.name}  ({t.kind}: {state.name} -> {t.target.name})")
            for e in t.edges:
                lines.append(f"           {e.name}: {e.source.name} -> {e.target.name}")
                kept = [c.name for c in e.path_constraints if id(c) not in everywhere]
                lines.append("             keeps: " + (", ".join(kept) or "-"))
    return "\n".join(lines) + "\n"


def _quote(text: str) -> str:
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def render_dot(graph: ConstraintGraph) -> str:
    """Main states as boxes, waypoints as small points; edges labelled with the transition probability."""
    out = ["digraph constraint_graph {", "  rankdir=LR;", "  node [fontname=Helvetica];"]
    for s in graph.states:
        shape = "point" if s.waypoint else "box"
        out.append(f"  {_quote(s.name)} [shape={shape}];")
    first = {t.edges[0].name: t for ts in graph.transitions.values() for t in ts}
    for e in graph.edges:
        t = first.get(e.name)
        label = f"{e.name} ({t.probability:.2f})" if t else ""
        out.append(f"  {_quote(e.source.name)} -> {_quote(e.target.name)} [label={_quote(label)}];")
    out.append("}")
    return "\n".join(out) + "\n"
