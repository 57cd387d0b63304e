"""The recording's summary: the task, the result and its statistics, the plan, what the search tried and
where it failed, the transitions and states."""

from __future__ import annotations


def summary_markdown(task: str | None, result: list[str] | None, story: list[str], graph: list[str]) -> str:
    """Markdown: the result (`result_lines`, None while planning), the search's `story` (attempts,
    failures), then the graph's transitions and states (`graph_lines`)."""
    lines = [f"# {task or 'leafwise plan'}", ""]
    result = ["*planning…*", ""] if result is None else result
    return "\n".join(lines + result[:2] + list(story) + [""] + result[2:] + list(graph))


def graph_lines(graph) -> list[str]:
    lines = ["", "## Transitions", ""]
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
    return lines


def result_lines(solved: bool, segments: list[str], stats: dict) -> list[str]:
    """`segments`: the plan's segments as their edges' names."""
    lines = [f"**{'solved' if solved else 'not solved'}**, {len(segments)} segments", ""]
    lines += ["## Statistics", "", "| statistic | value |", "|---|---|"] + [
        f"| {k} | {v:.4g} |" if isinstance(v, float) else f"| {k} | {cell(str(v))} |"
        for k, v in stats.items()
    ]
    if segments:
        lines += ["", "## Plan", ""] + [f"{i}. {name}" for i, name in enumerate(segments)]
    return lines


def cell(text: str) -> str:
    """`text` in a markdown table's cell: its bars escaped (waypoint names hold " | ")."""
    return text.replace("|", "\\|")
