"""Load an affordance file: YAML with positions, validated, its URDF and SRDF found, its SRDF tags merged."""

from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path

import yaml
from pydantic import ValidationError

from ..errors import CompileError, Span, names_hint, not_utf8, read_limited
from .models import AFFORDANCE_ADAPTER, Environment, Object, Robot
from .packages import UnresolvedPath, resolve_path
from .srdf import read_srdf_tags
from .urdf_checks import check_urdf
from .validation import ENTRIES, closest_span, readable_error


@dataclass(frozen=True)
class LoadedAffordance:
    """A validated affordance file; `spans` maps a key path like ("grippers", 0, "frame") to its value."""

    affordance: Robot | Object | Environment
    path: Path
    urdf: Path  # absolute
    srdf: Path | None  # absolute
    spans: dict[tuple, Span] = field(default_factory=dict)
    key_spans: dict[tuple, Span] = field(default_factory=dict)  # where the key itself is written

    def span(self, *key) -> Span:
        """The span of `key`, or of its closest written parent (the file's start if none)."""
        return closest_span(self.spans, tuple(key), str(self.path))


def load_affordance(path: Path, span: Span | None = None) -> LoadedAffordance:
    """Load, validate and complete the affordance file `path`; `span` is the import that asked for it."""
    path = Path(path)
    text = _read(path, span)
    data, spans, key_spans = _compose(text, str(path))
    try:
        affordance = AFFORDANCE_ADAPTER.validate_python(data)
    except ValidationError as err:
        raise readable_error(err.errors()[0], data, spans, key_spans, str(path)) from err
    urdf = _resolve(affordance.urdf, path, spans, "urdf")
    check_urdf(urdf)
    srdf = _resolve(affordance.srdf, path, spans, "srdf") if affordance.srdf is not None else None
    if srdf is not None and srdf.suffix.lower() != ".srdf":  # pinocchio refuses it, blamed on no statement
        raise CompileError(
            f"'{affordance.srdf}' is not an SRDF file: its name does not end in .srdf",
            closest_span(spans, ("srdf",), str(path)),
            "srdf: names the model's semantic description (<name>.srdf), not its URDF (that is urdf:)",
        )
    if srdf is not None:
        affordance = _merge_srdf(affordance, srdf, spans)
    return LoadedAffordance(affordance, path.resolve(), urdf, srdf, spans, key_spans)


def _read(path: Path, span: Span | None) -> str:
    try:
        return read_limited(path, "affordance file", span)
    except FileNotFoundError as err:
        folder = path.parent
        if "\\" in str(path):  # a Windows path: a backslash is part of a file's name here
            hint = f"paths are written with /, on Windows too: {str(path).replace(chr(92), '/')}"
        elif folder.is_dir():
            names = sorted(p.name for p in folder.iterdir() if p.suffix in (".yaml", ".yml"))
            hint = names_hint("affordance file", path.name, names) + f" (in {folder})"
            hint = hint if names else f"folder {folder} holds no .yaml file"
        else:
            hint = f"folder {folder} does not exist"
        raise CompileError(f"affordance file '{path}' not found", span, hint) from err
    except IsADirectoryError as err:
        names = sorted(p.name for p in path.iterdir() if p.suffix in (".yaml", ".yml"))
        hint = f"import one of its files: {', '.join(names)}" if names else "it holds no .yaml file"
        raise CompileError(f"'{path}' is a folder, not an affordance file", span, hint) from err
    except UnicodeDecodeError as err:
        raise not_utf8(path, "affordance file") from err
    except OSError as err:
        raise CompileError(f"cannot read affordance file '{path}': {err}", span) from err


# ---- YAML with positions -------------------------------------------------------------------------


