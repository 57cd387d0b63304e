"""What is wrong with a plan file's shape, found without the task: the keys `plan export` reads and `plan
verify` walks, of the right kinds and sizes, every number finite (as verify's `finite` check), times from 0
that never run backwards and segments that start where the previous one ended (as verify's `timing` check).
The first problem, named by its place in the JSON (`segments[2].times[5]`), or None."""

from __future__ import annotations

from numbers import Real

from leafwise.runtime.plan.format import FORMAT, TIME_TOL
from leafwise.runtime.plan.verify_task import non_finite


class _Bad(Exception):
    """A problem found: its message."""


def plan_problem(data: dict) -> str | None:
    """The first problem of the plan `data`'s shape (read_plan's: its format already checked), or None."""
    try:
        _check(data)
    except _Bad as bad:
        return str(bad)
    return None


def _check(data: dict) -> None:
    bad = non_finite(data)
    if bad:
        more = f" (and {len(bad) - 1} more)" if len(bad) > 1 else ""
        raise _Bad(f"{bad[0]}{more}: a plan's numbers are finite")
    timed = data.get("format") == FORMAT
    models = _of(_of(data.get("scene"), dict, "scene").get("models"), list, "scene.models")
    for i, model in enumerate(models):
        for key in ("name", "kind"):
            _of(_of(model, dict, f"scene.models[{i}]").get(key), str, f"scene.models[{i}].{key}")
    nq = nv = 0
    for i, joint in enumerate(_of(data.get("joints"), list, "joints")):
        joint = _of(joint, dict, f"joints[{i}]")
        nq += _count(joint.get("nq"), f"joints[{i}].nq")
        nv += _count(joint.get("nv"), f"joints[{i}].nv") if timed else 0
    last = None
    for i, seg in enumerate(_of(data.get("segments"), list, "segments")):
        where = f"segments[{i}]"
        seg = _of(seg, dict, where)
        if timed and "times" not in seg:
            raise _Bad(f"{where} has no times: a plan of {FORMAT} is timed, plan the task again")
        k = _rows(seg.get("configurations"), nq, f"{where}.configurations", "joints' nq")
        if timed:
            _rows(seg.get("velocities"), nv, f"{where}.velocities", "joints' nv", k)
            last = _times(seg.get("times"), k, where, last)


def _of(value, kind: type, where: str):
    if not isinstance(value, kind) or isinstance(value, bool):
        names = {dict: "an object", list: "a list", str: "a string"}
        found = "null or missing" if value is None else f"{type(value).__name__} {_short(value)}"
        raise _Bad(f"{where} is {found}, not {names.get(kind, kind.__name__)}")
    return value


def _count(value, where: str) -> int:
    if not isinstance(value, int) or isinstance(value, bool) or value < 0:
        raise _Bad(f"{where} is {_short(value)}, not a count (0 or more)")
    return value


def _number(value, where: str) -> float:
    if not isinstance(value, Real) or isinstance(value, bool):
        raise _Bad(f"{where} is {_short(value)}, not a number")
    return float(value)


def _rows(value, width: int, where: str, what: str, k: int | None = None) -> int:
    """A (k, width) list of lists of numbers (k given: exactly k rows); its number of rows."""
    rows = _of(value, list, where)
    if k is not None and len(rows) != k:
        raise _Bad(f"{where} has {len(rows)} rows, not {k} (one per configuration)")
    if not rows:
        raise _Bad(f"{where} is empty: a segment has at least one configuration")
    for j, row in enumerate(rows):
        row = _of(row, list, f"{where}[{j}]")
        if len(row) != width:
            raise _Bad(f"{where}[{j}] has {len(row)} numbers, not {width} (the sum of the {what})")
        for c, x in enumerate(row):
            _number(x, f"{where}[{j}][{c}]")
    return len(rows)


def _times(value, k: int, where: str, last: float | None) -> float:
    """A segment's times: k numbers from the previous segment's end (0 for the first), never decreasing;
    its last."""
    times = [_number(t, f"{where}.times[{j}]") for j, t in enumerate(_of(value, list, f"{where}.times"))]
    if len(times) != k:
        raise _Bad(f"{where}.times has {len(times)} numbers, not {k} (one per configuration)")
    start = 0.0 if last is None else last
    if abs(times[0] - start) > TIME_TOL:
        after = "the plan starts at 0 s" if last is None else f"the previous segment ended at {last:.9g} s"
        raise _Bad(f"{where}.times[0] is {times[0]:.9g} s, but {after}")
    for j in range(1, k):
        if times[j] < times[j - 1]:
            raise _Bad(
                f"{where}.times[{j}] is {times[j]:.9g} s, before times[{j - 1}] ({times[j - 1]:.9g} s): "
                "time runs backwards"
            )
    return times[-1]


def _short(value) -> str:
    text = repr(value)
    return text if len(text) <= 40 else text[:37] + "..."
