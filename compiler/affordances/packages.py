"""Where model files live: `package://` URIs resolved against share folders, other paths against a folder."""

from __future__ import annotations

import errno
import importlib.metadata
from pathlib import Path

from ..errors import names_hint

PACKAGE_SCHEME = "package://"
_LOOP_HINT = "the link points back at itself (through other links): make it point at the model file"


class UnresolvedPath(FileNotFoundError):
    """A path or `package://` URI that names no existing file; `hint` says what does exist."""

    def __init__(self, message: str, hint: str | None = None):
        super().__init__(message)
        self.message = message
        self.hint = hint


def share_dir() -> Path:
    """The `share` folder of example-robot-data's cmeel prefix (it ships no Python module in 6.0.0)."""
    distribution = importlib.metadata.distribution("example-robot-data")
    return Path(str(distribution.locate_file("cmeel.prefix/share")))


def package_dirs() -> list[str]:
    """Folders holding ROS-style packages, as pinocchio's `package_dirs` argument expects them."""
    return [str(share_dir())]


def resolve_path(text: str, base_dir: Path) -> Path:
    """The absolute path of the file `text` names: a `package://` URI or a path relative to `base_dir`."""
    if "\x00" in text:  # a YAML "\0" escape: the OS refuses such a path outright
        raise UnresolvedPath(f"the path {text!r} holds a NUL character", "retype the path")
    try:
        return _resolve_package(text) if text.startswith(PACKAGE_SCHEME) else _resolve_file(text, base_dir)
    except UnresolvedPath:
        raise
    except RuntimeError as err:  # pathlib's "Symlink loop from ..." (Python 3.11; 3.13 raises OSError)
        raise UnresolvedPath(f"the path '{text}' is a symbolic link loop", _LOOP_HINT) from err
    except OSError as err:  # a name longer than the file system allows: is_file passes ENAMETOOLONG on
        if err.errno == errno.ELOOP:
            raise UnresolvedPath(f"the path '{text}' is a symbolic link loop", _LOOP_HINT) from err
        raise UnresolvedPath(
            f"the path '{text}' cannot name a file: {err.strerror.lower()}", "check the path"
        ) from err


def _resolve_file(text: str, base_dir: Path) -> Path:
    path = Path(text).expanduser()
    if not path.is_absolute():
        path = Path(base_dir) / path
    path = path.resolve()
    if not path.is_file():
        hint = (
            "a relative path starts from the affordance file's folder; package://<package>/<path> also works"
        )
        raise UnresolvedPath(f"file '{text}' not found (looked for {path})", hint)
    return path


def _resolve_package(uri: str) -> Path:
    package, _, rest = uri[len(PACKAGE_SCHEME) :].partition("/")
    if not package or not rest:
        raise UnresolvedPath(f"'{uri}' is not of the form package://<package>/<path>")
    roots = [Path(d) for d in package_dirs()]
    for root in roots:
        if (root / package).is_dir():
            path = (root / package / rest).resolve()
            if path.is_file():
                return path
            raise UnresolvedPath(f"'{uri}' not found: no file {path}")
    known = sorted(
        p.name for root in roots if root.is_dir() for p in root.iterdir() if (p / "package.xml").is_file()
    )
    raise UnresolvedPath(f"package '{package}' not found", hint=names_hint("package", package, known))
