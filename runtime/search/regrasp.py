"""A chain of segments through waypoint states (a grasp: approach, grasp, lift) moved to another leaf of its
source state: its ends projected on the same constraints with the other leaf's right-hand side, its motions
made again between them (leaf_connect.py). The optimiser (optimize.py) uses it where a plan grasps, lets go
and grasps again in another way (another branch of the arm's inverse kinematics): the second grasp, moved
to where the first one started, replaces the first cycle."""

from __future__ import annotations

import numpy as np

from .roadmap import Segment
from .steering import Steering


def _project(steer: Steering, constraints, q: np.ndarray, rhs_at: np.ndarray) -> np.ndarray | None:
    """`q` projected on `constraints`, their leaf rows read at `rhs_at`; None when Newton fails."""
    cs = steer.constraint_set(constraints)
    return cs.project(q, cs.rhs_from(rhs_at))


def move_chain(steer: Steering, chain: list[Segment], q_leaf: np.ndarray, connect) -> list[Segment] | None:
    """`chain` started in the leaf of its source state that `q_leaf` lies in, or None where a projection or
    a motion fails; `connect(edge, rhs, qa, qb)`: a motion along `edge` in the leaf `rhs` (or None)."""
    source = chain[0].edge.source
    start = _project(steer, source.constraints + source.leaf_constraints, chain[0].configurations[0], q_leaf)
    if start is None or not steer.checker.free(start, source.allowed_contacts):
        return None
    out, q = [], start
    for seg in chain:
        end = _project(steer, seg.edge.target_constraints, seg.configurations[-1], q)
        if end is None:
            return None
        rhs = steer.constraint_set(seg.edge.path_constraints).rhs_from(q)
        motion = connect(seg.edge, rhs, q, end)
        if motion is None:
            return None
        out.append(Segment(seg.edge, motion))
        q = end
    return out
