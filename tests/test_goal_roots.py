"""The goal tree's roots (runtime/search/roots.py): a goal configuration keeps every joint the goal sets, even
where a grasp or a robot-wide constraint the goal state holds could be solved by moving it."""

from __future__ import annotations

import math

import numpy as np
from spec_variants import spec_variant

from leafwise.api import plan, plan_file, verify_plan
from leafwise.compiler.compile import compile_task
from leafwise.runtime.model.collision import CollisionChecker
from leafwise.runtime.search.extension import ProjectionStart
from leafwise.runtime.search.roots import draw_goal, project_goal
from leafwise.runtime.search.steering import Steering

HELD = [("    door.hinge = 60 deg\n", "    door.hinge = 60 deg\n    ur5.gripper grasps door.handle\n")]


def test_a_door_held_open_at_the_goal_keeps_the_angle_the_goal_gives(spec_folder):
    """`door.hinge = 60 deg` and the handle held: the projection may not turn the hinge to meet the grasp
    (it did: 39 to 43 degrees, and `plan verify` refused the plan)."""
    compiled = compile_task(str(spec_variant(spec_folder, "door", "door_held", HELD)), visuals=False)
    problem = compiled.problem
    steer = Steering(problem.scene.model, CollisionChecker(problem.scene))
    start, rng = ProjectionStart(problem.scene), np.random.default_rng(1)
    model = steer.model
    hinge = model.joints[model.getJointId("door/hinge")].idx_q
    found = 0
    for _ in range(20):
        q, _ = project_goal(problem.goal, steer, draw_goal(problem.goal, model, rng, start))
        if q is not None:
            found += 1
            assert math.isclose(q[hinge], math.radians(60), abs_tol=1e-6)
    assert found >= 5
    run = compiled.with_settings(seed=1, time_limit=30.0)
    result = plan(run)
    assert result.solved
    report = verify_plan(plan_file(run, result, 1), run.problem)
    assert report.ok, report.problems
