"""What the HPP (pyhpp 9.0.2) problem scripts of bench/hpp/ share: the environment, seeding, the timed
solve, the check of the returned path and the one JSON line a run prints.

A problem script defines its scene and calls `run(Problem(...))`:

    python bench/hpp/<problem>.py --seed 1 --time-limit 60      # one JSON line on stdout
    python bench/hpp/<problem>.py --write-leafwise-task PATH    # the like-for-like leafwise task

It does not import leafwise, and leafwise does not import it: bench/compare.py runs both as processes.
The JSON line holds: solved, planning_time_s (ManipulationPlanner.solve alone), nodes (HPP's roadmap
nodes, start and goal included), import_time_s, load_time_s (the models), graph_time_s (the constraint
graph and the problem's settings), seed, python_hash_seed (the seed too, see ensure_environment), error
(when unsolved), and for a solved run the check below: valid, paths, samples, colliding_paths,
constraint_violations, invalid_configs, end_error, path_length, states, check_time_s (the check's own
time, not planning), plus the problem's own checks (`extra_check`).
"""

from __future__ import annotations

import argparse
import ctypes
import json
import os
import sys
import sysconfig
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO = HERE.parents[1]
MODELS = HERE / "models"
ERD = "package://example-robot-data/robots"


def ensure_environment(seed_value: int) -> None:
    """Re-execute this script, once, with what pyhpp 9.0.2's wheels and a reproducible run need from the
    environment:
    - cmeel's lib/ on LD_LIBRARY_PATH: the pyhpp extension modules and libhpp-*.so carry no RUNPATH, so
      `import pyhpp.core` fails with "libhpp-core.so: cannot open shared object file" otherwise (the loader
      reads the variable at process start only, hence the re-exec);
    - cmeel's share/ on ROS_PACKAGE_PATH: hpp's URDF loader resolves `package://` URIs only through it;
    - PYTHONHASHSEED = the run's seed: the graph factory keeps a state's and an edge's constraints in Python
      sets, so their order (hence HPP's projections, and the run) follows the string hash seed, which
      Python draws at random otherwise: a seed would not reproduce its run (baxter_2_boxes, seed 1: 0.7 s
      or 8 s by PYTHONHASHSEED)."""
    prefix = os.path.join(sysconfig.get_paths()["purelib"], "cmeel.prefix")
    env = dict(os.environ)
    env["PYTHONHASHSEED"] = str(seed_value % 2**32)  # its range: 0 .. 4294967295
    for var, path in (("LD_LIBRARY_PATH", os.path.join(prefix, "lib")),
                      ("ROS_PACKAGE_PATH", os.path.join(prefix, "share"))):
        parts = [p for p in env.get(var, "").split(os.pathsep) if p]
        if path not in parts:
            env[var] = os.pathsep.join([path, *parts])
    if env != os.environ:
        os.execve(sys.executable, [sys.executable, *sys.argv], env)


def seed(n: int) -> None:
    """HPP's shooters and planners draw from libc's rand(): seed it (pyhpp 9.0.2 has no seed setting)."""
    ctypes.CDLL(None).srand(n)


def timed_imports() -> float:
    """Import what every script uses (pyhpp, pinocchio, numpy); the time it took [s]."""
    t0 = time.perf_counter()
    import numpy  # noqa: F401
    import pinocchio  # noqa: F401
    import pyhpp.core  # noqa: F401
    import pyhpp.manipulation  # noqa: F401
    import pyhpp.manipulation.constraint_graph_factory  # noqa: F401
    import pyhpp.manipulation.urdf  # noqa: F401

    return time.perf_counter() - t0


def configure(robot, problem, graph) -> None:
    """The settings both problems use: straight steering, a continuous (Dichotomy) path validation, the
    progressive path projector, the graph. Setters are methods in these bindings: `problem.pathValidation
    = x` rebinds the Python attribute and leaves the C++ problem as it was, silently."""
    from pyhpp.core import Dichotomy, Straight
    from pyhpp.manipulation import ProgressiveProjector

    graph.initialize()
    problem.steeringMethod(Straight(problem))
    problem.pathValidation(Dichotomy(robot, 0.0))
    problem.pathProjector(ProgressiveProjector(problem.distance(), problem.steeringMethod(), 0.01))
    problem.constraintGraph(graph)