YAML_HINT = "an affordance file is YAML: `key: value` lines, lists as `- item` or [a, b], indented by spaces"
YAML_TAB_HINT = "YAML indents with spaces only: replace the tab by spaces"
MAX_DEPTH = 50  # nested mappings and lists; the deepest of specs/affordances is 5
# an integer beyond what a float holds (1.8e308) is no number of an affordance file; past this many
# characters it is refused unread (Python refuses int() of 4300 digits)
MAX_INT_CHARS = 320
_YAML_BREAKS = ("\r\n", "\r", "\x85", "\u2028", "\u2029")  # besides "\n", as YAML counts lines
_CONTROL_NAMES = {0: "NUL", 7: "BEL", 8: "BS", 11: "VT", 12: "FF", 27: "ESC", 127: "DEL"}


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader without aliases and with bounded nesting: each node is composed once, so
    composing and walking take the time of the text (no "billion laughs"), and recursion stays shallow."""

    def __init__(self, text: str, path: str):
        super().__init__(text)
        self.text, self.path, self.depth = text, path, 0

    def compose_node(self, parent, index):
        if self.check_event(yaml.AliasEvent):
            event = self.peek_event()
            raise CompileError(
                "YAML aliases (`*name`) are not allowed in an affordance file",
                self._mark(event.start_mark, event.end_mark),
                "write the value out where it is used (anchors, aliases and `<<` merges are refused)",
                self.text,
            )
        self.depth += 1
        try:
            if self.depth > MAX_DEPTH:
                raise self._too_deep(self.peek_event().start_mark)
            return super().compose_node(parent, index)
        finally:
            self.depth -= 1

    def fetch_flow_collection_start(self, TokenClass):  # noqa: N803 (PyYAML's name)
        """`[` or `{`: refused past MAX_DEPTH while scanning, not only while composing: PyYAML's scanner
        keeps each open bracket of a line's first 1024 characters as a possible key, in quadratic time."""
        if self.flow_level >= MAX_DEPTH:
            raise self._too_deep(self.get_mark())
        super().fetch_flow_collection_start(TokenClass)

    def _too_deep(self, mark) -> CompileError:
        return CompileError(
            f"YAML nested more than {MAX_DEPTH} levels deep",
            self._mark(mark, None),
            "an affordance file needs a few levels: kind, grippers, a gripper, its pose",
            self.text,
        )

    def construct_yaml_int(self, node):
        """PyYAML's integer, refused at its node when no float can hold it."""
        digits = node.value.lstrip("+-").replace("_", "")
        value = None if len(digits) > MAX_INT_CHARS else super().construct_yaml_int(node)
        if value is None or abs(value) > sys.float_info.max:
            shown = digits if len(digits) <= 12 else f"{digits[:6]}…{digits[-3:]}"
            raise CompileError(
                f"integer {shown} ({len(digits)} digits) is too large for a number",
                self._mark(node.start_mark, node.end_mark),
                "numbers are at most 1.8e308 (308 digits); lengths are in metres, at most 10 km",
                self.text,
            )
        return value

    def _mark(self, start, end) -> Span:
        if end is None or end.line != start.line:
            return Span(self.path, start.line + 1, start.column + 1)
        return Span(self.path, start.line + 1, start.column + 1, end.line + 1, end.column + 1)


_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)


def _compose(text: str, path: str) -> tuple[object, dict[tuple, Span], dict[tuple, Span]]:
    """The file's data and, for each key path, the span of its value and of its key."""
    try:
        loader = _Loader(text, path)
    except yaml.reader.ReaderError as err:  # a control character: PyYAML checks the text before reading
        raise _unprintable(err, text, path) from err
    try:
        node = loader.get_single_node()
        data = loader.construct_document(node) if node is not None else None
    except yaml.MarkedYAMLError as err:
        problem = f"{err.problem} ({err.context})" if err.context else str(err.problem)
        hint = YAML_TAB_HINT if "'\\t'" in problem else YAML_HINT
        raise CompileError(f"invalid YAML: {problem}", _mark_span(err, text, path), hint, text) from err
    finally:
        loader.dispose()
    spans: dict[tuple, Span] = {}
    key_spans: dict[tuple, Span] = {}
    if node is None or not isinstance(node, yaml.MappingNode):
        span = _span(node, path) if node is not None else Span(path, 1, 1)
        raise CompileError(
            "an affordance file is a mapping of keys (kind, name, urdf, ...)",
            span,
            source=text,
            hint="start with `kind: robot`, `kind: object` or `kind: environment`",
        )
    _walk(node, (), path, spans, key_spans)
    return data, spans, key_spans


def _unprintable(err: yaml.reader.ReaderError, text: str, path: str) -> CompileError:
    """The located error of a character YAML refuses (a NUL, a BEL, an escape), at its line and column."""
    before = text[: err.position]
    for brk in _YAML_BREAKS:
        before = before.replace(brk, "\n")
    line = before.count("\n") + 1
    column = len(before) - (before.rfind("\n") + 1) + 1
    code = err.character
    name = f" ({_CONTROL_NAMES[code]})" if code in _CONTROL_NAMES else ""
    return CompileError(
        f"invalid YAML: control character U+{code:04X}{name} in the text",
        Span(path, line, column, line, column + 1),
        "YAML allows no control character but tabs and line breaks: delete it (most editors do not show it)",
        text,
    )


def _mark_span(err: yaml.MarkedYAMLError, text: str, path: str) -> Span:
    """Where a YAML error is; one past the end of the last line when it is at the end of the file."""
    mark = err.problem_mark or err.context_mark
    if mark is None:
        return Span(path, 1, 1)
    lines = text.splitlines()
    if lines and mark.line >= len(lines):
        return Span(path, len(lines), len(lines[-1]) + 1)
    return Span(path, mark.line + 1, mark.column + 1)


