"""`plan sweep SPEC.task`: the thesis' experiment (§7.3), plans over a grid of P(H→NH) × P(NH→H) × seeds.

The flags become a SweepConfig (a mistake in one is a UsageError with a hint); leafwise.sweep runs the
sweep and writes runs.csv, report.md and the plots; this module prints the progress and the report.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

from leafwise.errors import UsageError
from leafwise.sweep.config import SweepConfig
from leafwise.sweep.grid import DEFAULT_VALUES

from .progress import SweepProgress
from .task_inputs import not_among_inputs, task_inputs
from .usage import cluster_address, interrupted_exit, output_folder, positive_seconds, spec_path, writing

EXIT_DONE, EXIT_RUN_ERRORS = 0, 1
JOBS_PER_CORE = 4  # --jobs at most this many worker processes per core ...
MAX_JOBS = 256  # ... and never more (a planner is CPU-bound: beyond the cores, runs only take longer)
MAX_RUNS = 100_000  # runs in one sweep (the thesis' 49 points × 20 seeds are 980; 100000 of 60 s: 70 days)
NO_PLOTS = "no plots: matplotlib is not installed (pip install 'leafwise[sweep]')"


def add_parser(sub) -> None:
    """The `sweep` subcommand's arguments, on the subparsers `sub` of `plan`."""
    p = sub.add_parser(
        "sweep", help="plan over a grid of transition probabilities × seeds (thesis §7.3)", allow_abbrev=False
    )  # `--seed 3` is a mistake, not `--seeds 3`
    p.add_argument("spec", help="the .task file")
    p.add_argument(
        "--values",
        default=",".join(f"{v:g}" for v in DEFAULT_VALUES),
        help="the values of P(H→NH) and of P(NH→H), comma-separated, in (0, 1) (default: %(default)s)",
    )
    p.add_argument("--seeds", type=int, default=20, help="runs per grid point, seeds 1..N (default: 20)")
    p.add_argument(
        "--time-limit",
        type=float,
        default=60.0,
        metavar="SECONDS",
        help="planning time limit of each run (default: 60)",
    )
    p.add_argument(
        "--adaptive",
        action="store_true",
        help="add a series in adaptive mode, the spec's probabilities as priors",
    )
    p.add_argument(
        "--held-out",
        type=int,
        metavar="N",
        help="with --adaptive: seeds for the held-out comparison of the best grid point and the adaptive "
        "mode, seeds S+1..S+N after the grid's S (default: as many as --seeds)",
    )
    p.add_argument(
        "--out",
        metavar="DIR",
        help="where runs.csv, report.md and the plots go "
        "(default: ./<spec>.sweep/); a sweep interrupted there resumes",
    )
    p.add_argument("--jobs", type=int, help="local worker processes (default: the number of CPUs)")
    p.add_argument("--cluster", metavar="tcp://HOST:PORT", help="run on this Dask scheduler instead")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")


def config(args) -> SweepConfig:
    """The sweep asked for by `args`; a bad flag raises a UsageError with a hint."""
    spec = spec_path(args.spec)
    if args.seeds < 1:
        raise UsageError(f"--seeds must be at least 1, not {args.seeds}", None, "e.g. --seeds 20")
    positive_seconds("--time-limit", args.time_limit, "60")
    jobs = _jobs(args.jobs)
    if args.cluster is not None:
        cluster_address(args.cluster)
    held = args.seeds if args.held_out is None else args.held_out
    if held < 1:
        raise UsageError(f"--held-out must be at least 1, not {held}", None, "e.g. --held-out 100")
    if args.held_out is not None and not args.adaptive:
        raise UsageError(
            "--held-out compares the best grid point with the adaptive mode: it needs --adaptive",
            None,
            f"e.g. --adaptive --held-out {held}",
        )
    values = _values(args.values)
    _runs(len(values), args.seeds, args.adaptive, held)
    out = output_folder("--out", args.out or Path.cwd() / f"{spec.stem}.sweep", f"{spec.stem}.sweep")
    return SweepConfig(
        spec, values, args.seeds, args.time_limit, args.adaptive, out, jobs, args.cluster, held
    )


