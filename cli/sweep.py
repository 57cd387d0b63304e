"""`plan sweep SPEC.task`: the thesis' experiment (§7.3), plans over a grid of P(H→NH) × P(NH→H) × seeds."""

from __future__ import annotations

import math
import os
import sys
import time
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path

from leafwise.errors import UsageError

from .sweep_grid import ADAPTIVE, DEFAULT_VALUES, RunsFile, RunTask, grid, label, row_key, run_task, summarize

EXIT_DONE, EXIT_RUN_ERRORS = 0, 1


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


@dataclass(frozen=True)
class SweepConfig:
    spec: Path
    values: tuple[float, ...]
    seeds: int
    time_limit: float  # [s]
    adaptive: bool
    out: Path
    jobs: int
    cluster: str | None
    held_out: int = 0  # seeds of the held-out comparison (--adaptive): seeds+1..seeds+held_out

    @property
    def held_out_seeds(self) -> range:
        return range(self.seeds + 1, self.seeds + self.held_out + 1)

    def tasks(self):
        return grid(str(self.spec.resolve()), self.values, self.seeds, self.time_limit, self.adaptive)


def config(args) -> SweepConfig:
    """The sweep asked for by `args`; a bad flag raises a UsageError with a hint."""
    from .main import _spec_path

    spec = _spec_path(args.spec)
    if args.seeds < 1:
        raise UsageError(f"--seeds must be at least 1, not {args.seeds}", None, "e.g. --seeds 20")
    if not args.time_limit > 0:
        raise UsageError(
            f"--time-limit must be positive, not {args.time_limit:g}", None, "e.g. --time-limit 60"
        )
    jobs = (os.cpu_count() or 1) if args.jobs is None else args.jobs
    if jobs < 1:
        raise UsageError(f"--jobs must be at least 1, not {jobs}", None, "e.g. --jobs 4")
    if args.cluster is not None and "://" not in args.cluster:
        raise UsageError(
            f"--cluster wants a scheduler address, not {args.cluster!r}",
            None,
            "e.g. --cluster tcp://127.0.0.1:8786",
        )
    held = args.seeds if args.held_out is None else args.held_out
    if held < 1:
        raise UsageError(f"--held-out must be at least 1, not {held}", None, "e.g. --held-out 100")
    if args.held_out is not None and not args.adaptive:
        raise UsageError(
            "--held-out compares the best grid point with the adaptive mode: it needs --adaptive",
            None,
            f"e.g. --adaptive --held-out {held}",
        )
    out = Path(args.out) if args.out else Path.cwd() / f"{spec.stem}.sweep"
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
    from leafwise.compiler.compile import compile_task

    cfg = config(args)
    compile_task(str(cfg.spec), visuals=False)  # a mistake in the spec is reported once, not in every run
    runs = RunsFile(cfg.out / "runs.csv")
    _check_resumable(runs.read(), cfg)
    enabled = sys.stderr.isatty() and not args.quiet
    try:
        rows = _run_missing(cfg.tasks(), runs, cfg, enabled)
        cells, held_rows = summarize(rows), []
        if cfg.adaptive and (best := best_point(cells)) is not None:
            held_rows = _run_missing(held_out(cfg, best), runs, cfg, enabled)
            rows = rows + held_rows
    except KeyboardInterrupt:
        print(f"\ninterrupted: the runs done are in {runs.path}; the same command resumes", file=sys.stderr)
        return 130
    write_outputs(cfg, cells, say=(lambda _: None) if args.quiet else print, held_rows=held_rows)
    return EXIT_RUN_ERRORS if any(r["error"] for r in rows) else EXIT_DONE


def _run_missing(tasks, runs: RunsFile, cfg: SweepConfig, enabled: bool) -> list[dict]:
    """Run what runs.csv lacks of `tasks`; their rows, read back."""
    execute(tasks, runs, backend(cfg), progress=Progress(len(tasks), enabled=enabled))
    keys = {t.key for t in tasks}
    return [r for r in runs.read() if row_key(r) in keys]


