"""A planner in a process of its own, timed with wait4 (Run, the one record of such a run, for leafwise and
HPP alike), and leafwise's run: the `plan` CLI for one spec and seed, its plan read and verified."""

from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import threading
import time
from dataclasses import dataclass
from pathlib import Path

from leafwise.runtime.plan.format import FORMAT as PLAN_FORMAT

# this interpreter, not the `plan` script: a pyenv shim in front of it (a shell script) would add its
# own start-up to every run's wall time, and might pick another Python
PLAN = (sys.executable, "-m", "leafwise.cli.main")
GRACE_FACTOR, GRACE_S = 1.25, 60.0  # a run is killed after 1.25 × its time limit (as OMPL's) + 60 s of setup
VERIFY_TIMEOUT_S = 600.0

SOLVED, UNSOLVED, CRASHED = "solved", "unsolved", "crashed"


@dataclass(frozen=True)
class Run:
    """One planner process, leafwise's `plan run` or an HPP script: how the process went and what it
    reported. Times in [s], memory in [MB]. bench/run.py, bench/compare and the OMPL logs all read this."""

    spec: str  # what was planned: the .task file (leafwise), the problem (HPP)
    seed: int
    status: str  # SOLVED, UNSOLVED or CRASHED (no readable result: error exit, signal, killed)
    exit_code: int | None  # negative: killed by that signal
    wall_time_s: float  # the whole process: interpreter start, imports, compile, plan, write
    cpu_time_s: float  # user + system time of the process
    peak_rss_mb: float  # maximum resident set size of the process
    stats: dict  # the plan file's stats (leafwise), the script's JSON line (HPP); {} if none was read
    verified: bool | None  # `plan verify` (leafwise), the script's path check (HPP); None if unsolved
    error: str  # why a run crashed or its result failed the check, else ""
    segments: int = 0  # of the plan (leafwise)
    configurations: int = 0
    plan_file: str = ""

    @property
    def solved(self) -> bool:
        return self.status == SOLVED

    @property
    def planning_time_s(self) -> float | None:
        """The search alone (stats.planning_time_s): no imports, compile, shortcut or file writing."""
        return self.stats.get("planning_time_s")

    @property
    def shortcut_time_s(self) -> float | None:
        """Path shortcutting after the search (stats.total_time_s − stats.planning_time_s), if solved."""
        total, planning = self.stats.get("total_time_s"), self.planning_time_s
        return None if total is None or planning is None or not self.solved else total - planning

    @property
    def load_graph_time_s(self) -> float | None:
        """Model loading + graph building, when the process reports them (HPP's load_time_s, graph_time_s)."""
        load, graph = self.stats.get("load_time_s"), self.stats.get("graph_time_s")
        return None if load is None or graph is None else load + graph

    @property
    def cpu_share(self) -> float:
        """CPU time / wall time: about 1 for a process that had a CPU to itself, less when it had to wait."""
        return self.cpu_time_s / self.wall_time_s if self.wall_time_s > 0 else 0.0

    @property
    def overhead_time_s(self) -> float | None:
        """Everything but the search: wall time − planning time − the process's own check of its result
        (stats.check_time_s, HPP's): interpreter start, imports, model loading and graph building mostly."""
        t = self.planning_time_s
        return None if t is None else self.wall_time_s - t - self.stats.get("check_time_s", 0.0)


@dataclass(frozen=True)
class Process:
    """How a process went: its exit code, wall and CPU time [s], peak memory [MB], killed at its time-out."""

    exit_code: int
    wall_time_s: float
    cpu_time_s: float
    peak_rss_mb: float
    killed: bool

    def run(self, spec: str, seed: int, status: str, stats: dict, verified, error: str, **plan) -> Run:
        """The Run of this process, with what it reported (`plan`: segments, configurations, plan_file)."""
        times = (self.wall_time_s, self.cpu_time_s, self.peak_rss_mb)
        return Run(spec, seed, status, self.exit_code, *times, stats, verified, error, **plan)


def kill_after(time_limit_s: float) -> float:
    """When a run with planning time limit `time_limit_s` is killed [s]."""
    return time_limit_s * GRACE_FACTOR + GRACE_S