def _walk(node: yaml.Node, key: tuple, path: str, spans: dict, key_spans: dict) -> None:
    spans[key] = _span(node, path)
    if isinstance(node, yaml.MappingNode):
        for key_node, value_node in node.value:
            if key_node.tag != _STR_TAG:
                raise _not_a_word(key_node, path)
            child = key + (key_node.value,)
            if child in key_spans:
                first = key_spans[child]
                raise CompileError(
                    f"key '{key_node.value}' is written twice",
                    _span(key_node, path),
                    f"it is first written at line {first.line}; keep one (YAML would keep the last silently)",
                )
            key_spans[child] = _span(key_node, path)
            _walk(value_node, child, path, spans, key_spans)
    elif isinstance(node, yaml.SequenceNode):
        for index, item in enumerate(node.value):
            _walk(item, key + (index,), path, spans, key_spans)


_STR_TAG = "tag:yaml.org,2002:str"


def _not_a_word(key_node: yaml.Node, path: str) -> CompileError:
    """A key YAML reads as something else than text: `~` (null), `1`, `true`, a list or a mapping."""
    written = key_node.value if isinstance(key_node, yaml.ScalarNode) else None
    what = {"null": "null", "int": "a number", "float": "a number", "bool": "a boolean"}.get(
        key_node.tag.rsplit(":", 1)[-1], "not a word"
    )
    shown = f"key '{written}'" if written is not None else "a key"
    return CompileError(
        f"{shown} is {what}, not a key name",
        _span(key_node, path),
        "keys are words: kind, name, urdf, grippers, handles, contacts ... (`~`, numbers, true and false are "
        "values)",
    )


def _span(node: yaml.Node, path: str) -> Span:
    start, end = node.start_mark, node.end_mark
    return Span(path, start.line + 1, start.column + 1, end.line + 1, end.column + 1)


# ---- URDF, SRDF ----------------------------------------------------------------------------------


def _resolve(text: str, path: Path, spans: dict[tuple, Span], key: str) -> Path:
    try:
        return resolve_path(text, path.parent)
    except UnresolvedPath as err:
        raise CompileError(err.message, closest_span(spans, (key,), str(path)), err.hint) from err


def _merge_srdf(affordance, srdf: Path, spans: dict[tuple, Span]):
    """Add the SRDF's tags the YAML does not define (the YAML wins on a name clash); record their spans."""
    tags = read_srdf_tags(srdf)
    taken = {e.name for f in ENTRIES for e in getattr(affordance, f, ())}
    update = {}
    for list_field in ENTRIES:
        if list_field not in type(affordance).model_fields:
            continue
        own = list(getattr(affordance, list_field))
        for index, entry in enumerate(getattr(tags, list_field)):
            if entry.name in taken:
                continue
            taken.add(entry.name)
            for key, span in tags.spans.items():
                if key[:2] == (list_field, index):
                    spans[(list_field, len(own)) + key[2:]] = span
            own.append(entry)
        update[list_field] = tuple(own)
    try:
        return type(affordance).model_validate({**affordance.model_dump(), **update})
    except ValidationError as err:  # e.g. an SRDF name the YAML uses for another kind of entry
        raise CompileError(f"merging {srdf.name}: {err.errors()[0]['msg']}", spans.get(("srdf",))) from err


# ---- names against the URDF ----------------------------------------------------------------------


def check_names(loaded: LoadedAffordance, model, prefix: str = "") -> None:
    """Raise a CompileError at the YAML if a frame or link `loaded` names is not in the pinocchio `model`."""
    import pinocchio

    frames = [f.name[len(prefix) :] for f in model.frames if f.name.startswith(prefix)]
    links = [
        f.name[len(prefix) :] for f in model.frames if f.name.startswith(prefix) and f.type == pinocchio.BODY
    ]
    affordance = loaded.affordance
    for index, gripper in enumerate(getattr(affordance, "grippers", ())):
        _check(
            loaded, gripper.frame, frames, "frame", ("grippers", index, "frame"), f"gripper '{gripper.name}'"
        )
        for j, link in enumerate(gripper.contact_links):
            key = ("grippers", index, "contact_links", j)
            _check(loaded, link, links, "link", key, f"gripper '{gripper.name}'")
    for index, handle in enumerate(getattr(affordance, "handles", ())):
        _check(loaded, handle.frame, frames, "frame", ("handles", index, "frame"), f"handle '{handle.name}'")
    for index, contact in enumerate(affordance.contacts):
        _check(loaded, contact.link, links, "link", ("contacts", index, "link"), f"contact '{contact.name}'")
    for which in ("disable", "check"):
        for index, pair in enumerate(getattr(affordance.collisions, which)):
            for j, link in enumerate(pair):
                key = ("collisions", which, index, j)
                _check(loaded, link, links, "link", key, f"collisions.{which}")


def _check(
    loaded: LoadedAffordance, name: str, existing: list[str], kind: str, key: tuple, owner: str
) -> None:
    if name not in existing:
        message = f"unknown {kind} '{name}' in {owner}: {loaded.urdf.name} has no such {kind}"
        raise CompileError(message, loaded.span(*key), names_hint(kind, name, existing))