def best_point(cells: dict):
    """The grid point with the fewest timeouts, then the lowest median time (None: no grid run yet)."""
    fixed = sorted((c for k, c in cells.items() if k != (ADAPTIVE, ADAPTIVE)), key=_rank)
    return fixed[0] if fixed else None


def held_out(cfg: SweepConfig, best) -> list[RunTask]:
    """The best grid point and the adaptive mode again, on seeds after the grid's that chose neither: the
    best of 49 noisy medians is biased low (it was picked because its seeds were lucky), fresh seeds are not."""
    spec = str(cfg.spec.resolve())
    a, b = float(best.p_h_nh), float(best.p_nh_h)
    pairs = ((a, b), (None, None))
    return [RunTask(spec, p, q, s, cfg.time_limit) for s in cfg.held_out_seeds for p, q in pairs]


def backend(cfg: SweepConfig):
    from .sweep_backends import DaskBackend, LocalBackend

    return DaskBackend(cfg.cluster) if cfg.cluster else LocalBackend(cfg.jobs)


def execute(tasks, runs: RunsFile, backend, runner=run_task, progress=None) -> int:
    """Run the tasks runs.csv does not hold yet, appending each row as it comes; how many were started."""
    done = {row_key(r) for r in runs.read()}
    todo = [t for t in tasks if t.key not in done]
    progress = progress or Progress(len(tasks), enabled=False)
    progress.start(len(tasks) - len(todo))
    runs.open()
    try:
        for _, row in backend.run(runner, todo):
            runs.append(row)
            progress.update(row)
    finally:
        runs.close()
        progress.close()
    return len(todo)


def _check_resumable(rows: list[dict], cfg: SweepConfig) -> None:
    """runs.csv in --out must be of the same spec and time limit: else its runs are another experiment."""
    hint = f"resume with the same spec and --time-limit, or give another --out than {cfg.out}"
    for r in rows:
        if Path(r["spec"]).name != cfg.spec.name:
            raise UsageError(f"{cfg.out / 'runs.csv'} holds runs of {r['spec']}, not {cfg.spec}", None, hint)
        if not math.isclose(float(r["time_limit_s"]), cfg.time_limit):
            raise UsageError(
                f"{cfg.out / 'runs.csv'} holds runs with --time-limit {r['time_limit_s']}, "
                f"not {cfg.time_limit:g}",
                None,
                hint,
            )


class Progress:
    """One line on a terminal: runs done / total, timeouts and errors so far, time left; silent otherwise."""

    def __init__(self, total: int, enabled: bool, stream=None, period: float = 0.5):
        self.total, self.enabled, self.period = total, enabled, period
        self.stream = stream or sys.stderr
        self.done = self.before = self.timeouts = self.errors = 0
        self._t0 = self._last = 0.0

    def start(self, already_done: int) -> None:
        self.done = self.before = already_done
        self._t0 = time.perf_counter()
        if self.enabled and already_done:
            self.stream.write(f"resuming: {already_done} of {self.total} runs already done\n")
        self._show(force=True)

    def update(self, row: dict) -> None:
        self.done += 1
        self.errors += bool(row["error"])
        self.timeouts += not row["error"] and row["solved"] != "true"
        self._show(force=self.done == self.total)

    def close(self) -> None:
        if self.enabled:
            self.stream.write("\n")
            self.stream.flush()

    def _show(self, force: bool = False) -> None:
        now = time.perf_counter()
        if not self.enabled or (not force and now - self._last < self.period):
            return
        self._last = now
        ran = self.done - self.before
        eta = (now - self._t0) / ran * (self.total - self.done) if ran else math.nan
        errors = f"  {self.errors} errors" if self.errors else ""
        self.stream.write(
            f"\r  sweep: {self.done}/{self.total} runs  {self.timeouts} timeouts{errors}  "
            f"ETA {_duration(eta)}   "
        )
        self.stream.flush()


