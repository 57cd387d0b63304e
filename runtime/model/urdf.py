"""A URDF loaded by pinocchio with the parser's own lines kept off the terminal and checked: a parse that
reported an error, or a link left without the collision geometry its URDF declares, is a `ModelFileError`
naming the file and the element (its line and column, read from the XML with expat)."""

from __future__ import annotations

import os
import re
import sys
import tempfile
from collections.abc import Callable
from contextlib import contextmanager
from dataclasses import dataclass
from pathlib import Path
from xml.parsers import expat

import pinocchio as pin

from leafwise.errors import ModelFileError

_BRACKETED = re.compile(r"\[([^\]]*)\]")
_PARSER_LINE = re.compile(r"^(Error|Warning):\s*(.*)$")
_MISSING_MESH = re.compile(r"Mesh (\S+) could not be found")
JOINT_TYPES = ("revolute", "continuous", "prismatic", "fixed", "floating", "planar")
_XML_HINT = "a URDF is an XML file: <robot name=...> with <link> and <joint> elements"
_ELEMENT_WORDS = ("collision", "visual", "inertial", "origin", "geometry", "limit", "axis", "mass", "inertia")


@dataclass(frozen=True)
class Element:
    """An XML element as written: its tag, attributes, 1-based line and column, and its parent's index."""

    tag: str
    attributes: dict[str, str]
    line: int
    column: int
    parent: int | None


def elements(path: str) -> list[Element]:
    """Every element of the XML file `path` in document order; a ModelFileError where it is not XML."""
    out: list[Element] = []
    stack: list[int] = []
    parser = expat.ParserCreate()

    def start(tag, attributes):
        out.append(Element(tag, attributes, parser.CurrentLineNumber, parser.CurrentColumnNumber + 1,
                           stack[-1] if stack else None))  # fmt: skip
        stack.append(len(out) - 1)

    parser.StartElementHandler = start
    parser.EndElementHandler = lambda tag: stack.pop()
    try:
        with open(path, "rb") as file:
            parser.ParseFile(file)
    except expat.ExpatError as err:
        if err.code == expat.errors.codes[expat.errors.XML_ERROR_NO_ELEMENTS] and stack:
            open_ = out[stack[-1]]
            raise ModelFileError(
                f"not a valid URDF: the file ends before <{open_.tag}> (line {open_.line}) is closed",
                path,
                open_.line,
                open_.column,
                hint=f"close it with </{open_.tag}>",
            ) from err
        raise ModelFileError(
            f"not a valid URDF: {expat.ErrorString(err.code)}",
            path,
            err.lineno,
            err.offset + 1,
            hint=_XML_HINT,
        ) from err
    return out


@contextmanager
def captured_stderr():
    """What C++ code writes to file descriptor 2 inside the block, kept off the terminal: yields a list that
    holds the captured text once the block ends."""
    text: list[str] = []
    sys.stderr.flush()
    saved = os.dup(2)
    with tempfile.TemporaryFile() as sink:
        os.dup2(sink.fileno(), 2)
        try:
            yield text
        finally:
            os.dup2(saved, 2)
            os.close(saved)
            sink.seek(0)
            text.append(sink.read().decode("utf-8", "replace"))


def parser_errors(captured: str) -> list[str]:
    """The messages of urdfdom's `Error:` lines (its `at line N in <file>.cpp` continuations dropped),
    each once, in order."""
    found = []
    for line in captured.splitlines():
        match = _PARSER_LINE.match(line.strip())
        if match and match.group(1) == "Error" and match.group(2) not in found:
            found.append(match.group(2))
    return found


def load_checked(path: str, build: Callable[[], tuple], collision: int | None = None):
    """`build()` (a pinocchio URDF build of `path`) with the parser's lines captured; the geometry model at
    `collision` in its result (None: the kinematics alone) is checked against the collision elements the
    URDF declares per link. Raises ModelFileError for a missing file, a parse error or a lost geometry."""
    try:
        missing = None if Path(path).is_file() else "a directory" if Path(path).is_dir() else "no such file"
    except (OSError, ValueError) as err:  # a name too long for the file system, a NUL
        missing = str(err)
    if missing is not None:
        raise ModelFileError(f"cannot load the URDF: {missing}: {path}", path, None, None)
    with captured_stderr() as captured:
        try:
            result = build()
        except (ValueError, RuntimeError) as err:
            failure = err
        else:
            failure = None
    errors = parser_errors(captured[0])
    if errors or failure is not None:
        raise _located(path, errors, failure) from failure
    if collision is not None:
        _check_geometry(path, result[0], result[collision])
    return result


