"""The compiler's front door: a `.task` path through the stages (parse → resolve → configure → graph →
project) to a planning problem, checked collision-free at the start and the goal."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from leafwise.runtime.graph import ConstraintGraph
from leafwise.runtime.model.collision import CollisionChecker
from leafwise.runtime.search.problem import Goal, PlannerSettings, Problem

from .configure import Configured, configure
from .errors import CompileError
from .graph.modes import rest_state_name
from .graph.spec import graph_spec
from .language import GOAL, SCENE, planner_settings
from .parse import syntax as st
from .parse.parser import parse_file
from .project.bind import build_graph
from .project.robot import global_constraints, locked_joints
from .resolve import resolve
from .resolve.resolved import ResolvedTask


@dataclass(frozen=True, eq=False)
class CompiledTask:
    """A compiled task: its syntax tree, its resolved names, the runtime constraint graph, the planning
    problem (Scene, graph, start, goal) and the planner settings of its `planner` block."""

    task: st.TaskFile
    resolved: ResolvedTask
    graph: ConstraintGraph
    problem: Problem
    settings: PlannerSettings

    def with_settings(self, **changes) -> CompiledTask:
        """The same task with other planner settings (None: keep the task's)."""
        changes = {k: v for k, v in changes.items() if v is not None}
        return replace(self, settings=replace(self.settings, **changes))


def compile_task(path: str, visuals: bool = True) -> CompiledTask:
    """Compile the `.task` file at `path`; every mistake in it or its files raises a CompileError."""
    task = parse_file(path)
    resolved = resolve(task)
    configured = configure(resolved, visuals)
    scene, q_start = configured.scene, configured.q_start
    robot_wide = global_constraints(resolved.robot_wide, scene, q_start)
    robot_wide += locked_joints(scene, resolved.locks, q_start)
    spec = graph_spec(resolved, scene)
    graph = build_graph(spec, scene, robot_wide)
    start_state = graph.by_name[rest_state_name(spec, resolved.start_rests)]
    goal_state = graph.by_name[rest_state_name(spec, resolved.goal_rests)]
    goal = Goal(goal_state, configured.goal_template, configured.goal_free)
    settings = planner_settings(task.settings)
    weights = np.ones(scene.model.nq)
    problem = Problem(scene, graph, q_start, start_state, goal, weights, settings.max_acceleration)
    _check_free(problem, q_start, start_state, SCENE, task.section(SCENE))
    moved = _moved_geometries(configured)
    _check_free(problem, configured.goal_template, goal_state, GOAL, task.section(GOAL), moved)
    return CompiledTask(task, resolved, graph, problem, settings)


def _check_free(problem: Problem, q: np.ndarray, state, where: str, span, moved=frozenset()) -> None:
    """`q` collides nowhere, apart from pairs with a geometry in `moved` (the planner will move those)."""
    pairs = CollisionChecker(problem.scene).colliding_pairs(q, state.allowed_contacts)
    pairs = [(a, b) for a, b in pairs if a not in moved and b not in moved]
    if pairs:
        shown = ", ".join(f"{a} / {b}" for a, b in pairs[:4]) + (" ..." if len(pairs) > 4 else "")
        raise CompileError(
            f"the {where} configuration is in collision: {shown}",
            span,
            "move the models apart or change the joint values",
        )


def _moved_geometries(configured: Configured) -> frozenset[str]:
    """Geometries a free goal joint moves: those below a joint (or its ancestors) with a free coordinate."""
    model, geom = configured.scene.model, configured.scene.collision
    free = {
        jid
        for jid in range(1, model.njoints)
        if configured.goal_free[
            model.joints[jid].idx_q : model.joints[jid].idx_q + model.joints[jid].nq
        ].any()
    }
    moved = set()
    for g in geom.geometryObjects:
        jid = g.parentJoint
        while jid > 0 and jid not in free:
            jid = model.parents[jid]
        if jid > 0:
            moved.add(g.name)
    return frozenset(moved)