def _duration(seconds: float) -> str:
    if math.isnan(seconds):
        return "?"
    minutes, s = divmod(int(round(seconds)), 60)
    hours, m = divmod(minutes, 60)
    return f"{hours} h {m:02d} min" if hours else f"{m} min {s:02d} s" if m else f"{s} s"


# -- the report ----------------------------------------------------------------------------------------------
def write_outputs(cfg: SweepConfig, cells: dict, say, held_rows: Sequence[dict] = ()) -> None:
    """DIR/report.md and the plots (when matplotlib is there); the report printed through `say`."""
    from leafwise.runtime.atomic import write_text_atomic

    text = report_text(cfg, cells, held_rows)
    write_text_atomic(cfg.out / "report.md", text)
    say(text.rstrip())
    try:
        from .sweep_plots import write_plots
    except ImportError:
        say("no plots: matplotlib is not installed (pip install 'leafwise[sweep]')")
        return
    written = write_plots(
        cells, cfg.values, cfg.out, f"{cfg.spec.name}, {cfg.seeds} seeds, time limit {cfg.time_limit:g} s"
    )
    say("plots: " + ", ".join(str(p) for p in written))


def report_text(cfg: SweepConfig, cells: dict, held_rows: Sequence[dict] = ()) -> str:
    """report.md: the grid's table and verdict, then the held-out comparison when `held_rows` has one."""
    n = len(cfg.values)
    series = ", and an adaptive series (the spec's probabilities as priors)" if cfg.adaptive else ""
    lines = [
        f"# Sweep of {cfg.spec.name}",
        "",
        f"{n} × {n} grid of P(H→NH) × P(NH→H), seeds 1..{cfg.seeds}, "
        f"time limit {cfg.time_limit:g} s{series}.",
        "A timeout is a run that found no plan within the time limit. Times to solve are over solved",
        "runs; nodes (N_T), e_distri = Var(n_i / N_T) and e_foliation = N_f / N_T are means over runs",
        "without error.",
        "",
        "| P(H→NH) | P(NH→H) | runs | timeouts | errors | mean time [s] | median time [s] | mean nodes "
        "| mean e_distri | mean e_foliation |",
        "|" + "---|" * 10,
    ]
    keys = [(label(a), label(b)) for a in cfg.values for b in cfg.values]
    keys += [(ADAPTIVE, ADAPTIVE)] * cfg.adaptive
    lines += [_table_row(cells[k]) for k in keys if k in cells]
    return "\n".join(lines + [""] + _verdict(cells) + _held_out_text(cfg, held_rows)) + "\n"


def _held_out_text(cfg: SweepConfig, rows: Sequence[dict]) -> list[str]:
    held = summarize(list(rows))
    adaptive = held.get((ADAPTIVE, ADAPTIVE))
    fixed = [c for k, c in held.items() if k != (ADAPTIVE, ADAPTIVE)]
    if adaptive is None or not fixed:
        return []
    best = fixed[0]
    return [
        "",
        f"## Held-out seeds {cfg.held_out_seeds.start}..{cfg.held_out_seeds.stop - 1}",
        "",
        "The best grid point was chosen on seeds 1..N, so its figures are the luckiest of many; here it and",
        "the adaptive mode run again on seeds that chose neither.",
        "",
        "| series | runs | timeouts | errors | mean time [s] | median time [s] | mean nodes "
        "| mean e_distri | mean e_foliation |",
        "|" + "---|" * 9,
        _table_row(best, f"best grid point ({best.p_h_nh}, {best.p_nh_h})"),
        _table_row(adaptive, "adaptive"),
        "",
        f"Adaptive on held-out seeds: {adaptive.timeout_rate:.0%} timeouts, median {adaptive.median_time:.2f} s "
        f"{_versus(adaptive, best)}.",
    ] + _paired_text(rows, (best.p_h_nh, best.p_nh_h))


BOOTSTRAP = 4000  # resamples of the held-out seeds for the ratio's interval (a fixed seed: the same report)