def _located(path: str, errors: list[str], failure: Exception | None) -> ModelFileError:
    """The error of a URDF whose parse failed: at the element its messages name, said by the innermost."""
    if os.path.getsize(path) == 0:
        return ModelFileError("an empty file, not a URDF", path, 1, 1, hint=_XML_HINT)
    tree = elements(path)  # a file that is not XML raises here, at expat's position
    missing = _missing_mesh(path, tree, failure)
    if missing is not None:
        return missing
    element, owner = _named_element(tree, errors)
    if element is None or not errors:
        return ModelFileError(
            f"not a valid URDF: {errors[0] if errors else failure}", path, 1, 1, hint=_XML_HINT
        )
    token = _token(errors)
    line, column, width = element.line, element.column, None
    if token:
        line, column, width = _token_position(path, element, token) or (line, column, width)
    what = f"<{element.tag}> of {owner.tag} {owner.attributes['name']!r}"
    if element is owner:
        what = f"<{element.tag}> {element.attributes['name']!r}"
    detail = errors[0][0].lower() + errors[0][1:]
    hint = _hint(element, token, errors[0])
    return ModelFileError(f"the URDF parser dropped {what}: {detail}", path, line, column, width, hint)


def _missing_mesh(path: str, tree: list[Element], failure: Exception | None) -> ModelFileError | None:
    """pinocchio's "Mesh <file> could not be found", at the <mesh> that names the file."""
    mesh = _MISSING_MESH.search(str(failure or ""))
    found = [e for e in tree if mesh and e.tag == "mesh" and e.attributes.get("filename") == mesh.group(1)]
    if not found:
        return None
    return ModelFileError(
        f"mesh file {mesh.group(1)!r} not found",
        path,
        found[0].line,
        found[0].column,
        hint="a mesh's filename is package://<package>/<path> or a path relative to the URDF's folder",
    )


def _hint(element: Element, token: str | None, message: str) -> str:
    """What the URDF parser expects of the element it dropped."""
    if element.tag == "joint" and "type" in message:
        return f"joint types are: {', '.join(JOINT_TYPES)}"
    if element.tag in ("collision", "visual") and not token:
        return f"a <{element.tag}> holds a <geometry>: <box size>, <cylinder>, <sphere radius> or <mesh filename>"
    return "pinocchio's URDF parser drops what it cannot read; numbers are finite decimals (no nan, inf)"


def _named_element(tree: list[Element], errors: list[str]) -> tuple[Element | None, Element | None]:
    """The element the parser's messages name and its link or joint: the `[name]` of a link or joint, then
    its child of the kind the message says (collision, inertial, origin ...), the one whose attributes hold
    the offending text."""
    token = _token(errors)
    for message in errors:
        lowered = message.lower()
        for name in _BRACKETED.findall(message):
            owners = [
                i
                for i, e in enumerate(tree)
                if e.tag in ("link", "joint") and e.attributes.get("name") == name
            ]
            if not owners:
                continue
            owner = owners[0]
            kinds = [w for w in _ELEMENT_WORDS if w in lowered]
            children = [i for i, e in enumerate(tree) if e.parent == owner and e.tag in kinds]
            if not children:
                return tree[owner], tree[owner]
            holding = [i for i in children if token and _holds(tree, i, token)]
            return tree[(holding or children)[0]], tree[owner]
    return None, None


def _holds(tree: list[Element], index: int, token: str) -> bool:
    """Whether element `index` or one under it has an attribute whose words include `token`."""
    inside = {index}
    for i in range(index, len(tree)):
        if i in inside or tree[i].parent in inside:
            inside.add(i)
            if any(token in v.split() for v in tree[i].attributes.values()):
                return True
    return False


def _token(errors: list[str]) -> str | None:
    """The offending text of the first message that quotes one (`component [nan]`, `mass [abc]`)."""
    for message in errors:
        if "for link" in message.lower() or "for joint" in message.lower():
            continue
        found = _BRACKETED.findall(message)
        if found and found[-1]:
            return found[-1]  # `joint [hinge] has no known type [spinning]`: the last is the offending text
    return None


def _token_position(path: str, element: Element, token: str) -> tuple[int, int, int] | None:
    """(line, column, width) of `token` as an attribute's word at or after `element`'s start, within a few
    lines (the element's own attributes or its children's)."""
    with open(path, encoding="utf-8", errors="replace") as file:
        lines = file.read().split("\n")
    for number in range(element.line, min(len(lines), element.line + 8) + 1):
        text = lines[number - 1]
        start = element.column - 1 if number == element.line else 0
        for match in re.finditer(rf'(?<=["\s]){re.escape(token)}(?=["\s])', text[start:]):
            return number, start + match.start() + 1, len(token)
    return None


def _check_geometry(path: str, model: pin.Model, geometry: pin.GeometryModel) -> None:
    """Every link keeps as many collision geometries as its URDF declares `<collision>` elements."""
    tree = elements(path)
    loaded: dict[str, int] = {}
    for g in geometry.geometryObjects:
        name = model.frames[g.parentFrame].name
        loaded[name] = loaded.get(name, 0) + 1
    for index, element in enumerate(tree):
        if element.tag != "link":
            continue
        name = element.attributes.get("name", "")
        declared = [e for e in tree if e.parent == index and e.tag == "collision"]
        if len(declared) > loaded.get(name, 0):
            lost = declared[loaded.get(name, 0)] if loaded.get(name, 0) else declared[0]
            raise ModelFileError(
                f"link {name!r} lost its collision geometry: {len(declared)} <collision> element(s) declared, "
                f"{loaded.get(name, 0)} loaded",
                path,
                lost.line,
                lost.column,
                hint="pinocchio's URDF parser drops a <collision> it cannot read: check its numbers and mesh",
            )
