"""User-facing errors: every mistake in a spec, an affordance file or a flag is a located `CompileError`."""

from __future__ import annotations

import difflib
from dataclasses import dataclass
from pathlib import Path


@dataclass(frozen=True)
class Span:
    """A region of a source file; lines and columns start at 1, `end_*` is exclusive."""

    path: str
    line: int
    column: int
    end_line: int | None = None
    end_column: int | None = None

    def __str__(self) -> str:
        return f"{self.path}:{self.line}:{self.column}"


class LeafwiseError(Exception):
    """Root of every exception leafwise raises on purpose."""


class CompileError(LeafwiseError):
    """A user's mistake: printed as `path:line:col: error: message`, the source line, a caret, a hint."""

    def __init__(
        self, message: str, span: Span | None = None, hint: str | None = None, source: str | None = None
    ):
        super().__init__(message)
        self.message = message
        self.span = span
        self.hint = hint
        self.source = source  # the file's text when it is not on disk (tests, stdin)

    def format(self) -> str:
        if self.span is None:
            head = f"leafwise: error: {self.message}"
            return head + (f"\n  hint: {self.hint}" if self.hint else "")
        lines = [f"{self.span}: error: {self.message}"]
        text = self._line_text()
        if text is not None:
            width = 1
            if self.span.end_line == self.span.line and self.span.end_column:
                width = max(1, self.span.end_column - self.span.column)
            lines.append(f"  {text}".rstrip())
            lines.append("  " + " " * (self.span.column - 1) + "^" * width)
        if self.hint:
            lines.append(f"  hint: {self.hint}")
        return "\n".join(lines)

    def _line_text(self) -> str | None:
        source = self.source
        if source is None:
            try:
                source = Path(self.span.path).read_text(encoding="utf-8")
            except (OSError, UnicodeDecodeError):
                return None
        all_lines = source.splitlines() or [""]  # an empty file still shows a caret at 1:1
        if 1 <= self.span.line <= len(all_lines):
            return all_lines[self.span.line - 1].expandtabs(1)
        return None

    def __str__(self) -> str:
        return self.format()


def closest(name: str, candidates, n: int = 6) -> list[str]:
    """Candidates ordered by similarity to `name` (closest first), all of them when few."""
    candidates = list(dict.fromkeys(candidates))
    if not candidates:
        return []
    close = difflib.get_close_matches(name, candidates, n=len(candidates), cutoff=0.0)
    return close[:n]


def names_hint(kind: str, name: str, candidates) -> str:
    """A hint listing the names that do exist, closest to `name` first."""
    options = closest(name, candidates)
    if not options:
        return f"no {kind} is defined"
    more = len(set(candidates)) - len(options)
    tail = f" (and {more} more)" if more > 0 else ""
    return f"{kind}s are: " + ", ".join(options) + tail


def part_span(name, index: int) -> Span:
    """The span of part `index` of a dotted `syntax.Name` written on one line (`ur6` in `ur6.elbow_joint`)."""
    span = name.span
    start = span.column + sum(len(part) + 1 for part in name.parts[:index])
    return Span(span.path, span.line, start, span.line, start + len(name.parts[index]))
