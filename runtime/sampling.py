"""Uniform configurations drawn through an explicit numpy Generator (pinocchio's sampler has its own seed)."""

from __future__ import annotations

import numpy as np
import pinocchio as pin


def _unit_quaternion(rng: np.random.Generator) -> np.ndarray:
    v = rng.normal(size=4)
    v /= np.linalg.norm(v)
    return v if v[3] >= 0 else -v


def sample_configuration(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """One configuration, uniform within position limits; rotations uniform on SO(3) / SO(2)."""
    q = np.empty(model.nq)
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    for j in range(1, model.njoints):
        joint = model.joints[j]
        iq, nq = joint.idx_q, joint.nq
        kind = joint.shortname()
        if kind == "JointModelFreeFlyer":
            q[iq : iq + 3] = rng.uniform(lo[iq : iq + 3], hi[iq : iq + 3])
            q[iq + 3 : iq + 7] = _unit_quaternion(rng)
        elif kind == "JointModelPlanar":
            q[iq : iq + 2] = rng.uniform(lo[iq : iq + 2], hi[iq : iq + 2])
            a = rng.uniform(-np.pi, np.pi)
            q[iq + 2 : iq + 4] = (np.cos(a), np.sin(a))
        elif nq == 2:  # continuous revolute: (cos, sin)
            a = rng.uniform(-np.pi, np.pi)
            q[iq : iq + 2] = (np.cos(a), np.sin(a))
        else:
            q[iq : iq + nq] = rng.uniform(lo[iq : iq + nq], hi[iq : iq + nq])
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
