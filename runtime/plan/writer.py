"""The plan file `leafwise.plan/2`: build it from a PlanResult, write it atomically, read it back.

Beyond DESIGN's keys, each segment carries `allowed_contacts`: the sorted [geometry_a, geometry_b] pairs
its edge lets touch (fingers on the held object, an object on its table); `rests`, the objects resting
along it and their supports; a joint the task locks has `locked` (its coordinates, kept all along).
Version 2 adds `task_file` (the task's absolute path, which `plan verify` compiles to check the plan
against), `start` (the task's start configuration) and `goal` (its state, configuration template and the
coordinates left free). Version 1 files are refused with a message saying to plan again.
"""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import numpy as np

from leafwise.errors import PlanFileError

from ..atomic import write_text_atomic
from ..constraints.complement import PlacementComplement
from ..constraints.locked import LockedJoint
from ..search.roadmap import Segment

FORMAT = "leafwise.plan/2"
OLD_FORMATS = ("leafwise.plan/1",)
_HINT = "give a plan file written by `plan SPEC`"
STATS_FIRST = ("planning_time_s", "iterations", "nodes", "leaves", "e_distri", "e_foliation")
TIME_STATS = ("planning_time_s", "total_time_s")  # the only values that differ between identical runs


def _jsonable(value):
    """numpy scalars and arrays to Python; non-finite floats to None (JSON has no inf or nan)."""
    if isinstance(value, dict):
        return {str(k): _jsonable(v) for k, v in value.items()}
    if isinstance(value, (list, tuple, np.ndarray)):
        return [_jsonable(v) for v in value]
    if isinstance(value, (bool, np.bool_)):
        return bool(value)
    if isinstance(value, (int, np.integer)):
        return int(value)
    if isinstance(value, (float, np.floating)):
        return float(value) if math.isfinite(value) else None
    return value


def _stats(stats: dict) -> dict:
    """DESIGN's stats first, in DESIGN's order, then the planner's others sorted by name."""
    out = {k: _jsonable(stats.get(k)) for k in STATS_FIRST}
    out.update({k: _jsonable(stats[k]) for k in sorted(stats) if k not in out})
    return out


def segment_state(segment: Segment) -> str:
    """The main state whose constraints hold along the motion: the source if main, else the target if main."""
    edge = segment.edge
    if not edge.source.waypoint:
        return edge.source.name
    return edge.target.name if not edge.target.waypoint else edge.source.name


def _rests(model, edge) -> list[dict]:
    """Objects resting along the motion and the (URDF) frame of what supports them: such an object keeps
    its pose relative to that frame, which moves when the support does (a box in a drawer)."""
    out = []
    for c in edge.path_constraints:
        if isinstance(c, PlacementComplement):
            obj = model.frames[c.object_frame].name.split("/")[0]
            support = model.frames[model.frames[c.surface_frame].parentFrame].name
            out.append({"object": obj, "support_frame": support})
    return sorted(out, key=lambda r: r["object"])


def _joints(scene, global_constraints, q_start) -> list[dict]:
    """[{name, nq}] in configuration order; a joint the task locks also has `locked`: its coordinates."""
    locked = {c.idx_q for c in global_constraints if isinstance(c, LockedJoint) and not c.leaf}
    out = []
    for name, iq, nq, _ in scene.joints():
        entry = {"name": name, "nq": int(nq)}
        if iq in locked:
            entry["locked"] = [float(v) for v in q_start[iq : iq + nq]]
        out.append(entry)
    return out


def edge_keys(model, edge) -> dict:
    """A segment's keys but its configurations: what the graph says of a motion along `edge`."""
    contacts = sorted(sorted(pair) for pair in edge.allowed_contacts)
    return {
        "edge": edge.name,
        "state": segment_state(Segment(edge, np.zeros((0, model.nq)))),
        "from": edge.source.name,
        "to": edge.target.name,
        "grasps": [g.to_json() for g in edge.grasps],
        "allowed_contacts": [list(p) for p in contacts],
        "rests": _rests(model, edge),
    }


def _segment(model, segment: Segment) -> dict:
    out = edge_keys(model, segment.edge)
    out["configurations"] = [[float(v) for v in q] for q in segment.configurations]  # (k, nq)
    return out


def goal_keys(goal) -> dict:
    return {
        "state": goal.state.name,
        "configuration": [float(v) for v in goal.template],
        "free": [bool(v) for v in goal.free],
    }


def _task_file(task_path: str) -> str:
    path = Path(task_path)
    return str(path.resolve()) if path.is_file() else task_path


def plan_to_json(problem, result, task_path: str, task_text: str, seed: int) -> dict:
    """The plan file's content for `result`, planned on `problem` from the task at `task_path`."""
    scene = problem.scene
    return {
        "format": FORMAT,
        "task": task_path,
        "task_sha256": hashlib.sha256(task_text.encode("utf-8")).hexdigest(),
        "seed": int(seed),
        "solved": bool(result.solved),
        "stats": _stats(result.stats),
        "task_file": _task_file(task_path),
        "scene": {
            "models": [spec.to_json() for spec in scene.specs],
            "package_dirs": [str(d) for d in scene.package_dirs],
        },
        "joints": _joints(scene, problem.graph.global_constraints, problem.q_start),
        "start": [float(v) for v in problem.q_start],
        "goal": goal_keys(problem.goal),
        "segments": [_segment(scene.model, s) for s in result.segments],
    }


def _dump(value, indent: int = 0) -> str:
    """JSON with containers indented and flat lists of numbers or strings on one line; floats by repr."""
    pad, inner = " " * indent, " " * (indent + 1)
    if isinstance(value, dict):
        if not value:
            return "{}"
        items = [f"{inner}{json.dumps(k)}: {_dump(v, indent + 1)}" for k, v in value.items()]
        return "{\n" + ",\n".join(items) + "\n" + pad + "}"
    if isinstance(value, list):
        if all(not isinstance(v, (dict, list)) for v in value):
            return "[" + ", ".join(_dump(v) for v in value) + "]"
        return "[\n" + ",\n".join(inner + _dump(v, indent + 1) for v in value) + "\n" + pad + "]"
    return json.dumps(value, allow_nan=False)  # float repr: byte-identical for identical values


def write_plan(path, data: dict) -> None:
    """Write `data` to `path` atomically (runtime/atomic.py)."""
    write_text_atomic(path, _dump(_jsonable(data)) + "\n")


def read_plan(path) -> dict:
    """The plan at `path`; PlanFileError when it is not JSON or not `leafwise.plan/2`."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as err:
        raise PlanFileError(f"{path}: cannot read a plan: {err}", None, _HINT) from err
    check_format(data, str(path))
    return data


def check_format(data, where: str) -> None:
    """PlanFileError unless `data` is a `leafwise.plan/2` plan (an older version says to plan again)."""
    found = data.get("format") if isinstance(data, dict) else type(data).__name__
    if found in OLD_FORMATS:
        raise PlanFileError(
            f"{where}: format {found!r} is from before {FORMAT!r}, which carries the task's start and "
            "goal for `plan verify`: plan the task again",
            None,
            "plan the task again: `plan SPEC.task` writes the current format",
        )
    if found != FORMAT:
        raise PlanFileError(f"{where}: format is {found!r}, expected {FORMAT!r}", None, _HINT)
