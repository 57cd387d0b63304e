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
    jobs = (os.cpu_count() or 1) if args.jobs is None else args.jobs
    if jobs < 1:
        raise UsageError(f"--jobs must be at least 1, not {jobs}", None, "e.g. --jobs 4")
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
    out = output_folder("--out", args.out or Path.cwd() / f"{spec.stem}.sweep", f"{spec.stem}.sweep")
    return SweepConfig(
        spec, _values(args.values), args.seeds, args.time_limit, args.adaptive, out, jobs, args.cluster, held
    )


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
