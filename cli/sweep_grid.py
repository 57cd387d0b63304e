"""The sweep's runs: the grid of transition probabilities × seeds, one run as a task, runs.csv to resume."""

from __future__ import annotations

import csv
import math
import os
import statistics
from dataclasses import dataclass, replace
from pathlib import Path

ADAPTIVE = "adaptive"  # the p_h_nh / p_nh_h of a run in adaptive mode (the spec's probabilities as priors)
WORKER_DIED = "worker died"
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
    def norm(text: str) -> str:
        return text if text == ADAPTIVE else label(float(text))

    return norm(row["p_h_nh"]), norm(row["p_nh_h"]), int(row["seed"])


# -- one run, in a worker process ---------------------------------------------------------------------------
_COMPILED: dict = {}  # spec path → CompiledTask, compiled once per worker process


def _compiled(spec: str):
    if spec not in _COMPILED:
        from leafwise.compiler.compile import compile_task

        _COMPILED[spec] = compile_task(spec, visuals=False)
    return _COMPILED[spec]


def run_task(task: RunTask) -> dict:
    """Plan `task` and return its row; an exception becomes the row's error, never escapes."""
    try:
        from leafwise.compiler.variants import with_kind_weights
        from leafwise.runtime.search.rrt import ConstrainedRRT as Planner

        compiled = _compiled(task.spec)
        if not task.adaptive:
            compiled = with_kind_weights(
                compiled,
                {
                    "release": task.p_h_nh,
                    "transfer": 1.0 - task.p_h_nh,
                    "grasp": task.p_nh_h,
                    "transit": 1.0 - task.p_nh_h,
                },
            )
        settings = replace(
            compiled.settings, seed=task.seed, time_limit=task.time_limit, adaptive=task.adaptive
        )
        result = Planner(compiled.problem, settings).solve()
        return task.row(result.stats, result.solved)
    except Exception as err:  # noqa: BLE001 -- a run's failure is data: recorded in its row
        return task.row(error=error_text(err))


def error_text(err: BaseException) -> str:
    text = err.format() if hasattr(err, "format") and callable(err.format) else str(err)
    return f"{type(err).__name__}: {text}" if text else type(err).__name__


# -- runs.csv -----------------------------------------------------------------------------------------------
class RunsFile:
    """DIR/runs.csv: rows appended and flushed as runs finish, the header once; read back to resume."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self._file = None
        self._writer = None

    def read(self) -> list[dict]:
        """The complete rows already written (a line cut by an interruption is dropped)."""
        if not self.path.is_file():
            return []
        with open(self.path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        return [
            r for r in rows if None not in r and all(r.get(c) is not None for c in COLUMNS) and _parses(r)
        ]

    def open(self) -> RunsFile:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._cut_partial_line()
        new = not self.path.is_file() or self.path.stat().st_size == 0
        self._file = open(self.path, "a", newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._file, fieldnames=COLUMNS, lineterminator="\n")
        if new:
            self._writer.writeheader()
            self._file.flush()
        return self

    def append(self, row: dict) -> None:
        self._writer.writerow(row)
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def _cut_partial_line(self) -> None:
        """Drop a last line written halfway (a process killed mid-write): the next row starts clean."""
        if not self.path.is_file():
            return
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            with open(self.path, "r+b") as f:
                f.truncate(data.rfind(b"\n") + 1)


def _parses(row: dict) -> bool:
    try:
        row_key(row)
    except ValueError:
        return False
    return row["solved"] in ("true", "false")


# -- per grid point ------------------------------------------------------------------------------------------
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
