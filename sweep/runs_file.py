"""DIR/runs.csv, the sweep's record: one row per run, appended and flushed to disk as runs end, the header
once; read back, its complete rows say which runs a resumed sweep may skip."""

from __future__ import annotations

import csv
import os
from pathlib import Path

from leafwise.runtime.atomic import write_bytes_atomic

from .grid import COLUMNS, row_key


class RunsFile:
    """DIR/runs.csv: rows appended and flushed as runs finish, the header once; read back to resume."""

    def __init__(self, path: Path):
        self.path = Path(path)
        self._file = None
        self._writer = None

    def read(self) -> list[dict]:
        """The complete rows already written (a line cut by an interruption is dropped)."""
        if not self.path.is_file():
            return []
        with open(self.path, newline="", encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        return [
            r for r in rows if None not in r and all(r.get(c) is not None for c in COLUMNS) and _parses(r)
        ]

    def open(self) -> RunsFile:
        self.path.parent.mkdir(parents=True, exist_ok=True)
        self._cut_partial_line()
        new = not self.path.is_file() or self.path.stat().st_size == 0
        self._file = open(self.path, "a", newline="", encoding="utf-8")
        self._writer = csv.DictWriter(self._file, fieldnames=COLUMNS, lineterminator="\n")
        if new:
            self._writer.writeheader()
            self._file.flush()
        return self

    def append(self, row: dict) -> None:
        self._writer.writerow(row)
        self._file.flush()
        os.fsync(self._file.fileno())

    def close(self) -> None:
        if self._file is not None:
            self._file.close()
            self._file = None

    def _cut_partial_line(self) -> None:
        """Drop a last line written halfway (a process killed mid-write): the next row starts clean."""
        if not self.path.is_file():
            return
        data = self.path.read_bytes()
        if data and not data.endswith(b"\n"):
            write_bytes_atomic(self.path, data[: data.rfind(b"\n") + 1])


def _parses(row: dict) -> bool:
    try:
        row_key(row)
    except ValueError:
        return False
    return row["solved"] in ("true", "false")
