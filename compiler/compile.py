"""The compiler's front door: a `.task` path through the stages (parse → resolve → configure → graph →
project) to a planning problem, then the check stage's static checks (check/: collisions, reach, what the
goal needs)."""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np

from leafwise.errors import CompileWarning
from leafwise.runtime.graph import ConstraintGraph
from leafwise.runtime.search.problem import Goal, PlannerSettings, Problem

from .check import (
    Facts,
    approach_warnings,
    check_contact_sides,
    check_free,
    check_held_on_the_way,
    check_moves,
    check_reach,
    check_reachable,
)
from .configure import Configured, configure
from .graph.builder import graph_data
from .graph.modes import goal_state_name, rest_state_name
from .graph.prune import Pruned, prune
from .graph.spec import graph_spec
from .language import planner_settings
from .parse import syntax as st
from .parse.parser import parse_file
from .project.bind import bind
from .project.factory import ProjectorFactory
from .project.robot import global_constraints, locked_joints
from .resolve import resolve
from .resolve.resolved import ResolvedTask


@dataclass(frozen=True, eq=False)
class CompiledTask:
    """A compiled task: its syntax tree, its resolved names, the runtime constraint graph, the planning
    problem (Scene, graph, start, goal), the planner settings of its `planner` block, and what pruning
    removed from the graph (states and transitions on no start-to-goal path), and the warnings: what
    compiles but is likely a mistake (the cli prints them)."""

    task: st.TaskFile
    resolved: ResolvedTask
    graph: ConstraintGraph
    problem: Problem
    settings: PlannerSettings
    pruned: Pruned | None = None
    warnings: tuple[CompileWarning, ...] = ()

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
    template, free = configured.goal_template, configured.goal_free
    robot_wide = global_constraints(resolved.robot_wide, scene, q_start)
    robot_wide += locked_joints(scene, resolved.locks, q_start)
    spec = graph_spec(resolved, scene)
    facts = Facts(task, resolved, spec, scene, q_start, template, free, configured.goal_regions)
    check_contact_sides(facts)
    check_moves(facts)
    start_name = rest_state_name(spec, resolved.start_rests)
    goal_name = goal_state_name(spec, resolved.goal_grasps, resolved.goal_rests)
    data = graph_data(spec)
    check_reachable(task, data, start_name, goal_name)
    handles = {h.name: h.object for h in spec.handles}
    check_held_on_the_way(task, data, start_name, goal_name, facts.moved(), handles)
    data, pruned = prune(data, start_name, goal_name)
    graph = bind(data, ProjectorFactory(scene, spec), robot_wide)
    start_state, goal_state = graph.by_name[start_name], graph.by_name[goal_name]
    settings = planner_settings(task.settings)
    turns = {id(c) for e in graph.edges for c in e.level_set}  # a symmetric handle held at the goal
    any_leaf = tuple(c for c in goal_state.leaf_constraints if id(c) in turns)
    goal = Goal(goal_state, template, free, configured.goal_regions, any_leaf)
    problem = Problem(
        scene, graph, q_start, start_state, goal, np.ones(scene.model.nq), settings.max_acceleration
    )
    check_free(task, scene, q_start, start_state, "scene")
    check_free(task, scene, template, goal_state, "goal", _moved_geometries(configured))
    check_reach(facts)
    warnings = task.warnings + approach_warnings(facts)
    return CompiledTask(task, resolved, graph, problem, settings, pruned, warnings)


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
