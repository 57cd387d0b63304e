"""The benchmark, from the repository root: specs × seeds, one `plan` process per run; tables on stdout, a
CSV and OMPL logs on request (bench/README.md).

    python -m bench.run [SPEC ...] --seeds 20 --time-limit 60 [--jobs 1 --csv F --ompl-log F]
"""

from __future__ import annotations

import argparse
import fnmatch
import hashlib
import os
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor, as_completed
from datetime import datetime
from pathlib import Path

from . import csv_rows, ompl_log
from .machine import Machine, this_machine
from .report import SLOW_FACTOR, Summary, overview, table
from .runs import PLAN, Run, run_once

REPO = Path(__file__).resolve().parents[1]
SPECS = REPO / "specs"


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog="python -m bench.run",
        description="Plan every spec for N seeds, one "
        "`plan` process per run, and report success, planning time and tree sizes.",
    )
    p.add_argument(
        "specs",
        nargs="*",
        metavar="SPEC",
        help="the .task files (default: every specs/**/*.task whose name no --exclude matches)",
    )
    p.add_argument("--seeds", type=int, default=20, metavar="N", help="runs per spec (default 20)")
    p.add_argument("--first-seed", type=int, default=1, metavar="S", help="seeds S .. S+N-1 (default 1)")
    p.add_argument("--time-limit", type=float, default=60.0, metavar="SECONDS", help="per run (default 60)")
    p.add_argument("--jobs", type=int, default=1, help="runs at once (default 1; more skews timings)")
    p.add_argument(
        "--exclude",
        action="append",
        default=[],
        metavar="GLOB",
        help="leave out default specs whose file name or stem matches (repeatable)",
    )
    p.add_argument("--csv", metavar="FILE", help="write one row per run")
    p.add_argument(
        "--ompl-log",
        metavar="FILE",
        help="write an OMPL benchmark log (one per spec if several: "
        "FILE's stem.<spec>.log) for ompl_benchmark_statistics.py and Planner Arena",
    )
    p.add_argument(
        "--plans-dir",
        metavar="DIR",
        help="keep plan files and process output here (default: a temporary directory, removed at the end)",
    )
    p.add_argument(
        "--slow-factor",
        type=float,
        default=SLOW_FACTOR,
        metavar="K",
        help=f"list solved runs slower than K × the median (default {SLOW_FACTOR:g})",
    )
    return p


def _shown(path: Path) -> str:
    """`path` relative to the working directory when it is below it (the plan file records it as given)."""
    try:
        return str(path.resolve().relative_to(Path.cwd()))
    except ValueError:
        return str(path.resolve())


def _specs(args, parser) -> list[str]:
    if args.specs:
        missing = [s for s in args.specs if not Path(s).is_file()]
        if missing:
            parser.error(f"no such spec: {', '.join(missing)}")
        return list(args.specs)
    found = [
        p
        for p in sorted(SPECS.rglob("*.task"))
        if not any(fnmatch.fnmatch(p.name, g) or fnmatch.fnmatch(p.stem, g) for g in args.exclude)
    ]
    if not found:
        parser.error(f"no spec under {SPECS} (after --exclude {' '.join(args.exclude)})")
    return [_shown(p) for p in found]


def _check(args, parser) -> None:
    if args.seeds < 1 or args.jobs < 1:
        parser.error("--seeds and --jobs must be at least 1")
    if args.time_limit <= 0:
        parser.error("--time-limit must be positive")


def _header(specs: list[str], args, machine: Machine) -> str:
    last = args.first_seed + args.seeds - 1
    lines = [
        f"leafwise benchmark: {len(specs)} spec(s) x {args.seeds} seeds ({args.first_seed}-{last}), "
        f"time limit {args.time_limit:g} s, {args.jobs} run(s) at a time, one `plan` process per run",
        *machine.lines(),
    ]
    if args.jobs > 1:
        lines.append(
            f"NOTE: --jobs {args.jobs} on {machine.usable_cpus} usable CPUs: runs share the CPU, so "
            "these timings are not comparable with --jobs 1 runs (nor across machines)"
        )
    return "\n".join(lines)


