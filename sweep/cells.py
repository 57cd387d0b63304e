"""The runs of each grid point summed up as a Cell (timeouts, errors, times, means of what they explored),
and the grid points ranked: fewest timeouts first, then the lowest median time to solve."""

from __future__ import annotations

import math
import statistics
from dataclasses import dataclass

from .grid import ADAPTIVE, row_key


@dataclass(frozen=True)
class Cell:
    """The runs of one grid point (or of the adaptive series): timeouts, and means over what they explored."""

    p_h_nh: str
    p_nh_h: str
    runs: int  # rows, errors included
    timeouts: int  # runs that found no plan within the time limit
    errors: int  # runs that stopped on an error (a worker died, an exception)
    mean_time: float  # [s] over solved runs
    median_time: float  # [s] over solved runs
    mean_nodes: float  # over runs without error
    mean_e_distri: float
    mean_e_foliation: float

    @property
    def timeout_rate(self) -> float:
        ran = self.runs - self.errors
        return self.timeouts / ran if ran else math.nan


def summarize(rows: list[dict]) -> dict[tuple[str, str], Cell]:
    """One Cell per (p_h_nh, p_nh_h) present in `rows`."""
    groups: dict[tuple[str, str], list[dict]] = {}
    for r in rows:
        groups.setdefault(row_key(r)[:2], []).append(r)
    return {k: _cell(k, g) for k, g in groups.items()}


def _cell(key: tuple[str, str], rows: list[dict]) -> Cell:
    ran = [r for r in rows if not r["error"]]
    times = [float(r["planning_time_s"]) for r in ran if r["solved"] == "true"]

    def mean(column: str, among=ran) -> float:
        values = [float(r[column]) for r in among if r[column] not in ("", None)]
        return statistics.fmean(values) if values else math.nan

    return Cell(
        key[0],
        key[1],
        len(rows),
        sum(r["solved"] != "true" for r in ran),
        len(rows) - len(ran),
        statistics.fmean(times) if times else math.nan,
        statistics.median(times) if times else math.nan,
        mean("nodes"),
        mean("e_distri"),
        mean("e_foliation"),
    )


def rank(c: Cell) -> tuple[float, float]:
    """Fewest timeouts first, then the lowest median time to solve; a point without data ranks last."""
    inf = math.inf
    return (
        inf if math.isnan(c.timeout_rate) else c.timeout_rate,
        inf if math.isnan(c.median_time) else c.median_time,
    )


def ranked(cells: dict) -> list[Cell]:
    """The grid points of `cells` (the adaptive series left out), best first."""
    return sorted((c for k, c in cells.items() if k != (ADAPTIVE, ADAPTIVE)), key=rank)


def best_point(cells: dict) -> Cell | None:
    """The grid point with the fewest timeouts, then the lowest median time (None: no grid run yet)."""
    fixed = ranked(cells)
    return fixed[0] if fixed else None