def cores() -> int:
    """The cores this process may run on (its affinity: a container's share, not the host's count)."""
    try:
        return len(os.sched_getaffinity(0)) or 1
    except (AttributeError, OSError):
        return os.cpu_count() or 1


def _jobs(given: int | None) -> int:
    """--jobs: from 1 to JOBS_PER_CORE × the cores, and never more than MAX_JOBS (default: one per core)."""
    n = cores()
    cap = min(JOBS_PER_CORE * n, MAX_JOBS)
    if given is None:
        return min(n, cap)
    if given < 1:
        raise UsageError(f"--jobs must be at least 1, not {given}", None, f"e.g. --jobs {n}")
    if given > cap:
        why = f"{JOBS_PER_CORE} × the {n} cores here" if cap < MAX_JOBS else "the most a sweep starts here"
        raise UsageError(
            f"--jobs {given} is more than {cap} ({why}): that many planners at once only slow each other",
            None,
            f"e.g. --jobs {n}, one per core (the default); for more at once, run on a Dask cluster (--cluster)",
        )
    return given


def _runs(values: int, seeds: int, adaptive: bool, held: int) -> int:
    """How many runs the sweep makes: values² grid points (and the adaptive series) × seeds, and with
    --adaptive the held-out comparison's 2 × held; more than MAX_RUNS is a mistake (a sweep of years)."""
    per_seed = values * values + (1 if adaptive else 0)
    total = per_seed * seeds + (2 * held if adaptive else 0)
    if total > MAX_RUNS:
        grid = f"{values}² grid points" + (" and the adaptive series" if adaptive else "")
        extra = f" + 2 × {held} held out" if adaptive else ""
        raise UsageError(
            f"the sweep would plan {total} runs ({grid} × --seeds {seeds}{extra}): more than {MAX_RUNS}",
            None,
            _fewer(per_seed, values, adaptive),
        )
    return total


def _fewer(per_seed: int, values: int, adaptive: bool) -> str:
    if per_seed * 2 > MAX_RUNS:
        return f"give fewer --values: {values}² grid points are {values * values} runs per seed"
    seeds = min(20, MAX_RUNS // (per_seed * 2 if adaptive else per_seed))
    return f"give fewer --seeds (or --held-out), e.g. --seeds {seeds}: {per_seed * seeds} runs of the grid"


def _values(text: str) -> tuple[float, ...]:
    hint = "e.g. --values 0.125,0.25,0.5,0.75,0.875"
    try:
        values = tuple(float(v) for v in text.split(",") if v.strip())
    except ValueError as err:
        raise UsageError(f"--values wants numbers separated by commas, not {text!r}", None, hint) from err
    bad = [v for v in values if not 0.0 < v < 1.0]
    if not values or bad:
        raise UsageError(f"--values must lie strictly between 0 and 1, not {text!r}", None, hint)
    return tuple(dict.fromkeys(values))


def sweep(args) -> int:
    """`plan sweep`: run what runs.csv lacks, then write and print the report and the plots."""
    from leafwise.sweep.engine import prepare, run_sweep
    from leafwise.sweep.report import write_figures, write_report

    cfg = config(args)
    runs = prepare(cfg, check=lambda compiled: not_among_inputs(task_inputs(compiled), "--out", cfg.out))
    enabled = sys.stderr.isatty() and not args.quiet
    try:
        with writing("--out", cfg.out):
            outcome = run_sweep(cfg, runs, progress=lambda total: SweepProgress(total, enabled=enabled))
    except KeyboardInterrupt as err:  # Ctrl-C or SIGTERM
        print(f"\ninterrupted: the runs done are in {runs.path}; the same command resumes", file=sys.stderr)
        return interrupted_exit(err)
    say = (lambda _: None) if args.quiet else print
    with writing("--out", cfg.out):
        say(write_report(cfg, outcome.cells, outcome.held_rows).rstrip())
        plots = write_figures(cfg, outcome.cells)
    say(NO_PLOTS if plots is None else "plots: " + ", ".join(str(p) for p in plots))
    return EXIT_RUN_ERRORS if outcome.run_errors else EXIT_DONE
