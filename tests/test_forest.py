"""The forest's kinematics (one pinocchio model per tree of the scene) equal a Data of the whole composite model,
a large model builds no Data of the composite (its size grows as nv³), and a collision checker's GeometryDatas
turned from one allowed set to another answer as one made for each set."""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
from problems import ROOT

import leafwise
from leafwise.compiler.compile import compile_task
from leafwise.runtime.model.collision import CollisionChecker
from leafwise.runtime.model.forest import SPLIT_NV, Forest
from leafwise.runtime.model.sampling import sample_configuration
from leafwise.runtime.plan.format import CONTACT_DEPTH

SPECS = ["ur5_pick_place.task", "pr2_drawer.task", "humanoid_door.task", "baxter_handover.task"]


def _close(a: pin.SE3, b: pin.SE3) -> bool:
    return np.allclose(a.homogeneous, b.homogeneous, atol=1e-12)


@pytest.mark.parametrize("spec", SPECS)
def test_forest_placements_and_jacobians_equal_a_composite_data(spec):
    scene = compile_task(str(ROOT / "specs" / spec), visuals=False).problem.scene
    model, forest = scene.model, Forest(scene.model, split=True)  # these specs are small enough not to be
    assert len(forest.trees) >= 2  # a robot and an object at least: something to split
    whole, trees = model.createData(), forest.data()  # the composite's Data: small scenes only
    rng = np.random.default_rng(5)
    for _ in range(5):
        q = sample_configuration(model, rng)
        pin.computeJointJacobians(model, whole, q)
        pin.updateFramePlacements(model, whole)
        trees.update(q, jacobians=True)
        for f in range(model.nframes):
            assert _close(trees.frame_placement(f), whole.oMf[f]), model.frames[f].name
            for ref in (pin.LOCAL, pin.LOCAL_WORLD_ALIGNED):
                expected = pin.getFrameJacobian(model, whole, f, ref)
                assert np.allclose(trees.frame_jacobian(f, ref), expected, atol=1e-12), model.frames[f].name
        for j in range(model.njoints):
            assert _close(trees.joint_placement(j), whole.oMi[j]), model.names[j]
        top = next(j for j in range(1, model.njoints) if model.parents[j] == 0)
        jc = pin.jacobianSubtreeCenterOfMass(model, whole, q, top)
        c, jac = trees.subtree_com(top)
        assert np.allclose(c, whole.com[top]) and np.allclose(jac, jc)


@pytest.mark.parametrize("spec", SPECS)
def test_geometry_placements_from_the_forest_equal_the_composite_ones(spec):
    scene = compile_task(str(ROOT / "specs" / spec), visuals=False).problem.scene
    model, geom = scene.model, scene.collision
    whole, expected, found = model.createData(), pin.GeometryData(geom), pin.GeometryData(geom)
    forest = Forest(model, split=True)
    trees = forest.data()
    rng = np.random.default_rng(6)
    q = sample_configuration(model, rng)
    for k in range(6):  # then one tree's coordinates changed at a time: the others are not copied again
        if k:
            tree = forest.trees[k % len(forest.trees)]
            q = q.copy()
            q[tree.q] = sample_configuration(model, rng)[tree.q]
        pin.updateGeometryPlacements(model, whole, geom, expected, q)
        trees.update(q)
        pin.updateGeometryPlacements(model, trees.joint_placements(), geom, found)
        for g in range(geom.ngeoms):
            assert _close(found.oMg[g], expected.oMg[g]), geom.geometryObjects[g].name


def test_a_model_is_split_only_beyond_split_nv(tmp_path):
    from bench.compile_scale import ur5_boxes

    small = compile_task(str(ROOT / "specs" / "ur5_two_boxes.task"), visuals=False).problem.scene
    assert small.model.nv <= SPLIT_NV and small.forest.trees[0].model is small.model
    path = tmp_path / "ur5_12_boxes.task"
    path.write_text(ur5_boxes(12))
    large = compile_task(str(path), visuals=False).problem.scene
    assert large.model.nv > SPLIT_NV and len(large.forest.trees) == 13  # the UR5 and each box


@pytest.mark.parametrize("capacity", [1, 2, 100])
def test_checker_answers_alike_whatever_order_the_allowed_sets_come_in(capacity):
    """GeometryDatas turned from set to set by their margins (`capacity` of them): a set's answer does not
    depend on the sets checked before (each compared with a GeometryData of its own)."""
    problem = compile_task(str(ROOT / "specs" / "ur5_two_boxes.task"), visuals=False).problem
    model, geom = problem.scene.model, problem.scene.collision
    checker, whole = CollisionChecker(problem.scene), model.createData()
    checker.capacity = capacity
    sets = sorted({s.allowed_contacts for s in problem.graph.states} | {frozenset()}, key=sorted)
    assert len(sets) >= 4
    names = {
        (geom.geometryObjects[cp.first].name, geom.geometryObjects[cp.second].name): k
        for k, cp in enumerate(geom.collisionPairs)
    }
    own = {}
    for allowed in sets:
        gd = own[allowed] = pin.GeometryData(geom)
        for (a, b), k in names.items():
            if (a, b) in allowed or (b, a) in allowed:
                gd.collisionRequests[k].security_margin = -CONTACT_DEPTH
    rng = np.random.default_rng(7)
    free = 0
    for i in range(300):
        allowed = sets[rng.integers(len(sets))]
        q = pin.interpolate(model, problem.q_start, sample_configuration(model, rng), 0.1 if i % 2 else 0.02)
        expected = not pin.computeCollisions(model, whole, geom, own[allowed], q, True)
        assert checker.free(q, allowed) == expected
        assert (not checker.colliding_pairs(q, allowed)) == expected
        free += expected
    assert 0 < free < 300


def test_no_data_of_the_composite_model_is_made(monkeypatch, tmp_path):
    """Compiling and planning a UR5 and 12 boxes (nv 78) makes pinocchio Datas of its trees only (nv ≤ 12)."""
    from bench.compile_scale import ur5_boxes

    path = tmp_path / "ur5_12_boxes.task"
    path.write_text(ur5_boxes(12))
    made = []
    create = pin.Model.createData

    def watched(model):
        made.append(model.nv)
        return create(model)

    monkeypatch.setattr(pin.Model, "createData", watched)
    compiled = leafwise.compile_task(str(path))
    assert compiled.problem.scene.model.nv == 78
    leafwise.plan(compiled, seed=1, max_iterations=30, time_limit=20.0)
    assert made and max(made) <= 12, sorted(set(made))
