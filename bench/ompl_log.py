"""Runs as an OMPL benchmark log (ompl::tools::Benchmark::saveResultsToFile's text), for Planner Arena.

One log is one experiment (one spec) with one planner. `ompl_benchmark_statistics.py LOG... -d bench.db`
turns logs into the database Planner Arena plots. The reader splits run lines on "; " and takes
property names (spaces become underscores) as SQL column names; its views need `time` and `solved`.
"""

from __future__ import annotations

import math
import re
from dataclasses import dataclass
from pathlib import Path

from .machine import Machine
from .runs import CRASHED, SOLVED, UNSOLVED, Run

PLANNER = "leafwise_crrt"
# ompl::base::PlannerStatus, in its order, so these logs share a database with OMPL's own
STATUS = (
    "Unknown status",
    "Invalid start",
    "Invalid goal",
    "Unrecognized goal type",
    "Timeout",
    "Approximate solution",
    "Exact solution",
    "Crash",
    "Abort",
    "Infeasible",
)
STATUS_OF = {
    SOLVED: STATUS.index("Exact solution"),
    UNSOLVED: STATUS.index("Timeout"),
    CRASHED: STATUS.index("Crash"),
}
NO_MEMORY_LIMIT = -1  # as MoveIt's logs write it: runs have no memory cap


def stat(key: str):
    """A run's property read from its stats."""
    return lambda r: r.stats.get(key)


# (property as OMPL writes it: "name TYPE", value of a run); written sorted by name, as OMPL does
PROPERTIES = {
    "collision checks INTEGER": stat("collision_checks"),
    "connections INTEGER": stat("connections"),
    "correct solution BOOLEAN": lambda r: r.verified,
    "cpu time REAL": lambda r: r.cpu_time_s,
    "e_distri REAL": stat("e_distri"),
    "e_foliation REAL": stat("e_foliation"),
    "extension failures INTEGER": stat("extension_failures"),
    "extensions INTEGER": stat("extensions"),
    "iterations INTEGER": stat("iterations"),
    "leaves INTEGER": stat("leaves"),
    "memory REAL": lambda r: r.peak_rss_mb,
    "nodes INTEGER": stat("nodes"),
    "overhead time REAL": lambda r: r.overhead_time_s,
    "plan configurations INTEGER": lambda r: r.configurations if r.solved else None,
    "plan segments INTEGER": lambda r: r.segments if r.solved else None,
    "projection failures INTEGER": stat("projection_failures"),
    "seed INTEGER": lambda r: r.seed,
    "simplification time REAL": lambda r: r.shortcut_time_s if r.solved else None,
    "solved BOOLEAN": lambda r: r.solved,
    "status ENUM": lambda r: STATUS_OF[r.status],
    "time REAL": lambda r: r.planning_time_s,
    "wall time REAL": lambda r: r.wall_time_s,
}

MEANINGS = """\
time: the search alone (stats.planning_time_s) [s]; wall time: the whole `plan` process [s];
overhead time: wall time - time (interpreter start, imports, compile: models and graph, shortcut, writing);
simplification time: path shortcutting after the search (stats.total_time_s - planning_time_s) [s];
cpu time: user + system time of the process [s]; memory: its peak resident set size [MB], not a delta;
solved: a plan was found; correct solution: `plan verify` accepted it (empty when unsolved);
status: Exact solution, Timeout (no plan within the limit) or Crash (no readable plan: error, signal, killed);
nodes, iterations, leaves, e_distri, e_foliation, ...: the plan file's stats."""


@dataclass(frozen=True)
class Experiment:
    """What one log describes: a spec's runs and how they were made."""

    name: str  # one word: Planner Arena's problem name
    spec: str
    runs: tuple[Run, ...]
    started: str  # ISO 8601, when the spec's first run started
    time_limit_s: float
    total_time_s: float  # wall time of the whole batch for this spec
    first_seed: int
    jobs: int
    command: str
    task_sha256: str


def _value(v) -> str:
    """A value as the reader takes it: a number, 1/0 for booleans, "" for missing or non-finite."""
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return ""
    if isinstance(v, bool):
        return "1" if v else "0"
    return repr(float(v)) if isinstance(v, float) else str(int(v))


def _block(text: str) -> list[str]:
    """A <<<| ... |>>> block; no line of it may start with the closing mark."""
    body = [line if not line.startswith("|>>>") else " " + line for line in text.splitlines()]
    return ["<<<|", *body, "|>>>"]


def _word(text: str) -> str:
    return re.sub(r"\s+", "_", text.strip()) or "NO_NAME"


def _planner_lines(e: Experiment) -> list[str]:
    # the planner's settings, the same for every spec so that experiments share one planner config
    common = {
        "jobs": str(e.jobs),
        "runs": "one `plan` process per run, --no-rrd --quiet",
        "time_limit": f"{e.time_limit_s:g}",
    }
    names = sorted(PROPERTIES)
    lines = [
        PLANNER,
        f"{len(common)} common properties",
        *(f"{k} = {common[k]}" for k in sorted(common)),
        f"{len(names)} properties for each run",
        *names,
        f"{len(e.runs)} runs",
    ]
    lines += ["".join(f"{_value(PROPERTIES[p](r))}; " for p in names) for r in e.runs]
    return [*lines, "."]


def header(
    name: str,
    machine: Machine,
    *,
    started: str,
    setup: str,
    first_seed: int,
    time_limit_s: float,
    runs: int,
    total_time_s: float,
    planners: int,
) -> list[str]:
    """The lines before the planners, in saveResultsToStream's order (OMPL 1.6); `setup` is free text."""
    version = machine.versions.get("leafwise", "0.0.0")
    commit = machine.git.split()[0] if machine.git else ""
    return [
        f"leafwise version {version}" + (f"+git.{commit}" if commit else ""),
        f"Experiment {_word(name)}",
        "0 experiment properties",
        f"Running on {_word(machine.host)}",
        f"Starting at {started}",
        *_block(setup),
        *_block("\n".join(machine.lines()) + "\n"),
        f"{first_seed} is the random seed",
        f"{time_limit_s:g} seconds per run",
        f"{NO_MEMORY_LIMIT} MB per run",
        f"{runs} runs per planner",
        f"{total_time_s:.3f} seconds spent to collect the data",
        "1 enum type",
        "|".join(("status", *STATUS)),
        f"{planners} planners",
    ]


def render(e: Experiment, machine: Machine) -> str:
    """The log's text for one leafwise experiment."""
    setup = (
        f"leafwise benchmark of {e.spec} (task sha256 {e.task_sha256 or 'unknown'})\n"
        f"{len(e.runs)} runs, seeds {e.first_seed}-{e.first_seed + len(e.runs) - 1}, one process each, "
        f"{e.jobs} at a time\ncommand: {e.command}\n"
        f"source: git {machine.git or 'unknown'}\n{MEANINGS}\n"
    )
    lines = header(
        e.name,
        machine,
        started=e.started,
        setup=setup,
        first_seed=e.first_seed,
        time_limit_s=e.time_limit_s,
        runs=len(e.runs),
        total_time_s=e.total_time_s,
        planners=1,
    )
    return "\n".join([*lines, *_planner_lines(e)]) + "\n"


def log_paths(path: Path, names: list[str]) -> dict[str, Path]:
    """One log per experiment: `path` itself for one spec, else `out.log` -> `out.<name>.log`."""
    if len(names) == 1:
        return {names[0]: path}
    return {n: path.with_name(f"{path.stem}.{_word(n)}{path.suffix or '.log'}") for n in names}


def write(path: Path, e: Experiment, machine: Machine) -> None:
    path.write_text(render(e, machine))
