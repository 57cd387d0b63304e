"""What the checks read of a compiled task: its syntax tree, resolved names, graph spec, scene, start and
goal."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from leafwise.runtime.model.scene import Scene

from ..graph.spec import GraphSpec
from ..parse import syntax as st
from ..resolve.resolved import ResolvedTask


@dataclass(frozen=True, eq=False)
class Facts:
    """`q_start` (nq,), the goal's `template` (nq,) and `free` (nq,) bool: the coordinates it leaves free."""

    task: st.TaskFile
    resolved: ResolvedTask
    spec: GraphSpec
    scene: Scene
    q_start: np.ndarray
    template: np.ndarray
    free: np.ndarray
