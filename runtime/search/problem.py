"""What the planner is asked: a compiled graph on a scene, a start configuration and a goal; and how."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..graph import ConstraintGraph, State
from ..model.scene import Scene
from ..timing import DEFAULT_ACCELERATION
from .region import RestRegion

PLACEMENT_BIAS = 0.5  # PlannerSettings.placement_bias's default (search/placements.py)
FOCUS_STATES = 8  # PlannerSettings.focus_states's default (search/focus.py)


@dataclass(frozen=True)
class PlannerSettings:
    """How to plan.

    `seed`: the random generator's seed (the same seed, the same plan); `time_limit` [s] and
    `max_iterations`: the search's budget, whichever ends first; `step` [rad or m]: the longest extension
    inside a leaf (along a loop edge); `goal_samples`: goal configurations drawn at first when the goal
    leaves the robot free; `shortcut_iterations`: random shortcuts tried on each run of the solution inside
    one leaf; `adaptive`: learn the transition probabilities from what extensions achieve (adaptive.py)
    instead of keeping the graph's; `max_acceleration` [rad/s² or m/s²]: every robot joint's acceleration
    limit, which the compiler writes into the Problem (the timing and `plan verify` read it there);
    `optimize` [s]: the safety cap on the solution's discrete shortening (search/optimize.py: its budget is
    counted in attempts), None for its default (1 s), 0 for none; `placement_bias` [0, 1]: the share of
    releases onto a surface the other tree wants the object on that put it at the wanted spot
    (placements.py), 0 for none; `focus_states`: the most states a tree extends per iteration, drawn by
    their distance to the other tree's end when it has reached more (focus.py), 0 for every state;
    `sequence`: when the goal puts several resting objects elsewhere, plan a sequence of placements, one
    object at a time, with the buffer poses it needs (sequence.py), instead of the whole task at once."""

    seed: int = 0
    time_limit: float = 60.0  # [s]
    max_iterations: int = 1_000_000
    step: float = 1.0  # [rad or m] longest extension inside a leaf
    goal_samples: int = 4  # goal configurations drawn when the robot is left free at the goal
    shortcut_iterations: int = 60
    adaptive: bool = False  # learn transition probabilities from what extensions achieve (see adaptive.py)
    max_acceleration: float = DEFAULT_ACCELERATION  # [rad/s² or m/s²] every robot joint's (timing.py)
    optimize: float | None = None  # [s] the optimiser's time cap (optimize.py); None: its default, 0: off
    placement_bias: float = PLACEMENT_BIAS  # [0, 1] releases put down where the other tree wants them
    focus_states: int = FOCUS_STATES  # most states a tree extends per iteration (focus.py); 0: all
    sequence: bool = True  # a goal that moves several resting objects: one at a time (sequence.py)


@dataclass(frozen=True)
class Goal:
    """Goal configurations: `template` with the coordinates in `free` (bool, (nq,)) drawn at random.

    `state`: the state a goal configuration is in (its leaf read from the template); `template` (nq,): the
    coordinates the goal sets (and a start for the free ones); `free` (nq,) bool: the coordinates left free;
    `regions`: the resting objects whose goal is a region (drawn in it, their leaf read where drawn);
    `any_leaf`: leaf constraints of the state the goal leaves free (a symmetric handle held at the goal: any
    turn will do), not read at all."""

    state: State
    template: np.ndarray  # (nq,)
    free: np.ndarray  # (nq,) bool
    regions: tuple[RestRegion, ...] = ()  # objects the goal lets rest anywhere in a region (their roots free)
    any_leaf: tuple = ()  # of Constraint

    @property
    def fully_specified(self) -> bool:
        return not bool(self.free.any())

    def leaf_source(self, q: np.ndarray, model) -> np.ndarray:
        """The configuration the goal's leaf is read from for a goal configuration q: the template, with the
        objects resting in a region where q puts them (their leaf is q's)."""
        out = self.template.copy()
        for region in self.regions:
            at = region.coordinates(model)
            out[at] = q[at]
        return out

    @property
    def set_leaf(self) -> tuple:
        """The state's leaf constraints the goal sets (their values read from the template): all but
        `any_leaf`."""
        return tuple(c for c in self.state.leaf_constraints if all(c is not a for a in self.any_leaf))


@dataclass(frozen=True, eq=False)
class Problem:
    """One planning problem.

    `scene`: the composite model; `graph`: the constraint graph compiled for it; `q_start` (nq,): the start
    configuration, in `start_state`; `goal`: the goal configurations; `weights` (nq,): per configuration
    coordinate, its scale in the trees' nearest-neighbour distance; `max_acceleration` [rad/s² or m/s²]:
    every robot joint's acceleration limit (the velocity limits are the URDFs': timing.py)."""

    scene: Scene
    graph: ConstraintGraph
    q_start: np.ndarray
    start_state: State
    goal: Goal
    weights: np.ndarray  # (nq,) distance weights per configuration coordinate
    max_acceleration: float = DEFAULT_ACCELERATION  # [rad/s² or m/s²]
