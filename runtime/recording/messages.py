"""What the recorder sends the writer process once, at the start (pickled: plain data, no model; light, as
the writer process imports it): the geometry drawn, its poses, the camera, the graph view, the summary's
parts. The messages that follow are tuples (recorder.py's `_send` and `on_finish`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .graph_view import GraphView


@dataclass(frozen=True)
class Drawn:
    """One geometry to draw at `world/<model>/<name>`: `shape` is ("box", half sizes), ("cylinder",
    length, radius), ("sphere", radius) or ("mesh", file, scale); `fixed` ones never move."""

    model: str
    name: str
    kind: str  # robot | object | environment
    shape: tuple
    color: tuple[int, int, int, int]
    fixed: bool


@dataclass(frozen=True)
class Poses:
    """Placements of the drawn geometries: translations (n, 3) and quaternions (n, 4, x y z w)."""

    translations: np.ndarray
    quaternions: np.ndarray


@dataclass(frozen=True)
class Opening:
    """What the writer needs to begin: the scene drawn and posed at the start, the objects' goal poses, the
    camera (and the drawn geometries hiding the robot from it), the graph view, the summary's parts."""

    application_id: str
    task: str | None
    drawn: list[Drawn]
    start: Poses
    goal: Poses
    eye: np.ndarray
    target: np.ndarray
    hidden: list[int]
    moved: list[int]  # the drawn geometries of the objects the goal moves
    robot: list[int]  # the drawn geometries of the robots that move (drawn at the goal configurations)
    view: GraphView
    roles: dict[str, str]  # state -> "start", "goal" or "start and goal"
    graph_lines: list[str]
