"""The recording's summary: the task, the result and its statistics, the plan, the transitions and states."""

from __future__ import annotations


def summary_markdown(task: str | None, graph, result) -> str:
    """Markdown: the result and its statistics (once known, `result` None before), then the plan,
    transitions and states."""
    lines = [f"# {task or 'leafwise plan'}", ""]
    lines += ["*planning…*", ""] if result is None else _result_lines(result)
    lines += ["", "## Transitions", ""]
    for state, transitions in graph.transitions.items():
        lines += [
            f"- {state} → **{t.name}** ({t.kind}, p = {t.probability:.3f}, {len(t.edges)} edges)"
            for t in transitions
        ]
    lines += ["", "## States", ""]
    for s in graph.states:
        kind = "waypoint" if s.waypoint else f"priority {s.priority}"
        lines.append(
            f"- **{s.name}** ({kind}, {len(s.constraints)} constraints, "
            f"{len(s.leaf_constraints)} leaf constraints)"
        )
    return "\n".join(lines)


def _result_lines(result) -> list[str]:
    lines = [f"**{'solved' if result.solved else 'not solved'}**, {len(result.segments)} segments", ""]
    lines += ["| statistic | value |", "|---|---|"] + [
        f"| {k} | {v:.4g} |" if isinstance(v, float) else f"| {k} | {v} |" for k, v in result.stats.items()
    ]
    lines += ["", "## Plan", ""] + [
        f"{i}. {seg.edge.name} ({len(seg.configurations)} configurations)"
        for i, seg in enumerate(result.segments)
    ]
    return lines
