"""Reading a plan: the JSON of a `leafwise.plan/3` file, its format checked (format.py)."""

from __future__ import annotations

import json
import re
import sys
from pathlib import Path

from leafwise.errors import PlanFileError, Span

from .format import HINT, PlanKeys, check_format

# an integer no float holds (beyond 1.8e308) is no number of a plan; past this many digits it is refused
# unread (Python refuses int() of 4300 digits)
MAX_INT_DIGITS = 320


class _TooLarge(ValueError):
    """An integer of the JSON text that no float holds, as written."""

    def __init__(self, written: str):
        super().__init__(written)
        self.written = written


def _integer(written: str) -> int:
    """json's `parse_int`: the integer, unless no float holds it (a configuration's value, a seed)."""
    if len(written) > MAX_INT_DIGITS or abs(value := int(written)) > sys.float_info.max:
        raise _TooLarge(written)
    return value


def _too_large(err: _TooLarge, text: str, path) -> PlanFileError:
    """The error of an integer too large, at the first place it is written outside a string."""
    digits = err.written.lstrip("-")
    shown = digits if len(digits) <= 12 else f"{digits[:6]}…{digits[-3:]}"
    found = re.search(rf"(?<![\w.\"]){re.escape(err.written)}(?![\w.])", text)
    span = None
    if found is not None:
        line = text.count("\n", 0, found.start()) + 1
        column = found.start() - (text.rfind("\n", 0, found.start()) + 1) + 1
        span = Span(str(path), line, column, line, column + len(err.written))
    return PlanFileError(
        f"{'' if span else f'{path}: '}integer {shown} ({len(digits)} digits) is too large for a number",
        span,
        "a plan's numbers are at most 1.8e308; " + HINT,
    )


def read_plan(path) -> PlanKeys:
    """The plan at `path`; PlanFileError when it is not JSON or neither `leafwise.plan/3` nor `/2`."""
    text = None
    try:
        text = Path(path).read_text(encoding="utf-8")
        data = json.loads(text, parse_int=_integer)
    except _TooLarge as err:
        raise _too_large(err, text, path) from err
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
