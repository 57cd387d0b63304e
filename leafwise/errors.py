"""The errors of every layer, below all of them (grammar, compiler, runtime and cli import this; it imports
nothing of leafwise).

```
LeafwiseError                  what leafwise raises on purpose
├── UserError                  a user's mistake: `path:line:col: error: ...`, the line, a caret, a hint; exit 2
│   ├── CompileError           in a .task file, an affordance file or a model it names
│   ├── UsageError             in a flag or a command line
│   └── PlanFileError          a file that is not a readable plan (`plan verify`)
└── RuntimeFault               the runtime was handed what it cannot work with; carries its evidence
    ├── ModelError             a model, a frame, a joint or a polygon the runtime cannot use
    │   └── ModelFileError     a model file (URDF) that does not load whole: the file, line, column
    ├── GraphError             a constraint graph that breaks its own rules
    └── SettingsError          a planner or solver setting out of its range
```

A `CompileWarning` (not an exception) is what compiles but is likely a mistake: `compile_task` returns it
with the task, the cli prints it, `leafwise: warning: path:line:col: ...`, and goes on.

Planning that fails is not an error (the planner returns an unsolved result); a projection that does not
converge is not one either, nor is one whose linear algebra breaks down (a NaN or infinity in a Jacobian):
`ConstraintSet.failure` says why (`ProjectionFailure`).
"""

from __future__ import annotations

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


class UserError(LeafwiseError):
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
        return _located(f"{self.span}: error: {self.message}", self.span, self.hint, self.source)

    def __str__(self) -> str:
        return self.format()


@dataclass(frozen=True)
class CompileWarning:
    """Something in a task or an affordance file that compiles but is likely a mistake (a handle whose
    approach points away from its object): printed as `leafwise: warning: path:line:col: message`, the
    source line, a caret and a hint; planning goes on."""

    message: str
    span: Span
    hint: str
    source: str | None = None  # the file's text when it is not on disk (tests)

    def format(self) -> str:
        return _located(f"leafwise: warning: {self.span}: {self.message}", self.span, self.hint, self.source)


def _located(head: str, span: Span, hint: str | None, source: str | None) -> str:
    """`head`, then the line `span` starts on with a caret under the span, then the hint."""
    lines = [head]
    text = _line_text(span, source)
    if text is not None:
        width = 1
        if span.end_line == span.line and span.end_column:
            width = max(1, span.end_column - span.column)
        text, column, width = _clipped(text, span.column, width)
        lines.append(f"  {text}".rstrip())
        lines.append("  " + " " * (column - 1) + "^" * width)
    if hint:
        lines.append(f"  hint: {hint}")
    return "\n".join(lines)


def _line_text(span: Span, source: str | None) -> str | None:
    if source is None:
        try:
            with open(span.path, encoding="utf-8-sig", newline="") as file:  # a BOM is not text
                source = file.read(MAX_SOURCE_CHARS)
        except (OSError, UnicodeDecodeError):
            return None
    all_lines = _lines(source, Path(span.path).suffix.lower() in (".yaml", ".yml")) or [""]
    if 1 <= span.line <= len(all_lines):
        return all_lines[span.line - 1].expandtabs(1).translate(_CONTROLS)
    return None


# a control character of the shown line (a NUL, an escape, a form feed) printed as one visible character,
# so the terminal shows the line as written and the caret stays under its column
_CONTROLS = {c: "\ufffd" for c in (*range(32), 127)}
MAX_SOURCE_CHARS = 1_000_000  # of a source file read back to show a line
SHOWN = 160  # characters shown around the caret of a source line longer than LONG
LONG = 200


def _lines(source: str, yaml: bool) -> list[str]:
    """The lines as the parser that gave the span counts them: lark counts "\n" only (a form feed or
    U+2028 is not a line break there); YAML also breaks at "\r", NEL, U+2028 and U+2029."""
    if yaml:
        for brk in ("\r\n", "\r", "\x85", "\u2028", "\u2029"):
            source = source.replace(brk, "\n")
    return [line.removesuffix("\r") for line in source.split("\n")]


def _clipped(text: str, column: int, width: int) -> tuple[str, int, int]:
    """A long line cut to SHOWN characters around the caret (`…` marks a cut), the caret moved with it."""
    if len(text) <= LONG:
        return text, column, width
    start = max(0, min(column - 1 - SHOWN // 2, len(text) - SHOWN))
    shown = text[start : start + SHOWN]
    head, tail = ("…" if start > 0 else ""), ("…" if start + SHOWN < len(text) else "")
    column = column - start + len(head)
    return head + shown + tail, column, max(1, min(width, SHOWN + len(head) - column + 1))


class CompileError(UserError):
    """A mistake in a .task file, an affordance file or a model it names."""


class UsageError(UserError):
    """A mistake in a flag or a command line (no source span: the message names the flag)."""


class PlanFileError(UserError):
    """A file that is not a readable plan of the current format."""


class RuntimeFault(LeafwiseError):
    """The runtime was handed something it cannot work with; the message carries the evidence."""


class ModelError(RuntimeFault, ValueError):
    """A model, frame, joint or polygon the runtime cannot use (an unknown name, a joint that cannot be
    locked, a degenerate support polygon)."""


class ModelFileError(ModelError):
    """A model file that does not load whole (missing, not XML, an element its parser dropped): the
    evidence is the file, the element's 1-based line and column (None: the file as a whole), the offending
    text's width and a hint; the compiler shows it as a located error."""

    def __init__(
        self,
        message: str,
        path: str,
        line: int | None,
        column: int | None,
        width: int | None = None,
        hint: str | None = None,
    ):
        where = f"{path}:{line}:{column}: " if line is not None else ""
        super().__init__(where + message)
        self.message, self.path, self.line, self.column = message, path, line, column
        self.width, self.hint = width, hint

    def span(self) -> Span | None:
        """The element's span (None when the error is about the file as a whole)."""
        if self.line is None:
            return None
        end = self.column + self.width if self.width else None
        return Span(self.path, self.line, self.column, self.line if end else None, end)


class UnknownName(ModelError, KeyError):
    """A frame or joint name the composite model does not have (pinocchio would answer `nframes`)."""

    def __init__(self, kind: str, name: str):
        super().__init__(f"no {kind} named {name!r} in the model")
        self.kind, self.name = kind, name

    def __str__(self) -> str:  # KeyError's own would quote the message
        return self.args[0]


class GraphError(RuntimeFault, ValueError):
    """A constraint graph that breaks its own rules (a waypoint state with two ways forward)."""


class SettingsError(RuntimeFault, ValueError):
    """A planner or solver setting out of its range (the CLI and the compiler check the user's first)."""


@dataclass(frozen=True)
class ProjectionFailure:
    """Why a projection gave up: `reason` (stalled, diverged, iterations, singular: a NaN or infinity in
    the error or the Jacobian, normal equations that cannot be factored, bounds: an explicit output
    outside its joint's bounds, leaf: a leaf value off its constraint), the worst constraint and its
    residual (infinity norm of its rows)."""

    reason: str
    constraint: str | None = None
    residual: float | None = None

    def __str__(self) -> str:
        if self.constraint is None:
            return self.reason
        if self.residual is None:  # an explicit output refused (bounds): no residual to give
            return f"{self.reason}: {self.constraint}"
        return f"{self.reason}: {self.constraint} off by {self.residual:.3g}"
