"""Parse `.task` text into the frozen tree of `syntax.py`, turning every mistake into a `CompileError`; the
checks that need no other file (units, ranges, repeats) are made here, against the tables of `language.py`."""

from __future__ import annotations

import functools
import math
import os
import re
from dataclasses import dataclass

import lark
from lark import Token, v_args
from lark.exceptions import UnexpectedInput, VisitError

from ..errors import CompileError, Span, names_hint, not_utf8, read_limited
from ..language import (
    ANGLE_UNITS,
    BLOCKS,
    EDGE_KINDS,
    JOINT_UNITS,
    LENGTH_UNITS,
    MAX_STATEMENTS,
    MAX_TILT,
    PLANNER,
    PROBABILITIES,
    SETTINGS,
)
from . import syntax as st
from .errors import syntax_error
from .values import Quantity, Values


@functools.cache
def task_parser() -> lark.Lark:
    """The LALR parser for `.task` files, built once (strictness is checked by the test suite)."""
    return lark.Lark.open_from_package(  # cache: lark keeps the built LALR tables in a temp file
        "leafwise.grammar", "task.lark", parser="lalr", propagate_positions=True, cache=True
    )


def parse_task(text: str, path: str) -> st.TaskFile:
    """The syntax tree of `text`, read from `path` (used in spans only)."""
    try:
        tree = task_parser().parse(text)
    except UnexpectedInput as err:
        raise syntax_error(err, task_parser(), text, path) from err
    try:
        return _ToSyntax(text, path).transform(tree)
    except VisitError as err:
        if isinstance(err.orig_exc, CompileError):
            raise err.orig_exc from None
        raise


def parse_file(path: str | os.PathLike) -> st.TaskFile:
    """The syntax tree of the `.task` file at `path`."""
    try:
        text = read_limited(path, "task file")
    except FileNotFoundError as err:
        raise CompileError(
            f"no such task file '{path}'", hint="check the path and the current directory"
        ) from err
    except IsADirectoryError as err:
        raise CompileError(
            f"'{path}' is a directory, not a task file", hint="give the path of a .task file"
        ) from err
    except UnicodeDecodeError as err:
        raise not_utf8(path, "task file") from err
    except OSError as err:
        raise CompileError(
            f"cannot read '{path}': {err.strerror}", hint="check the file's permissions"
        ) from err
    return parse_task(text, os.fspath(path))


# ---- from the parse tree to the syntax tree -----------------------------------------------------------


@dataclass(frozen=True)
class _Block:
    keyword: Token
    items: tuple
    span: Span


