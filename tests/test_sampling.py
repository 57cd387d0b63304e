"""Uniform configurations: within the limits, unit rotations, and the same draws as one per joint."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from problems import ROOT

from leafwise.compiler.compile import compile_task
from leafwise.runtime.model.sampling import sample_configuration

SPECS = ["ur5_pick_place.task", "pr2_drawer.task", "humanoid_door.task", "box_in_drawer.task"]


def _one_draw_per_joint(model: pin.Model, rng: np.random.Generator) -> np.ndarray:
    """The reference: every joint in order, its own draws."""
    q = np.empty(model.nq)
    lo, hi = model.lowerPositionLimit, model.upperPositionLimit
    for joint in model.joints[1:]:
        iq, nq, kind = joint.idx_q, joint.nq, joint.shortname()
        if kind == "JointModelFreeFlyer":
            q[iq : iq + 3] = rng.uniform(lo[iq : iq + 3], hi[iq : iq + 3])
            v = rng.normal(size=4)
            v /= np.linalg.norm(v)
            q[iq + 3 : iq + 7] = v if v[3] >= 0 else -v
        elif kind == "JointModelPlanar" or nq == 2:
            a = iq + 2 if kind == "JointModelPlanar" else iq
            q[iq:a] = rng.uniform(lo[iq:a], hi[iq:a])
            angle = rng.uniform(-np.pi, np.pi)
            q[a : a + 2] = (np.cos(angle), np.sin(angle))
        else:
            q[iq : iq + nq] = rng.uniform(lo[iq : iq + nq], hi[iq : iq + nq])
    return q


@pytest.mark.parametrize("spec", SPECS)
def test_samples_are_the_per_joint_draws_within_the_limits(spec):
    model = compile_task(str(ROOT / "specs" / spec), visuals=False).problem.scene.model
    a, b = np.random.default_rng(7), np.random.default_rng(7)
    for _ in range(50):
        q = sample_configuration(model, a)
        np.testing.assert_array_equal(q, _one_draw_per_joint(model, b))
        assert np.all(q >= model.lowerPositionLimit - 1e-12) and np.all(q <= model.upperPositionLimit + 1e-12)
        np.testing.assert_allclose(pin.normalize(model, q), q, atol=1e-12)
