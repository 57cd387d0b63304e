"""The collision checker's broadphase answers as checking every active pair does."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from problems import ROOT

from leafwise.compiler.compile import compile_task
from leafwise.runtime.model.collision import CollisionChecker
from leafwise.runtime.model.sampling import sample_configuration
from leafwise.runtime.plan.format import CONTACT_DEPTH

SPECS = ["ur5_pick_place.task", "pr2_drawer.task", "humanoid_door.task"]


@pytest.mark.parametrize("spec", SPECS)
def test_free_agrees_with_every_pair_checked(spec):
    compiled = compile_task(str(ROOT / "specs" / spec), visuals=False)
    problem = compiled.problem
    checker = CollisionChecker(problem.scene)
    rng = np.random.default_rng(3)
    sets = {s.allowed_contacts for s in problem.graph.states} | {frozenset()}
    free = checks = 0
    for allowed in sorted(sets, key=sorted):
        for _ in range(100):
            # near the start, where many configurations are free, and anywhere, where most collide
            q = sample_configuration(problem.scene.model, rng)
            if rng.random() < 0.7:
                q = pin.interpolate(problem.scene.model, problem.q_start, q, 0.15)
            pairs = checker.colliding_pairs(q, allowed)
            assert checker.free(q, allowed) == (not pairs), (allowed, pairs)
            free += not pairs
            checks += 1
    assert 0 < free < checks  # both answers were exercised


@pytest.mark.parametrize("depth, free", [(0.0, True), (0.0005, True), (0.002, False)])
def test_an_allowed_contact_collides_only_beyond_its_depth(depth, free):
    """The box on the table at rest may touch it, but not sink in more than CONTACT_DEPTH."""
    problem = compile_task(str(ROOT / "specs" / "ur5_pick_place.task"), visuals=False).problem
    checker = CollisionChecker(problem.scene)
    model = problem.scene.model
    box = model.joints[model.getJointId("box/root_joint")].idx_q
    q = problem.q_start.copy()
    q[box + 2] -= depth  # [m] into the table top
    allowed = problem.start_state.allowed_contacts
    assert depth < CONTACT_DEPTH or not free
    assert checker.free(q, allowed) == free
    assert not checker.free(q, frozenset())  # touching at all collides when not allowed
    assert bool(checker.colliding_pairs(q, allowed)) == (not free)
