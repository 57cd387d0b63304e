"""The sequence of placements (runtime/search/sequence.py): which goals it takes, the graph a move searches,
and plans that rotate boxes through a cycle with a hand that holds one (two grippers) or a buffer pose (one
gripper), each verified by the strict `plan verify`."""

from __future__ import annotations

from pathlib import Path

import pytest

import leafwise
from leafwise.runtime.search.optimize import grasp_changes
from leafwise.runtime.search.rrt import ConstrainedRRT
from leafwise.runtime.search.sequence import SequencedPlanner, holding_only, sequence_planner

ROOT = Path(__file__).resolve().parents[1]
FAMILIES = ROOT / "bench" / "problems" / "families"


@pytest.fixture(scope="module")
def baxter_2():
    return leafwise.compile_task(str(FAMILIES / "baxter_boxes_2.task"), visuals=False)


def _plan(compiled, seed: int):
    run = compiled.with_settings(seed=seed, time_limit=60.0)
    result = sequence_planner(run.problem, run.settings).solve()
    assert result.solved
    report = leafwise.verify_plan(leafwise.plan_file(run, result, seed), run.problem)
    assert report.ok, report.problems
    return result


def test_a_goal_that_moves_several_resting_objects_is_sequenced(baxter_2):
    assert isinstance(sequence_planner(baxter_2.problem, baxter_2.settings), SequencedPlanner)
    off = baxter_2.with_settings(sequence=False)
    assert isinstance(sequence_planner(off.problem, off.settings), ConstrainedRRT)


def test_a_goal_that_moves_one_object_or_a_drawer_is_the_whole_task_search():
    for spec in ("ur5_pick_place", "box_in_drawer"):
        compiled = leafwise.compile_task(str(ROOT / "specs" / f"{spec}.task"), visuals=False)
        assert isinstance(sequence_planner(compiled.problem, compiled.settings), ConstrainedRRT), spec


def test_a_move_searches_only_the_states_that_hold_its_object(baxter_2):
    graph = baxter_2.graph
    box1 = holding_only(graph, "box1")
    assert baxter_2.problem.start_state in box1.states
    assert {g.object for s in box1.states for g in s.grasps} == {"box1"}
    assert len(box1.states) < len(graph.states)
    grasp = next(s for s in box1.states if len(s.grasps) == 1).grasps[0]
    kept = holding_only(graph, "box2", grasp)
    assert kept.states and all(grasp in s.grasps for s in kept.states)
    assert {g.object for s in kept.states for g in s.grasps} == {"box1", "box2"}


def test_two_hands_swap_two_boxes_holding_one_with_one_grasp_each(baxter_2):
    """Baxter swaps two boxes: one hand keeps box1 while the other puts box2 on its spot (no buffer)."""
    result = _plan(baxter_2, seed=1)
    kinds = [(m["object"], m["to"]) for m in result.stats["sequence"] if m["solved"]]
    assert kinds == [("box1", "hold"), ("box2", "goal"), ("box1", "goal")]
    assert grasp_changes(result.segments) == (2, 2)


def test_one_gripper_breaks_a_cycle_with_a_buffer_pose():
    compiled = leafwise.compile_task(str(FAMILIES / "ur5_swap_2.task"), visuals=False)
    result = _plan(compiled, seed=1)
    kinds = [m["to"] for m in result.stats["sequence"] if m["solved"]]
    assert kinds[0] == "buffer" and kinds.count("goal") == 2


def test_the_same_seed_gives_the_same_plan(baxter_2):
    """The moves' budgets are iterations, not seconds: the same seed, the same plan, however busy the machine
    (the optimiser is off here: its cap is a time, which a loaded machine reaches sooner)."""
    unoptimised = baxter_2.with_settings(optimize=0.0)
    a, b = _plan(unoptimised, seed=2), _plan(unoptimised, seed=2)
    assert len(a.segments) == len(b.segments)
    for x, y in zip(a.segments, b.segments, strict=True):
        assert x.edge is y.edge and (x.configurations == y.configurations).all()


def test_a_grasp_keeps_the_arm_that_holds_on_where_it_is(baxter_2):
    """The right hand grasping box2 while the left keeps box1: the projection starts the left arm where it
    is (not drawn at random) and the right arm from the draw; a loop and a first grasp start all from it."""
    from leafwise.runtime.search.extension import ProjectionStart

    problem = baxter_2.problem
    model, start = problem.scene.model, ProjectionStart(problem.scene)
    graph = baxter_2.graph

    def arm(side: str) -> set[int]:
        return {
            i
            for j in model.joints[1:]
            if model.names[j.id].startswith(f"baxter/{side}_") and j.nq
            for i in range(j.idx_q, j.idx_q + j.nq)
        }

    both = next(
        t
        for ts in graph.transitions.values()
        for t in ts
        if t.kind == "grasp"
        and len(t.source.grasps) == 1
        and t.source.grasps[0].gripper.endswith("l_gripper")
        and t.source.grasps[0].object == "box1"
        and len(t.target.grasps) == 2
    )
    kept = set(map(int, start.kept_mask(both).nonzero()[0]))
    assert arm("left") <= kept and not kept & arm("right")
    first = next(t for t in graph.transitions[problem.start_state.name] if t.kind == "grasp")
    loop = next(
        t for ts in graph.transitions.values() for t in ts if t.source is t.target and t.source.grasps
    )
    assert not start.kept_mask(first).any() and not start.kept_mask(loop).any()
    q_near, q_rand = problem.q_start, problem.q_start + 0.1
    begin = start(q_near, q_rand, both)
    at = sorted(kept)
    assert (begin[at] == q_near[at]).all()
    right = sorted(arm("right"))
    assert (begin[right] == q_rand[right]).all()