@v_args(meta=True)
class _ToSyntax(Values):
    """Builds `syntax` nodes bottom-up and checks what needs no other file (units, ranges, repeats)."""

    # -- scene and goal --

    def placed(self, meta, children) -> st.Placed:
        return st.Placed(self._name(children[0]), children[1], self._span(meta))

    def on_surface(self, meta, children) -> st.OnSurface:
        obj, surface, *rest = children
        spot = next((c for c in rest if isinstance(c, tuple)), (None, None, None))
        turn = next((c for c in rest if isinstance(c, st.Number | list)), None)
        yaw, yaw_within = turn if isinstance(turn, list) else (turn, None)
        any_yaw = next((c for c in rest if isinstance(c, Span)), None)
        x, y, within = spot
        return st.OnSurface(
            self._name(obj), self._name(surface), x, y, yaw, self._span(meta), within, any_yaw, yaw_within
        )

    def spot(self, meta, children) -> tuple:
        """(x, y, the radius of `within` or None)."""
        x, y = self._numbers(children[0], LENGTH_UNITS, "length", "x, y")
        return x, y, children[1] if len(children) > 1 else None

    def within(self, meta, children) -> st.Number:
        radius = self._number(children[0], LENGTH_UNITS, "length")
        if radius.value <= 0.0:
            raise self._error(
                "a goal region's radius must be more than 0",
                radius.span,
                "write e.g. `within 2 cm`, or leave `within` out for the spot itself",
            )
        return radius

    def any_yaw(self, meta, children) -> Span:
        return self._span(meta)

    def yaw_within(self, meta, children) -> list:
        """[the yaw, its tolerance] [rad]: a tolerance of half a turn or more is any yaw."""
        yaw, tolerance = (self._number(q, ANGLE_UNITS, "angle") for q in children)
        if not 0.0 < tolerance.value < math.pi:
            raise self._error(
                "a yaw tolerance is more than 0 and less than 180 deg",
                tolerance.span,
                "write e.g. `yaw 90 deg within 10 deg`, or `yaw any` for any way",
            )
        return [yaw, tolerance]

    def joint_value(self, meta, children) -> st.JointValue:
        quantity = children[1]
        value = self._number(quantity, JOINT_UNITS, "joint")
        unit = str(quantity.unit) if quantity.unit is not None else None
        kind = None if unit is None else "angle" if unit in ANGLE_UNITS else "length"
        return st.JointValue(self._name(children[0]), value, self._span(meta), kind)

    def robot_free(self, meta, children) -> st.RobotConfig:
        return st.RobotConfig(self._name(children[0]), None, self._span(meta))

    def robot_config(self, meta, children) -> st.RobotConfig:
        return st.RobotConfig(self._name(children[0]), self._name(children[1]), self._span(meta))

    def locked(self, meta, children) -> st.Locked:
        return st.Locked(self._name(children[0], wildcard=True), self._span(meta))

    def holding(self, meta, children) -> st.Holding:
        return st.Holding(self._name(children[0]), self._name(children[1]), self._span(meta))

    def bounded(self, meta, children) -> st.Bounded:
        lower, upper = self._numbers(children[1], JOINT_UNITS, "joint", "lower, upper")
        kinds = {"angle" if str(q.unit) in ANGLE_UNITS else "length" for q in children[1].items if q.unit}
        if len(kinds) > 1:
            raise self._error(
                "the two bounds of a joint are in units of different kinds",
                children[1].span,
                "write both as angles (deg, rad) for a revolute joint, or both as lengths (m, cm, mm)",
            )
        return st.Bounded(self._name(children[0]), lower, upper, self._span(meta), next(iter(kinds), None))

    # -- grasps, probabilities, planner --

    def allow(self, meta, children) -> st.GraspRule:
        return self._rule(True, meta, children)

    def forbid(self, meta, children) -> st.GraspRule:
        return self._rule(False, meta, children)

    def _rule(self, allow: bool, meta, children) -> st.GraspRule:
        gripper, handle = (self._name(token, wildcard=True) for token in children)
        return st.GraspRule(allow, gripper, handle, self._span(meta))

    def allow_rest(self, meta, children) -> st.RestRule:
        return self._rest_rule(True, meta, children)

    def forbid_rest(self, meta, children) -> st.RestRule:
        return self._rest_rule(False, meta, children)

    def _rest_rule(self, allow: bool, meta, children) -> st.RestRule:
        obj, surface = (self._name(token, wildcard=True) for token in children)
        return st.RestRule(allow, obj, surface, self._span(meta))

    def kind_probability(self, meta, children) -> st.Probability:
        kind, value = children
        if kind not in EDGE_KINDS:
            hint = names_hint("edge kind", kind, EDGE_KINDS) + '; or quote an edge\'s name: "<name>" 0.3'
            raise self._error(f"unknown edge kind '{kind}'", self._span(kind), hint)
        return st.Probability(str(kind), None, self._probability(value), self._span(meta))

    def edge_probability(self, meta, children) -> st.Probability:
        edge = self._string(children[0])
        if not edge.strip():
            raise self._error(
                "empty edge name", self._span(children[0]), 'quote an edge\'s name: "<name>" 0.3'
            )
        return st.Probability(None, edge, self._probability(children[1]), self._span(meta))

    def _probability(self, q: Quantity) -> st.Number:
        number = self._number(q, None, "a probability")
        if not 0.0 <= number.value <= 1.0:
            raise self._error(
                f"probability {q.text} is outside [0, 1]", q.span, "a probability is between 0 and 1"
            )
        return number

    def setting(self, meta, children) -> st.Setting:
        key, q = children
        if key not in SETTINGS:
            hint = names_hint("planner setting", key, SETTINGS)
            raise self._error(f"unknown planner setting '{key}'", self._span(key), hint)
        s = SETTINGS[key]
        number = self._number(q, s.units, "time" if s.units else str(key))
        if (
            (s.whole and not number.value.is_integer())
            or number.value < 0
            or (s.positive and number.value == 0)
        ):
            kind = f"a {'positive' if s.positive else 'non-negative'} {'whole ' if s.whole else ''}number"
            raise self._error(f"{key} must be {kind}, got {q.text}", q.span, f"write e.g. {s.example}")
        if s.bounds is not None and not s.bounds[0] <= number.value <= s.bounds[1]:
            low, high = s.bounds
            raise self._error(
                f"{key} must be from {low:g} to {high:g}, got {q.text}",
                q.span,
                f"{s.why}; write e.g. {s.example}",
            )
        if s.type is bool and number.value not in (0.0, 1.0):
            hint = f"{s.example} {s.note}"
            raise self._error(f"{key} is 0 or 1, got {q.text}", q.span, hint)
        return st.Setting(self._name(key), number, self._span(meta))

    # -- motion --

    def keep_upright(self, meta, children) -> st.KeepUpright:
        within = children[1] if len(children) > 1 else None
        return st.KeepUpright(self._name(children[0]), within, self._span(meta))

    def tilt(self, meta, children) -> st.Number:
        q = children[0]
        if q.unit is None:
            raise self._error("a tilt needs a unit", q.span, f"write an angle: within {q.text} deg (or rad)")
        number = self._number(q, ANGLE_UNITS, "angle")
        if not 0.0 <= number.value < math.radians(MAX_TILT):
            raise self._error(
                f"a tilt of {q.text} {q.unit} is not upright",
                q.span,
                f"write a tilt from 0 (exactly upright) to below {MAX_TILT:g} deg: within 10 deg",
            )
        return number

    # -- sections and the file --

    def import_item(self, meta, children) -> tuple:
        token, alias = children[0], (children[1] if len(children) > 1 else None)
        if alias is not None and "." in alias:
            raise self._error(
                f"a model's name cannot hold a '.': {alias}", self._span(alias), "write e.g. `as box_b`"
            )
        return token, (self._name(alias) if alias is not None else None)

    def imports(self, meta, children) -> list[st.Import]:
        aliases = {id(token): alias for token, alias in children}
        children = [token for token, _ in children]
        paths = {id(token): self._string(token) for token in children}
        for token in children:
            if not paths[id(token)].strip():
                raise self._error(
                    "empty import path", self._span(token), 'write e.g. import "affordances/ur5.yaml"'
                )
            if "\x00" in paths[id(token)]:  # no file has one: the OS refuses the path outright
                raise self._error(
                    "an import path cannot hold a NUL character", self._span(token), "retype the path"
                )
            if _URL.match(paths[id(token)]):
                raise self._error(
                    f"an import path names a file, not a URL: {paths[id(token)]}",
                    self._span(token),
                    "download the affordance file and import its path, relative to the task's folder",
                )
        return [st.Import(paths[id(token)], self._span(token), aliases[id(token)]) for token in children]

    def __default__(self, data, children, meta):
        """A block (its rule is named by its keyword, one of `BLOCKS`): keyword, statements and span."""
        if data not in BLOCKS:
            return super().__default__(data, children, meta)
        items = tuple(child for child in children if not isinstance(child, Token))
        if len(items) > MAX_STATEMENTS:  # each statement is resolved against the models: bounded work
            raise self._error(
                f"a '{data}' block holds at most {MAX_STATEMENTS} statements, this one {len(items)}",
                getattr(items[MAX_STATEMENTS], "span", self._span(meta)),
                "the examples need fewer than 50; is the file generated by mistake?",
            )
        return _Block(children[0], items, self._span(meta))

    def start(self, meta, children) -> st.TaskFile:
        imports = [item for child in children if isinstance(child, list) for item in child]
        blocks: dict[str, _Block] = {}
        for block in (child for child in children if isinstance(child, _Block)):
            first = blocks.setdefault(str(block.keyword), block)
            if first is not block:
                hint = f"the first '{block.keyword}' block is at line {first.span.line}; merge the two"
                raise self._error(f"'{block.keyword}' appears twice", self._span(block.keyword), hint)
        self._check_repeats(blocks)
        items = {keyword: block.items for keyword, block in blocks.items()}
        sections = tuple(st.Section(str(b.keyword), b.span) for b in blocks.values())
        statements = {field: items.get(keyword, ()) for keyword, field in BLOCKS.items()}
        return st.TaskFile(
            self.path,
            self.text,
            tuple(imports),
            sections=sections,
            warnings=tuple(self.warnings),
            **statements,
        )

    def _check_repeats(self, blocks: dict[str, _Block]) -> None:
        """A planner setting or a probability written twice is a mistake: which one would win?"""
        keyed = [(f"'{s.key.text}'", s) for s in blocks[PLANNER].items] if PLANNER in blocks else []
        if PROBABILITIES in blocks:
            keyed += [(f"'{p.kind}'" if p.kind else f'"{p.edge}"', p) for p in blocks[PROBABILITIES].items]
        seen: dict[str, Span] = {}
        for key, item in keyed:
            if key in seen:
                hint = f"it is first set at line {seen[key].line}; keep one"
                raise self._error(f"{key} is set twice", item.span, hint)
            seen[key] = item.span


_URL = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*://")  # http://, https://, file://, package://
