"""The public API: compile a task, plan it, write and verify plans — what `plan` itself does, in Python.

```python
import leafwise

compiled = leafwise.compile_task("specs/ur5_pick_place.task")
result = leafwise.plan(compiled, seed=1, time_limit=10.0)
if result.solved:
    data = leafwise.plan_file(compiled, result)
    leafwise.write_plan("box.plan.json", data)
    report = leafwise.verify_plan(data, compiled.problem)
    print(report.ok, report.problems)
```

This layer sits above the compiler and the runtime (it imports both); the command line, the sweep and the
benchmarks plan through `plan()` so that "compile, override settings, plan" is written once.
"""

from __future__ import annotations

from leafwise import _API
from leafwise.compiler.compile import CompiledTask
from leafwise.compiler.compile import compile_task as compile_task
from leafwise.runtime.plan.reader import read_plan as read_plan
from leafwise.runtime.plan.verify import verify_plan as verify_plan
from leafwise.runtime.plan.writer import plan_to_json
from leafwise.runtime.plan.writer import write_plan as write_plan
from leafwise.runtime.search.observer import Observer
from leafwise.runtime.search.planner import PlanResult
from leafwise.runtime.search.sequence import sequence_planner

__all__ = list(_API)  # the names leafwise/__init__.py exports lazily


def plan(
    compiled: CompiledTask,
    observer: Observer | None = None,
    *,
    seed: int | None = None,
    time_limit: float | None = None,
    max_iterations: int | None = None,
    adaptive: bool | None = None,
    **settings,
) -> PlanResult:
    """Plan `compiled` with its spec's planner settings, those given here overriding them (None: the
    spec's); `observer` sees the search (a recorder, a progress bar)."""
    run = compiled.with_settings(
        seed=seed, time_limit=time_limit, max_iterations=max_iterations, adaptive=adaptive, **settings
    )
    return sequence_planner(run.problem, run.settings, observer).solve()


def plan_file(compiled: CompiledTask, result: PlanResult, seed: int | None = None) -> dict:
    """The `leafwise.plan/3` content of `result`, planned on `compiled` (seed: the one it was planned with,
    default the spec's)."""
    seed = compiled.settings.seed if seed is None else seed
    return plan_to_json(compiled.problem, result, compiled.resolved.path, compiled.resolved.text, seed)
