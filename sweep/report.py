"""report.md: the grid's table and verdict (the best and the worst point, the adaptive series), then the
held-out comparison of the best point and the adaptive mode, seed by seed with a bootstrap interval; and
the files a finished sweep writes (report.md and the plots), atomically."""

from __future__ import annotations

import math
from collections.abc import Sequence
from pathlib import Path

from leafwise.runtime.atomic import write_text_atomic

from .cells import ranked, summarize
from .config import SweepConfig
from .grid import ADAPTIVE, label, row_key

BOOTSTRAP = 4000  # resamples of the held-out seeds for the ratio's interval (a fixed seed: the same report)


def write_report(cfg: SweepConfig, cells: dict, held_rows: Sequence[dict] = ()) -> str:
    """DIR/report.md, written atomically; its text."""
    text = report_text(cfg, cells, held_rows)
    write_text_atomic(cfg.out / "report.md", text)
    return text


def write_figures(cfg: SweepConfig, cells: dict) -> list[Path] | None:
    """The plots in DIR (plots.py), the paths written; None when matplotlib is not installed."""
    try:
        from .plots import write_plots
    except ImportError:
        return None
    subtitle = f"{cfg.spec.name}, {cfg.seeds} seeds, time limit {cfg.time_limit:g} s"
    return write_plots(cells, cfg.values, cfg.out, subtitle)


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
    ] + paired_text(rows, (best.p_h_nh, best.p_nh_h))


def paired_text(rows: Sequence[dict], best_key: tuple[str, str]) -> list[str]:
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


def _verdict(cells: dict) -> list[str]:
    fixed = ranked(cells)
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
