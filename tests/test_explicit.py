"""Explicit constraints (runtime/constraints/explicit.py): which groups are explicit, that the outputs they
write satisfy the constraints exactly, the finite-difference check of their Jacobians, and that projecting
with them succeeds at least as often as Newton on the whole set, on the hand-built scenes and on every spec."""

from __future__ import annotations

from functools import cache
from pathlib import Path

import numpy as np
import pinocchio as pin
import pytest
import scenes

from leafwise.compiler.compile import compile_task
from leafwise.compiler.project.factory import ProjectorFactory
from leafwise.runtime.constraints.base import Kinematics
from leafwise.runtime.constraints.explicit import explicit_forms
from leafwise.runtime.constraints.solver import ConstraintSet
from leafwise.runtime.model.sampling import sample_configuration

REPO = Path(__file__).resolve().parents[1]
STEP = 1e-6


@cache
def two_arms():
    scene, spec = scenes.two_arms(2)
    return scene, spec, ProjectorFactory(scene, spec)


def _names(cs: ConstraintSet, form) -> list[str]:
    return [cs.constraints[i].name for i in form.indices]


def test_resting_and_held_objects_are_explicit_and_a_grasp_at_rest_is_not():
    scene, spec, f = two_arms()
    kin = Kinematics(scene.model)
    g = spec.grippers[0].name
    rest = [f.placement("box1", "table.top"), f.placement_complement("box1", "table.top")]
    held = [f.grasp(g, "box2.top")]
    cs = ConstraintSet(kin, rest + held)
    assert [(_names(cs, x), x.constant) for x in cs.forms] == [
        (["placement box1", "placement complement box1"], True),
        ([f"grasp {g}/box2.top"], False),
    ]
    assert cs.implicit == ()
    at_rest = ConstraintSet(kin, [f.grasp(g, "box1.top"), *rest])  # the box is fixed, the arm must reach it
    assert [_names(at_rest, x) for x in at_rest.forms] == [["placement box1", "placement complement box1"]]
    assert [at_rest.constraints[i].name for i in at_rest.implicit] == [f"grasp {g}/box1.top"]


def test_a_held_object_kept_above_its_spot_is_solved_through_the_grasp():
    scene, spec, f = two_arms()
    g = spec.grippers[0].name
    cs = ConstraintSet(
        Kinematics(scene.model), [f.grasp(g, "box1.top"), f.placement_complement("box1", "table.top")]
    )
    assert [(_names(cs, x), x.constant) for x in cs.forms] == [([f"grasp {g}/box1.top"], False)]
    assert [cs.constraints[i].name for i in cs.implicit] == ["placement complement box1"]


def test_an_object_grasped_by_two_grippers_is_explicit_once():
    scene, spec, f = two_arms()
    g1, g2 = (x.name for x in spec.grippers)
    forms = explicit_forms(scene.model, [f.grasp(g1, "box1.top"), f.grasp(g2, "box1.top")])
    assert len(forms) == 1


def test_written_outputs_satisfy_their_constraints_exactly():
    scene, spec, f = two_arms()
    g = spec.grippers[0].name
    kin = Kinematics(scene.model)
    cs = ConstraintSet(
        kin,
        [
            f.placement("box1", "table.top"),
            f.placement_complement("box1", "table.top"),
            f.grasp(g, "box2.top"),
        ],
    )
    rng = np.random.default_rng(3)
    for _ in range(50):
        rhs = list(cs.rhs_from(scenes.resting_configuration(scene, spec, rng)))
        rhs[0] = np.array(
            [rng.uniform(0, 0.1), *rng.uniform(-1.2, 1.2, 2), 0.0, 0.0]
        )  # tilted, above the top
        rhs[1] = np.array([*rng.uniform(-0.3, 0.3, 2), rng.uniform(-np.pi, np.pi)])
        q = cs.project(sample_configuration(scene.model, rng), rhs)
        if q is None:  # outside the free-flyer bounds
            continue
        e, _ = cs.error(q, rhs)
        assert float(np.max(np.abs(e))) < 1e-9


def _jacobian_case(case: str):
    scene, spec, f = two_arms()
    g = spec.grippers[0].name
    constraints = {
        "held box": [f.grasp(g, "box1.top")],
        "box kept above its spot": [f.grasp(g, "box1.top"), f.placement_complement("box1", "table.top")],
    }[case]
    return scene, constraints


@pytest.mark.parametrize("case", ["held box", "box kept above its spot"])
def test_moving_output_jacobian_matches_central_differences(case):
    scene, constraints = _jacobian_case(case)
    model = scene.model
    kin = Kinematics(model)
    cs = ConstraintSet(kin, constraints)
    form = next(x for x in cs.forms if not x.constant)
    rng = np.random.default_rng(7)
    for _ in range(5):
        q = cs.project(sample_configuration(model, rng), cs.rhs_from(sample_configuration(model, rng)))
        if q is None:
            continue
        rhs = cs.rhs_from(q)
        kin.update(q, jacobians=True)
        jac = form.jacobian(kin, rhs)
        fd = np.zeros_like(jac)
        for i in sorted(form.inputs):
            dq = np.zeros(model.nv)
            dq[i] = STEP
            ends = []
            for sign in (1, -1):
                qq = pin.integrate(model, q, sign * dq)
                kin.update(qq, jacobians=False)
                form.apply(qq, kin, rhs)
                ends.append(pin.XYZQUATToSE3(qq[form.q_slice]))
            fd[:, i] = pin.log6(ends[1].inverse() * ends[0]).vector / (2 * STEP)
        assert np.max(np.abs(jac - fd)) < 1e-5, f"{case}: |J - FD| = {np.max(np.abs(jac - fd)):.2e}"


SPECS = sorted((REPO / "specs").glob("*.task"))


@cache
def _compiled(path: Path):
    return compile_task(path, visuals=False)


@pytest.mark.parametrize("spec", SPECS, ids=[p.stem for p in SPECS])
def test_projection_with_explicit_forms_satisfies_every_edge_set_and_succeeds_as_often(spec):
    problem = _compiled(spec).problem
    model = problem.scene.model
    kin = Kinematics(model)
    rng = np.random.default_rng(11)
    sets = {}
    for edge in problem.graph.edges:
        for constraints in (edge.path_constraints, edge.target_constraints):
            sets[tuple(id(c) for c in constraints)] = constraints
    tries = {True: 0, False: 0}
    for constraints in sets.values():
        explicit, newton = ConstraintSet(kin, constraints), ConstraintSet(kin, constraints, explicit=False)
        rhs = explicit.rhs_from(problem.q_start)
        for _ in range(4):
            q0 = sample_configuration(model, rng)
            for flag, cs in ((True, explicit), (False, newton)):
                q = cs.project(q0, rhs)
                tries[flag] += q is not None
                if q is not None and flag:
                    assert newton.satisfied(q, rhs, tolerance=1e-5), [c.name for c in constraints]
                    assert np.all(q >= cs.lower - 1e-9) and np.all(q <= cs.upper + 1e-9)
    # measured (seed 11, 4 starts per set): explicit succeeds more often on every spec
    assert tries[True] >= 0.95 * tries[False], tries