def in_state(graph, state: str, q):
    """`q` projected onto `state`; raises if the projection fails or moves it by more than 1 mm."""
    import numpy as np

    ok, qp, err = graph.applyStateConstraints(graph.getState(state), np.asarray(q, dtype=float))
    if not ok or np.linalg.norm(qp - q) > 1e-3:
        raise RuntimeError(f"configuration {list(q)} is not in state {state} (error {err})")
    return qp


def solve(problem, q_init, q_goal, time_limit_s: float, seed_value: int) -> dict:
    """ManipulationPlanner from q_init to q_goal, seeded, timed (solve() alone); the path or the error."""
    from pyhpp.manipulation import ManipulationPlanner

    problem.initConfig(q_init)
    problem.addGoalConfig(q_goal)
    planner = ManipulationPlanner(problem)
    planner.maxIterations(10**9)
    planner.timeOut(time_limit_s)
    seed(seed_value)
    t0 = time.perf_counter()
    try:
        path, error = planner.solve(), None
    except Exception as e:  # HPP raises a plain std::runtime_error on a failure or a time-out
        path, error = None, str(e)
    planning_time = time.perf_counter() - t0
    return {"path": path, "error": error, "planning_time_s": planning_time,
            "nodes": len(planner.roadmap().nodes())}


def leaves(path) -> list:
    """The elementary paths of a (nested) path vector, in order."""
    out = []
    for i in range(path.numberPaths()):
        sub = path.pathAtRank(i)
        out += leaves(sub) if hasattr(sub, "numberPaths") else [sub]
    return out


def check_path(robot, problem, graph, path, q_init, q_goal, step: float = 0.01) -> dict:
    """Our own check of the returned path, independent of the graph's (discretised, step 0.05) edge checks:
    - it starts at q_init and ends at q_goal;
    - each elementary path is collision-free by a continuous Dichotomy check over every collision pair
      (stricter than HPP's own, which drops pairs an edge keeps in contact: object-surface while placed,
      gripper-object while held; HPP's placement leaves a 0.1 mm gap, so it passes);
    - every configuration sampled along it, `step` apart in path parameter, satisfies the constraints the
      path was built with (the edge's: grasp, placement, locked joints, with their right-hand sides) and
      the config validations.
    Also returns the states the elementary paths end in (repeats merged), to see the object was held."""
    import numpy as np
    from pyhpp.core import Dichotomy

    continuous = Dichotomy(robot, 0.0)
    subs = leaves(path)
    bad_collision = bad_constraint = bad_config = samples = 0
    states = [graph.getStateFromConfiguration(q_init)]
    for sub in subs:
        state = graph.getStateFromConfiguration(sub.end())
        if state != states[-1]:
            states.append(state)
        if not continuous.validate(sub, False)[0]:
            bad_collision += 1
        constraints = sub.constraints()
        r = sub.paramRange()
        for t in np.linspace(r.first, r.second, max(2, int(np.ceil((r.second - r.first) / step)) + 1)):
            q, ok = sub.eval(t)
            samples += 1
            if not ok or (constraints is not None and not constraints.isSatisfied(q)):
                bad_constraint += 1
            if not problem.isConfigValid(q)[0]:
                bad_config += 1
    ends = max(np.linalg.norm(path.initial() - q_init), np.linalg.norm(path.end() - q_goal))
    return {"valid": bool(ends < 1e-6 and bad_collision == bad_constraint == bad_config == 0),
            "paths": len(subs), "samples": samples, "colliding_paths": bad_collision,
            "constraint_violations": bad_constraint, "invalid_configs": bad_config, "end_error": float(ends),
            "path_length": path.length(), "states": states}


def emit(result: dict) -> None:
    """The run's one JSON line on stdout (bench/compare.py reads the last line that parses)."""
    print(json.dumps(result), flush=True)


