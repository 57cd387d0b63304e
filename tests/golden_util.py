"""Compare a text with its golden file in tests/golden/; LEAFWISE_UPDATE_GOLDEN=1 rewrites it on purpose."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

GOLDEN = Path(__file__).parent / "golden"


def assert_golden(name: str, text: str) -> None:
    """`text` equals the file `tests/golden/<name>`; with LEAFWISE_UPDATE_GOLDEN=1 the file is (re)written."""
    path = GOLDEN / name
    text = text if text.endswith("\n") else text + "\n"
    if os.environ.get("LEAFWISE_UPDATE_GOLDEN") == "1":
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text, encoding="utf-8")
        return
    if not path.exists():
        pytest.fail(f"no golden file {path}; write it with LEAFWISE_UPDATE_GOLDEN=1 and review it")
    assert text == path.read_text(encoding="utf-8"), f"{path} differs (LEAFWISE_UPDATE_GOLDEN=1 rewrites it)"
