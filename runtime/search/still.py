"""Objects nobody holds stay where they are: a motion the optimiser makes again keeps them within KEEP of where
it starts. `plan verify` checks them to STILL_TOL, and the projections keep a leaf to 1e-5 only: a shortcut
across a boundary moved box_in_drawer's unheld drawer 1.4 um (seed 3), and nothing but this check stops a
motion made again in a leaf (leaf_connect.py) or a route's projected targets (resequence.py) doing so."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..graph import Edge
from ..model.coordinates import object_joints
from ..plan.format import STILL_TOL
from .steering import Steering

KEEP = STILL_TOL / 10  # [rad or m] a tenth of what plan verify allows


def held_objects(edge: Edge) -> set[str]:
    """The objects `edge` holds along its motion."""
    return {g.object for g in edge.grasps}


def still_columns(steer: Steering, held: set[str], qs: np.ndarray) -> np.ndarray:
    """The velocity coordinates of the objects not in `held` that move less than KEEP over `qs` (k, nq) from
    its first configuration: the ones a motion replacing `qs` must keep."""
    model, cols = steer.model, []
    tangents = _tangents(steer, qs[0], qs)
    for name, joints in object_joints(steer.checker.scene).items():
        if name in held:
            continue
        for j in joints:
            at = slice(model.joints[j].idx_v, model.joints[j].idx_v + model.joints[j].nv)
            if np.abs(tangents[:, at]).max() <= KEEP:
                cols.extend(range(at.start, at.stop))
    return np.array(cols, dtype=int)


def keeps(steer: Steering, qs: np.ndarray, cols: np.ndarray, q0: np.ndarray) -> bool:
    """Whether every configuration of `qs` (k, nq) is within KEEP of `q0` on the velocity coordinates
    `cols` (the tangent space, as plan verify measures: a quaternion and its opposite are one rotation)."""
    return not cols.size or float(np.abs(_tangents(steer, q0, qs)[:, cols]).max()) <= KEEP


def _tangents(steer: Steering, q0: np.ndarray, qs: np.ndarray) -> np.ndarray:
    """(k, nv): each configuration of `qs` as a motion from `q0`."""
    return np.array([pin.difference(steer.model, q0, q) for q in qs])