def _progress(r: Run, done: int, total: int) -> None:
    t = r.planning_time_s
    nodes = r.stats.get("nodes")
    what = f"{r.status} in {t:.3f} s, {nodes} nodes" if t is not None else f"{r.status}: {r.error}"
    check = {True: ", verified", False: f", NOT verified: {r.error}", None: ""}[r.verified]
    print(f"  [{done}/{total}] {Path(r.spec).stem} seed {r.seed}: {what}{check}", file=sys.stderr, flush=True)


def _run_spec(spec: str, args, plans_dir: Path) -> tuple[list[Run], float, str]:
    """Every seed of `spec`, `args.jobs` processes at a time: (runs by seed, wall time [s], start time)."""
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    started, t0, runs = datetime.now().isoformat(timespec="seconds"), time.perf_counter(), []
    with ThreadPoolExecutor(max_workers=args.jobs) as pool:
        futures = [pool.submit(run_once, spec, s, args.time_limit, plans_dir) for s in seeds]
        for future in as_completed(futures):
            runs.append(future.result())
            _progress(runs[-1], len(runs), len(futures))
    return sorted(runs, key=lambda r: r.seed), time.perf_counter() - t0, started


def _experiment(spec: str, runs: list[Run], total: float, started: str, args) -> ompl_log.Experiment:
    command = (
        f"{' '.join(PLAN)} run {spec} --seed N --out PLAN --time-limit {args.time_limit:g} --no-rrd --quiet"
    )
    sha = hashlib.sha256(Path(spec).read_text(encoding="utf-8").encode("utf-8")).hexdigest()
    return ompl_log.Experiment(
        name=Path(spec).stem,
        spec=spec,
        runs=tuple(runs),
        started=started,
        time_limit_s=args.time_limit,
        total_time_s=total,
        first_seed=args.first_seed,
        jobs=args.jobs,
        command=command,
        task_sha256=sha,
    )


def _bench(specs: list[str], args, plans_dir: Path, machine: Machine) -> None:
    summaries, experiments = [], []
    for spec in specs:
        print(f"{spec}: {args.seeds} runs ...", file=sys.stderr, flush=True)
        runs, total, started = _run_spec(spec, args, plans_dir)
        summaries.append(Summary(Path(spec).stem, spec, tuple(runs)))
        experiments.append(_experiment(spec, runs, total, started, args))
        print(f"\n{table(summaries[-1], args.slow_factor)}", flush=True)
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(
        f"\n== overview (times: planning alone, min/median/max over all runs) ==\n{overview(summaries)}\n"
        f"load avg at the end: {load}",
        flush=True,
    )
    if args.csv:
        runs = [r for s in summaries for r in s.runs]
        csv_rows.write(Path(args.csv), runs, keep_plans=bool(args.plans_dir))
        print(f"csv: {args.csv}")
    if args.ompl_log:
        paths = ompl_log.log_paths(Path(args.ompl_log), [e.name for e in experiments])
        for e in experiments:
            ompl_log.write(paths[e.name], e, machine)
            print(f"ompl log: {paths[e.name]}")


def main(argv: list[str] | None = None) -> int:
    parser = _parser()
    args = parser.parse_args(argv)
    _check(args, parser)
    specs = _specs(args, parser)
    machine = this_machine(REPO)
    print(_header(specs, args, machine), flush=True)
    if args.plans_dir:
        Path(args.plans_dir).mkdir(parents=True, exist_ok=True)
        _bench(specs, args, Path(args.plans_dir), machine)
    else:
        with tempfile.TemporaryDirectory(prefix="leafwise-bench-") as tmp:
            _bench(specs, args, Path(tmp), machine)
    return 0


if __name__ == "__main__":
    sys.exit(main())
