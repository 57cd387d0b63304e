"""A composite model's kinematics tree by tree: a large model is split into one pinocchio model per subtree of
the universe (a robot, each free object), so no pinocchio Data of the whole composite is ever built.

Why: a pinocchio Data holds four nv × nv × nv tensors of second-order derivatives (d2tau_dqdq and the like),
zeroed when it is made, and `model.createData()` copies it once more on its way to Python. A UR5 and 30 boxes
(nv = 186) made a 200 MB Data, 0.4 s to build; with 100 boxes (nv = 606) one is 7 GB. The trees' Datas hold
the same placements and Jacobians and grow with the sum of the trees' nv³ (6³ for a box): O(models).

A model of nv ≤ SPLIT_NV stays one tree, the model itself (its Data is a few MB, and one call of pinocchio
places every joint, as fast as before). A consumer (a Kinematics, a collision checker) takes its own
`ForestData`; a tree's kinematics are computed when one of its frames is read, and again only when its
coordinates have changed, so a configuration that moves the robot and one object costs those two trees,
however many objects rest."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

SPLIT_NV = 64  # a larger model is split: its Data's tensors would be 4 · 8 · nv³ bytes (8.4 MB at 64)


@dataclass(frozen=True)
class Tree:
    """One subtree of the universe as a pinocchio model of its own (or the whole model, unsplit): `q` and `v`
    the composite's coordinates it has, `joints` the composite joint of each of its joints (0: universe)."""

    model: pin.Model
    q: slice | np.ndarray  # the composite q's coordinates (a slice when contiguous, as a scene's are)
    v: slice | np.ndarray  # the composite v's
    joints: tuple[int, ...]  # (tree njoints,) composite joint ids


class Forest:
    """The trees of `model` (the universe's children, with their frames) and where each composite frame and
    joint lives in them; one tree, the model itself, unless nv > SPLIT_NV (or `split`). Frames on the
    universe of a split model (a fixed environment's links) are static: their placement is the model's.
    Made once per model and shared; its Datas come from `data()`."""

    def __init__(self, model: pin.Model, split: bool | None = None):
        self.model = model
        self.split = model.nv > SPLIT_NV if split is None else split
        # lists of ints, not arrays: pinocchio's vectors take no numpy integer as an index
        self.joint_tree = [-1] * model.njoints  # composite joint -> tree (-1: the universe)
        self.joint_local = [0] * model.njoints  # composite joint -> its id in the tree
        self.frame_tree = [-1] * model.nframes  # composite frame -> tree (-1: static)
        self.frame_local = [0] * model.nframes
        if not self.split:
            joints = tuple(range(model.njoints))
            self.trees = [Tree(model, slice(0, model.nq), slice(0, model.nv), joints)]
            self.joint_tree, self.joint_local = [0] * model.njoints, list(joints)
            self.frame_tree, self.frame_local = [0] * model.nframes, list(range(model.nframes))
        else:
            self.trees: list[Tree] = []
            for top in range(1, model.njoints):
                if model.parents[top] == 0:
                    self._add_tree(top)
            for f, frame in enumerate(model.frames):
                j = frame.parentJoint
                if j:
                    t, local = self.joint_tree[j], self.joint_local[j]
                    copy = pin.Frame(frame.name, local, 0, frame.placement, frame.type, frame.inertia)
                    self.frame_tree[f], self.frame_local[f] = t, self.trees[t].model.addFrame(copy, False)
        self.q_tree = np.full(model.nq, -1)  # composite coordinate -> its tree
        for t, tree in enumerate(self.trees):
            self.q_tree[tree.q] = t

    def _add_tree(self, top: int) -> None:
        model, sub = self.model, pin.Model()
        t, joints = len(self.trees), [0]
        members = [j for j in range(top, model.njoints) if top in model.supports[j]]
        for j in members:
            parent = self.joint_local[model.parents[j]] if j != top else 0
            local = sub.addJoint(parent, model.joints[j], model.jointPlacements[j], model.names[j])
            sub.appendBodyToJoint(local, model.inertias[j], pin.SE3.Identity())
            self.joint_tree[j], self.joint_local[j] = t, local
            joints.append(j)
        q = [np.arange(model.joints[j].idx_q, model.joints[j].idx_q + model.joints[j].nq) for j in members]
        v = [np.arange(model.joints[j].idx_v, model.joints[j].idx_v + model.joints[j].nv) for j in members]
        self.trees.append(Tree(sub, _indices(q), _indices(v), tuple(joints)))

    def data(self) -> ForestData:
        """Datas of every tree for one consumer (each evaluates at its own configurations)."""
        return ForestData(self)


