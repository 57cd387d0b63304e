"""Planner settings from the `planner { ... }` block (command-line flags override them later)."""

from __future__ import annotations

from dataclasses import replace

from leafwise.runtime.search.problem import PlannerSettings

from . import syntax as st

_FIELDS = {
    "seed": ("seed", int),
    "time_limit": ("time_limit", float),
    "iterations": ("max_iterations", int),
    "step": ("step", float),
    "adaptive": ("adaptive", bool),
}


def planner_settings(task: st.TaskFile) -> PlannerSettings:
    settings = PlannerSettings()
    for s in task.settings:
        field, cast = _FIELDS[s.key.text]  # the parser rejects unknown keys
        settings = replace(settings, **{field: cast(s.value.value)})
    return settings
