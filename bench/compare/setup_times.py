"""leafwise's set-up times, which its plan file does not hold: one process that imports what `plan run`
imports and compiles a task as `plan run --no-rrd` does (without visual meshes: bench/runs.py's runs record
nothing), builds the planner (its constraint sets and broadphases, as HPP's graph initialize builds its
solvers: outside the planning time on both sides) and prints {import_time_s, compile_time_s} as JSON.

    python -m bench.compare.setup_times TASK
    python -m bench.compare.setup_times TASK --describe    # the task's joints instead (check.py)

bench/compare runs it beside each leafwise run (in its own process, untimed by the run) so the table can
say where a `plan` process's time goes: interpreter start, imports, compile (models, graph, projectors),
planning. The process's own wall time minus the two is the interpreter's start and exit.
"""

from __future__ import annotations

import json
import sys
import time


def main(argv=None) -> int:
    task, *flags = argv or sys.argv[1:]
    t0 = time.perf_counter()
    from leafwise.compiler.compile import compile_task
    from leafwise.runtime.plan.writer import plan_to_json  # noqa: F401
    from leafwise.runtime.search.rrt import ConstrainedRRT

    t1 = time.perf_counter()
    compiled = compile_task(task, visuals=False)  # as `plan run --no-rrd` (bench/runs.py's run) compiles it
    if flags == ["--describe"]:  # the task's joints, for check.py
        from .check import leafwise_joints

        print(json.dumps(leafwise_joints(compiled)), flush=True)
        return 0
    ConstrainedRRT(
        compiled.problem, compiled.settings
    )  # builds every edge's solver, as HPP's graph initialize
    t3 = time.perf_counter()
    print(json.dumps({"import_time_s": t1 - t0, "compile_time_s": t3 - t1}), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
