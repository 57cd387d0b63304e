"""The runs as CSV: one row per run, the columns named after the plan file's stats where they come from it."""

from __future__ import annotations

import csv
import json
from pathlib import Path

from .runs import Run

STATS = (
    "iterations",
    "nodes",
    "leaves",
    "e_distri",
    "e_foliation",
    "collision_checks",
    "extensions",
    "extension_failures",
    "projection_failures",
    "connections",
)
COLUMNS = (
    "spec",
    "seed",
    "status",
    "exit_code",
    "verified",
    "planning_time_s",
    "shortcut_time_s",
    "wall_time_s",
    "overhead_time_s",
    "cpu_time_s",
    "peak_rss_mb",
    *STATS,
    "segments",
    "configurations",
    "nodes_per_state",
    "error",
    "plan_file",
)


def row(r: Run, keep_plans: bool) -> dict:
    out = {
        "spec": r.spec,
        "seed": r.seed,
        "status": r.status,
        "exit_code": r.exit_code,
        "verified": "" if r.verified is None else int(r.verified),
        "planning_time_s": r.planning_time_s,
        "shortcut_time_s": r.shortcut_time_s,
        "wall_time_s": r.wall_time_s,
        "overhead_time_s": r.overhead_time_s,
        "cpu_time_s": r.cpu_time_s,
        "peak_rss_mb": r.peak_rss_mb,
        "segments": r.segments,
        "configurations": r.configurations,
        "nodes_per_state": json.dumps(r.stats.get("nodes_per_state") or {}, sort_keys=True),
        "error": r.error,
        "plan_file": r.plan_file if keep_plans else "",
    }
    out.update({k: r.stats.get(k) for k in STATS})
    return {k: "" if v is None else v for k, v in out.items()}


def write(path: Path, runs: list[Run], keep_plans: bool) -> None:
    with open(path, "w", newline="", encoding="utf-8") as f:
        w = csv.DictWriter(f, fieldnames=COLUMNS)
        w.writeheader()
        w.writerows(row(r, keep_plans) for r in runs)
