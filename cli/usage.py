"""What every subcommand of `plan` shares: the exit codes, the checks of a spec argument, of a numeric
flag and of an output path (made before anything is compiled or planned, so a mistake loses no work)."""

from __future__ import annotations

import errno
import math
import os
import tempfile
from contextlib import contextmanager
from pathlib import Path
from urllib.parse import urlsplit

from leafwise.errors import UsageError
from leafwise.runtime.atomic import special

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
    try:
        if not path.exists() and not path.is_symlink():
            raise UsageError(f"no such file: {text}", None, hint)
        if path.is_symlink() and not path.exists():  # a link to nothing, or to itself round a loop
            loop = False
            try:
                os.stat(path)
            except OSError as err:
                loop = err.errno == errno.ELOOP
            problem = "a symbolic link loop" if loop else "a symbolic link to a missing file"
            raise UsageError(
                f"{text}: {problem}, not {what}", None, "make the link point at the file, or give it"
            )
        if path.is_dir():
            problem = "a directory"
        elif not path.is_file():
            problem = "a device, a pipe or a socket"
        elif path.stat().st_size == 0 and not empty_ok:
            problem = "an empty file"
        else:
            return path
    except OSError as err:  # a name too long, a loop of symbolic links
        raise UsageError(f"cannot read {_shown(text)}: {_strerror(err)}", None, hint) from err
    raise UsageError(f"{text}: {problem}, not {what}", None, hint)


def _shown(text) -> str:
    """A path as a message shows it: a long one cut to its first and last 30 characters."""
    text = str(text)
    return text if len(text) <= 80 else f"{text[:30]}...{text[-30:]}"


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
    """The file an output flag names, checked before any work: not a directory (nor a name ending in `/`),
    not the spec, a name the file system takes, its folder writable for real (a missing folder is created when
    the file is written, so its nearest existing ancestor must be a directory a file can be created in);
    `example`: a file name for the hint."""
    path = Path(text)
    hint = f"give {flag} the path of a file to write, e.g. {flag} {example}"
    if isinstance(text, str) and text.endswith(("/", os.sep)):
        hint = f"give {flag} the path of a file to write, e.g. {flag} {text}{example}"
        raise UsageError(f"{flag} {text} ends in '/': it names a folder, not a file", None, hint)
    _name_fits(flag, path, text, hint)
    try:
        if path.is_dir():
            hint = f"give {flag} the path of a file to write, e.g. {flag} {path / example}"
            raise UsageError(f"{flag} {text} is a directory, not a file", None, hint)
        if path.exists() and os.path.samefile(path, spec):
            raise UsageError(
                f"{flag} {text} is the spec itself: writing it would overwrite the task", None, hint
            )
        if not special(path):
            _writable_ancestor(flag, path.absolute().parent, text, hint)
    except OSError as err:  # a loop of symbolic links, a component that is not a folder, ...
        raise UsageError(f"{flag} {text}: {_strerror(err)}", None, hint) from err
    return path


def output_folder(flag: str, text: str | Path, example: str) -> Path:
    """The folder an output flag names (created when missing), checked like `output_path`'s file."""
    path = Path(text)
    hint = f"give {flag} a folder to write into, e.g. {flag} {example}"
    _name_fits(flag, path / "runs.csv", text, hint)
    try:
        if path.exists() and not path.is_dir():
            raise UsageError(f"{flag} {text} is a file, not a folder", None, hint)
        _writable_ancestor(flag, path.absolute(), text, hint)
    except OSError as err:
        raise UsageError(f"{flag} {text}: {_strerror(err)}", None, hint) from err
    return path


# what the atomic writer (runtime/atomic.py) adds to a file's name for its temporary file: `.NAME.XXXXXXXX.tmp`
TEMPORARY_EXTRA = len(".") + len(".") + 8 + len(".tmp")


def _name_fits(flag: str, path: Path, text, hint: str) -> None:
    """Every name along `path` within the file system's limit (PC_NAME_MAX bytes, the file's own less what
    its temporary file adds), and the whole path within PC_PATH_MAX: else the write would fail, after the work
    (`File name too long`)."""
    absolute = Path(os.path.abspath(path))
    folder = _nearest_existing(absolute.parent)
    name_max = _pathconf(folder, "PC_NAME_MAX", 255)
    path_max = _pathconf(folder, "PC_PATH_MAX", 4096)
    last = len(absolute.parts) - 1
    for i, part in enumerate(absolute.parts[1:], start=1):
        size = len(os.fsencode(part))
        limit = name_max - TEMPORARY_EXTRA if i == last else name_max
        if size > limit:
            what = "its file name" if i == last else f"the folder name {_shown(part)}"
            why = f" (less the {TEMPORARY_EXTRA} its temporary file adds)" if i == last else ""
            raise UsageError(
                f"{flag} {_shown(text)}: {what} is {size} bytes long, more than the {limit} this file "
                f"system allows{why}",
                None,
                hint,
            )
    if len(os.fsencode(str(absolute))) + TEMPORARY_EXTRA >= path_max:
        raise UsageError(
            f"{flag} {_shown(text)}: the path is longer than the {path_max} bytes this file system allows",
            None,
            hint,
        )


