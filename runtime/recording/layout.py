"""The recording's layout: the blueprint of its views (the one that fits the outcome) and the styles of its
time series."""

from __future__ import annotations

SERIES_STYLES = {  # entity path: (colour, name)
    "metrics/nodes/start": ((31, 119, 180), "start tree nodes"),
    "metrics/nodes/goal": ((214, 39, 40), "goal tree nodes"),
    "metrics/leaves": ((44, 160, 44), "N_f leaves"),
    "metrics/e_distri": ((148, 103, 189), "e_distri"),
    "metrics/e_foliation": ((255, 127, 14), "e_foliation"),
}


def log_series_styles(rr, rec, states: list[str]) -> None:
    """The metrics' colours and names, and one series of leaves explored per state (the coverage view)."""
    from .shapes import hashed_color

    for path, (color, name) in SERIES_STYLES.items():
        rec.log(path, rr.SeriesLines(colors=[color], names=[name], widths=[2.0]), static=True)
    for state in states:
        style = rr.SeriesLines(colors=[hashed_color(state)], names=[state], widths=[2.0])
        rec.log(f"coverage/{rr.escape_entity_path_part(state)}", style, static=True)


def blueprint(eye, target, solved: bool, hidden: list[str]):
    """Solved: the motion on `plan_time` (the trees in a tab beside it), the graph with the solution's path,
    the summary. Failed: the trees and the failures on `iteration`, the graph with its counts, the tree
    sizes, the leaves per state and the summary. The scene seen from `eye` towards `target`, the fixed
    bodies in `hidden` (entity paths of walls in the line of sight) left out."""
    import rerun.blueprint as rrb

    ever = rrb.VisibleTimeRange  # every node logged once, shown from its iteration on
    ranges = [
        ever(name, start=rrb.TimeRangeBoundary.infinite(), end=rrb.TimeRangeBoundary.cursor_relative())
        for name in ("iteration", "plan_time")
    ]
    hide = [f"- /{p}/**" for p in hidden]  # the entity and its mesh

    def scene(name: str, contents: list[str]):
        return rrb.Spatial3DView(
            name=name,
            origin="/",
            contents=contents + hide,
            background=(245, 245, 245),
            eye_controls=rrb.EyeControls3D(position=eye, look_target=target, eye_up=(0.0, 0.0, 1.0)),
            time_ranges=ranges,
        )

    search = scene("search", ["+ /world/**", "+ /goal/**", "+ /search/**"])
    if solved:
        search = rrb.Tabs(scene("motion", ["+ /world/**", "+ /goal/**", "+ /plan/**"]), search)
    graph = rrb.GraphView(name="constraint graph (nodes start + goal; reached/attempts)", origin="/graph")
    sizes = rrb.TimeSeriesView(
        name="tree sizes and leaves", contents=["+ /metrics/nodes/**", "+ /metrics/leaves"]
    )
    estimators = rrb.TimeSeriesView(
        name="estimators", contents=["+ /metrics/e_distri", "+ /metrics/e_foliation"]
    )
    coverage = rrb.TimeSeriesView(name="leaves explored per state", origin="/coverage")
    summary = rrb.TextDocumentView(name="summary", origin="/summary")
    if solved:
        side = rrb.Vertical(
            graph,
            rrb.Tabs(summary, rrb.TextLogView(name="plan", origin="/plan/log"), sizes, coverage, estimators),
            row_shares=[3, 2],
        )
        columns = [3, 2]
    else:
        side = rrb.Vertical(
            graph, rrb.Horizontal(sizes, coverage), rrb.Tabs(summary, estimators), row_shares=[5, 2, 3]
        )
        columns = [1, 1]
    return rrb.Blueprint(
        rrb.Horizontal(search, side, column_shares=columns),
        rrb.TimePanel(timeline="plan_time" if solved else "iteration"),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
    )
