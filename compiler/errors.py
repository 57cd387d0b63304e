"""The compiler's errors: every mistake in a spec or an affordance file is a located `CompileError` (the
classes live in leafwise/errors.py, below every layer); the hints that list the names that do exist, and
the spans and source text that messages quote."""

from __future__ import annotations

import difflib
import errno
import os
import stat
from pathlib import Path

from leafwise.errors import CompileError, LeafwiseError, ModelFileError, Span

__all__ = [
    "MAX_FILE_BYTES",
    "CompileError",
    "LeafwiseError",
    "Span",
    "closest",
    "model_file_error",
    "not_utf8",
    "names_hint",
    "part_span",
    "read_limited",
    "resolved",
    "symlink_loop",
    "written",
]

# A .task file or an affordance file: larger is refused, unread. The examples are below 5 kB; PyYAML and
# lark take about 15 s and 8 s on a 1 MB file, 4 s and 2 s at this limit.
MAX_FILE_BYTES = 256_000


def read_limited(path: str | os.PathLike, what: str, span: Span | None = None) -> str:
    """The UTF-8 text of the regular file `path` (a `what`: "task file", "affordance file"), at most
    MAX_FILE_BYTES: a device, a pipe or a larger file is a CompileError at `span`, checked before reading.
    A symbolic link loop is a CompileError at `span`; other OSErrors (FileNotFoundError,
    IsADirectoryError, ...) and UnicodeDecodeError pass to the caller."""
    try:
        info = os.stat(path)
    except OSError as err:
        if err.errno == errno.ELOOP:
            raise symlink_loop(path, what, span) from err
        raise
    if stat.S_ISDIR(info.st_mode):
        raise IsADirectoryError(21, "Is a directory", str(path))
    if not stat.S_ISREG(info.st_mode):
        raise CompileError(
            f"'{os.fspath(path)}' is not a regular file (a device, a pipe or a socket)",
            span,
            f"give the path of the {what} itself, saved on disk",
        )
    if info.st_size > MAX_FILE_BYTES:
        raise CompileError(_too_large(path, what, info.st_size), span, _LIMIT_HINT)
    with open(path, encoding="utf-8-sig", newline="") as file:  # a UTF-8 byte-order mark is not text
        text = file.read(MAX_FILE_BYTES + 1)  # a file that grew since: still bounded
    if len(text) > MAX_FILE_BYTES:
        raise CompileError(_too_large(path, what, None), span, _LIMIT_HINT)
    return text


def symlink_loop(path: str | os.PathLike, what: str, span: Span | None) -> CompileError:
    """The error of a path that is a symbolic link leading, through links, back to itself."""
    return CompileError(
        f"'{os.fspath(path)}' is a symbolic link loop",
        span,
        f"the link points back at itself (through other links): make it point at the {what}",
    )


def resolved(path: Path, what: str, span: Span | None) -> Path:
    """`path` made absolute, its symbolic links followed; a loop of links is a CompileError at `span`."""
    try:
        return Path(path).resolve()
    except RuntimeError as err:  # pathlib's "Symlink loop from ..." (Python 3.11; 3.13 raises OSError)
        raise symlink_loop(path, what, span) from err
    except OSError as err:
        if err.errno == errno.ELOOP:
            raise symlink_loop(path, what, span) from err
        raise


_LIMIT_HINT = f"the limit is {MAX_FILE_BYTES // 1000} kB; is this the file you meant?"


def _too_large(path, what: str, size: int | None) -> str:
    size_text = f" ({size / 1000:.0f} kB)" if size is not None else ""
    return f"{what} '{os.fspath(path)}' is too large{size_text}"


def not_utf8(path: str | os.PathLike, what: str) -> CompileError:
    """The located error of a `what` ("task file") that is not UTF-8: at its first byte that is not, the
    line shown with U+FFFD in its place."""
    with open(path, "rb") as file:
        data = file.read(MAX_FILE_BYTES + 1)
    try:
        data.decode("utf-8")
        start, bad = len(data), b""
    except UnicodeDecodeError as err:
        start, bad = err.start, data[err.start : err.end]
    line_start = data.rfind(b"\n", 0, start) + 1
    column = len(data[line_start:start].decode("utf-8", "replace")) + 1
    return CompileError(
        f"{what} '{os.fspath(path)}' is not UTF-8 text: byte {bad.hex() or '?'} cannot start a character",
        Span(os.fspath(path), data.count(b"\n", 0, start) + 1, column),
        f"save the {what} as UTF-8",
        source=data.decode("utf-8-sig", "replace"),
    )


def model_file_error(err: ModelFileError, fallback: Span | None) -> CompileError:
    """The located CompileError of a model file that did not load whole: at its element, or at `fallback`
    (the affordance file's `urdf:`) when the error is about the file as a whole."""
    span = err.span()
    return CompileError(err.message if span else str(err), span or fallback, err.hint)


def closest(name: str, candidates, n: int = 8) -> list[str]:
    """Candidates ordered by similarity to `name` (closest first), all of them when few (up to `n`: a
    handle's seven keys are all listed)."""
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
