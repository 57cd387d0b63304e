"""Atomic file writes, the one way leafwise writes a file: a temporary file in the same folder, flushed to
disk, then renamed over the target, so a reader sees the old file or the new one, never half of one.
The file gets ordinary permissions (0666 less the umask), not the temporary file's 0600.

`write_bytes_atomic` and `write_text_atomic` write content at once; a `PendingFile` is for a writer that
streams into the temporary file itself (the Rerun recording) before `commit` moves it into place.

A target that exists and is neither a regular file nor a folder (`--out /dev/null`, a named pipe) is written
into, not renamed over: a rename would put a regular file in the device's place (as root, /dev/null itself).
"""

from __future__ import annotations

import os
import shutil
import stat
import tempfile
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def special(path) -> bool:
    """Whether `path` exists and is neither a regular file nor a folder (a device, a pipe, a socket)."""
    try:
        mode = os.stat(path).st_mode
    except (FileNotFoundError, NotADirectoryError):
        return False
    return not stat.S_ISREG(mode) and not stat.S_ISDIR(mode)


class PendingFile:
    """`temporary`: a new empty file beside `path` (whose folder must exist; in the temporary folder when
    `path` is special) with ordinary permissions; `commit()` renames it over `path` (copies it into a
    special one), `discard()` removes it."""

    def __init__(self, path):
        self.path = Path(path)
        folder = None if special(self.path) else self.path.parent
        fd, tmp = tempfile.mkstemp(prefix=f".{self.path.name}.", suffix=".tmp", dir=folder)
        os.close(fd)
        self.temporary = Path(tmp)
        try:
            os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it 0600
        except BaseException:
            self.discard()
            raise

    def commit(self) -> None:
        if special(self.path):
            with open(self.temporary, "rb") as source, open(self.path, "wb") as target:
                shutil.copyfileobj(source, target)
            self.discard()
            return
        os.replace(self.temporary, self.path)

    def discard(self) -> None:
        self.temporary.unlink(missing_ok=True)


def write_bytes_atomic(path, data: bytes) -> None:
    """Write `data` to `path` atomically (its folder created if needed)."""
    path = Path(path)
    if special(path):
        with open(path, "wb") as f:
            f.write(data)
        return
    path.parent.mkdir(parents=True, exist_ok=True)
    pending = PendingFile(path)
    try:
        with open(pending.temporary, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        pending.commit()
    except BaseException:
        pending.discard()
        raise


def write_text_atomic(path, text: str) -> None:
    """Write `text` to `path` atomically, UTF-8 with '\\n' line ends."""
    write_bytes_atomic(path, text.encode("utf-8"))