class ForestData:
    """The kinematics of a forest at the configuration last given to `update`, each tree computed when read."""

    def __init__(self, forest: Forest):
        self.forest = forest
        self.model = forest.model
        n = len(forest.trees)
        self.datas: list[pin.Data | None] = [None] * n  # each made when first read
        self._q = np.full(forest.model.nq, np.nan)  # the configuration of update()
        self._jacobians = False
        self._generation = 0  # counts update() calls; a tree read at the current one is read as it is
        self._read = [-1] * n
        # per tree: its coordinates where it was computed last (None: never) and whether with Jacobians
        self._done: list[np.ndarray | None] = [None] * n
        self._done_jac = [False] * n
        self._placed = np.full(forest.model.nq, np.nan)  # the coordinates `joint_placements` copied last
        self._oMi: pin.Data | None = None  # a split forest's: a Data holding only the composite's oMi
        # an unsplit forest's Data, computed at once by update(): one call of pinocchio, nothing to defer; its
        # reads go straight to it (Kinematics binds them: the constraints' inner loop)
        self._whole = None if forest.split else forest.model.createData()
        if self._whole is not None:
            model, whole, jacobian = self.model, self._whole, pin.getFrameJacobian
            self.frame_placement = whole.oMf.__getitem__
            self.local_jacobian = lambda frame: jacobian(model, whole, frame, pin.LOCAL)

    def update(self, q: np.ndarray, jacobians: bool = False) -> None:
        """Kinematics at q from now on (Jacobians too with `jacobians`); a split forest's computed when read."""
        whole = self._whole
        if whole is not None:
            if jacobians:
                pin.computeJointJacobians(self.model, whole, q)  # also forward kinematics
            else:
                pin.forwardKinematics(self.model, whole, q)
            pin.updateFramePlacements(self.model, whole)
            self._q = q
            return
        self._q, self._jacobians = np.array(q, dtype=float), jacobians
        self._generation += 1

    def _tree(self, t: int) -> pin.Data:
        data = self.datas[t]
        if self._read[t] == self._generation:
            return data
        self._read[t] = self._generation
        tree = self.forest.trees[t]
        if data is None:
            data = self.datas[t] = tree.model.createData()
        q = self._q[tree.q]
        done = self._done[t]
        if done is None or (self._jacobians and not self._done_jac[t]) or not np.array_equal(done, q):
            if self._jacobians:
                pin.computeJointJacobians(tree.model, data, q)  # also forward kinematics
            else:
                pin.forwardKinematics(tree.model, data, q)
            pin.updateFramePlacements(tree.model, data)
            self._done[t], self._done_jac[t] = q, self._jacobians
        return data

    def frame_placement(self, frame: int) -> pin.SE3:
        if self._whole is not None:
            return self._whole.oMf[frame]
        t = self.forest.frame_tree[frame]
        if t < 0:
            return self.model.frames[frame].placement
        return self._tree(t).oMf[self.forest.frame_local[frame]]

    def local_jacobian(self, frame: int) -> np.ndarray:
        """The body Jacobian (6, nv) of `frame`; needs `update(q, jacobians=True)`."""
        return self.frame_jacobian(frame, pin.LOCAL)

    def joint_placement(self, joint: int) -> pin.SE3:
        if self._whole is not None:
            return self._whole.oMi[joint]
        t = self.forest.joint_tree[joint]
        if t < 0:
            return pin.SE3.Identity()
        return self._tree(t).oMi[self.forest.joint_local[joint]]

    def frame_jacobian(self, frame: int, reference=pin.LOCAL) -> np.ndarray:
        """The Jacobian (6, nv) of `frame` in `reference`; needs `update(q, jacobians=True)`."""
        if self._whole is not None:
            return pin.getFrameJacobian(self.model, self._whole, frame, reference)
        t = self.forest.frame_tree[frame]
        out = np.zeros((6, self.model.nv))
        if t >= 0:
            data, tree = self._tree(t), self.forest.trees[t]
            jac = pin.getFrameJacobian(tree.model, data, self.forest.frame_local[frame], reference)
            out[:, tree.v] = jac.reshape(6, -1)  # a tree of one coordinate comes back as (6,)
        return out

    def subtree_com(self, joint: int) -> tuple[np.ndarray, np.ndarray]:
        """The centre of mass (3,) [m] of the subtree of `joint` in the world and its Jacobian (3, nv)."""
        if self._whole is not None:
            jc = pin.jacobianSubtreeCenterOfMass(self.model, self._whole, self._q, joint)  # (3, nv)
            return self._whole.com[joint], jc
        t = self.forest.joint_tree[joint]
        tree, data = self.forest.trees[t], self._tree(t)
        local = self.forest.joint_local[joint]
        jc = pin.jacobianSubtreeCenterOfMass(tree.model, data, self._q[tree.q], local)  # (3, tree nv)
        out = np.zeros((3, self.model.nv))
        out[:, tree.v] = jc.reshape(3, -1)
        return data.com[local].copy(), out

    def place_geometry(self, geometry: pin.GeometryModel, gd: pin.GeometryData, q: np.ndarray) -> None:
        """Every geometry of `geometry` at its placement at q (gd.oMg); the kinematics are then at q too."""
        if self._whole is not None:
            pin.updateGeometryPlacements(self.model, self._whole, geometry, gd, q)
            self._q = q
            return
        self.update(q)
        pin.updateGeometryPlacements(self.model, self.joint_placements(), geometry, gd)

    def joint_placements(self) -> pin.Data:
        """A Data whose `oMi` holds every composite joint's placement at the configuration of `update`, for
        `pin.updateGeometryPlacements(model, data, geometry, geometry_data)`, which reads `oMi` alone: an
        unsplit forest's own Data; a split one's copies the trees whose coordinates changed since the last
        call."""
        if self._whole is not None:
            return self._whole
        if self._oMi is None:
            self._oMi = pin.Data()
            self._oMi.oMi.extend([pin.SE3.Identity()] * self.model.njoints)
        changed = np.flatnonzero(self._q != self._placed)  # every coordinate at the first call (NaN)
        oMi = self._oMi.oMi
        for t in set(self.forest.q_tree[changed].tolist()):
            tree, data = self.forest.trees[t], self._tree(t)
            for local in range(1, tree.model.njoints):
                oMi[tree.joints[local]] = data.oMi[local]
        self._placed = self._q.copy()
        return self._oMi