def _nearest_existing(folder: Path) -> Path:
    """`folder`, or its nearest ancestor that exists (a name too long to look up counts as missing)."""
    while folder != folder.parent:
        try:
            if folder.exists():
                return folder
        except OSError:
            pass
        folder = folder.parent
    return folder


def _pathconf(folder: Path, name: str, default: int) -> int:
    try:
        return os.pathconf(folder, name)
    except (OSError, ValueError):
        return default


def _writable_ancestor(flag: str, folder: Path, text, hint: str) -> None:
    """`folder`, or its nearest existing ancestor when it is missing, must be a directory one can create a
    file in: tried for real (a file made and removed), since os.access says yes to root everywhere, and a
    folder of /proc or /sys takes no file."""
    folder = _nearest_existing(folder)
    if not folder.is_dir():
        raise UsageError(f"{flag} {text}: {folder} is a file, not a folder", None, hint)
    if not os.access(folder, os.W_OK | os.X_OK):
        raise UsageError(f"{flag} {text}: cannot write into {folder} (permission denied)", None, hint)
    try:
        fd, probe = tempfile.mkstemp(prefix=".leafwise-probe.", suffix=".tmp", dir=folder)
    except OSError as err:
        raise UsageError(f"{flag} {text}: cannot write into {folder} ({_strerror(err)})", None, hint) from err
    os.close(fd)
    os.unlink(probe)


def _strerror(err: OSError) -> str:
    """An OSError's reason in a sentence's middle: `no such file or directory`."""
    text = err.strerror or str(err)
    return text[:1].lower() + text[1:]


@contextmanager
def writing(flag: str, path):
    """Around writing the output `flag` names: an OSError there (the disk full, the folder removed meanwhile)
    is one UsageError, `cannot write --out X: <why>`, not a traceback."""
    try:
        yield
    except OSError as err:
        raise UsageError(
            f"cannot write {flag} {path}: {_strerror(err)}",
            None,
            f"give {flag} a path in a folder you can write in, with room left",
        ) from err


DASK_SCHEMES = (
    "inproc",
    "tcp",
    "tls",
    "ucx",
    "ws",
    "wss",
)  # distributed.comm.registry's, when not importable
CLUSTER_HINT = "e.g. --cluster tcp://127.0.0.1:8786, the address `dask scheduler` prints"


def cluster_address(text: str) -> str:
    """A Dask scheduler's address, `scheme://host:port` of a scheme Dask knows and a port from 0 to 65535;
    else a UsageError (before anything is compiled: Dask's own is `ValueError: unknown address scheme`)."""
    scheme, sep, rest = text.partition("://")
    if not sep or not scheme or not rest:
        raise UsageError(f"--cluster wants a scheduler address, not {text!r}", None, CLUSTER_HINT)
    schemes = _dask_schemes()
    if scheme not in schemes:
        raise UsageError(
            f"--cluster {text}: {scheme}:// is not a scheme Dask connects with",
            None,
            f"Dask's schemes are {', '.join(f'{s}://' for s in schemes)}; {CLUSTER_HINT}",
        )
    if scheme == "inproc":
        raise UsageError(
            f"--cluster {text}: an inproc:// scheduler lives inside one process: no command reaches it",
            None,
            CLUSTER_HINT,
        )
    try:
        parts = urlsplit(f"//{rest}")
        host = parts.hostname
        parts.port  # noqa: B018 -- raises ValueError for a port beyond 65535 or not a number
    except ValueError as err:  # a port out of range or not a number
        raise UsageError(
            f"--cluster {text}: the port is not a number from 0 to 65535", None, CLUSTER_HINT
        ) from err
    if not host or parts.path not in ("", "/") or parts.query or parts.fragment:
        raise UsageError(f"--cluster {text}: not {scheme}://HOST:PORT", None, CLUSTER_HINT)
    return text


def _dask_schemes() -> tuple[str, ...]:
    try:
        from distributed.comm.registry import backends
    except ImportError:  # said when the cluster is used: dask[distributed] is not installed
        return DASK_SCHEMES
    return tuple(sorted(backends)) or DASK_SCHEMES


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
