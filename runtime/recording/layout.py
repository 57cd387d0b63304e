"""The recording's layout: the blueprint of its views and the styles of its time series."""

from __future__ import annotations

SERIES_STYLES = {  # entity path: (colour, name)
    "metrics/nodes/start": ((31, 119, 180), "start tree nodes"),
    "metrics/nodes/goal": ((214, 39, 40), "goal tree nodes"),
    "metrics/leaves": ((44, 160, 44), "N_f leaves"),
    "metrics/e_distri": ((148, 103, 189), "e_distri"),
    "metrics/e_foliation": ((255, 127, 14), "e_foliation"),
}


def log_series_styles(rr, rec) -> None:
    for path, (color, name) in SERIES_STYLES.items():
        rec.log(path, rr.SeriesLines(colors=[color], names=[name], widths=[2.0]), static=True)


def blueprint(eye, target, solved: bool):
    """The scene seen from `eye` towards `target`, beside the graph, the metrics and the summary; the time
    panel on `plan_time` once solved, else on `iteration`."""
    import rerun.blueprint as rrb

    scene = rrb.Spatial3DView(
        name="scene",
        origin="/",
        contents=["+ /world/**", "+ /search/**", "+ /plan/**"],
        background=(245, 245, 245),
        eye_controls=rrb.EyeControls3D(position=eye, look_target=target, eye_up=(0.0, 0.0, 1.0)),
    )
    side = rrb.Vertical(
        rrb.GraphView(name="constraint graph", origin="/graph"),
        rrb.TimeSeriesView(
            name="tree sizes and leaves", contents=["+ /metrics/nodes/**", "+ /metrics/leaves"]
        ),
        rrb.TimeSeriesView(name="estimators", contents=["+ /metrics/e_distri", "+ /metrics/e_foliation"]),
        rrb.TextDocumentView(name="summary", origin="/summary"),
        row_shares=[5, 2, 2, 3],
    )
    return rrb.Blueprint(
        rrb.Horizontal(scene, side, column_shares=[3, 2]),
        rrb.TimePanel(timeline="plan_time" if solved else "iteration"),
        rrb.BlueprintPanel(state="collapsed"),
        rrb.SelectionPanel(state="collapsed"),
    )