def test_an_object_a_hold_found_graspable_is_not_tested_again(baxter_2, monkeypatch):
    """The hold's checks found box2 graspable by the other hand with nothing resting moved since: the move
    of box2 that follows does not test its grasps for obstructions again (each test costs projections)."""
    tested = []
    original = SequencedPlanner.obstructers

    def obstructers(self, q, state, placed, held, rng):
        tested.append(placed.name)
        return original(self, q, state, placed, held, rng)

    monkeypatch.setattr(SequencedPlanner, "obstructers", obstructers)
    result = _plan(baxter_2, seed=1)
    kinds = [(m["object"], m["to"]) for m in result.stats["sequence"] if m["solved"]]
    assert kinds[0] == ("box1", "hold")
    assert "box2" not in tested


def test_an_object_no_hand_carries_all_the_way_is_relayed_through_a_placement():
    """Baxter swaps a box and a cylinder across the table: the right arm grasps the cylinder where it stands,
    only the left reaches its goal, so the cylinder is put down where both reach (no single hand's move to
    its goal was found in its first round) and the left hand takes it from there."""
    compiled = leafwise.compile_task(str(ROOT / "bench" / "problems" / "baxter_relay.task"), visuals=False)
    result = _plan(compiled, seed=1)
    moves = [(m["object"], m["to"], m["solved"]) for m in result.stats["sequence"]]
    failed = moves.index(("can", "goal", False))
    assert moves[failed + 1] == ("can", "buffer", True)
    assert moves[-1][2] and {o for o, to, ok in moves if to == "goal" and ok} == {"box", "can"}


def test_a_goal_region_another_object_covers_is_blocked_by_it():
    """ur5_regions: box_a's region (within 4 cm of box_c's spot) has no pose clear of box_c, so box_c is in
    its way; with box_c moved off, the region is free again."""
    compiled = leafwise.compile_task(str(ROOT / "bench" / "problems" / "ur5_regions.task"), visuals=False)
    run = compiled.with_settings(seed=1)
    planner = sequence_planner(run.problem, run.settings)
    assert isinstance(planner, SequencedPlanner)
    by_name = {p.name: p for p in planner.placed}
    box_a, box_c = by_name["box_a"], by_name["box_c"]
    assert box_a.pose is None and box_c.pose is None  # both goals are regions
    q = run.problem.q_start
    assert planner._goal_blockers(q, box_a, None) == [box_c]
    assert planner._goal_blockers(q, box_c, None) == [box_a]
    moved = q.copy()
    moved[box_c.at.start + 2] += 0.3  # box_c lifted 30 cm
    assert planner._goal_blockers(moved, box_a, None) == []


def test_goal_regions_that_cover_each_other_are_a_cycle_a_buffer_breaks():
    compiled = leafwise.compile_task(str(ROOT / "bench" / "problems" / "ur5_regions.task"), visuals=False)
    result = _plan(compiled, seed=1)
    moves = [(m["object"], m["to"]) for m in result.stats["sequence"] if m["solved"]]
    assert moves[0][1] == "buffer" and ("*", "goal") not in moves
    assert {o for o, to in moves if to == "goal"} == {"box_a", "box_c"}


def test_cartons_in_front_go_aside_front_to_back_and_back_the_other_way():
    """ur5_shelf_3: carton3, at the back of the cubby, is the one the goal moves; carton1 stands in front of
    carton2, which stands in front of carton3. carton1 goes aside first (where it no longer blocks carton3;
    carton2 still does, and goes aside next, carton1 staying where it was put), then carton3 out, then carton2
    back before carton1 (carton1 back first would stand in front of carton2's spot again)."""
    compiled = leafwise.compile_task(str(FAMILIES / "ur5_shelf_3.task"), visuals=False)
    result = _plan(compiled, seed=2)
    moves = [(m["object"], m["to"]) for m in result.stats["sequence"] if m["solved"]]
    assert moves == [
        ("carton1", "buffer"),
        ("carton2", "buffer"),
        ("carton3", "goal"),
        ("carton2", "goal"),
        ("carton1", "goal"),
    ]
    assert grasp_changes(result.segments)[0] == 5  # the fewest: 2N - 1


def test_a_goal_region_is_reached_at_a_pose_the_hand_that_picks_the_object_reaches():
    """baxter_occupied_tray (a tester's task), seed 4: box_a goes out of the tray to anywhere on the table.
    Its move's search was rooted at one pose of the table, which it reached with the right hand, the left hand
    taking it from the tray: box_a was set down on the way for the right hand (3 grasps, which the optimiser
    kept). Its move now goes to a pose of the region the left hand also grasps it at: 2 grasps, found by the
    sequence itself."""
    compiled = leafwise.compile_task(
        str(ROOT / "bench" / "problems" / "baxter_occupied_tray.task"), visuals=False
    )
    result = _plan(compiled, seed=4)
    moves = [(m["object"], m["to"]) for m in result.stats["sequence"] if m["solved"]]
    assert moves == [("box_a", "goal"), ("box_b", "goal")]
    assert result.stats["optimize"]["grasps_before"] == 2 == grasp_changes(result.segments)[0]
