"""The driver of bench/compare.py: for each problem, N seeds, one leafwise and one HPP process per seed.

For a problem P (bench/hpp/P.py holds its HPP side):
- the leafwise task is the one `bench/hpp/P.py --write-leafwise-task` writes: the spec with the goal that
  HPP gets (one configuration: the robot's goal joints fixed), so both plan the same start to the same goal;
  bench/compare_check.py then compares the two sides' joints (bounds, start, goal, locks) and says what
  differs, before any run;
- leafwise: `python -m leafwise.cli.main run TASK --seed N --no-rrd --quiet --time-limit T --out PLAN`
  (bench/runs.py's run_once: timed with wait4, the plan read, `plan verify` run on a solved plan), then
  bench/compare_setup.py in a process of its own for the import and compile times the plan file lacks;
- HPP: `HPP_PYTHON bench/hpp/P.py --seed N --time-limit T`, its JSON line read (planning time of
  ManipulationPlanner.solve alone, nodes, import / load / graph times, the script's own check of the path);
- leafwise and HPP runs alternate (the order flips every seed), one process at a time, so a change of
  load on the machine hits both alike.
HPP_PYTHON is this interpreter when it can import pyhpp, else --hpp-python (default /tmp/hppvenv/bin/python).
"""

from __future__ import annotations

import argparse
import importlib.util
import json
import os
import shlex
import subprocess
import sys
import time
from dataclasses import dataclass, field
from datetime import datetime
from pathlib import Path

from . import compare_check, compare_ompl, compare_report
from .machine import this_machine
from .runs import CRASHED, GRACE_FACTOR, GRACE_S, SOLVED, UNSOLVED, Run, _run_process, run_once

REPO = Path(__file__).resolve().parents[1]
HPP_DIR = REPO / "bench" / "hpp"
DEFAULT_HPP_PYTHON = "/tmp/hppvenv/bin/python"
HPP_PACKAGES = (
    "hpp-python",
    "hpp-manipulation",
    "hpp-manipulation-urdf",
    "hpp-core",
    "hpp-constraints",
    "hpp-environments",
    "pin",
    "coal",
    "numpy",
)
# leafwise specs of the problems bench/hpp/ covers (for the record; the task run is the one the script writes)
SPECS = (
    {"ur5_box": "specs/ur5_pick_place.task", "door": "specs/door.task"}
    | {f"baxter_{k}_boxes": f"bench/problems/baxter_{k}_boxes.task" for k in (1, 2, 3)}
    | {"ur3_spheres": "bench/problems/ur3_spheres.task", "pr2_kitchen": "bench/problems/pr2_kitchen.task"}
)
ALL_PROBLEMS = ",".join(SPECS)  # the default of --problems
# the HPP side of a problem: bench/hpp/<problem>.py, unless named here (script, arguments)
HPP_SCRIPTS = {f"baxter_{k}_boxes": ("baxter_boxes.py", "--boxes", str(k)) for k in (1, 2, 3)}


@dataclass(frozen=True)
class HppRun:
    """One HPP process: its JSON line (`result`, {} if none) and how the process went."""

    seed: int
    status: str  # SOLVED, UNSOLVED, CRASHED (no JSON line: error, signal, killed)
    exit_code: int | None
    wall_time_s: float
    cpu_time_s: float
    peak_rss_mb: float
    result: dict
    error: str

    @property
    def solved(self) -> bool:
        return self.status == SOLVED

    @property
    def valid(self) -> bool | None:
        return self.result.get("valid") if self.solved else None

    @property
    def planning_time_s(self) -> float | None:
        return self.result.get("planning_time_s")

    @property
    def load_graph_time_s(self) -> float | None:
        load, graph = self.result.get("load_time_s"), self.result.get("graph_time_s")
        return None if load is None or graph is None else load + graph

    @property
    def overhead_time_s(self) -> float | None:
        """Wall − planning − the script's own path check: interpreter start (twice: the script re-executes
        itself for LD_LIBRARY_PATH), imports, models, graph."""
        t = self.planning_time_s
        return None if t is None else self.wall_time_s - t - self.result.get("check_time_s", 0.0)

    @property
    def cpu_share(self) -> float:
        return self.cpu_time_s / self.wall_time_s if self.wall_time_s > 0 else 0.0


@dataclass
class Pair:
    """One seed of a problem: the leafwise run (with its set-up times) and the HPP run."""

    seed: int
    leafwise: Run | None = None
    setup: dict = field(default_factory=dict)  # compare_setup's import_time_s, compile_time_s, process wall
    hpp: HppRun | None = None


