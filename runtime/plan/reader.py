"""Reading a plan: the JSON of a `leafwise.plan/3` file, its format checked (format.py)."""

from __future__ import annotations

import json
from pathlib import Path

from leafwise.errors import PlanFileError

from .format import HINT, PlanKeys, check_format


def read_plan(path) -> PlanKeys:
    """The plan at `path`; PlanFileError when it is not JSON or neither `leafwise.plan/3` nor `/2`."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except (OSError, UnicodeDecodeError, json.JSONDecodeError, RecursionError) as err:
        raise PlanFileError(f"{path}: cannot read a plan: {err}", None, HINT) from err
    check_format(data, str(path))
    return data
