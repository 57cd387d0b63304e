"""The solution's discrete shortening (runtime/search/optimize.py): a move the goal does not need dropped
(needless.py), a needless regrasp removed, a sequence of transitions re-planned (resequence.py), the plan
still verified, the same seed giving the same plan, the cap overshot by one step at most, and `--optimize 0`
leaving the solution alone."""

from __future__ import annotations

import dataclasses
import functools
from pathlib import Path

import numpy as np

from leafwise.compiler.compile import compile_task
from leafwise.runtime import timing
from leafwise.runtime.constraints.solver import ConstraintSet
from leafwise.runtime.plan.verify import verify_plan
from leafwise.runtime.plan.writer import plan_to_json
from leafwise.runtime.search import solution as solution_module
from leafwise.runtime.search.leaf_connect import leaf_connect
from leafwise.runtime.search.optimize import Optimizer, grasp_changes, optimize
from leafwise.runtime.search.resequence import Resequencer, Routes, event, guides
from leafwise.runtime.search.rrt import ConstrainedRRT
from leafwise.runtime.search.sequence import SequencedPlanner, sequence_planner

DOOR = Path(__file__).resolve().parents[1] / "specs" / "door.task"
YAW_ANY = Path(__file__).resolve().parents[1] / "bench" / "problems" / "baxter_occupied_tray_yaw_any.task"
REGRASP_SEED = 5  # the UR5 door, seed 5: the search grasps the handle, lets go, and grasps it again


@functools.cache
def _compiled():
    return compile_task(str(DOOR), visuals=False)


def _solve(optimize: float):
    compiled = _compiled().with_settings(seed=REGRASP_SEED, optimize=optimize)
    result = ConstrainedRRT(compiled.problem, compiled.settings).solve()
    assert result.solved
    return compiled, result


@functools.cache
def _optimised():
    return _solve(60.0)  # a cap no run reaches: the attempt budget alone ends the optimisation


def test_a_needless_regrasp_is_removed_and_the_plan_still_verifies():
    compiled, result = _optimised()
    raw = _solve(0.0)[1]
    assert grasp_changes(raw.segments) == (2, 2)  # what the search found
    stats = result.stats["optimize"]
    assert (stats["grasps_before"], stats["releases_before"]) == (2, 2)
    assert (stats["grasps_after"], stats["releases_after"]) == (1, 1) == grasp_changes(result.segments)
    assert stats["detours_removed"] >= 1
    before, after = stats["path_length_before"]["ur5"]["rad"], stats["path_length_after"]["ur5"]["rad"]
    assert after < before
    data = plan_to_json(compiled.problem, result, str(DOOR), compiled.resolved.text, REGRASP_SEED)
    report = verify_plan(data, compiled.problem)
    assert report.ok, report.problems


def test_the_same_seed_gives_the_same_optimised_plan():
    again = _solve(60.0)[1]
    first = _optimised()[1]
    assert [s.edge.name for s in again.segments] == [s.edge.name for s in first.segments]
    assert all(
        (a.configurations == b.configurations).all()
        for a, b in zip(again.segments, first.segments, strict=True)
    )
    assert all((a.times == b.times).all() for a, b in zip(again.segments, first.segments, strict=True))


def test_optimize_0_leaves_the_solution_and_writes_no_optimiser_stats():
    result = _solve(0.0)[1]
    assert "optimize" not in result.stats and "optimize_time_s" not in result.stats
    assert result.stats["execution_time_s"] > 0.0


