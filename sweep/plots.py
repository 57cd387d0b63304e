"""The sweep's figures (the thesis' Figs 7.3-7.8) as heat maps over (P(H→NH), P(NH→H)), one PNG each."""

from __future__ import annotations

import io
import math
from pathlib import Path

import matplotlib

matplotlib.use("Agg")  # files only: no display, no GUI toolkit

import matplotlib.pyplot as plt  # noqa: E402 -- after the backend is chosen
import numpy as np  # noqa: E402

from leafwise.runtime.atomic import write_bytes_atomic  # noqa: E402

from .grid import ADAPTIVE, label  # noqa: E402

# file, Cell attribute, title, colour-bar label, number format, colour map, colour range (None: the data's)
FIGURES = (
    ("timeouts.png", "timeout_rate", "Timeout ratio", "timeouts / runs [1]", "{:.0%}", "Reds", (0.0, 1.0)),
    (
        "nodes.png",
        "mean_nodes",
        "Mean number of nodes N_T",
        "nodes in both trees [count]",
        "{:.0f}",
        "Blues",
        None,
    ),
    (
        "e_distri.png",
        "mean_e_distri",
        "Mean e_distri = Var(n_i / N_T)",
        "variance of the distribution [1]",
        "{:.3g}",
        "Purples",
        None,
    ),
    (
        "e_foliation.png",
        "mean_e_foliation",
        "Mean e_foliation = N_f / N_T",
        "leaves explored per node [1]",
        "{:.3g}",
        "Greens",
        None,
    ),
    (
        "time.png",
        "mean_time",
        "Mean time to solve (solved runs)",
        "planning time [s]",
        "{:.2f}",
        "Oranges",
        None,
    ),
)


def write_plots(cells: dict, values, out: Path, subtitle: str) -> list[Path]:
    """Every figure of FIGURES in `out`, written atomically; the paths written."""
    written = []
    adaptive = cells.get((ADAPTIVE, ADAPTIVE))
    for name, attr, title, unit, fmt, cmap, limits in FIGURES:
        grid = _matrix(cells, values, attr)
        if adaptive is not None:
            title += f" (adaptive series: {_fmt(fmt, getattr(adaptive, attr))})"
        fig = _heat_map(grid, values, f"{title}\n{subtitle}", unit, fmt, cmap, limits)
        path = Path(out) / name
        _save_atomic(fig, path)
        written.append(path)
    return written


def _matrix(cells: dict, values, attr: str) -> np.ndarray:
    """(n, n): row i is P(NH→H) = values[i], column j is P(H→NH) = values[j]; nan where no data."""
    out = np.full((len(values), len(values)), np.nan)
    for i, b in enumerate(values):
        for j, a in enumerate(values):
            cell = cells.get((label(a), label(b)))
            if cell is not None:
                out[i, j] = getattr(cell, attr)
    return out


def _heat_map(grid: np.ndarray, values, title: str, unit: str, fmt: str, cmap: str, limits):
    n = len(values)
    fig, ax = plt.subplots(
        figsize=(max(6.4, 2.4 + 0.8 * n), max(5.0, 1.8 + 0.7 * n)), dpi=100, layout="constrained"
    )
    colours = plt.get_cmap(cmap).with_extremes(bad="0.85")  # grey: grid points without data
    vmin, vmax = limits or (None, None)
    image = ax.imshow(
        np.ma.masked_invalid(grid), origin="lower", cmap=colours, aspect="auto", vmin=vmin, vmax=vmax
    )
    ticks = [f"{v:g}" for v in values]
    ax.set_xticks(range(n), ticks)
    ax.set_yticks(range(n), ticks)
    ax.set_xlabel("P(H→NH): release, from holding [1]")
    ax.set_ylabel("P(NH→H): grasp, from not holding [1]")
    ax.set_title(title, fontsize=10)
    fig.colorbar(image, ax=ax, label=unit)
    low, high = image.get_clim()
    for (i, j), v in np.ndenumerate(grid):
        dark = np.isfinite(v) and high > low and (v - low) / (high - low) > 0.6
        ax.text(j, i, _fmt(fmt, v), ha="center", va="center", fontsize=9, color="white" if dark else "black")
    return fig


def _fmt(fmt: str, v: float) -> str:
    return "–" if v is None or math.isnan(v) else fmt.format(v)


def _save_atomic(fig, path: Path) -> None:
    """The figure as a PNG at `path`, written atomically: never a half-written image."""
    buffer = io.BytesIO()
    try:
        fig.savefig(buffer, format="png")
    finally:
        plt.close(fig)
    write_bytes_atomic(path, buffer.getvalue())
