"""The compiler's front door: `.task` path → parsed, resolved, graph built, projectors bound: a Problem."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from leafwise.runtime.graph import ConstraintGraph
from leafwise.runtime.model.collision import CollisionChecker
from leafwise.runtime.search.problem import Goal, PlannerSettings, Problem

from . import syntax as st
from .errors import CompileError
from .graph_builder import build_graph, state_name
from .parser import parse_file
from .resolve import resolve
from .resolved import ResolvedTask


@dataclass(frozen=True, eq=False)
class CompiledTask:
    task: st.TaskFile
    resolved: ResolvedTask
    graph: ConstraintGraph
    problem: Problem

    @property
    def settings(self) -> PlannerSettings:
        return self.resolved.settings

    def with_settings(self, **changes) -> CompiledTask:
        changes = {k: v for k, v in changes.items() if v is not None}
        return replace(
            self, resolved=replace(self.resolved, settings=replace(self.resolved.settings, **changes))
        )


def _section(task: st.TaskFile, keyword: str):
    return next((s.span for s in task.sections if s.keyword == keyword), None)


def _check_free(task, problem: Problem, q: np.ndarray, state, where: str, moved=frozenset()) -> None:
    """`q` collides nowhere, apart from pairs with a geometry in `moved` (the planner will move those)."""
    pairs = CollisionChecker(problem.scene).colliding_pairs(q, state.allowed_contacts)
    pairs = [(a, b) for a, b in pairs if a not in moved and b not in moved]
    if pairs:
        shown = ", ".join(f"{a} / {b}" for a, b in pairs[:4]) + (" ..." if len(pairs) > 4 else "")
        raise CompileError(
            f"the {where} configuration is in collision: {shown}",
            _section(task, where),
            "move the models apart or change the joint values",
        )


def _moved_geometries(resolved: ResolvedTask) -> frozenset[str]:
    """Geometries a free goal joint moves: those below a joint (or its ancestors) with a free coordinate."""
    model, geom = resolved.scene.model, resolved.scene.collision
    free = {
        jid
        for jid in range(1, model.njoints)
        if resolved.goal_free[model.joints[jid].idx_q : model.joints[jid].idx_q + model.joints[jid].nq].any()
    }
    moved = set()
    for g in geom.geometryObjects:
        jid = g.parentJoint
        while jid > 0 and jid not in free:
            jid = model.parents[jid]
        if jid > 0:
            moved.add(g.name)
    return frozenset(moved)


def rest_state_name(resolved: ResolvedTask, rests: dict[str, str]) -> str:
    """The state where nothing is held and each free-flying object rests where `rests` says."""
    several = frozenset(o.name for o in resolved.graph.objects if len(o.surfaces) > 1)
    return state_name((), tuple(sorted(rests.items())), several)


def compile_task(path: str, visuals: bool = True) -> CompiledTask:
    """Compile the `.task` file at `path`; every mistake in it or its files raises a CompileError."""
    task = parse_file(path)
    resolved = resolve(task, visuals)
    graph = build_graph(resolved.graph, resolved.scene, resolved.global_constraints)
    start_state = graph.by_name[rest_state_name(resolved, resolved.start_rests)]
    goal_state = graph.by_name[rest_state_name(resolved, resolved.goal_rests)]
    weights = np.ones(resolved.scene.model.nq)
    problem = Problem(
        resolved.scene,
        graph,
        resolved.q_start,
        start_state,
        Goal(goal_state, resolved.goal_template, resolved.goal_free),
        weights,
    )
    _check_free(task, problem, resolved.q_start, start_state, "scene")
    _check_free(task, problem, resolved.goal_template, goal_state, "goal", _moved_geometries(resolved))
    return CompiledTask(task, resolved, graph, problem)