def test_a_negative_optimize_budget_is_a_usage_error(capsys):
    from leafwise.cli.main import main

    assert main([str(DOOR), "--optimize", "-1", "--no-rrd"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("leafwise: error: --optimize must be 0 or more") and "Traceback" not in err


def test_a_regrasp_to_another_ik_branch_is_replaced_by_the_second_grasp_alone():
    """UR5 door seed 10: the search grasps the handle, turns the door 0.31 rad, lets go and grasps it again
    with the wrist turned by pi: the two visits of the holding leaf do not connect inside it, so the second
    grasp is moved back to the closed door and replaces the first cycle."""
    compiled = _compiled().with_settings(seed=10, optimize=60.0)
    result = ConstrainedRRT(compiled.problem, compiled.settings).solve()
    stats = result.stats["optimize"]
    assert (stats["grasps_before"], stats["grasps_after"]) == (2, 1) == (2, grasp_changes(result.segments)[0])
    data = plan_to_json(compiled.problem, result, str(DOOR), compiled.resolved.text, 10)
    report = verify_plan(data, compiled.problem)
    assert report.ok, report.problems


def _on_a_clock_of_work(monkeypatch) -> dict:
    """The optimiser's cap read on a clock of work (1 ms per collision check and per TOPP-RA estimate, its
    steps) instead of the wall: {"used": the clock's reading when it returned}, filled by each plan."""
    work = {"estimates": 0, "used": None}
    estimate = timing.duration

    def counted(*args):
        work["estimates"] += 1
        return estimate(*args)

    def capped(problem, segments, steer, rng, settings):
        first, estimates = steer.checker.checks, work["estimates"]

        def clock() -> float:
            return (steer.checker.checks - first + work["estimates"] - estimates) * 1e-3

        out = optimize(problem, segments, steer, rng, settings, clock=clock)
        work["used"] = clock()
        return out

    monkeypatch.setattr(timing, "duration", counted)
    monkeypatch.setattr(solution_module, "optimize", capped)
    return work


def test_the_cap_is_overshot_by_one_step_at_most(monkeypatch):
    """On a clock of work, the optimiser stops within one step of the cap, and the plan it returns still
    verifies."""
    work = _on_a_clock_of_work(monkeypatch)
    cap = 0.2  # 200 steps: the detour is removed, the boundaries' shortcuts are cut short
    compiled = _compiled().with_settings(seed=REGRASP_SEED, optimize=cap)
    result = ConstrainedRRT(compiled.problem, compiled.settings).solve()
    assert cap <= work["used"] <= cap + 1e-3 + 1e-9
    assert result.stats["optimize"]["grasps_after"] == 1
    data = plan_to_json(compiled.problem, result, str(DOOR), compiled.resolved.text, REGRASP_SEED)
    report = verify_plan(data, compiled.problem)
    assert report.ok, report.problems


def test_two_regrasps_to_other_ik_branches_are_removed_early_in_the_cap(monkeypatch):
    """UR5 door seed 13 grasps the handle three times. The straight motions are tried first (the moved
    regrasp needs no more), so 0.3 s of work removes both cycles; trying RRT-Connect in the leaf first, which
    cannot join two IK branches, spent the door's whole 1 s cap (3/3 then: one of the two misses)."""
    _on_a_clock_of_work(monkeypatch)
    compiled = _compiled().with_settings(seed=13, optimize=0.3)
    result = ConstrainedRRT(compiled.problem, compiled.settings).solve()
    stats = result.stats["optimize"]
    assert (stats["grasps_before"], stats["releases_before"]) == (3, 3)
    assert (stats["grasps_after"], stats["releases_after"]) == (1, 1) == grasp_changes(result.segments)


def test_the_route_with_fewest_grasp_changes_between_two_states_is_found():
    graph = _compiled().problem.graph
    routes = Routes(graph)
    held = [s for s in graph.main_states() if s.grasps]
    free = next(s for s in graph.main_states() if not s.grasps)
    assert held
    for state in held:
        route = routes.best(state, free)
        assert route.changes == 1 and route.transitions[-1].target is free
    assert routes.best(free, free).transitions == ()


def test_a_second_grasp_cycle_is_replaced_by_a_route_made_again_from_the_first(monkeypatch):
    """UR5 door seed 10 (grasp, turn, let go, grasp again, turn further): the sequence from the first grasp
    to the end is made again through the release alone, at the door's final angle, and joined to the end
    inside its leaf; the plan then has one grasp and still verifies."""
    box = {}
    wrapped = solution_module.optimize

    def only_resequence(problem, segments, steer, rng, settings):
        optimizer = Optimizer(problem, steer, rng, settings, float("inf"))
        box["segments"] = optimizer.resequence(list(segments))
        box["counts"] = optimizer.counts
        return wrapped(problem, box["segments"], steer, rng, dataclasses.replace(settings, optimize=0.0))

    monkeypatch.setattr(solution_module, "optimize", only_resequence)
    compiled = _compiled().with_settings(seed=10)
    result = ConstrainedRRT(compiled.problem, compiled.settings).solve()
    assert box["counts"]["sequences_replaced"] >= 1
    assert grasp_changes(box["segments"]) == (1, 1)
    data = plan_to_json(compiled.problem, result, str(DOOR), compiled.resolved.text, 10)
    report = verify_plan(data, compiled.problem)
    assert report.ok, report.problems


def test_a_shortcut_across_a_boundary_keeps_an_object_nobody_holds_still():
    """box_in_drawer, seed 3: a shortcut from the drawer handle's grasp into the transfer after it ended
    where the drawer had moved 1.4 um, while nobody held it; plan verify refuses that (STILL_TOL)."""
    spec = DOOR.parent / "box_in_drawer.task"
    compiled = compile_task(str(spec), visuals=False).with_settings(seed=3, optimize=60.0)
    result = ConstrainedRRT(compiled.problem, compiled.settings).solve()
    assert result.solved
    data = plan_to_json(compiled.problem, result, str(spec), compiled.resolved.text, 3)
    report = verify_plan(data, compiled.problem)
    assert report.ok, report.problems


def test_a_regrasp_to_another_turn_of_a_symmetric_grasp_is_made_one_grasp(monkeypatch):
    """The Panda's cylinder, seed 12: the search grasps the cylinder with the turn about its axis at 0, sets
    it down, grasps it again turned by -1.92 rad and carries it to its goal. Neither turn reaches both ends;
    a turn the long way round between them does: the grasp and the last release made again with it (the
    cylinder where the plan had it), within 1 s of work, and the plan verifies."""
    _on_a_clock_of_work(monkeypatch)
    spec = DOOR.parent / "panda_cylinder.task"
    compiled = compile_task(str(spec), visuals=False).with_settings(seed=12, optimize=1.0)
    result = ConstrainedRRT(compiled.problem, compiled.settings).solve()
    stats = result.stats["optimize"]
    assert (stats["grasps_before"], stats["releases_before"]) == (2, 2)
    assert (stats["grasps_after"], stats["releases_after"]) == (1, 1) == grasp_changes(result.segments)
    data = plan_to_json(compiled.problem, result, str(spec), compiled.resolved.text, 12)
    report = verify_plan(data, compiled.problem)
    assert report.ok, report.problems


def _drifting(steer, monkeypatch, where: str, make):
    """`steer`'s `where` ("path" or a ConstraintSet's "project") patched to move the door's hinge by 1e-6
    (what a projection keeping its leaf to 1e-5 may do) in what it returns."""
    hinge = steer.model.joints[steer.model.getJointId("door/hinge")].idx_q

    def drift(q: np.ndarray) -> np.ndarray:
        q = q.copy()
        q[..., hinge] += 1e-6
        return q

    if where == "path":
        real = steer.path

        def path(*args, **kwargs):
            qs, done = real(*args, **kwargs)
            return np.vstack([qs[:1], drift(qs[1:-1]), qs[-1:]]), done

        monkeypatch.setattr(steer, "path", path)
    else:
        real = ConstraintSet.project
        monkeypatch.setattr(ConstraintSet, "project", lambda self, q, rhs: make(drift, real(self, q, rhs)))


def test_a_motion_made_again_in_a_leaf_keeps_the_objects_nobody_holds(monkeypatch):
    """The UR5 door's transit (the door not held): leaf_connect refuses a motion along which the hinge moves
    1e-6, as plan verify would (STILL_TOL), and gives the same motion without the drift."""
    problem = _compiled().problem
    planner = ConstrainedRRT(problem, _compiled().settings)
    steer, free = planner.steer, next(s for s in problem.graph.main_states() if not s.grasps)
    loop, qa = problem.graph.loop_edge(free), problem.q_start.copy()
    qb = qa.copy()
    qb[steer.model.joints[steer.model.getJointId("ur5/shoulder_pan_joint")].idx_q] += 0.3
    rhs = steer.constraint_set(loop.path_constraints).rhs_from(qa)

    def connect():
        rng = np.random.default_rng(0)
        return leaf_connect(steer, loop, rhs, qa, qb, rng, 4, 1.0, problem.weights, lambda: True)

    assert connect() is not None
    _drifting(steer, monkeypatch, "path", None)
    assert connect() is None


def test_a_route_made_again_keeps_the_objects_its_edges_do_not_hold(monkeypatch):
    """The UR5 door's grasp made again from the plan's own ends (resequence.py): its targets are refused
    where a projection moved the hinge 1e-6 while nothing holds the door, and found without the drift."""
    compiled, result = _optimised()
    graph, steer = compiled.problem.graph, ConstrainedRRT(compiled.problem, compiled.settings).steer
    marks = guides(result.segments)
    grasp = next(
        t for s in graph.main_states() if not s.grasps for t in graph.transitions[s.name] if event(t)[0]
    )
    ends = next(g for g in marks.get(event(grasp), []) if len(g) == len(grasp.edges))
    start = next(s for s in result.segments if s.edge is grasp.edges[0]).configurations[0]
    resequencer = Resequencer(steer, compiled.problem.scene, None)
    assert resequencer._targets(grasp, start, None, ends, lambda: True) is not None
    _drifting(steer, monkeypatch, "project", lambda drift, q: None if q is None else drift(q))
    assert resequencer._targets(grasp, start, None, ends, lambda: True) is None


def test_an_object_set_down_in_its_goal_region_and_moved_again_is_left_where_it_was_set_down(monkeypatch):
    """baxter_occupied_tray_yaw_any, seed 3, its goal region's pose drawn as before the sequence chose one:
    box_a's move sets it down on the table (in its region, any turn), grasps it again and takes it on to the
    pose its search was rooted at, then box_b goes into the tray. The optimiser drops the second move, box_a
    left where it was first set down for the rest of the plan: 2 grasps, and the plan verifies."""
    monkeypatch.setattr(SequencedPlanner, "_region_goals", lambda self, *args: [])
    spec = YAW_ANY
    compiled = compile_task(str(spec), visuals=False).with_settings(seed=3, optimize=60.0)
    result = sequence_planner(compiled.problem, compiled.settings).solve()
    stats = result.stats["optimize"]
    assert (stats["grasps_before"], stats["releases_before"]) == (3, 3)
    assert (stats["grasps_after"], stats["releases_after"]) == (2, 2) == grasp_changes(result.segments)
    assert stats["moves_dropped"] == 1
    data = plan_to_json(compiled.problem, result, str(spec), compiled.resolved.text, 3)
    report = verify_plan(data, compiled.problem)
    assert report.ok, report.problems
