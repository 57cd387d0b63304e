"""Pydantic validation errors on an affordance file, as one readable CompileError at the right line."""

from __future__ import annotations

import yaml

from ..errors import CompileError, Span, names_hint
from ..language import MAX_LENGTH
from .models import ContactSurface, Environment, Gripper, Handle, Object, Robot

KINDS = {"robot": Robot, "object": Object, "environment": Environment}
ENTRIES = {"grippers": Gripper, "handles": Handle, "contacts": ContactSurface}  # list field -> entry model
# number of items of a fixed-size value (of each point, for a polygon)
LENGTHS = {"pose": 7, "approach": 3, "mask": 6, "polygon": 3}
FIELD_HINTS = {
    "pose": "a pose is [x, y, z, qx, qy, qz, qw]: translation [m], then a unit quaternion",
    "approach": "approach is a non-zero direction [x, y, z] in the handle frame",
    "mask": "mask is 6 booleans: translation x y z, rotation x y z (false = free); a rigid grasp is all true",
    "polygon": "a polygon is >= 3 points [x, y, z] in the link frame: planar, convex, "
    "counter-clockwise seen from outside (the right-hand rule gives the outward normal)",
    "name": "names use letters, digits, '_' and '-', and start with a letter or '_'",
    "clearance": "a clearance is a distance [m] from 0 to 10000: how far the gripper stays at pregrasp",
    "offset": "an offset is a distance [m]: how far before the handle the gripper holds it",
    "urdf": "urdf: is the path of the model's URDF, relative to this file, or package://<package>/<path>",
    "srdf": "srdf: is the path of an .srdf file, relative to this file, or package://<package>/<path>",
    "frame": "frame: names a link or frame of the URDF",
    "link": "link: names a link of the URDF",
    "grippers": "grippers is a list of entries, each `- name: ...` with its frame: (or [] for none)",
    "handles": "handles is a list of entries, each `- name: ...` with its frame: (or [] for none)",
    "contacts": "contacts is a list of entries, each `- name: ...` with its link: and polygon: (or [])",
    "constraints": "constraints is a list of entries, each `- name: ...` with its type: and rows: (or [])",
    "contact_links": "contact_links is a list of link names, even of one: [tool0]",
    "rows": "rows is a list of one or more of x, y, z, rx, ry, rz, e.g. [z, rx, ry]",
    "relative_to": "relative_to: names a frame of the robot, or world",
}

FINITE_HINT = "write a finite number: .nan, .inf and numbers beyond 1.8e308 have no meaning here"


def closest_span(spans: dict[tuple, Span], key: tuple, path: str) -> Span:
    """The span of `key`, or of its closest written parent (the file's start if none)."""
    while key not in spans and key:
        key = key[:-1]
    return spans.get(key, Span(path, 1, 1))


def readable_error(error: dict, data, spans: dict, key_spans: dict, path: str) -> CompileError:
    """One readable CompileError, at the right line, for pydantic's `error`."""
    kind = error["loc"][0] if error["loc"] and error["loc"][0] in KINDS else None
    loc = tuple(error["loc"][1:] if kind else error["loc"])
    kind_error = _kind_error(error, data, spans, path)
    if kind_error is not None:
        return kind_error
    if error["type"] == "duplicate_name":
        loc = loc + (error["ctx"]["field"], error["ctx"]["index"], "name")
    message, hint = _describe(error, loc, data, kind)
    if error["type"] == "extra_forbidden":
        span = closest_span(key_spans, loc, path)
    elif error["type"] == "missing" and loc and isinstance(loc[-1], str):
        span = closest_span(spans, loc[:-1], path)
    else:
        span = closest_span(spans, loc, path)
    return CompileError(message, span, hint)


def _kind_error(error: dict, data, spans: dict, path: str) -> CompileError | None:
    kinds = list(KINDS)
    if error["type"] == "union_tag_not_found":
        hint = "kinds are: " + ", ".join(kinds)
        return CompileError("missing key 'kind'", closest_span(spans, (), path), hint)
    if error["type"] == "union_tag_invalid":
        tag = str(error["ctx"]["tag"])
        return CompileError(
            f"unknown kind '{tag}'", closest_span(spans, ("kind",), path), names_hint("kind", tag, kinds)
        )
    return None


