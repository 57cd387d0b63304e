"""Uniform configurations drawn through an explicit numpy Generator (pinocchio's sampler has its own seed)."""

from __future__ import annotations

import weakref

import numpy as np
import pinocchio as pin


def _unit_quaternion(rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=4)
    v /= np.linalg.norm(v)
    return v if v[3] >= 0 else -v


def _draws(model: pin.Model) -> tuple[tuple, ...]:
    """How sample_configuration fills q for `model`: ("uniform", a, b) draws q[a:b] within the limits (runs of
    neighbouring coordinates merged into one draw: numpy fills them in order, so the values are the same as
    one draw per joint), ("quaternion", a) a unit quaternion at q[a:a+4], ("angle", a) (cos, sin) at q[a:a+2]."""
    out: list[tuple] = []

    def uniform(a: int, b: int) -> None:
        if out and out[-1][0] == "uniform" and out[-1][2] == a:
            out[-1] = ("uniform", out[-1][1], b)
        else:
            out.append(("uniform", a, b))

    for j in range(1, model.njoints):
        joint = model.joints[j]
        iq, nq = joint.idx_q, joint.nq
        kind = joint.shortname()
        if kind == "JointModelFreeFlyer":
            uniform(iq, iq + 3)
            out.append(("quaternion", iq + 3))
        elif kind == "JointModelPlanar":
            uniform(iq, iq + 2)
            out.append(("angle", iq + 2))
        elif nq == 2:  # continuous revolute: (cos, sin)
            out.append(("angle", iq))
        else:
            uniform(iq, iq + nq)
    return tuple(out)


_DRAWS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # pin.Model -> its draws, while it lives


def sample_configuration(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """One configuration, uniform within position limits; rotations uniform on SO(3) / SO(2)."""
    draws = _DRAWS.get(model)
    if draws is None:
        draws = _DRAWS[model] = _draws(model)
    q = np.empty(model.nq)
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    for kind, a, *rest in draws:
        if kind == "uniform":
            b = rest[0]
            q[a:b] = rng.uniform(lo[a:b], hi[a:b])
        elif kind == "quaternion":
            q[a : a + 4] = _unit_quaternion(rng)
        else:
            angle = rng.uniform(-np.pi, np.pi)
            q[a : a + 2] = (np.cos(angle), np.sin(angle))
    return q


def quaternion_slices(model: pin.Model) -> list[slice]:
    """Where the unit quaternions of free-flyer (and spherical) joints sit in a configuration."""
    out = []
    for j in range(1, model.njoints):
        joint = model.joints[j]
        if joint.shortname() in ("JointModelFreeFlyer", "JointModelSpherical"):
            start = joint.idx_q + (3 if joint.shortname() == "JointModelFreeFlyer" else 0)
            out.append(slice(start, start + 4))
    return out


def canonical(q: np.ndarray, slices: list[slice]) -> np.ndarray:
    """q with every quaternion on the w >= 0 half (the same rotations; keeps coordinates comparable)."""
    for s in slices:
        if q[s.stop - 1] < 0:
            q[s] = -q[s]
    return q
