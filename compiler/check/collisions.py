"""The start and the goal collide nowhere but where the graph allows contact: the two bodies named, the
message at the statement that put one of them there."""

from __future__ import annotations

import numpy as np

from leafwise.runtime.graph import State
from leafwise.runtime.model.collision import CollisionChecker
from leafwise.runtime.model.scene import Scene

from ..errors import CompileError
from ..parse import syntax as st
from .locate import statement_of


def check_free(
    task: st.TaskFile, scene: Scene, q: np.ndarray, state: State, block: str, moved=frozenset()
) -> None:
    """`q` (the `block`'s configuration: "scene" or "goal") collides nowhere, apart from pairs with a
    geometry in `moved` (the planner will move those)."""
    pairs = CollisionChecker(scene).colliding_pairs(q, state.allowed_contacts)
    pairs = [(a, b) for a, b in pairs if a not in moved and b not in moved]
    if not pairs:
        return
    owners = [scene.geometry_owner.get(g, g.split("/")[0]) for g in pairs[0]]
    shown = ", ".join(f"{a} / {b}" for a, b in pairs[:4]) + (" ..." if len(pairs) > 4 else "")
    if owners[0] == owners[1]:
        what, hint = f"{owners[0]} collides with itself", f"change {owners[0]}'s joint values"
    else:
        what, hint = (
            f"{owners[0]} and {owners[1]} collide",
            "move the models apart or change the joint values",
        )
    where = "start" if block == "scene" else "goal"
    raise CompileError(
        f"the {where} configuration is in collision: {what} ({shown})",
        _blamed(task, scene, q, block, pairs[0]),
        hint,
    )


def _blamed(task: st.TaskFile, scene: Scene, q: np.ndarray, block: str, pair: tuple[str, str]):
    """The statement that most likely put the pair in contact: an object's placement (it moves more easily
    than a robot); else the last statement setting a joint that moves one geometry relative to the other;
    else the placement of the first model named (also when the pair still collides with those joints at
    their neutral values: the model was put in the way)."""
    owners = [scene.geometry_owner.get(g, g.split("/")[0]) for g in pair]
    kinds = {s.name: s.kind for s in scene.specs}
    for owner in owners:
        if kinds.get(owner) == "object":
            return statement_of(task, block, owner)
    model, geom = scene.model, scene.collision
    chains = []
    for g in pair:
        j, chain = geom.geometryObjects[geom.getGeometryId(g)].parentJoint, []
        while j > 0:
            chain.append(model.names[j])
            j = model.parents[j]
        chains.append(chain)
    # the joints below the pair's common ancestor, but a model's root joint (its placement statement's)
    between = {j for j in set(chains[0]) ^ set(chains[1]) if not j.endswith("/root_joint")}
    setting = [
        item
        for item in getattr(task, block)
        if isinstance(item, st.JointValue) and item.joint.text.replace(".", "/", 1) in between
    ]
    if setting and not _still_colliding(scene, q, between, pair):
        parting = [  # the values that, put back to neutral alone, part the pair
            item
            for item in setting
            if not _still_colliding(scene, q, {item.joint.text.replace(".", "/", 1)}, pair)
        ]
        if parting:  # the most extreme of them: nearest a limit, relative to the joint's range
            return min(parting, key=lambda item: _to_limit(scene, item)).span
        return setting[-1].span
    return statement_of(task, block, owners[0], placement=True)


def _still_colliding(scene: Scene, q: np.ndarray, joints: set[str], pair: tuple[str, str]) -> bool:
    """Whether `pair` collides with `joints` at their neutral values instead of those of `q`."""
    neutral, q = scene.neutral(), q.copy()
    for name, iq, nq, _ in scene.joints():
        if name in joints:
            q[iq : iq + nq] = neutral[iq : iq + nq]
    return tuple(pair) in {tuple(p) for p in CollisionChecker(scene).colliding_pairs(q)}


def _to_limit(scene: Scene, item: st.JointValue) -> float:
    """How far the statement's value is from its joint's nearer limit, as a share of the joint's range."""
    j = scene.model.joints[scene.joint_id(item.joint.text.replace(".", "/", 1))]
    lo, hi = scene.model.lowerPositionLimit[j.idx_q], scene.model.upperPositionLimit[j.idx_q]
    v = item.value.value
    return min(v - lo, hi - v) / (hi - lo) if j.nq == 1 and hi > lo else 1.0
