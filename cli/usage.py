"""What every subcommand of `plan` shares: the exit codes, and the check of a spec argument."""

from __future__ import annotations

from pathlib import Path

from leafwise.errors import UsageError

EXIT_SOLVED, EXIT_UNSOLVED, EXIT_USAGE = 0, 1, 2
EXIT_INTERRUPTED = 130  # 128 + SIGINT, as a shell reports a command Ctrl-C stopped


def spec_path(text: str) -> Path:
    """The .task file given on the command line; a missing one raises a UsageError with a hint."""
    path = Path(text)
    if not path.is_file():
        raise UsageError(f"no such file: {text}", None, "give the path of a .task file, e.g. specs/door.task")
    return path