def run_process(cmd: list[str], timeout_s: float, log: Path) -> Process:
    """Run `cmd` with its output to `log`; kill it after `timeout_s`. Reaps it with wait4 for its rusage."""
    lock, state = threading.Lock(), {"exited": False, "killed": False}
    with open(log, "wb") as out:
        t0 = time.perf_counter()
        proc = subprocess.Popen(cmd, stdin=subprocess.DEVNULL, stdout=out, stderr=subprocess.STDOUT)

        def kill() -> None:
            with lock:  # the pid is still ours while not reaped (a zombie at worst): no reuse race
                if not state["exited"]:
                    state["killed"] = True
                    os.kill(proc.pid, signal.SIGKILL)

        timer = threading.Timer(timeout_s, kill)
        timer.start()
        os.waitid(os.P_PID, proc.pid, os.WEXITED | os.WNOWAIT)  # wait, but leave it to reap below
        wall = time.perf_counter() - t0
        with lock:
            state["exited"] = True
        timer.cancel()
        _, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)  # Popen must not wait for it again
    return Process(
        proc.returncode, wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024, state["killed"]
    )


def _error_line(path: Path) -> str:
    """The process output's first line that says `error`, else its last line."""
    try:
        lines = [line.strip() for line in path.read_text(errors="replace").splitlines() if line.strip()]
    except OSError:
        return ""
    return next((line for line in lines if "error" in line.lower()), lines[-1] if lines else "")


def _read_plan(path: Path) -> tuple[dict | None, str]:
    try:
        data = json.loads(path.read_text())
    except FileNotFoundError:
        return None, "no plan file written"
    except (OSError, ValueError) as err:
        return None, f"unreadable plan file: {err}"
    if data.get("format") != PLAN_FORMAT:
        return None, f"plan file format {data.get('format')!r}, not {PLAN_FORMAT!r}"
    return data, ""


def verify(plan: Path) -> tuple[bool, str]:
    """`plan verify` in its own process: (ok, the first problem it reports or why it could not run)."""
    try:
        done = subprocess.run(
            [*PLAN, "verify", str(plan), "--quiet"],
            capture_output=True,
            text=True,
            timeout=VERIFY_TIMEOUT_S,
            stdin=subprocess.DEVNULL,
        )
    except subprocess.TimeoutExpired:
        return False, f"plan verify took more than {VERIFY_TIMEOUT_S:g} s"
    if done.returncode == 0:
        return True, ""
    lines = [line.strip() for line in done.stderr.splitlines() if line.strip()]
    first = lines[1] if done.returncode == 1 and len(lines) > 1 else (lines[-1] if lines else "")
    return False, f"verify (exit {done.returncode}): {first}"


def run_once(spec: str, seed: int, time_limit_s: float, plans_dir: Path) -> Run:
    """Plan `spec` with `seed` in a new process (`plan run SPEC --seed N ...`); read its plan, verify it."""
    plan = plans_dir / f"{Path(spec).stem}.seed{seed}.plan.json"
    log = plan.with_suffix("").with_suffix(".log")
    plan.unlink(missing_ok=True)  # never read a previous run's plan
    cmd = [
        *PLAN,
        "run",
        spec,
        "--seed",
        str(seed),
        "--out",
        str(plan),
        "--time-limit",
        f"{time_limit_s:g}",
        "--no-rrd",
        "--quiet",
    ]
    p = run_process(cmd, kill_after(time_limit_s), log)
    data, error = _read_plan(plan)
    if p.killed:
        data, error = None, f"killed after {p.wall_time_s:.0f} s (time limit {time_limit_s:g} s)"
    elif p.exit_code not in (0, 1):
        data, error = None, f"exit {p.exit_code}: {_error_line(log)}"
    status = CRASHED if data is None else (SOLVED if data["solved"] else UNSOLVED)
    if data is not None and (p.exit_code == 0) != bool(data["solved"]):
        error = f"exit {p.exit_code} disagrees with solved={data['solved']} in the plan file"
    verified = None
    if status == SOLVED:
        verified, problem = verify(plan)
        error = error or problem
    segments = (data or {}).get("segments", [])
    return p.run(
        spec,
        seed,
        status,
        (data or {}).get("stats") or {},
        verified,
        error,
        segments=len(segments),
        configurations=sum(len(s.get("configurations", [])) for s in segments),
        plan_file=str(plan),
    )
