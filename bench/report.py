"""Per-spec figures of runs (success, verified, min / median / max) and the text tables that show them."""

from __future__ import annotations

import statistics
from dataclasses import dataclass

from .runs import CRASHED, Run

SLOW_FACTOR = 3.0  # a solved run whose planning time is above 3 × the spec's median is listed as slow


@dataclass(frozen=True)
class Spread:
    """min, median (the mean of the two middle values for an even count) and max of `n` values."""

    min: float
    median: float
    max: float
    n: int


def spread(values) -> Spread | None:
    values = sorted(v for v in values if v is not None)
    if not values:
        return None
    return Spread(values[0], statistics.median(values), values[-1], len(values))


@dataclass(frozen=True)
class Summary:
    """The figures of one spec. Spreads are over every run that wrote a plan, solved or not."""

    name: str
    spec: str
    runs: tuple[Run, ...]

    @property
    def solved(self) -> int:
        return sum(r.solved for r in self.runs)

    @property
    def verified(self) -> int:
        return sum(bool(r.verified) for r in self.runs)

    @property
    def crashed(self) -> int:
        return sum(r.status == CRASHED for r in self.runs)

    def of(self, key: str, solved_only: bool = False) -> Spread | None:
        """The spread of a Run property or a plan stat (`planning_time_s`, `nodes`, ...)."""
        runs = [r for r in self.runs if r.status != CRASHED and (r.solved or not solved_only)]
        return spread(getattr(r, key) if hasattr(r, key) else r.stats.get(key) for r in runs)

    def to_look_at(self, slow_factor: float = SLOW_FACTOR) -> list[tuple[Run, str]]:
        """Runs that failed, crashed, did not verify, or were slow, with the reason."""
        median = self.of("planning_time_s", solved_only=True)
        out = []
        for r in self.runs:
            if not r.solved:
                out.append((r, r.status))
            elif r.verified is False:
                out.append((r, "not verified"))
            elif median and r.planning_time_s > slow_factor * median.median:
                out.append((r, f"slow (> {slow_factor:g} × median)"))
        return out


def _num(x: float | None, digits: int) -> str:
    if x is None:
        return "-"
    if digits == 0:
        return f"{x:.0f}" if float(x).is_integer() else f"{x:.1f}"
    return f"{x:.{digits}f}"


ROWS = (  # (label, key, digits, note)
    ("planning time [s]", "planning_time_s", 3, "stats.planning_time_s: the search alone"),
    ("nodes", "nodes", 0, "both trees, every state"),
    ("iterations", "iterations", 0, ""),
    ("wall - planning [s]", "overhead_time_s", 2, "process start, imports, compile (models, graph), write"),
    ("  of which shortcut [s]", "shortcut_time_s", 3, "path shortcutting after the search"),
    ("peak memory [MB]", "peak_rss_mb", 0, "maximum resident set size of the process"),
    ("cpu / wall", "cpu_share", 2, "about 1 when a run has a CPU to itself"),
)
CONTENDED = 0.9  # a median cpu / wall below this: the runs waited for a CPU, their times are inflated


def table(s: Summary, slow_factor: float = SLOW_FACTOR) -> str:
    """The spec's table: success, verified, then min / median / max of each figure."""
    n = len(s.runs)
    seeds = sorted(r.seed for r in s.runs)
    title = f"== {s.name} ({s.spec}): {n} runs" + (f", seeds {seeds[0]}-{seeds[-1]}" if seeds else "")
    lines = [
        title + " ==",
        f"success   {s.solved}/{n} ({100 * s.solved / max(n, 1):.0f} %)"
        + (f", {s.crashed} crashed" if s.crashed else ""),
        f"verified  {s.verified}/{s.solved} solved plans pass `plan verify`",
        f"{'':25}{'min':>9}{'median':>9}{'max':>9}",
    ]
    for label, key, digits, note in ROWS:
        sp = s.of(key)
        cells = [_num(getattr(sp, f, None) if sp else None, digits) for f in ("min", "median", "max")]
        lines.append(f"{label:25}" + "".join(f"{c:>9}" for c in cells) + (f"   {note}" if note else ""))
    if s.solved < n - s.crashed:
        solved = s.of("planning_time_s", solved_only=True)
        only = f"median planning time {solved.median:.3f} s" if solved else "none"
        lines.append(f"(spreads include unsolved runs at the time they gave up; solved runs only: {only})")
    share = s.of("cpu_share")
    if share and share.median < CONTENDED:
        lines.append(
            f"WARNING: the median run had {share.median:.0%} of a CPU: other processes competed "
            "for it, so these times are inflated and not comparable"
        )
    look = s.to_look_at(slow_factor)
    lines += ["runs to look at:" if look else "runs to look at: none"] + [_detail(r, why) for r, why in look]
    return "\n".join(lines)


def _detail(r: Run, why: str) -> str:
    st = r.stats
    if not st:
        return f"  seed {r.seed}: {why}: {r.error}"
    per_state = ", ".join(f"{k}: {v}" for k, v in (st.get("nodes_per_state") or {}).items())
    text = (
        f"  seed {r.seed}: {why}: planning {_num(r.planning_time_s, 3)} s, "
        f"{st.get('iterations')} iterations, "
        f"{st.get('nodes')} nodes ({per_state}), {st.get('leaves')} leaves, "
        f"{st.get('projection_failures')} projection / {st.get('extension_failures')} extension failures, "
        f"cpu / wall {r.cpu_share:.2f}"
    )
    return text + (f"; {r.error}" if r.error else "")


def overview(summaries: list[Summary]) -> str:
    """One line per spec: the figures to compare with targets."""
    head = (
        f"{'spec':22}{'solved':>8}{'verified':>10}{'median s':>10}{'min s':>8}{'max s':>8}"
        f"{'nodes med':>11}{'min':>6}{'max':>7}{'iter med':>10}{'wall-plan s':>13}"
    )
    lines = [head]
    for s in summaries:
        t, nodes, it, over = (s.of(k) for k in ("planning_time_s", "nodes", "iterations", "overhead_time_s"))
        lines.append(
            f"{s.name:22}{f'{s.solved}/{len(s.runs)}':>8}{f'{s.verified}/{s.solved}':>10}"
            f"{_num(t and t.median, 3):>10}{_num(t and t.min, 3):>8}{_num(t and t.max, 3):>8}"
            f"{_num(nodes and nodes.median, 0):>11}{_num(nodes and nodes.min, 0):>6}"
            f"{_num(nodes and nodes.max, 0):>7}{_num(it and it.median, 0):>10}"
            f"{_num(over and over.median, 2):>13}"
        )
    return "\n".join(lines)
