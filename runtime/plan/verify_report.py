"""The outcome of checking a plan: problems by kind, the first few of each in full, the rest counted."""

from __future__ import annotations

from dataclasses import dataclass, field

MAX_PER_KIND = 5  # problems listed per kind; the rest are counted


@dataclass(frozen=True)
class VerifyReport:
    """`ok` when no problem was found; `checked` counts what was looked at."""

    ok: bool
    problems: tuple[str, ...]
    checked: dict[str, int] = field(default_factory=dict)


class Problems:
    """Problems grouped by kind: the first MAX_PER_KIND of each in full, the rest counted."""

    def __init__(self):
        self.listed: list[str] = []
        self.counts: dict[str, int] = {}

    def add(self, kind: str, message: str) -> None:
        self.counts[kind] = self.counts.get(kind, 0) + 1
        if self.counts[kind] <= MAX_PER_KIND:
            self.listed.append(f"{kind}: {message}")

    def report(self, checked: dict[str, int]) -> VerifyReport:
        more = [f"{kind}: {n - MAX_PER_KIND} more" for kind, n in self.counts.items() if n > MAX_PER_KIND]
        return VerifyReport(not self.counts, tuple(self.listed + more), dict(checked))
