"""Reading a plan: the JSON of a `leafwise.plan/3` file, its format checked (format.py)."""

from __future__ import annotations

import json
from pathlib import Path

from leafwise.errors import PlanFileError, Span

from .format import HINT, PlanKeys, check_format


def read_plan(path) -> PlanKeys:
    """The plan at `path`; PlanFileError when it is not JSON or neither `leafwise.plan/3` nor `/2`."""
    try:
        data = json.loads(Path(path).read_text(encoding="utf-8"))
    except json.JSONDecodeError as err:  # located: the line and column JSON stopped at
        span = Span(str(path), err.lineno, err.colno)
        raise PlanFileError(f"not JSON: {err.msg[:1].lower()}{err.msg[1:]}", span, HINT) from err
    except RecursionError as err:
        raise PlanFileError(f"{path}: not a plan: JSON nested too deeply", None, HINT) from err
    except UnicodeDecodeError as err:
        raise PlanFileError(f"{path}: not a plan: not UTF-8 text (byte {err.start})", None, HINT) from err
    except OSError as err:
        raise PlanFileError(f"{path}: cannot read a plan: {err}", None, HINT) from err
    check_format(data, str(path))
    return data