def _indices(parts: list[np.ndarray]) -> slice | np.ndarray:
    """The coordinates of `parts` as a slice when they follow each other (faster to read), else an array."""
    idx = np.concatenate(parts).astype(int) if parts else np.zeros(0, dtype=int)
    if idx.size and np.array_equal(idx, np.arange(idx[0], idx[0] + idx.size)):
        return slice(int(idx[0]), int(idx[0]) + idx.size)
    return idx


_SHARED: dict[int, tuple[pin.Model, int, ForestData]] = {}  # id(model) -> (model, its nframes, Datas)
SHARED_MODELS = 4  # models whose forest one-off reads keep


def frame_placements(model: pin.Model, q: np.ndarray, frames) -> list[pin.SE3]:
    """The world placements of `frames` at q (copies), for one-off reads that hold no Kinematics (a goal
    region's draw): the model's forest and Datas are kept for the next call, for the last few models."""
    entry = _SHARED.get(id(model))
    if entry is None or entry[0] is not model or entry[1] != model.nframes:
        if len(_SHARED) >= SHARED_MODELS:
            _SHARED.pop(next(iter(_SHARED)))
        entry = _SHARED[id(model)] = (model, model.nframes, Forest(model).data())
    data = entry[2]
    data.update(q)
    return [pin.SE3(data.frame_placement(f)) for f in frames]