def hpp_python(given: str | None) -> str:
    if given:
        return given
    if importlib.util.find_spec("pyhpp") is not None:
        return sys.executable
    if Path(DEFAULT_HPP_PYTHON).exists():
        return DEFAULT_HPP_PYTHON
    raise SystemExit("no pyhpp here and no /tmp/hppvenv: pip install -e '.[bench]' or give --hpp-python")


def hpp_versions(python: str) -> dict:
    code = (
        "import json; from importlib import metadata as m\n"
        "def v(n):\n    try: return m.version(n)\n    except m.PackageNotFoundError: return None\n"
        f"print(json.dumps({{n: v(n) for n in {list(HPP_PACKAGES)!r}}}))"
    )
    try:
        out = subprocess.run([python, "-c", code], capture_output=True, text=True, check=True, timeout=60)
        return {k: v for k, v in json.loads(out.stdout).items() if v}
    except (OSError, subprocess.SubprocessError, ValueError) as e:
        return {"error": str(e)}


def hpp_script(problem: str) -> list[str]:
    """The HPP script of `problem` and its arguments (before --seed ... or --write-leafwise-task)."""
    script, *args = HPP_SCRIPTS.get(problem, (f"{problem}.py",))
    return [str(HPP_DIR / script), *args]


def run_hpp(python: str, problem: str, seed: int, time_limit_s: float, log: Path) -> HppRun:
    cmd = [python, *hpp_script(problem), "--seed", str(seed), "--time-limit", f"{time_limit_s:g}"]
    p = _run_process(cmd, time_limit_s * GRACE_FACTOR + GRACE_S, log)
    result, error = {}, ""
    for line in reversed(log.read_text(errors="replace").splitlines()):
        try:
            result = json.loads(line)
            break
        except ValueError:
            continue
    if p.killed:
        result, error = {}, f"killed after {p.wall_time_s:.0f} s"
    elif not result:
        tail = [s for s in log.read_text(errors="replace").splitlines() if s.strip()][-1:]
        error = f"exit {p.exit_code}: {tail[0] if tail else 'no output'}"
    status = CRASHED if not result else (SOLVED if result.get("solved") else UNSOLVED)
    if status == UNSOLVED:
        error = result.get("error", "")
    elif status == SOLVED and not result.get("valid"):
        bad = {
            k: result.get(k)
            for k in (
                "colliding_paths",
                "constraint_violations",
                "invalid_configs",
                "end_error",
                "hinge_moves_unheld",
                "hinge_lock",
            )
        }
        error = f"path check failed: {bad}"
    return HppRun(seed, status, p.exit_code, p.wall_time_s, p.cpu_time_s, p.peak_rss_mb, result, error)


def _relative(cmd: list[str]) -> list[str]:
    return [str(Path(c).relative_to(REPO)) if c.startswith(str(REPO)) else c for c in cmd]


def leafwise_setup(task: Path) -> dict:
    t0 = time.perf_counter()
    done = subprocess.run(
        [sys.executable, str(REPO / "bench" / "compare_setup.py"), str(task)],
        capture_output=True,
        text=True,
        stdin=subprocess.DEVNULL,
        timeout=600,
    )
    wall = time.perf_counter() - t0
    try:
        out = json.loads(done.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        return {"error": done.stderr.strip()[-300:]}
    return {**out, "process_wall_s": wall}


def wait_for_quiet(max_load: float, poll_s: float, max_wait_s: float) -> list[float]:
    """Wait while the 1-min load average is above `max_load`, up to `max_wait_s`; the loads seen."""
    seen, t0 = [os.getloadavg()[0]], time.monotonic()
    while seen[-1] > max_load and time.monotonic() - t0 + poll_s <= max_wait_s:
        print(f"load {seen[-1]:.2f} > {max_load:g}: waiting {poll_s:g} s", file=sys.stderr, flush=True)
        time.sleep(poll_s)
        seen.append(os.getloadavg()[0])
    if seen[-1] > max_load:
        print(
            f"load still {seen[-1]:.2f} after {time.monotonic() - t0:.0f} s: running anyway",
            file=sys.stderr,
            flush=True,
        )
    return seen


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog="python bench/compare.py", description=__doc__.splitlines()[0])
    p.add_argument(
        "--problems",
        default=ALL_PROBLEMS,
        help=f"comma-separated, among {ALL_PROBLEMS} (default: all of them)",
    )
    p.add_argument("--seeds", type=int, default=20, metavar="N")
    p.add_argument("--first-seed", type=int, default=1, metavar="S")
    p.add_argument("--time-limit", type=float, default=60.0, metavar="SECONDS")
    p.add_argument(
        "--hpp-python",
        help=f"interpreter with pyhpp (default: this one if it has pyhpp, else {DEFAULT_HPP_PYTHON})",
    )
    p.add_argument("--out", type=Path, default=REPO / "docs" / "benchmarks.md", help="the Markdown report")
    p.add_argument(
        "--work-dir",
        type=Path,
        default=REPO / "out" / "compare",
        help="tasks, plans, process logs and the OMPL logs (<problem>.log)",
    )
    p.add_argument("--max-load", type=float, default=0.7, help="wait while the load average is above it")
    p.add_argument("--max-wait", type=float, default=900.0, metavar="SECONDS", help="at most this long")
    return p


