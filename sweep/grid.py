"""The sweep's runs: the grid of transition probabilities × seeds, one run as a RunTask, and its runs.csv row
(the columns are a file format: old runs.csv files resume, so they stay as they are)."""

from __future__ import annotations

from dataclasses import dataclass

ADAPTIVE = "adaptive"  # the p_h_nh / p_nh_h of a run in adaptive mode (the spec's probabilities as priors)
DEFAULT_VALUES = (0.125, 0.25, 0.375, 0.5, 0.625, 0.75, 0.875)
STATS = ("planning_time_s", "nodes", "iterations", "leaves", "e_distri", "e_foliation")
COLUMNS = ("spec", "p_h_nh", "p_nh_h", "seed", "time_limit_s", "solved", *STATS, "error")


def label(p: float | None) -> str:
    """How a probability is written in runs.csv: `0.125`, or `adaptive` for None."""
    return ADAPTIVE if p is None else f"{p:.6g}"


@dataclass(frozen=True)
class RunTask:
    """One planning run: the spec (absolute path), P(H→NH) and P(NH→H) (None: adaptive), a seed, a budget."""

    spec: str
    p_h_nh: float | None
    p_nh_h: float | None
    seed: int
    time_limit: float  # [s]

    @property
    def adaptive(self) -> bool:
        return self.p_h_nh is None

    @property
    def key(self) -> tuple[str, str, int]:
        return label(self.p_h_nh), label(self.p_nh_h), self.seed

    def row(self, stats: dict | None = None, solved: bool = False, error: str = "") -> dict:
        """The runs.csv row of this run: its statistics, or empty ones and the error that stopped it."""
        stats = stats or {}
        out = {
            "spec": self.spec,
            "p_h_nh": self.key[0],
            "p_nh_h": self.key[1],
            "seed": self.seed,
            "time_limit_s": f"{self.time_limit:g}",
            "solved": "true" if solved else "false",
        }
        out.update({name: stats.get(name, "") for name in STATS})
        out["error"] = " ".join(error.split())  # one line
        return out


def grid(spec: str, values, seeds: int, time_limit: float, adaptive: bool) -> list[RunTask]:
    """Every run of the sweep, seed by seed (an interrupted sweep has covered the grid evenly)."""
    tasks = []
    for seed in range(1, seeds + 1):
        tasks += [RunTask(spec, a, b, seed, time_limit) for a in values for b in values]
        if adaptive:
            tasks.append(RunTask(spec, None, None, seed, time_limit))
    return tasks


def row_key(row: dict) -> tuple[str, str, int]:
    """A runs.csv row's (p_h_nh, p_nh_h, seed), its probabilities written as label() writes them."""

    def norm(text: str) -> str:
        return text if text == ADAPTIVE else label(float(text))

    return norm(row["p_h_nh"]), norm(row["p_nh_h"]), int(row["seed"])
