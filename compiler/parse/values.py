"""The values of a `.task` file: numbers with their units applied, tuples of the right length, poses, names;
the part of the parse tree → syntax tree transformer that every statement shares."""

from __future__ import annotations

import math
import re
from dataclasses import dataclass

import lark
from lark import Token, v_args

from leafwise.errors import CompileWarning

from ..errors import CompileError, Span, names_hint
from ..language import ANGLE_UNITS, LENGTH_UNITS, MAX_LENGTH
from . import syntax as st

_FINITE_HINT = "a number is finite: at most about 1.8e308 once its unit is applied"
QUATERNION_MIN_NORM = 1e-9  # a quaternion is normalised; one shorter than this is written by mistake
_ESCAPE = re.compile(r"\\(.)")  # in a STRING: a backslash and the character it escapes
BARE_TURN = 2 * math.pi  # [rad] a bare angle beyond a full turn is most likely degrees written without `deg`


@dataclass(frozen=True)
class Quantity:
    """A number as written, its unit not applied yet."""

    value: float
    text: str
    unit: Token | None
    span: Span


@dataclass(frozen=True)
class QuantityTuple:
    items: tuple[Quantity, ...]
    span: Span


@v_args(meta=True)
class Values(lark.Transformer):
    """Names, numbers and poses as `syntax` nodes, checked (units, counts, ranges); `text` and `path` are
    the file's, for spans and messages."""

    def __init__(self, text: str, path: str):
        super().__init__()
        self.text = text
        self.path = path
        self.warnings: list[CompileWarning] = []  # what parses but is likely a mistake

    def _span(self, meta) -> Span:
        return Span(self.path, meta.line, meta.column, meta.end_line, meta.end_column)

    def _error(self, message: str, span: Span, hint: str | None = None) -> CompileError:
        return CompileError(message, span, hint, source=self.text)

    def _string(self, token: Token) -> str:
        """The text of a quoted STRING token: its only escapes are `\\"` and `\\\\` (a backslash before
        another character is an error at it, not dropped: `\\n` read as `n` loses what was meant)."""
        body = str(token)[1:-1]
        for found in _ESCAPE.finditer(body):
            if found.group(1) not in '"\\':
                span = self._span(token)
                column = span.column + 1 + found.start()
                raise self._error(
                    f"unknown escape '\\{found.group(1)}' in a string",
                    Span(span.path, span.line, column, span.line, column + 2),
                    'a string knows two escapes, \\" and \\\\; paths are written with /, on Windows too',
                )
        return _ESCAPE.sub(r"\1", body)

    def _name(self, token: Token, wildcard: bool = False) -> st.Name:
        span = self._span(token)
        if "*" in token and not wildcard:
            raise self._error(
                "'*' patterns are only allowed in grasp rules and `lock`", span, "write the full name"
            )
        return st.Name(tuple(token.split(".")), span)

    def _number(self, q: Quantity, units: dict[str, float] | None, what: str) -> st.Number:
        """`q` in SI units; `units` maps the units allowed here to their scale (None: no unit allowed)."""
        number = self._scaled(q, units, what)
        if what == "angle" and q.unit is None and abs(q.value) > BARE_TURN:
            turns = abs(q.value) / (2 * math.pi)
            self.warnings.append(
                CompileWarning(
                    f"the angle {q.text} has no unit: it is {q.text} rad ({turns:.1f} turns)",
                    q.span,
                    f"a bare angle is in radians; write {q.text} deg if degrees were meant",
                    self.text,
                )
            )
        if what == "length" and abs(number.value) > MAX_LENGTH:  # 1e308 m: nonsense collisions downstream
            raise self._error(
                f"a length of {q.text}{' ' + str(q.unit) if q.unit else ''} is beyond any workspace",
                q.span,
                f"positions and lengths are at most {MAX_LENGTH:g} m (10 km) in a task",
            )
        return number

    def _scaled(self, q: Quantity, units: dict[str, float] | None, what: str) -> st.Number:
        if q.unit is None:
            return st.Number(q.value, q.span)
        unit_span = self._span(q.unit)
        if units is None:
            raise self._error(f"{what} takes no unit", unit_span, f"write the bare number: {q.text}")
        if str(q.unit) not in units:
            hint = names_hint(f"{what} unit", str(q.unit), units)
            raise self._error(f"unknown {what} unit '{q.unit}'", unit_span, hint)
        value = q.value * units[str(q.unit)]
        if not math.isfinite(value):  # 1e308 min
            raise self._error(f"number {q.text} {q.unit} is too large", q.span, _FINITE_HINT)
        return st.Number(value, q.span)

    def _numbers(self, tup: QuantityTuple, units, what: str, labels: str) -> tuple[st.Number, ...]:
        count = len(labels.split(","))
        if len(tup.items) != count:
            message = f"expected {count} numbers ({labels}), got {len(tup.items)}"
            raise self._error(message, tup.span, f"write ({labels})")
        return tuple(self._number(q, units, what) for q in tup.items)

    # -- values --

    def quantity(self, meta, children) -> Quantity:
        number, unit = children[0], (children[1] if len(children) > 1 else None)
        value = float(number)
        if not math.isfinite(value):
            raise self._error(f"number {number} is too large", self._span(number), _FINITE_HINT)
        return Quantity(value, str(number), unit, self._span(meta))

    def unit(self, meta, children) -> Token:
        return children[0]

    def tuple(self, meta, children) -> QuantityTuple:
        return QuantityTuple(tuple(children), self._span(meta))

    def rpy(self, meta, children):
        return "rpy", self._numbers(children[0], ANGLE_UNITS, "angle", "roll, pitch, yaw")

    def quat(self, meta, children):
        quat = self._numbers(children[0], None, "a quaternion", "qx, qy, qz, qw")
        norm = math.hypot(*(q.value for q in quat))
        if norm < QUATERNION_MIN_NORM:  # (1e-200, 0, 0, 0) has no direction to normalise: not the identity
            shown = f" (its norm is {norm:.3g})" if norm else ""
            raise self._error(
                f"a quaternion cannot be zero{shown}", children[0].span, "use quat (0, 0, 0, 1) for none"
            )
        return "quat", quat

    def yaw(self, meta, children) -> st.Number:
        return self._number(children[0], ANGLE_UNITS, "angle")

    def pose(self, meta, children) -> st.Pose:
        xyz = self._numbers(children[0], LENGTH_UNITS, "length", "x, y, z")
        rotation = dict(children[1:])
        return st.Pose(xyz, rotation.get("rpy"), rotation.get("quat"), self._span(meta))
