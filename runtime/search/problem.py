"""What the planner is asked: a compiled graph on a scene, a start configuration and a goal."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..graph import ConstraintGraph, State
from ..model.scene import Scene


@dataclass(frozen=True)
class PlannerSettings:
    seed: int = 0
    time_limit: float = 60.0  # [s]
    max_iterations: int = 1_000_000
    step: float = 1.0  # [rad or m] longest extension inside a leaf
    goal_samples: int = 4  # goal configurations drawn when the robot is left free at the goal
    shortcut_iterations: int = 60
    adaptive: bool = False  # learn transition probabilities from what extensions achieve (see adaptive.py)


@dataclass(frozen=True)
class Goal:
    """Goal configurations: `template` with the coordinates in `free` (bool, (nq,)) drawn at random."""

    state: State
    template: np.ndarray  # (nq,)
    free: np.ndarray  # (nq,) bool

    @property
    def fully_specified(self) -> bool:
        return not bool(self.free.any())


@dataclass(frozen=True, eq=False)
class Problem:
    scene: Scene
    graph: ConstraintGraph
    q_start: np.ndarray
    start_state: State
    goal: Goal
    weights: np.ndarray  # (nq,) distance weights per configuration coordinate