def main(argv=None) -> int:
    args = _parser().parse_args(argv)
    problems = [p.strip() for p in args.problems.split(",") if p.strip()]
    for p in problems:
        if not Path(hpp_script(p)[0]).exists():
            raise SystemExit(f"no HPP side for {p}: {Path(hpp_script(p)[0]).relative_to(REPO)}")
    python = hpp_python(args.hpp_python)
    work = args.work_dir
    work.mkdir(parents=True, exist_ok=True)
    loads = wait_for_quiet(args.max_load, 60.0, args.max_wait)
    machine = this_machine(REPO)
    hpp = hpp_versions(python)
    command = shlex.join(["python", "bench/compare.py", *(argv if argv is not None else sys.argv[1:])])
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    results, checks = {}, {}
    for problem in problems:
        task = work / f"{problem}.task"
        subprocess.run([sys.executable, *hpp_script(problem), "--write-leafwise-task", str(task)], check=True)
        checks[problem] = compare_check.check(
            [python, *hpp_script(problem), "--describe"],
            [sys.executable, str(REPO / "bench" / "compare_setup.py"), str(task), "--describe"],
        )
        print(
            f"{problem}: "
            + (
                "WARNING, the two sides differ:\n  " + "\n  ".join(checks[problem])
                if checks[problem]
                else "both sides have the same joints, bounds, start, goal and locked joints"
            ),
            file=sys.stderr,
            flush=True,
        )
        plans = work / problem
        plans.mkdir(exist_ok=True)
        started, t0 = datetime.now().isoformat(timespec="seconds"), time.perf_counter()
        pairs = []
        for i, seed in enumerate(seeds):
            pair = Pair(seed)
            order = ("leafwise", "hpp") if i % 2 == 0 else ("hpp", "leafwise")
            for side in order:
                if side == "leafwise":
                    pair.leafwise = run_once(str(task), seed, args.time_limit, plans)
                    pair.setup = leafwise_setup(task)
                else:
                    pair.hpp = run_hpp(python, problem, seed, args.time_limit, plans / f"hpp.seed{seed}.log")
            pairs.append(pair)
            lw, hp = pair.leafwise, pair.hpp
            print(
                f"{problem} seed {seed}: leafwise {lw.status} {lw.planning_time_s or 0:.3f} s "
                f"(verified {lw.verified}), HPP {hp.status} {hp.planning_time_s or 0:.3f} s "
                f"(valid {hp.valid}){' ' + hp.error if hp.error else ''}",
                file=sys.stderr,
                flush=True,
            )
        total = time.perf_counter() - t0
        results[problem] = (pairs, task)
        log = work / f"{problem}.log"
        log.write_text(
            compare_ompl.render(
                problem,
                pairs,
                machine,
                hpp,
                started=started,
                time_limit_s=args.time_limit,
                total_time_s=total,
                first_seed=args.first_seed,
                command=command,
                tasks={"leafwise": str(task), "hpp": shlex.join(_relative(hpp_script(problem)))},
            )
        )
        print(compare_report.text_table(problem, pairs), flush=True)
        print(flush=True)
    end_load = os.getloadavg()
    md = compare_report.markdown(
        results,
        machine,
        hpp,
        python=python,
        loads=loads,
        end_load=end_load,
        args=args,
        command=command,
        work=work,
        repo=REPO,
        specs=SPECS,
        hpp_commands={p: shlex.join(_relative(hpp_script(p))) for p in problems},
        checks=checks,
    )
    args.out.parent.mkdir(parents=True, exist_ok=True)
    args.out.write_text(md)
    print(f"wrote {args.out} and {', '.join(str(work / f'{p}.log') for p in problems)}", file=sys.stderr)
    return 0
