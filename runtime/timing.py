"""Time parameterisation of a plan with TOPP-RA (toppra): per segment, rest to rest, time-optimal under the
robots' joint velocity and acceleration limits.

Where the limits come from:
- velocity: each robot joint's URDF limit (pinocchio `model.velocityLimit`); a joint whose URDF gives none
  (0, infinite, or pinocchio's 1.8e308 of a root joint it adds) gets BASE_LINEAR [m/s] on translation and
  BASE_ANGULAR [rad/s] on rotation (a PR2's planar base, a Talos's free-flyer) or DEFAULT_VELOCITY;
- acceleration: one robot-wide value [rad/s² or m/s²] for every robot joint, the task's
  `planner { max_acceleration ... }` (default DEFAULT_ACCELERATION), carried by the Problem.
Objects have no limits: they move with the grippers that hold them (and so within the robots' limits).

toppra works on vectors: a segment is parameterised in the tangent space, as the running sum of
`pinocchio.difference` between consecutive configurations (exact for revolute and prismatic joints, a
continuous joint unwrapped, a base's or an object's local velocity for planar and free-flyer joints), with
the path parameter s the running largest motion of a robot joint. The plan stops at every segment boundary (so at
every grasp change): each segment starts and ends at rest.

What the file then holds is checked by finite differences (`rates`, the same that `plan verify` uses): where
toppra's grid discretisation exceeds a limit by a little, the segment is slowed uniformly until it does not.
"""

from __future__ import annotations

import functools
import logging
from dataclasses import dataclass, replace

import numpy as np
import pinocchio as pin

from .model.scene import Scene

DEFAULT_ACCELERATION = 2.0  # [rad/s² or m/s²] every robot joint's, unless the task's planner block says
BASE_LINEAR = 0.5  # [m/s] a root joint's translation (no URDF limit: pinocchio adds the joint)
BASE_ANGULAR = 1.0  # [rad/s] a root joint's rotation
DEFAULT_VELOCITY = 1.0  # [rad/s or m/s] a robot joint whose URDF gives no velocity limit
MIN_GRID = 8  # toppra's gridpoints per segment at least (intervals between configurations subdivided)
# toppra's gridpoints per interval between configurations at least: its path acceleration is constant per
# interval, so an interval between two gridpoints where the path must nearly stop (a corner next to the
# segment's end) takes 2 ds / (sd_i + sd_i+1), unbounded; a gridpoint inside lets it speed up and slow down
# (a UR5 transit of 37 configurations: 709 s with one, 1.88 s with two, 1.89 s with three)
MIN_SUB = 2
ESTIMATE_POINTS = 24  # configurations `duration` keeps of a segment (an estimate for comparing motions)


@dataclass(frozen=True, eq=False)
class Limits:
    """The robots' limits on the tangent space: `dofs` (n,) the velocity indices of robot joints,
    `velocity` (n,) [rad/s or m/s] and `acceleration` (n,) [rad/s² or m/s²] on them."""

    dofs: np.ndarray
    velocity: np.ndarray
    acceleration: np.ndarray


def _no_limit(v: float) -> bool:
    return not np.isfinite(v) or v <= 0.0 or v > 1e30


def limits(scene: Scene, max_acceleration: float = DEFAULT_ACCELERATION) -> Limits:
    """The velocity and acceleration limits of every robot joint of `scene` (the module's docstring)."""
    model = scene.model
    dofs, velocity = [], []
    for name, _, _, iv in scene.joints():
        if scene.owner_kind(name) != "robot":
            continue
        joint = model.joints[model.getJointId(name)]
        kind = joint.shortname()
        linear = {"JointModelFreeFlyer": 3, "JointModelPlanar": 2}.get(kind, 0)
        for k in range(joint.nv):
            v = float(model.velocityLimit[iv + k])
            if _no_limit(v):
                v = (BASE_LINEAR if k < linear else BASE_ANGULAR) if linear else DEFAULT_VELOCITY
            dofs.append(iv + k)
            velocity.append(v)
    velocity = np.array(velocity, dtype=float)
    return Limits(np.array(dofs, dtype=int), velocity, np.full(len(dofs), float(max_acceleration)))


def tangent_path(model: pin.Model, qs: np.ndarray) -> np.ndarray:
    """(k, nv): the running sum of `pinocchio.difference` between consecutive configurations, from 0."""
    steps = np.array([pin.difference(model, qs[i], qs[i + 1]) for i in range(len(qs) - 1)])
    return (
        np.vstack([np.zeros((1, model.nv)), np.cumsum(steps, axis=0)])
        if len(qs) > 1
        else np.zeros((1, model.nv))
    )


