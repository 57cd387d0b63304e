"""How far an arm reaches: a handle the goal needs grasped (an object it moves, at its start and at its goal)
must lie within reach of some gripper allowed to grasp it.

An arm bolted to the world (revolute and prismatic joints down from the world to its gripper) reaches at most
a distance R from its first joint's origin, the base: R is the largest distance of the gripper's frame from
the base over the joints' ranges (locked joints kept where the scene sets them), found by gradient ascent from
the best of a few hundred random configurations. A robot with a mobile base (a planar or free-flyer joint in
the chain) is not bounded this way. Only spots fixed in the world are checked: a spot on a drawer moves with
it, so an object may be put there while the drawer is elsewhere."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from leafwise.runtime.model.sampling import sample_configuration
from leafwise.runtime.model.scene import Scene

from ..errors import CompileError
from ..graph.spec import GripperInfo
from ..resolve.resolved import ResolvedTask
from .facts import Facts
from .locate import statement_of

ARM_JOINTS = ("RX", "RY", "RZ", "RevoluteUnaligned", "RUBX", "RUBY", "RUBZ", "RevoluteUnboundedUnaligned")
ARM_JOINTS += ("PX", "PY", "PZ", "PrismaticUnaligned")
SAMPLES = 300  # random configurations of the arm, the best ASCENTS of which are climbed
ASCENTS = 6
STEPS = 60
MARGIN = 0.01  # [m] a handle further than the reach by less than this is not reported


@dataclass(frozen=True)
class Reach:
    """A gripper bolted to the world: `base` (3,) the world position of its arm's first joint (`joint`), and
    `radius` [m] the furthest its frame gets from there."""

    gripper: str
    robot: str
    joint: str
    base: np.ndarray
    radius: float


def arm_reach(scene: Scene, gripper: GripperInfo, q_start: np.ndarray, locked, seed: int = 0) -> Reach | None:
    """The reach of `gripper` (None: a mobile base, unbounded); `locked`: joint names kept at q_start."""
    model = scene.model
    fid = scene.frame_id(gripper.frame)
    chain, j = [], model.frames[fid].parentJoint
    while j > 0:
        if model.joints[j].shortname().removeprefix("JointModel") not in ARM_JOINTS:
            return None
        chain.append(j)
        j = model.parents[j]
    if not chain:
        return None
    data = scene.forest.data()
    data.update(q_start)
    base = data.joint_placement(chain[-1]).translation.copy()
    moving = [j for j in chain if model.names[j] not in locked]
    iq = np.array([model.joints[j].idx_q + k for j in moving for k in range(model.joints[j].nq)], dtype=int)
    iv = np.array([model.joints[j].idx_v + k for j in moving for k in range(model.joints[j].nv)], dtype=int)
    lower, upper = model.lowerPositionLimit[iq], model.upperPositionLimit[iq]

    def distance(q: np.ndarray) -> float:
        data.update(q)
        return float(np.linalg.norm(data.frame_placement(fid).translation - base))

    rng = np.random.default_rng(seed)
    starts = []
    for _ in range(SAMPLES):
        q = q_start.copy()
        q[iq] = sample_configuration(model, rng)[iq]
        starts.append((distance(q), q))
    starts.sort(key=lambda s: -s[0])
    best = starts[0][0]
    for d, q in starts[:ASCENTS]:
        best = max(best, _climb(model, data, fid, base, q, iq, iv, lower, upper, d))
    return Reach(gripper.name, gripper.robot, model.names[chain[-1]], base, best)


def _climb(model, data, fid, base, q, iq, iv, lower, upper, d) -> float:
    """Gradient ascent of the frame's distance from `base` over the coordinates `iq` (velocities `iv`)."""
    alpha = 0.5
    for _ in range(STEPS):
        data.update(q, jacobians=True)
        J = data.frame_jacobian(fid, pin.LOCAL_WORLD_ALIGNED)[:3, iv]
        p = data.frame_placement(fid).translation - base
        grad = np.zeros(model.nv)
        grad[iv] = J.T @ (p / max(np.linalg.norm(p), 1e-12))
        trial = pin.integrate(model, q, alpha * grad)
        trial[iq] = np.clip(trial[iq], lower, upper)
        data.update(trial)
        dt = float(np.linalg.norm(data.frame_placement(fid).translation - base))
        if dt > d:
            q, d, alpha = trial, dt, alpha * 1.5
        else:
            alpha *= 0.5
            if alpha < 1e-4:
                break
    return d


def check_reach(facts: Facts) -> None:
    """Each object the goal moves has, at its start and at its goal, an allowed handle within reach."""
    task, resolved, spec, scene = facts.task, facts.resolved, facts.spec, facts.scene
    q_start, template = facts.q_start, facts.template
    reaches: dict[str, Reach | None] = {}
    handles = {h.name: h for h in spec.handles}
    grippers = {g.name: g for g in spec.grippers}
    data = scene.forest.data()
    regions = {r.object for r in facts.regions}  # no one spot to reach at the goal
    for obj in facts.moved():
        pairs = [(grippers[g], handles[h]) for g, h in spec.allowed if handles[h].object == obj]
        for block, q in (("scene", q_start), ("goal", template)):
            if not _fixed_in_world(scene, resolved, obj, block) or (block == "goal" and obj in regions):
                continue
            data.update(q)
            misses = []  # (beyond the reach, distance, reach, handle) of each pair out of reach
            for gripper, handle in pairs:
                if gripper.name not in reaches:
                    reaches[gripper.name] = arm_reach(scene, gripper, q_start, resolved.locks)
                reach = reaches[gripper.name]
                if reach is None or not all(handle.mask[:3]):  # not bounded: may reach it
                    break
                d = float(
                    np.linalg.norm(
                        data.frame_placement(scene.frame_id(handle.frame)).translation - reach.base
                    )
                )
                if d <= reach.radius + MARGIN + abs(handle.offset):
                    break
                misses.append((d - reach.radius, d, reach, handle.name))
            else:
                if misses:
                    _, d, reach, h = min(misses, key=lambda m: m[0])
                    where = "where it starts" if block == "scene" else "at its goal"
                    raise CompileError(
                        f"{h} is out of reach {where}: it is {d:.2f} m from {reach.robot}'s base "
                        f"({reach.joint}), and {reach.gripper} reaches at most {reach.radius:.2f} m",
                        statement_of(task, block, obj),
                        f"put {obj} within {reach.radius:.2f} m of ({_xyz(reach.base)}), or {reach.robot} closer",
                    )


def _fixed_in_world(scene: Scene, resolved: ResolvedTask, obj: str, block: str) -> bool:
    """Whether the object's spot in `block` stays put: an articulated object (its handles move with its own
    joints only), or a free-flying one on a surface of a link bolted to the world."""
    rests = resolved.start_rests if block == "scene" else resolved.goal_rests
    surface = rests.get(obj)
    if surface is None:
        return obj not in resolved.resting
    frame = scene.model.frames[scene.frame_id(resolved.surfaces[surface].frame)]
    return frame.parentJoint == 0


def _xyz(p: np.ndarray) -> str:
    return ", ".join(f"{v:.2f}" for v in p)
