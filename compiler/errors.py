"""The compiler's errors: every mistake in a spec or an affordance file is a located `CompileError` (the
classes live in leafwise/errors.py, below every layer); the hints that list the names that do exist, and
the spans and source text that messages quote."""

from __future__ import annotations

import difflib

from leafwise.errors import CompileError, LeafwiseError, Span

__all__ = ["CompileError", "LeafwiseError", "Span", "closest", "names_hint", "part_span", "written"]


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


def written(text: str, span: Span) -> str:
    """The source text of a one-line `span` (a number as written: `400 deg`)."""
    line = text.splitlines()[span.line - 1]
    return (
        line[span.column - 1 : span.end_column - 1] if span.end_line == span.line else line[span.column - 1 :]
    )
