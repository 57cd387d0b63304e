"""A sweep's definition (SweepConfig: the spec, the grid's values, the seeds, the budget, where it runs and
writes), and whether the runs.csv already in its folder belongs to the same experiment."""

from __future__ import annotations

import math
from dataclasses import dataclass
from pathlib import Path

from leafwise.errors import UsageError

from .grid import RunTask, grid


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

    def tasks(self) -> list[RunTask]:
        return grid(str(self.spec.resolve()), self.values, self.seeds, self.time_limit, self.adaptive)


def check_resumable(rows: list[dict], cfg: SweepConfig) -> None:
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
