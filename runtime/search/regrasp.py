"""A chain of segments through waypoint states (a grasp: approach, grasp, lift) moved to another leaf of its
source state: its ends projected on the same constraints with the other leaf's right-hand side (and a
symmetric grasp's turn as the chain took it: a level set), its motions made again between them
(leaf_connect.py). The optimiser (optimize.py) uses it where a plan grasps, lets go
and grasps again in another way (another branch of the arm's inverse kinematics): the second grasp, moved
to where the first one started, replaces the first cycle; and where a plan lets go of a symmetric handle
to grasp it again with another turn about its axis (a Panda's cylinder, put down and grasped from another
side): the second grasp, with its turn, moved back to where the first one started."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..constraints.base import Kinematics
from ..constraints.grasp import RelativePose
from ..model.coordinates import object_joints
from .roadmap import Segment
from .steering import Steering


def _project(
    steer: Steering, constraints, starts: list[np.ndarray], rhs_at: np.ndarray, kept=(), kept_at=None
) -> np.ndarray | None:
    """A configuration on `constraints`, their leaf rows read at `rhs_at`, and on `kept` (a level set: a
    symmetric grasp's turn) as at `kept_at`: Newton from each of `starts` in turn; None when all fail."""
    rhs = steer.constraint_set(constraints).rhs_from(rhs_at)
    if kept:
        constraints, rhs = (
            tuple(constraints) + tuple(kept),
            rhs + steer.constraint_set(kept).rhs_from(kept_at),
        )
    cs = steer.constraint_set(constraints)
    return next((q for q in (cs.project(start, rhs) for start in starts) if q is not None), None)


def move_chain(
    steer: Steering, chain: list[Segment], q_leaf: np.ndarray, connect, guides: list | None = None
) -> list[Segment] | None:
    """`chain` started in the leaf of its source state that `q_leaf` lies in, or None where a projection or
    a motion fails; `connect(edge, rhs, qa, qb)`: a motion along `edge` in the leaf `rhs` (or None).
    Each end's projection starts where the chain's segment ended, then (where Newton fails from there, the
    object far from where the chain grasped it) at `guides`' configuration for it: where the plan's earlier
    segment along the same edge ended (a grasp of the same handle in that leaf)."""
    source = chain[0].edge.source
    constraints = source.constraints + source.leaf_constraints
    start = _project(steer, constraints, [chain[0].configurations[0]], q_leaf)
    if start is None or not steer.checker.free(start, source.allowed_contacts):
        return None
    out, q = [], start
    for k, seg in enumerate(chain):
        ended = seg.configurations[-1]
        starts = [ended] if guides is None else [ended, guides[k]]
        end = _project(steer, seg.edge.target_constraints, starts, q, seg.edge.level_set, ended)
        if end is None:
            return None
        rhs = steer.constraint_set(seg.edge.path_constraints).rhs_from(q)
        motion = connect(seg.edge, rhs, q, end)
        if motion is None:
            return None
        out.append(Segment(seg.edge, motion))
        q = end
    return out


class _Kept(RelativePose):
    """A free-flying object's root kept where it is: its pose in the world, relative to the pose `keep` sets
    (so the log is taken near the identity: a cylinder turned by pi about the vertical, as at the Panda's
    goal, is where log6 relative to a fixed pose jumps). Never an explicit form (explicit.py takes a
    RelativePose only): the object follows the grasp, and the arm moves to keep it here."""

    def keep(self, kin: Kinematics, q: np.ndarray) -> np.ndarray:
        """Keep the object as at `q`; the rhs (6,) to project with."""
        kin.update(q, jacobians=False)
        self.target_inv = kin.placement(self.frame_b).inverse()
        return np.zeros(6)


class Turner:
    """Chains of segments made again with a symmetric grasp's turn about the handle's axis at another value
    (a level set), every free-flying object where the chain had it: the hand turns about the object, which
    keeps its path (a cylinder carried and set down as before, held from another side)."""

    def __init__(self, steer: Steering, scene):
        model, self.steer = steer.model, steer
        identity, rows = pin.SE3.Identity(), [True] * 6
        self.holds = tuple(
            _Kept(f"kept {name}", 0, model.getFrameId(model.names[joints[0]]), identity, rows, True)
            for name, joints in object_joints(scene).items()
            if joints and model.joints[joints[0]].nv == 6
        )

    def project(self, constraints, q: np.ndarray, rhs_at: np.ndarray, turns: dict) -> np.ndarray | None:
        """A configuration on `constraints` (their leaf rows read at `rhs_at`, a level set's at `turns`: id
        -> rhs) with the objects as at `q`: Newton from `rhs_at` (the hand already turned), else from `q`;
        None when both fail."""
        read = self.steer.constraint_set(constraints).rhs_from(rhs_at)
        rhs = [turns.get(id(c), r) for c, r in zip(constraints, read, strict=True)]
        rhs += [c.keep(self.steer.kin, q) for c in self.holds]
        cs = self.steer.constraint_set(tuple(constraints) + self.holds)
        return next(
            (out for out in (cs.project(start, tuple(rhs)) for start in (rhs_at, q)) if out is not None), None
        )

    def ends(self, chain: list[Segment], q: np.ndarray, turns: dict) -> list[np.ndarray] | None:
        """Where each segment of `chain`, made again from `q` with the turn at `turns`, ends (free), or
        None."""
        out = []
        for seg in chain:
            edge = seg.edge
            q = self.project(edge.target_constraints + edge.level_set, seg.configurations[-1], q, turns)
            if q is None or not self.steer.checker.free(q, edge.allowed_contacts):
                return None
            out.append(q)
        return out

    def motions(self, chain: list[Segment], q: np.ndarray, ends: list, connect) -> list[Segment] | None:
        """The motions along `chain`'s edges from `q` through `ends`, or None; `connect(edge, rhs, qa, qb)`
        as in `move_chain`."""
        out = []
        for seg, end in zip(chain, ends, strict=True):
            motion = connect(
                seg.edge, self.steer.constraint_set(seg.edge.path_constraints).rhs_from(q), q, end
            )
            if motion is None:
                return None
            out.append(Segment(seg.edge, motion))
            q = end
        return out
