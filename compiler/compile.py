"""The compiler's front door: `.task` path → parsed, resolved, graph built, projectors bound: a Problem."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from leafwise.runtime.collision import CollisionChecker
from leafwise.runtime.graph import ConstraintGraph
from leafwise.runtime.problem import Goal, PlannerSettings, Problem

from . import syntax as st
from .errors import CompileError
from .graph_builder import build_graph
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
        return replace(self, resolved=replace(self.resolved, settings=replace(self.resolved.settings, **changes)))


def _section(task: st.TaskFile, keyword: str):
    return next((s.span for s in task.sections if s.keyword == keyword), None)


def _check_free(task, problem: Problem, q: np.ndarray, state, where: str) -> None:
    pairs = CollisionChecker(problem.scene).colliding_pairs(q, state.allowed_contacts)
    if pairs:
        shown = ", ".join(f"{a} / {b}" for a, b in pairs[:4]) + (" ..." if len(pairs) > 4 else "")
        raise CompileError(f"the {where} configuration is in collision: {shown}", _section(task, where),
                           "move the models apart or change the joint values")


def compile_task(path: str) -> CompiledTask:
    """Compile the `.task` file at `path`; every mistake in it or its files raises a CompileError."""
    task = parse_file(path)
    resolved = resolve(task)
    graph = build_graph(resolved.graph, resolved.scene)
    free_state = next(s for s in graph.main_states() if not s.grasps)
    weights = np.ones(resolved.scene.model.nq)
    problem = Problem(resolved.scene, graph, resolved.q_start, free_state,
                      Goal(free_state, resolved.goal_template, resolved.goal_free), weights)
    _check_free(task, problem, resolved.q_start, free_state, "scene")
    if not resolved.goal_free.any():
        _check_free(task, problem, resolved.goal_template, free_state, "goal")
    return CompiledTask(task, resolved, graph, problem)
