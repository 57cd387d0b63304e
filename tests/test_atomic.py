"""Atomic writes (runtime/atomic.py): a regular target is replaced whole; a special one (`--out /dev/null`,
a named pipe) is written into and stays what it is (a rename over it had put a regular file in /dev/null's
place)."""

from __future__ import annotations

import os
import stat
import threading

from leafwise.runtime.atomic import PendingFile, write_text_atomic


def _read_fifo(path, into: list) -> threading.Thread:
    def read():
        with open(path, "rb") as f:
            into.append(f.read())

    thread = threading.Thread(target=read, daemon=True)
    thread.start()
    return thread


def test_a_regular_file_is_replaced_with_no_temporary_left(tmp_path):
    target = tmp_path / "plan.json"
    target.write_text("old", encoding="utf-8")
    write_text_atomic(target, "new")
    assert target.read_text(encoding="utf-8") == "new"
    assert [p.name for p in tmp_path.iterdir()] == ["plan.json"]


def test_a_named_pipe_is_written_into_and_stays_a_pipe(tmp_path):
    fifo = tmp_path / "out.fifo"
    os.mkfifo(fifo)
    got: list[bytes] = []
    reader = _read_fifo(fifo, got)
    write_text_atomic(fifo, "the plan")
    reader.join(timeout=10)
    assert got == [b"the plan"]
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
    assert [p.name for p in tmp_path.iterdir()] == ["out.fifo"]


def test_a_streamed_file_committed_into_a_pipe_leaves_no_temporary(tmp_path):
    fifo = tmp_path / "rec.fifo"
    os.mkfifo(fifo)
    pending = PendingFile(fifo)
    assert pending.temporary.parent != tmp_path  # not beside a special file
    pending.temporary.write_bytes(b"recording")
    got: list[bytes] = []
    reader = _read_fifo(fifo, got)
    pending.commit()
    reader.join(timeout=10)
    assert got == [b"recording"] and not pending.temporary.exists()
    assert stat.S_ISFIFO(os.stat(fifo).st_mode)
