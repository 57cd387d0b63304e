"""Atomic file writes, the one way leafwise writes a file: a temporary file in the same folder, flushed to
disk, then renamed over the target, so a reader sees the old file or the new one, never half of one.
The file gets ordinary permissions (0666 less the umask), not the temporary file's 0600."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path


def _umask() -> int:
    mask = os.umask(0)
    os.umask(mask)
    return mask


def write_bytes_atomic(path, data: bytes) -> None:
    """Write `data` to `path` atomically (its folder created if needed)."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes it 0600
        with os.fdopen(fd, "wb") as f:
            f.write(data)
            f.flush()
            os.fsync(f.fileno())
        os.replace(tmp, path)
    except BaseException:
        Path(tmp).unlink(missing_ok=True)
        raise


def write_text_atomic(path, text: str) -> None:
    """Write `text` to `path` atomically, UTF-8 with '\\n' line ends."""
    write_bytes_atomic(path, text.encode("utf-8"))