@dataclass(frozen=True)
class Problem:
    """One benchmark problem on the HPP side.

    build() -> (robot, problem, graph, {"load_time_s", "graph_time_s"}), with the imports already done;
    configurations(robot, graph) -> (q_init, q_goal);
    write_leafwise_task(path): the leafwise task with the same start and goal;
    extra_check(robot, graph, path, q_init, q_goal) -> dict: the problem's own checks of a solved path;
    a "valid" key in it (False) makes the run invalid."""

    name: str
    description: str
    build: Callable
    configurations: Callable
    write_leafwise_task: Callable[[Path], None]
    extra_check: Callable | None = None


def run(p: Problem, argv=None) -> int:
    ap = argparse.ArgumentParser(description=p.description)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--time-limit", type=float, default=60.0, help="[s]")
    ap.add_argument("--write-leafwise-task", metavar="PATH", type=Path,
                    help="write the leafwise task with HPP's start and goal, then exit")
    args = ap.parse_args(argv)
    if args.write_leafwise_task:
        p.write_leafwise_task(args.write_leafwise_task)
        return 0
    ensure_environment(args.seed)

    import_time = timed_imports()
    robot, problem, graph, times = p.build()
    q_init, q_goal = p.configurations(robot, graph)
    for name, q in (("start", q_init), ("goal", q_goal)):
        ok, why = problem.isConfigValid(q)
        if not ok:
            raise SystemExit(f"{p.name}: the {name} configuration is not valid: {why}")
    out = solve(problem, q_init, q_goal, args.time_limit, args.seed)
    path = out.pop("path")
    result = {"problem": p.name, "solved": path is not None, "planning_time_s": out["planning_time_s"],
              "nodes": out["nodes"], "import_time_s": import_time, **times, "seed": args.seed,
              "python_hash_seed": os.environ.get("PYTHONHASHSEED")}
    if path is None:
        result["error"] = out["error"]
    else:
        t0 = time.perf_counter()
        result.update(check_path(robot, problem, graph, path, q_init, q_goal))
        if p.extra_check is not None:
            extra = p.extra_check(robot, graph, path, q_init, q_goal)
            result["valid"] = bool(result["valid"] and extra.pop("valid", True))
            result.update(extra)
        result["check_time_s"] = time.perf_counter() - t0
    emit(result)
    return 0


def leafwise_task(src: Path, out: Path, robot: str, written_by: str, why: str, *,
                  angles: dict[str, float], lengths: dict[str, float] | None = None,
                  base: tuple[float, float, float] | None = None) -> None:
    """Write `src` with `<robot> free` in its goal replaced by HPP's goal configuration of the robot, its
    imports made absolute (so `out` can live anywhere):
    - `angles`: revolute (and continuous) joints [rad], written `<robot>.<joint> = <v> deg`;
    - `lengths`: prismatic joints [m], written `<robot>.<joint> = <v>` (the task language's metres);
    - `base`: a mobile base's (x, y, yaw) [m, m, rad], written `<robot> at (x, y, 0) rpy (0, 0, <yaw> deg)`.
    A joint the task locks may be given its start value (leafwise accepts it; another value is an error)."""
    import math
    import re

    text = src.read_text()
    line = f"    {robot} free\n"
    if line not in text:
        raise SystemExit(f"{src}: no `{robot} free` line to replace")
    goal = [f"    {robot}.{n} = {math.degrees(v):.12g} deg" for n, v in angles.items()]
    goal += [f"    {robot}.{n} = {v:.12g}" for n, v in (lengths or {}).items()]
    if base is not None:
        x, y, yaw = base
        goal.insert(0, f"    {robot} at ({x:.12g}, {y:.12g}, 0) rpy (0, 0, {math.degrees(yaw):.12g} deg)")
    text = text.replace(line, "\n".join(goal) + "\n")

    def absolute(m: re.Match) -> str:
        return f'"{(src.parent / m.group(1)).resolve()}"'

    text = "".join(re.sub(r'"([^"]*)"', absolute, t) if t.lstrip().startswith("import ") else t
                   for t in text.splitlines(keepends=True))
    header = f"# Written by {written_by} from {src.name}: {why}\n"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text(header + text)
