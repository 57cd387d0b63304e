"""What every subcommand of `plan` shares: the exit codes, the checks of a spec argument, of a numeric
flag and of an output path (made before anything is compiled or planned, so a mistake loses no work)."""

from __future__ import annotations

import math
import os
from pathlib import Path

from leafwise.errors import UsageError

EXIT_SOLVED, EXIT_UNSOLVED, EXIT_USAGE = 0, 1, 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as a shell reports a command Ctrl-C stopped
EXIT_TERMINATED = 143  # 128 + SIGTERM


class Terminated(KeyboardInterrupt):
    """SIGTERM, raised by main's handler: an interruption like Ctrl-C (the same cleanup), exit 143."""


def interrupted_exit(err: KeyboardInterrupt) -> int:
    return EXIT_TERMINATED if isinstance(err, Terminated) else EXIT_INTERRUPTED


def input_file(text: str, what: str, hint: str, empty_ok: bool = False) -> Path:
    """The regular file `text` names (non-empty unless `empty_ok`); else a UsageError saying what it is."""
    path = Path(text)
    if not path.exists() and not path.is_symlink():
        raise UsageError(f"no such file: {text}", None, hint)
    if path.is_dir():
        problem = "a directory"
    elif not path.is_file():
        problem = "a device, a pipe or a socket"
    elif path.stat().st_size == 0 and not empty_ok:
        problem = "an empty file"
    else:
        return path
    raise UsageError(f"{text}: {problem}, not {what}", None, hint)


def spec_path(text: str) -> Path:
    """The .task file given on the command line; a missing one raises a UsageError with a hint."""
    hint = "give the path of a .task file, e.g. specs/door.task"
    return input_file(text, "a .task file", hint, empty_ok=True)  # the compiler says what an empty task lacks


def positive_seconds(flag: str, value: float | None, example: str) -> float | None:
    """A time limit: a finite number of seconds above 0 (nan, inf, 0 and below are mistakes)."""
    if value is not None and not (math.isfinite(value) and value > 0):
        raise UsageError(
            f"{flag} must be positive and finite (seconds), not {value:g}",
            None,
            f"e.g. {flag} {example}",
        )
    return value


def output_path(flag: str, text: str | Path, spec: Path, example: str) -> Path:
    """The file an output flag names, checked before any work: not a directory, not the spec, its folder
    writable (a missing folder is created when the file is written, so its nearest existing ancestor must be
    a writable directory); `example`: a file name for the hint."""
    path = Path(text)
    hint = f"give {flag} the path of a file to write, e.g. {flag} {example}"
    if path.is_dir():
        hint = f"give {flag} the path of a file to write, e.g. {flag} {path / example}"
        raise UsageError(f"{flag} {text} is a directory, not a file", None, hint)
    if path.exists() and os.path.samefile(path, spec):
        raise UsageError(f"{flag} {text} is the spec itself: writing it would overwrite the task", None, hint)
    _writable_ancestor(flag, path.absolute().parent, text, hint)
    return path


def output_folder(flag: str, text: str | Path, example: str) -> Path:
    """The folder an output flag names (created when missing), checked like `output_path`'s file."""
    path = Path(text)
    hint = f"give {flag} a folder to write into, e.g. {flag} {example}"
    if path.exists() and not path.is_dir():
        raise UsageError(f"{flag} {text} is a file, not a folder", None, hint)
    _writable_ancestor(flag, path.absolute(), text, hint)
    return path


def _writable_ancestor(flag: str, folder: Path, text, hint: str) -> None:
    """`folder`, or its nearest existing ancestor when it is missing, must be a directory one can write in."""
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise UsageError(f"{flag} {text}: {folder} is a file, not a folder", None, hint)
    if not os.access(folder, os.W_OK | os.X_OK):
        raise UsageError(f"{flag} {text}: cannot write into {folder} (permission denied)", None, hint)


def distinct_outputs(spec: Path, outputs: list[tuple[str, Path | None]]) -> None:
    """Two outputs naming the same file would write one over the other, and one naming the spec over it;
    `outputs`: (what, path) pairs, a path None when that output is off."""
    seen = {spec.resolve(): "the spec"}
    for what, path in outputs:
        if path is None:
            continue
        key = path.resolve()
        if key in seen:
            raise UsageError(
                f"{what} {path} is the same file as {seen[key]}: one would overwrite the other",
                None,
                "give each output its own file, e.g. --out p.plan.json --rrd p.rrd",
            )
        seen[key] = f"{what} {path}"