def _describe(error: dict, loc: tuple, data, kind: str | None) -> tuple[str, str | None]:
    """Message and hint for an error at `loc` (discriminator tag removed) of the file's `data`."""
    kind_name = error["type"]
    names = [k for k in loc if isinstance(k, str)]
    key = names[-1] if names else "value"
    if kind_name == "extra_forbidden":
        owner_loc = loc[:-1]
        allowed = sorted(_model_at(kind, owner_loc).model_fields)
        return f"unknown key '{loc[-1]}' in {_where(data, kind, owner_loc)}", names_hint(
            "key", str(loc[-1]), allowed
        )
    if kind_name == "missing" and loc and isinstance(loc[-1], str):
        model = _model_at(kind, loc[:-1])
        required = [n for n, f in model.model_fields.items() if f.is_required()]
        return (
            f"missing key '{loc[-1]}' in {_where(data, kind, loc[:-1])}",
            "required keys are: " + ", ".join(required),
        )
    owner = _where(data, kind, _entry_loc(loc))
    if kind_name in ("missing", "too_long", "too_short") and key in LENGTHS:
        written = _value_at(data, loc[: loc.index(key) + (2 if key == "polygon" else 1)])
        count = len(written) if isinstance(written, list) else "?"
        what = "each point" if key == "polygon" else key
        return f"{what} of {owner} needs {LENGTHS[key]} numbers, got {count}", FIELD_HINTS.get(key)
    if kind_name == "literal_error":
        expected = [e.strip(" '") for e in error["ctx"]["expected"].replace(" or ", ", ").split(",")]
        given = str(error.get("input"))
        return f"unknown {key} '{given}' in {owner}", names_hint(f"{key} value", given, expected)
    if kind_name == "duplicate_name":
        return error["msg"], "grippers, handles and contacts of a file need distinct names"
    if kind_name in ("value_error", "polygon"):
        message = error["msg"].removeprefix("Value error, ")
        where = f"in {owner}" if key in message else f"in the {key} of {owner}"
        return f"{message} {where}", FIELD_HINTS.get(key)
    subject = owner if loc == _entry_loc(loc) else f"{key} of {owner}"
    if kind_name == "finite_number":  # a distance's hint says its range; what .inf means is said here
        hint = FINITE_HINT if key in ("clearance", "offset") else FIELD_HINTS.get(key, FINITE_HINT)
        return f"{subject}: {_phrase(error)}", hint
    return f"{subject}: {_phrase(error)}", FIELD_HINTS.get(key)


def _phrase(error: dict) -> str:
    """pydantic's message for `error`, reworded for an affordance file's author."""
    given = error.get("input")
    if isinstance(given, str):  # a number YAML left as text (`1e400`: no dot) is shown as written
        shown = given if error["type"] == "finite_number" else f"'{given}'"
    else:
        shown = yaml.safe_dump(given, default_flow_style=True).strip().removesuffix("...").strip()
    phrases = {
        "float_parsing": "should be a number",
        "float_type": "should be a number",
        "bool_number": "should be a number",
        "bool_parsing": "should be true or false",
        "bool_type": "should be true or false",
        "string_type": "should be a string",
        "tuple_type": "should be a list",
        "list_type": "should be a list",
        "model_type": "should be a mapping of keys",
        "dict_type": "should be a mapping of keys",
        "string_pattern_mismatch": "is not a name",
        "finite_number": "should be a finite number",
        "greater_than_equal": f"should be >= {error.get('ctx', {}).get('ge')}",
        "less_than_equal": f"should be at most {error.get('ctx', {}).get('le'):g} m (10 km)"
        if error.get("ctx", {}).get("le") == MAX_LENGTH
        else f"should be <= {error.get('ctx', {}).get('le')}",
    }
    if error["type"] == "too_short":
        least = error.get("ctx", {}).get("min_length")
        return f"should list at least {least} item{'s' if least != 1 else ''}, got {shown}"
    if error["type"] in phrases:
        return f"{phrases[error['type']]}, got {shown}"
    message = error["msg"].removeprefix("Value error, ")
    return message[:1].lower() + message[1:]


def _entry_loc(loc: tuple) -> tuple:
    return loc[:2] if len(loc) >= 2 and loc[0] in ENTRIES and isinstance(loc[1], int) else ()


def _model_at(kind: str | None, loc: tuple):
    entry = _entry_loc(loc)
    return ENTRIES[entry[0]] if entry else KINDS.get(kind, Robot)


def _where(data, kind: str | None, loc: tuple) -> str:
    """`gripper 'left'`, `robot 'ur5'`: the entry or file `loc` points into."""
    entry = _entry_loc(loc)
    if entry:
        label = entry[0][:-1]
        name = _value_at(data, entry + ("name",))
        return f"{label} '{name}'" if isinstance(name, str) else f"{label} #{entry[1] + 1}"
    name = data.get("name") if isinstance(data, dict) else None
    return f"{kind or 'file'} '{name}'" if isinstance(name, str) else (kind or "the file")


def _value_at(data, loc: tuple):
    for key in loc:
        try:
            data = data[key]
        except (KeyError, IndexError, TypeError):
            return None
    return data