def _paired_text(rows: Sequence[dict], best_key: tuple[str, str]) -> list[str]:
    """Seed by seed (the same seeds ran both): how often adaptive was faster, and a 90 % bootstrap interval
    of the ratio of median planning times (a run without a plan counts at its time limit)."""
    import numpy as np

    times: dict[tuple[str, str], dict[int, float]] = {}
    for r in rows:
        if not r["error"]:
            t = float(r["planning_time_s"]) if r["solved"] == "true" else float(r["time_limit_s"])
            times.setdefault(row_key(r)[:2], {})[int(r["seed"])] = t
    a, b = times.get((ADAPTIVE, ADAPTIVE), {}), times.get(best_key, {})
    seeds = sorted(set(a) & set(b))
    if len(seeds) < 2:
        return []
    ta, tb = np.array([a[s] for s in seeds]), np.array([b[s] for s in seeds])
    picks = np.random.default_rng(0).integers(0, len(seeds), size=(BOOTSTRAP, len(seeds)))
    ratios = np.median(ta[picks], axis=1) / np.maximum(np.median(tb[picks], axis=1), 1e-12)
    low, high = np.percentile(ratios, [5, 95])
    verdict = (
        "adaptive is faster"
        if high < 1
        else "the best grid point is faster"
        if low > 1
        else "neither is faster beyond the noise of these seeds"
    )
    return [
        "",
        f"Seed by seed ({len(seeds)} seeds, planning time, a run without a plan at its time limit): adaptive "
        f"faster on {int(np.sum(ta < tb))}, ratio of medians {np.median(ta) / max(np.median(tb), 1e-12):.2f}, 90 % "
        f"bootstrap interval [{low:.2f}, {high:.2f}]: {verdict}.",
    ]


def _table_row(c, first: str | None = None) -> str:
    """A cell's row of the report's table: its two probabilities first, or `first` in one column."""
    head = f"| {first} |" if first is not None else f"| {c.p_h_nh} | {c.p_nh_h} |"
    return head + (
        f" {c.runs} | {c.timeout_rate:.0%} | {c.errors} | {c.mean_time:.2f} | "
        f"{c.median_time:.2f} | {c.mean_nodes:.0f} | {c.mean_e_distri:.4f} | {c.mean_e_foliation:.4f} |"
    )


def _rank(c) -> tuple[float, float]:
    """Fewest timeouts first, then the lowest median time to solve; a point without data ranks last."""
    inf = math.inf
    return (
        inf if math.isnan(c.timeout_rate) else c.timeout_rate,
        inf if math.isnan(c.median_time) else c.median_time,
    )


def _verdict(cells: dict) -> list[str]:
    fixed = sorted((c for k, c in cells.items() if k != (ADAPTIVE, ADAPTIVE)), key=_rank)
    if not fixed:
        return ["No run finished yet."]
    best, worst = fixed[0], fixed[-1]
    lines = [
        f"Best: P(H→NH) = {best.p_h_nh}, P(NH→H) = {best.p_nh_h}: {best.timeout_rate:.0%} timeouts, "
        f"median time to solve {best.median_time:.2f} s.",
        f"Worst: P(H→NH) = {worst.p_h_nh}, P(NH→H) = {worst.p_nh_h}: {worst.timeout_rate:.0%} timeouts, "
        f"median {worst.median_time:.2f} s {_versus(worst, best)}.",
    ]
    adaptive = cells.get((ADAPTIVE, ADAPTIVE))
    if adaptive is not None:
        lines.append(
            f"Adaptive: {adaptive.timeout_rate:.0%} timeouts, median {adaptive.median_time:.2f} s "
            f"{_versus(adaptive, best)}."
        )
    return lines


def _versus(other, best) -> str:
    ratio = other.median_time / best.median_time if best.median_time > 0 else math.nan
    points = 100 * (other.timeout_rate - best.timeout_rate)
    return f"({ratio:.2f}× the best's median, timeout rate {points:+.0f} points vs the best's)"
