"""Are the two sides of a compared problem the same problem? bench/compare asks each side for its joints
(`bench/hpp/<script> --describe`, `python -m bench.compare.setup_times TASK --describe`: name, coordinates, bounds,
start, goal, locked value) and lists what differs beyond what the sides are known to do differently:
HPP's placement keeps a 0.1 mm gap under a resting object (START_GOAL_TOL), and HPP's bounds of a free
root's rotation coordinates are +-1.0001 where leafwise's are +-1 (ROTATION_TOL).
"""

from __future__ import annotations

import math

START_GOAL_TOL = 1e-3  # [m, rad, quaternion units]
BOUND_TOL = 1e-6
ROTATION_TOL = 2e-4


def leafwise_joints(compiled) -> dict:
    """The description of a compiled leafwise task, as bench/hpp/common.py's describe() gives HPP's: a joint
    the goal leaves free has goal None."""
    p = compiled.problem
    model = p.scene.model
    locked = {where.start for where in compiled.graph.locked_coordinates()}
    joints = []
    for jid in range(1, model.njoints):
        j, name = model.joints[jid], model.names[jid]
        at = slice(j.idx_q, j.idx_q + j.nq)
        start = [float(v) for v in p.q_start[at]]
        joints.append(
            {
                "name": name,
                "nq": j.nq,
                "lower": [float(v) for v in model.lowerPositionLimit[at]],
                "upper": [float(v) for v in model.upperPositionLimit[at]],
                "start": start,
                "goal": None if p.goal.free[at].any() else [float(v) for v in p.goal.template[at]],
                "locked": _angle(start) if j.idx_q in locked else None,
            }
        )
    return {"joints": joints}


def _angle(q: list[float]) -> float:
    """A locked joint's value: its coordinate, or a continuous joint's angle."""
    return q[0] if len(q) == 1 else math.atan2(q[1], q[0])


def _distance(a: list[float], b: list[float]) -> float:
    """Largest coordinate difference; a free-flyer's quaternion counts q and -q as one rotation."""
    d = [abs(x - y) for x, y in zip(a, b, strict=True)]
    if len(a) == 7:
        flipped = max(abs(x + y) for x, y in zip(a[3:], b[3:], strict=True))
        return max(max(d[:3]), min(max(d[3:]), flipped))
    return max(d, default=0.0)


def differences(hpp: dict, leafwise: dict) -> list[str]:
    """What differs between HPP's and leafwise's descriptions of a problem, one line each; [] if nothing."""
    h = {j["name"]: j for j in hpp["joints"]}
    lw = {j["name"]: j for j in leafwise["joints"]}
    out = [f"{n}: HPP's only" for n in h if n not in lw] + [f"{n}: leafwise's only" for n in lw if n not in h]
    for name in (n for n in h if n in lw):
        a, b = h[name], lw[name]
        if a["nq"] != b["nq"]:
            out.append(f"{name}: {a['nq']} coordinates in HPP, {b['nq']} in leafwise")
            continue
        for key in ("start", "goal"):
            if b[key] is None:
                out.append(f"{name}: free in leafwise's goal, {a[key]} in HPP's")
            elif _distance(a[key], b[key]) > START_GOAL_TOL:
                out.append(f"{name}: {key} {_show(a[key])} in HPP, {_show(b[key])} in leafwise")
        tol = [ROTATION_TOL if i >= _translations(a) else BOUND_TOL for i in range(a["nq"])]
        for key in ("lower", "upper"):
            if any(abs(x - y) > t for x, y, t in zip(a[key], b[key], tol, strict=True) if x != y):
                out.append(f"{name}: {key} bounds {_show(a[key])} in HPP, {_show(b[key])} in leafwise")
        la, lb = a["locked"], b["locked"]
        if (la is None) != (lb is None) or (la is not None and abs(la - lb) > BOUND_TOL):
            out.append(f"{name}: locked at {la} in HPP, {lb} in leafwise")
    return out


def _translations(joint: dict) -> int:
    """How many of a joint's coordinates are not a free root's rotation (quaternion, or cos and sin)."""
    return {7: 3, 4: 2}.get(joint["nq"], joint["nq"]) if joint["name"].endswith("root_joint") else joint["nq"]


def _show(values: list[float]) -> str:
    return "[" + ", ".join(f"{v:.4g}" for v in values) + "]"


def check(hpp_cmd: list[str], leafwise_cmd: list[str], cwd=None) -> list[str]:
    """Run both descriptions (each command prints one JSON line, run in `cwd`) and compare them; a side that
    fails to describe itself is one line saying so."""
    import json
    import subprocess

    described = []
    for side, cmd in (("HPP", hpp_cmd), ("leafwise", leafwise_cmd)):
        done = subprocess.run(
            cmd, capture_output=True, text=True, stdin=subprocess.DEVNULL, timeout=600, cwd=cwd
        )
        try:
            described.append(json.loads(done.stdout.strip().splitlines()[-1]))
        except (ValueError, IndexError):
            tail = (done.stderr.strip().splitlines() or ["no output"])[-1]
            return [f"{side} could not describe the problem (exit {done.returncode}): {tail}"]
    return differences(*described)
