"""Fixtures shared by the test modules."""

from __future__ import annotations

import shutil
from pathlib import Path

import pytest

SPECS = Path(__file__).resolve().parents[1] / "specs"


@pytest.fixture(scope="module")
def spec_folder(tmp_path_factory) -> Path:
    """A folder holding copies of specs/affordances and specs/models, where a test writes variants of the
    specs (their imports resolve as in specs/)."""
    root = tmp_path_factory.mktemp("specs")
    shutil.copytree(SPECS / "affordances", root / "affordances")
    shutil.copytree(SPECS / "models", root / "models")
    return root
