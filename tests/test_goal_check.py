"""A start tree's node that meets a goal leaving coordinates free (the robot, the box anywhere on a shelf) is a
solution on its own, with no goal tree part (runtime/search/goal_check.py): the search no longer waits for
the trees to join while it holds a goal configuration."""

from __future__ import annotations

import dataclasses
from pathlib import Path

import numpy as np
import pytest

from leafwise.api import plan_file, verify_plan
from leafwise.compiler.compile import compile_task
from leafwise.runtime.search.extension import ProjectionStart
from leafwise.runtime.search.goal_check import GoalCheck
from leafwise.runtime.search.roadmap import GOAL
from leafwise.runtime.search.roots import GoalRoots, draw_goal, project_goal
from leafwise.runtime.search.rrt import ConstrainedRRT

SPEC = Path(__file__).resolve().parents[1] / "specs" / "ur5_box_to_shelf.task"  # `box on shelf.top yaw any`


@pytest.fixture(scope="module")
def compiled():
    return compile_task(str(SPEC), visuals=False)


def _goal_configuration(rrt: ConstrainedRRT) -> np.ndarray:
    """A goal configuration drawn and projected as the goal tree's roots are."""
    goal, rng = rrt.problem.goal, np.random.default_rng(0)
    for _ in range(50):
        q, _ = project_goal(
            goal, rrt.steer, draw_goal(goal, rrt.model, rng, ProjectionStart(rrt.problem.scene))
        )
        if q is not None:
            return q
    raise AssertionError("no goal configuration in 50 draws")


def test_a_start_tree_node_in_the_goal_region_solves_without_a_goal_tree(compiled, monkeypatch):
    monkeypatch.setattr(GoalRoots, "add", lambda self: None)  # no goal tree: the trees can never join
    monkeypatch.setattr(GoalRoots, "more", lambda self, iteration: None)
    settings = dataclasses.replace(compiled.settings, seed=3, time_limit=20.0, max_iterations=300)
    rrt = ConstrainedRRT(compiled.problem, settings)
    result = rrt.solve()
    assert result.solved
    assert not rrt.trees[GOAL].nodes
    assert result.segments[-1].edge.target is compiled.problem.goal.state
    report = verify_plan(plan_file(compiled, result, seed=3), compiled.problem)
    assert report.ok, report.problems


def test_the_goal_check_refuses_another_state_a_set_coordinate_moved_and_a_pose_outside_the_region(compiled):
    rrt = ConstrainedRRT(compiled.problem, compiled.settings)
    goal = compiled.problem.goal
    q = _goal_configuration(rrt)
    check = GoalCheck(goal, rrt.steer)
    assert check.met(q, goal.state)
    assert not check.met(q, compiled.problem.start_state)
    (region,) = goal.regions
    x, y, _ = region.where(rrt.model, q)
    elsewhere = dataclasses.replace(region, centre=(x + 0.05, y), radius=0.01)
    assert not GoalCheck(dataclasses.replace(goal, regions=(elsewhere,)), rrt.steer).met(q, goal.state)
    everything_set = dataclasses.replace(goal, template=q.copy(), free=np.zeros_like(goal.free))
    assert GoalCheck(everything_set, rrt.steer).met(q, goal.state)
    moved = q.copy()
    moved[0] += 1e-3  # [rad] ur5/shoulder_pan_joint, the first coordinate
    assert not GoalCheck(everything_set, rrt.steer).met(moved, goal.state)