def rates(
    model: pin.Model, qs: np.ndarray, times: np.ndarray, dofs: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """Finite differences of a rest-to-rest motion on the tangent coordinates `dofs` (n,): mean velocities
    over each interval (k-1, n) and the accelerations (k', n) between the velocities at rest at both ends
    and those means (at the intervals' middles); intervals where these coordinates do not move are skipped
    (they may take no time); one of no duration but some motion gives an infinite velocity."""
    steps = np.array([pin.difference(model, qs[i], qs[i + 1]) for i in range(len(qs) - 1)])
    steps = steps.reshape(-1, model.nv)[:, dofs]  # (k-1, n)
    dt = np.diff(times)
    moving = np.abs(steps).max(axis=1, initial=0.0) > 0.0
    with np.errstate(divide="ignore", invalid="ignore"):
        mean = np.where(dt[:, None] > 0.0, steps / np.where(dt > 0.0, dt, 1.0)[:, None], np.inf)
    mean[~moving] = 0.0
    at = np.concatenate([[times[0]], (times[:-1] + dt / 2.0)[moving], [times[-1]]])
    vel = np.vstack([np.zeros((1, len(dofs))), mean[moving], np.zeros((1, len(dofs)))])
    with np.errstate(divide="ignore", invalid="ignore"):
        acc = np.diff(vel, axis=0) / np.diff(at)[:, None]
    acc[~np.isfinite(acc) & (np.diff(vel, axis=0) == 0.0)] = 0.0
    return mean, acc


def excess(model: pin.Model, qs: np.ndarray, times: np.ndarray, lim: Limits) -> tuple[float, float]:
    """The largest ratio of a finite-difference velocity to its limit, and of an acceleration to its."""
    if len(qs) < 2 or lim.dofs.size == 0:
        return 0.0, 0.0
    mean, acc = rates(model, qs, times, lim.dofs)
    v = float(np.max(np.abs(mean) / lim.velocity, initial=0.0))
    a = float(np.max(np.abs(acc) / lim.acceleration, initial=0.0))
    return v, a


def load() -> None:
    """Import toppra (~0.9 s, scipy) before timing anything, so that its import is not counted as
    optimisation time."""
    import toppra.algorithm  # noqa: F401


@functools.lru_cache(maxsize=16)
def _constraints(lim: Limits) -> list:
    """toppra's velocity and acceleration constraints for `lim`, built once (they format their limits)."""
    import toppra.constraint

    return [
        toppra.constraint.JointVelocityConstraint(np.column_stack([-lim.velocity, lim.velocity])),
        toppra.constraint.JointAccelerationConstraint(np.column_stack([-lim.acceleration, lim.acceleration])),
    ]


def _toppra(s: np.ndarray, x: np.ndarray, lim: Limits) -> np.ndarray:
    """toppra's path velocities ds/dt (m,) at the gridpoints `s` (m,) of the tangent path `x` (m, nv)."""
    import toppra  # ~0.9 s to import (scipy): only when a plan is timed
    import toppra.algorithm

    logging.getLogger("toppra").setLevel(logging.ERROR)
    robot = toppra.SplineInterpolator(s, x[:, lim.dofs])
    sub = max(MIN_SUB, -(-MIN_GRID // (len(s) - 1)))  # gridpoints per interval: a short segment gets MIN_GRID
    grid = np.concatenate(
        [np.linspace(a, b, sub, endpoint=False) for a, b in zip(s[:-1], s[1:], strict=True)] + [s[-1:]]
    )
    instance = toppra.algorithm.TOPPRA(_constraints(lim), robot, gridpoints=grid, solver_wrapper="seidel")
    _, sd, _ = instance.compute_parameterization(0.0, 0.0)
    if sd is None or not np.all(np.isfinite(sd)):
        raise ArithmeticError("toppra found no parameterisation")
    sd = np.maximum(sd, 0.0)
    dt = 2.0 * np.diff(grid) / np.maximum(sd[:-1] + sd[1:], 1e-300)  # constant ds²/dt² per interval
    t = np.concatenate([[0.0], np.cumsum(dt)])
    return t[::sub], sd[::sub]


def time_segment(model: pin.Model, qs: np.ndarray, lim: Limits) -> tuple[np.ndarray, np.ndarray]:
    """Times (k,) [s] from 0 and tangent velocities (k, nv) of a rest-to-rest motion through `qs` (k, nq)."""
    k = len(qs)
    times, velocities = np.zeros(k), np.zeros((k, model.nv))
    x = tangent_path(model, qs)
    step = np.abs(np.diff(x[:, lim.dofs], axis=0)).max(axis=1, initial=0.0) if k > 1 else np.zeros(0)
    s_all = np.concatenate([[0.0], np.cumsum(step)])  # the path parameter: the robots' largest motion
    distinct = np.concatenate([[True], step > 1e-12])  # the robots still (an object by 1e-10): no time
    if distinct.sum() < 2 or lim.dofs.size == 0:
        return times, velocities
    s, xs = s_all[distinct], x[distinct]
    import toppra

    t, sd = _toppra(s, xs, lim)
    dxds = toppra.SplineInterpolator(s, xs)(s, 1)  # (m, nv)
    idx = np.cumsum(distinct) - 1  # each configuration's distinct one
    times, velocities = t[idx], (dxds * sd[:, None])[idx]
    v, a = excess(model, qs, times, lim)
    slow = max(1.0, v, np.sqrt(a)) * (1.0 + 1e-9)  # time ×c: velocities /c, accelerations /c²
    return times * slow, velocities / slow + 0.0  # + 0.0: no -0.0 at rest


def duration(model: pin.Model, qs: np.ndarray, lim: Limits) -> float:
    """An estimate [s] of the rest-to-rest time through `qs`: toppra on ESTIMATE_POINTS of them (the
    optimiser compares motions with it; the plan's own times are time_segment's)."""
    keep = np.unique(np.linspace(0, len(qs) - 1, min(len(qs), ESTIMATE_POINTS)).round().astype(int))
    return float(time_segment(model, qs[keep], lim)[0][-1])


def time_plan(model: pin.Model, segments: list, lim: Limits) -> list:
    """The segments with `times` (running over the plan, a boundary's time shared) and `velocities`."""
    out, t0 = [], 0.0
    for seg in segments:
        times, velocities = time_segment(model, seg.configurations, lim)
        out.append(replace(seg, times=times + t0, velocities=velocities))
        t0 += float(times[-1])
    return out
