"""Projection (Algorithm 4.1): success rates, iterations and convergence order on the hand-built scenes.

Rates are measured over SAMPLES seeded starts, from uniform configurations and from configurations near
the manifold (a projected configuration perturbed by NEAR_SIGMA on every tangent coordinate); `pytest -s`
prints them. The thresholds sit about 3 binomial standard deviations under the rates measured at seed 1
(given beside each), so a solver change that makes projection clearly worse fails.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache

import numpy as np
import pinocchio as pin
import pytest
import scenes

from leafwise.compiler.project.factory import ProjectorFactory
from leafwise.runtime.constraints.base import Kinematics
from leafwise.runtime.constraints.solver import ConstraintSet, SolverSettings
from leafwise.runtime.model.sampling import sample_configuration

SAMPLES = 200
NEAR_SIGMA = 0.05  # [rad or m] perturbation of a manifold configuration
QUADRATIC = 100.0  # e_{k+1} <= QUADRATIC * e_k^2 on the last step (infinity norms)

# (problem, start): minimum success rate; measured at seed 1 in the comment
THRESHOLDS = {
    ("grasp", "near"): 0.97,  # 1.000
    ("grasp", "uniform"): 0.90,  # 0.985
    ("placement", "near"): 0.97,  # 1.000
    ("placement", "uniform"): 0.70,  # 0.805: a box drawn upside down must turn by up to pi
    ("grasp at rest", "near"): 0.97,  # 1.000
    ("grasp at rest", "uniform"): 0.11,  # 0.195 (0.215 without the stall rule): the arm must reach a box
    # resting at a drawn (x, y, yaw)
    ("door grasp", "near"): 0.95,  # 1.000
    ("door grasp", "uniform"): 0.59,  # 0.690
}


class RecordingSet(ConstraintSet):
    """A ConstraintSet that keeps the error norms of the iterates `project` accepts."""

    def error(self, q, rhs, jacobians=False):
        e, jac = super().error(q, rhs, jacobians)
        if jacobians:  # project evaluates Jacobians at its start and at every line-search trial
            self.calls.append((float(e @ e), float(np.max(np.abs(e))) if e.size else 0.0))
        return e, jac

    def run(self, q0: np.ndarray, rhs) -> tuple[np.ndarray | None, list[float]]:
        """(project's result, infinity norms of the accepted iterates): the start, then one per iteration.
        The line search accepts the first trial that lowers the squared norm, so the accepted iterates are
        the evaluations whose squared norm is below every earlier one."""
        self.calls = []
        q = self.project(q0, rhs)
        accepted, best = [], np.inf
        for squared, inf_norm in self.calls:
            if squared < best:
                accepted.append(inf_norm)
                best = squared
        return q, accepted


@dataclass(frozen=True)
class Problem:
    scene: object
    spec: object
    constraints: RecordingSet
    rest: bool  # draw the leaf rhs from a configuration with the boxes resting on the table

    def rhs(self, rng: np.random.Generator):
        model = self.scene.model
        q = (
            scenes.resting_configuration(self.scene, self.spec, rng)
            if self.rest
            else sample_configuration(model, rng)
        )
        return self.constraints.rhs_from(q)


@cache
def problem(name: str) -> Problem:
    scene, spec = scenes.ur5_door() if name == "door grasp" else scenes.ur5_box_table()
    factory = ProjectorFactory(scene, spec)
    g, h = spec.grippers[0].name, spec.handles[0].name
    sets = {
        "grasp": lambda: [factory.grasp(g, h)],  # the box is free: the state "holds the box"
        "placement": lambda: [
            factory.placement("box", "table.top"),
            factory.placement_complement("box", "table.top"),
        ],
        "grasp at rest": lambda: [
            factory.grasp(g, h),
            factory.placement("box", "table.top"),
            factory.placement_complement("box", "table.top"),
        ],
        "door grasp": lambda: [factory.grasp(g, h)],  # the hinge is free
    }
    # Newton alone (explicit=False): these sets are all explicit otherwise (tests/test_explicit.py)
    constraints = RecordingSet(Kinematics(scene.model), sets[name](), explicit=False)
    return Problem(scene, spec, constraints, name != "door grasp")


@dataclass(frozen=True)
class Run:
    q0: np.ndarray
    rhs: tuple
    q: np.ndarray | None
    errors: list[float]  # infinity norms of the accepted iterates

    @property
    def iterations(self) -> int:
        return len(self.errors) - 1


def _manifold_point(p: Problem, rhs, rng: np.random.Generator) -> np.ndarray:
    while True:
        q, _ = p.constraints.run(sample_configuration(p.scene.model, rng), rhs)
        if q is not None:
            return q


@cache
def runs(name: str, start: str) -> tuple[Run, ...]:
    p = problem(name)
    model, cs = p.scene.model, p.constraints
    rng = np.random.default_rng(1)
    out = []
    for _ in range(SAMPLES):
        rhs = p.rhs(rng)
        if start == "uniform":
            q0 = sample_configuration(model, rng)
        else:
            q0 = pin.integrate(
                model, _manifold_point(p, rhs, rng), rng.normal(scale=NEAR_SIGMA, size=model.nv)
            )
            q0 = np.clip(q0, cs.lower, cs.upper)
        q, errors = cs.run(q0, rhs)
        out.append(Run(q0, rhs, q, errors))
    return tuple(out)


def _at_limit(p: Problem, q: np.ndarray) -> bool:
    cs = p.constraints
    return bool(np.any((q <= cs.lower + 1e-12) | (q >= cs.upper - 1e-12)))


def _quadratic(errors: list[float]) -> bool:
    return len(errors) < 3 or errors[-1] <= QUADRATIC * errors[-2] ** 2


CASES = sorted(THRESHOLDS)


@pytest.mark.parametrize(("name", "start"), CASES, ids=[f"{n}-{s}" for n, s in CASES])
def test_projection_succeeds_often_enough(name, start):
    done = runs(name, start)
    assert len(done) == SAMPLES
    successes = [r for r in done if r.q is not None]
    rate = len(successes) / SAMPLES
    iterations = np.mean([r.iterations for r in successes]) if successes else float("nan")
    print(f"\n[projection] {name:14s} from {start:7s}: success {rate:.3f}, mean iterations {iterations:.2f}")
    assert rate >= THRESHOLDS[name, start]


@pytest.mark.parametrize(("name", "start"), CASES, ids=[f"{n}-{s}" for n, s in CASES])
def test_projected_configurations_satisfy_the_set_within_limits_with_unit_quaternions(name, start):
    p = problem(name)
    model, cs = p.scene.model, p.constraints
    successes = [r for r in runs(name, start) if r.q is not None]
    assert successes
    quaternions = [
        model.joints[j].idx_q + 3
        for j in range(1, model.njoints)
        if model.joints[j].shortname() == "JointModelFreeFlyer"
    ]
    for r in successes:
        assert cs.satisfied(r.q, r.rhs)
        assert cs.satisfied(r.q, r.rhs, tolerance=cs.settings.tolerance)  # project's own criterion
        assert np.all(r.q >= cs.lower) and np.all(r.q <= cs.upper)
        for i in quaternions:
            assert abs(np.linalg.norm(r.q[i : i + 4]) - 1.0) < 1e-9
        assert r.errors[-1] <= cs.settings.tolerance


@pytest.mark.parametrize("name", ["grasp", "placement", "grasp at rest", "door grasp"])
def test_newton_converges_quadratically_near_a_solution_inside_the_limits(name):
    p = problem(name)
    inside = [r for r in runs(name, "near") if r.q is not None and not _at_limit(p, r.q)]
    assert len(inside) >= SAMPLES // 2
    quadratic = [r for r in inside if _quadratic(r.errors)]
    print(f"\n[convergence] {name:14s}: {len(quadratic)}/{len(inside)} quadratic on the last step")
    # seed 1: 175/175, 192/192, 200/200, 127/137; the door's 10 others end near the UR5's wrist
    # singularity (wrist_2 ~ 0), where the damped step converges linearly as it should
    assert len(quadratic) >= 0.85 * len(inside)
    assert np.median([r.iterations for r in inside]) <= 4


def test_newton_converges_quadratically_near_a_solution_at_a_joint_limit():
    p = problem("grasp")
    at = [r for r in runs("grasp", "near") if r.q is not None and _at_limit(p, r.q)]
    assert at  # seed 1: 25 of 200 runs end with a joint on a limit, all 25 converge linearly
    slow = [r for r in at if not _quadratic(r.errors)]
    assert not slow, (
        f"{len(slow)}/{len(at)} linear, e.g. errors {[f'{e:.1e}' for e in slow[0].errors]} "
        f"from q0 = {slow[0].q0.tolist()}"
    )


def _pan_at_its_limit_with_the_box_beyond() -> tuple[Problem, np.ndarray]:
    """UR5 shoulder pan at its upper limit (~pi); the box held where the gripper would be at pi + 0.05."""
    p = problem("grasp")
    scene, model = p.scene, p.scene.model
    q = pin.neutral(model)
    q[:6] = (model.upperPositionLimit[0], -1.2, 1.5, -0.3, 1.2, 0.4)
    beyond = q.copy()
    beyond[0] += 0.05
    data = model.createData()
    pin.framesForwardKinematics(model, data, beyond)
    handle_in_box = model.frames[scene.frame_id("box/top")].placement
    box = data.oMf[scene.frame_id("ur5/gripper")] * handle_in_box.inverse()
    scenes.set_free_flyer(scene, q, "box/root_joint", box)
    return p, q


def test_a_box_held_beyond_a_joint_limit_still_projects():
    p, q0 = _pan_at_its_limit_with_the_box_beyond()
    q, errors = p.constraints.run(q0, p.constraints.rhs_from(q0))
    assert q is not None and q[0] <= p.constraints.upper[0]


def test_a_box_held_beyond_a_joint_limit_projects_in_few_iterations():
    p, q0 = _pan_at_its_limit_with_the_box_beyond()
    q, errors = p.constraints.run(q0, p.constraints.rhs_from(q0))
    assert q is not None
    assert len(errors) - 1 <= 5, f"{len(errors) - 1} iterations: {[f'{e:.1e}' for e in errors]}"


def test_placement_projection_never_turns_the_box_upside_down():
    p = problem("placement")
    model, scene = p.scene.model, p.scene
    iq = model.joints[scene.joint_id("box/root_joint")].idx_q
    results = [r.q for r in runs("placement", "uniform") if r.q is not None]
    assert results
    upside_down = [q for q in results if pin.Quaternion(q[iq + 3 : iq + 7]).matrix()[2, 2] < 0]
    assert not upside_down, (
        f"{len(upside_down)}/{len(results)} upside down, e.g. box at {upside_down[0][iq : iq + 7]}"
    )


def test_a_projection_onto_an_unreachable_grasp_gives_up_once_the_error_stalls():
    """The box rests 3 m beyond the arm's reach: Newton cannot converge. Stopping once the squared error
    has fallen by less than 1 % over `stall` iterations saves a fifth of the iterations (at seed 2: 814
    against 1010 over 40 starts; the rest creep down by ~1 % an iteration, the arm stretched out, to
    `max_iterations`)."""
    p = problem("grasp at rest")
    cs = p.constraints
    patient = RecordingSet(cs.kin, cs.constraints, SolverSettings(stall=10**6), explicit=False)
    rng = np.random.default_rng(2)
    stalled, unbounded = [], []
    for _ in range(40):
        rhs = list(p.rhs(rng))
        rhs[2] = np.array([3.0, 0.0, 0.0])  # the complement's (x, y, yaw) on the table's top
        q0 = sample_configuration(p.scene.model, rng)
        for s, out in ((cs, stalled), (patient, unbounded)):
            q, errors = s.run(q0, tuple(rhs))
            assert q is None
            out.append(len(errors) - 1)
    assert sum(stalled) <= 0.9 * sum(unbounded), (sum(stalled), sum(unbounded))


def test_the_stall_rule_keeps_most_converging_projections():
    """What the rule costs Newton alone from uniform starts: a few slow convergences it stops (at seed 1, 39
    of the 43 starts that converge without it still do)."""
    p = problem("grasp at rest")
    cs = p.constraints
    patient = RecordingSet(cs.kin, cs.constraints, SolverSettings(stall=10**6), explicit=False)
    kept = [r.q is not None for r in runs("grasp at rest", "uniform")]
    without = [patient.run(r.q0, r.rhs)[0] is not None for r in runs("grasp at rest", "uniform")]
    assert sum(kept) >= 0.85 * sum(without), (sum(kept), sum(without))


@pytest.mark.filterwarnings("ignore:overflow encountered")
@pytest.mark.parametrize("far", [1e6, 1e200, np.inf, np.nan], ids=["1000km", "1e200", "inf", "nan"])
def test_a_numerical_breakdown_is_a_failed_projection_not_an_exception(far):
    """A target 1000 km away (normal equations that lose their damping), one whose squared error overflows,
    an infinite or NaN one: `project` returns None and says why; the planner draws again."""
    p = problem("grasp at rest")
    cs = p.constraints
    rng = np.random.default_rng(3)
    rhs = list(p.rhs(rng))
    rhs[2] = np.array([far, 0.0, 0.0])  # the complement's (x, y, yaw) on the table's top
    q, _ = cs.run(sample_configuration(p.scene.model, rng), tuple(rhs))
    assert q is None
    assert cs.failure is not None and cs.failure.reason in ("singular", "stalled", "diverged", "iterations")
    if not np.isfinite(far) or far > 1e100:
        assert cs.failure.reason == "singular", cs.failure
