"""`plan export`: a timed plan (`leafwise.plan/3`) as one trajectory per robot for a controller, in CSV or
JSON Lines: the robot's joint names (its URDF's, unprefixed), then per sample its time [s], positions
(pinocchio's coordinates: a planar base's x, y, cos, sin; a free-flyer's x, y, z, qx, qy, qz, qw) and
velocities (its tangent coordinates [rad/s or m/s], local frame for a base). A segment's first sample is the
previous segment's last (the plan stops there): it is written once.

CSV: a header `time,segment,<position columns>,<velocity columns>` (a joint of several coordinates named
`joint[i]`, a velocity `v:joint`), one row per sample. JSON Lines: a first line
`{"robot", "joints": [{name, nq, nv}], "positions", "velocities"}` naming the columns, then one line
`{"time", "segment", "positions", "velocities"}` per sample."""

from __future__ import annotations

import json
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from leafwise.errors import PlanFileError, UsageError

from ..atomic import write_text_atomic
from .format import FORMAT

FORMATS = ("csv", "jsonl")


@dataclass(frozen=True)
class Trajectory:
    """One robot's samples: `joints` [(URDF name, nq, nv)], `times` (n,) [s], `segments` (n,) the segment
    each sample belongs to, `positions` (n, Σnq), `velocities` (n, Σnv)."""

    robot: str
    joints: list[tuple[str, int, int]]
    times: np.ndarray
    segments: np.ndarray
    positions: np.ndarray
    velocities: np.ndarray

    def position_names(self) -> list[str]:
        return [n if nq == 1 else f"{n}[{i}]" for n, nq, _ in self.joints for i in range(nq)]

    def velocity_names(self) -> list[str]:
        return ["v:" + (n if nv == 1 else f"{n}[{i}]") for n, _, nv in self.joints for i in range(nv)]


def _bad(where: str, message: str) -> PlanFileError:
    return PlanFileError(f"{where}: {message}", None, "export a plan written by `plan SPEC` (format /3)")


def trajectories(data: dict, where: str) -> list[Trajectory]:
    """Every robot's trajectory in the plan `data` (read_plan's); PlanFileError when it has no timing."""
    if data.get("format") != FORMAT:
        raise _bad(where, f"format {data.get('format')!r} has no timing: plan the task again")
    if not data.get("solved") or not data.get("segments"):
        raise _bad(where, "the plan is unsolved: it holds no trajectory to export")
    try:
        robots = [m["name"] for m in data["scene"]["models"] if m["kind"] == "robot"]
        joints = data["joints"]
        segments = data["segments"]
        if any("times" not in s for s in segments):
            raise _bad(where, "a segment has no times: plan the task again")
        qs = np.vstack([np.asarray(s["configurations"], dtype=float) for s in segments])
        vs = np.vstack([np.asarray(s["velocities"], dtype=float) for s in segments])
        ts = np.concatenate([np.asarray(s["times"], dtype=float) for s in segments])
        which = np.concatenate([np.full(len(s["times"]), i) for i, s in enumerate(segments)])
        first = np.concatenate([np.arange(len(s["times"])) == 0 for s in segments])
        keep = ~first | (which == 0)  # a segment's first sample is the one before it
        out = [_robot(data, r, joints, qs[keep], vs[keep], ts[keep], which[keep]) for r in robots]
    except (KeyError, TypeError, ValueError, IndexError) as err:
        raise _bad(where, f"not a timed plan: {type(err).__name__}: {err}") from err
    if not out:
        raise _bad(where, "the plan has no robot")
    return out


def _robot(data, robot, joints, qs, vs, ts, which) -> Trajectory:
    prefix = next(m["prefix"] for m in data["scene"]["models"] if m["name"] == robot)
    iq = iv = 0
    cols_q, cols_v, names = [], [], []
    for j in joints:
        if j["model"] == robot:
            cols_q += range(iq, iq + j["nq"])
            cols_v += range(iv, iv + j["nv"])
            names.append((j["name"].removeprefix(prefix), j["nq"], j["nv"]))
        iq, iv = iq + j["nq"], iv + j["nv"]
    if qs.shape[1] != iq or vs.shape[1] != iv:
        raise ValueError(
            f"configurations of width {qs.shape[1]} and velocities of {vs.shape[1]}, not {iq}, {iv}"
        )
    return Trajectory(robot, names, ts, which, qs[:, cols_q], vs[:, cols_v])


def to_csv(t: Trajectory) -> str:
    lines = [",".join(["time", "segment", *t.position_names(), *t.velocity_names()])]
    for time, seg, q, v in zip(t.times, t.segments, t.positions, t.velocities, strict=True):
        lines.append(
            ",".join([repr(float(time)), str(int(seg)), *map(repr, q.tolist()), *map(repr, v.tolist())])
        )
    return "\n".join(lines) + "\n"


def to_jsonl(t: Trajectory) -> str:
    head = {
        "robot": t.robot,
        "joints": [{"name": n, "nq": nq, "nv": nv} for n, nq, nv in t.joints],
        "positions": t.position_names(),
        "velocities": t.velocity_names(),
    }
    lines = [json.dumps(head)]
    for time, seg, q, v in zip(t.times, t.segments, t.positions, t.velocities, strict=True):
        sample = {"time": float(time), "segment": int(seg), "positions": q.tolist(), "velocities": v.tolist()}
        lines.append(json.dumps(sample))
    return "\n".join(lines) + "\n"


def export(data: dict, where: str, fmt: str, out: Path, stem: str) -> list[Path]:
    """Write every robot's trajectory as `fmt`: to `out` when it is a file name (one robot only), else into
    the folder `out` as `<stem>.<robot>.<fmt>`; the paths written."""
    found = trajectories(data, where)
    if out.suffix == f".{fmt}":
        if len(found) > 1:
            raise UsageError(
                f"--out {out}: the plan has {len(found)} robots, one file each",
                None,
                f"give --out a folder, e.g. --out {out.with_suffix('')}",
            )
        paths = [out]
    else:
        paths = [out / f"{stem}.{t.robot}.{fmt}" for t in found]
    render = to_csv if fmt == "csv" else to_jsonl
    for path, t in zip(paths, found, strict=True):
        write_text_atomic(path, render(t))
    return paths
