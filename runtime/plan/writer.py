"""Writing a plan: the plan file's content for a planner's result (the keys of format.py), written atomically
(runtime/atomic.py) with containers indented and flat lists of numbers on one line."""

from __future__ import annotations

import hashlib
import json
import math
from pathlib import Path

import numpy as np

from ..atomic import write_text_atomic
from .format import FORMAT, STATS_FIRST, EdgeKeys, GoalKeys, JointKeys, PlanKeys, RestKeys, SegmentKeys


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


def _rests(model, edge) -> list[RestKeys]:
    """Objects resting along the motion and the (URDF) frame of what supports them: such an object keeps
    its pose relative to that frame, which moves when the support does (a box in a drawer)."""
    out = []
    for object_frame, surface_frame in edge.rests:
        obj = model.frames[object_frame].name.split("/")[0]
        support = model.frames[model.frames[surface_frame].parentFrame].name
        out.append({"object": obj, "support_frame": support})
    return sorted(out, key=lambda r: r["object"])


def _joints(scene, graph, q_start) -> list[JointKeys]:
    """[{name, nq, nv, model}] in configuration order; a joint the task locks also has `locked`: its
    coordinates."""
    locked = {where.start for where in graph.locked_coordinates()}
    out = []
    for name, iq, nq, _ in scene.joints():
        nv = scene.model.joints[scene.model.getJointId(name)].nv
        model = next((s.name for s in scene.specs if s.prefix and name.startswith(s.prefix)), None)
        entry = {"name": name, "nq": int(nq), "nv": int(nv), "model": model}
        if iq in locked:
            entry["locked"] = [float(v) for v in q_start[iq : iq + nq]]
        out.append(entry)
    return out


def edge_keys(model, edge) -> EdgeKeys:
    """A segment's keys but its configurations: what the graph says of a motion along `edge`."""
    contacts = sorted(sorted(pair) for pair in edge.allowed_contacts)
    return {
        "edge": edge.name,
        "state": edge.main_state.name,
        "from": edge.source.name,
        "to": edge.target.name,
        "grasps": [g.to_json() for g in edge.grasps],
        "allowed_contacts": [list(p) for p in contacts],
        "rests": _rests(model, edge),
    }


def _segment(model, segment) -> SegmentKeys:
    out = edge_keys(model, segment.edge)
    out["configurations"] = [[float(v) for v in q] for q in segment.configurations]  # (k, nq)
    if segment.times is not None:
        out["times"] = [float(t) for t in segment.times]  # (k,) [s]
        out["velocities"] = [[float(v) for v in dq] for dq in segment.velocities]  # (k, nv)
    return out


def goal_keys(goal) -> GoalKeys:
    return {
        "state": goal.state.name,
        "configuration": [float(v) for v in goal.template],
        "free": [bool(v) for v in goal.free],
    }


def _task_file(task_path: str) -> str:
    path = Path(task_path)
    return str(path.resolve()) if path.is_file() else task_path


def plan_to_json(problem, result, task_path: str, task_text: str, seed: int) -> PlanKeys:
    """The plan file's content for `result`, planned on `problem` from the task at `task_path`."""
    scene = problem.scene
    data: PlanKeys = {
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
        "joints": _joints(scene, problem.graph, problem.q_start),
        "start": [float(v) for v in problem.q_start],
        "goal": goal_keys(problem.goal),
        "segments": [_segment(scene.model, s) for s in result.segments],
    }
    if getattr(result, "diagnosis", None) is not None:
        data["diagnosis"] = _jsonable(result.diagnosis)
    return data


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
