"""Hypothesis strategies for the fuzz layer (tests/test_fuzz.py): `.task` files from the grammar itself
(hypothesis.extra.lark), affordance files from their JSON schema (docs/affordance.schema.json), and
byte-level and structured mutations of the real specs, affordance files, URDFs and plan files."""

from __future__ import annotations

import copy
import functools
import json
import math
from pathlib import Path

import lark
import yaml
from hypothesis import strategies as st
from hypothesis.extra.lark import from_lark

ROOT = Path(__file__).resolve().parents[1]
SPECS = ROOT / "specs"
PICK = (SPECS / "ur5_pick_place.task").read_text(encoding="utf-8")

# ---- the values a task or an affordance file is made of: valid ones and the edge cases ----------------

NAMES = [
    *("ur5", "box", "table", "door", "cabinet", "ur6", "x", "_", "*", "box.*", "*.gripper", "ur5.*_joint"),
    *("table.top", "box.bottom", "ur5.top", "ur5.gripper", "box.top", "door.handle", "door.hinge"),
    *("ur5.elbow_joint", "ur5.wrist_1_joint", "ur5.shoulder_lift_joint", "box.root_joint", "cabinet.slide"),
    *("transit", "grasp", "release", "seed", "time_limit", "iterations", "home", "free", "on", "at"),
    *("deg", "rad", "m", "cm", "mm", "km", "s", "ms", "scene", "goal", "import", "lock", "yaw", "quat"),
]
NUMBERS = [
    *("0", "1", "-1", "90", "-90", "0.5", ".5", "5.", "1e-3", "360", "1e308", "1e400", "-1e400", "1e-400"),
    *(
        "4.9e-324",
        "9" * 40,
        "0" * 30 + "1",
        "nan",
        "inf",
        "-inf",
        "NaN",
        "1e",
        "--1",
        "+0",
        "-0",
        "2147483648",
    ),
]
PATHS = [
    *("affordances/ur5.yaml", "affordances/box.yaml", "affordances/table.yaml", "affordances/door.yaml"),
    *("affordances/cabinet.yaml", "affordances/missing.yaml", "affordances", "models/box.urdf", "/dev/zero"),
    *("/dev/null", "", ".", "..", "/", "affordances/ur5.yaml\\n", "more/gen.yaml", "x" * 300, "\\u2028"),
]


def _spaced(values: list[str]) -> st.SearchStrategy[str]:
    """A token with a space before it (lark ignores it; generated tokens would otherwise run together),
    mostly from `values`, sometimes arbitrary text."""
    word = st.one_of(st.sampled_from(values), st.text(min_size=1, max_size=12))
    return st.tuples(st.sampled_from([" ", "  ", "\t"]), word).map("".join)


TERMINALS = {
    "NAME": _spaced(NAMES),
    "NUMBER": _spaced(NUMBERS),
    "STRING": st.sampled_from(PATHS).map(lambda p: f' "{p}"'),
    "_SEP": st.sampled_from(["\n", ";", "\n\n", "\n# a comment\n", "\r\n", "\n;\n", "\u2028\n", "\x0c\n"]),
    "COMMENT": st.just(" # c"),
    "WHITESPACE": st.just(" "),
}


def _grammar() -> lark.Lark:
    starts = ["start", "placed", "on_surface", "joint_value", "robot_free", "robot_config", "locked"]
    starts += ["allow", "forbid", "kind_probability", "edge_probability", "setting"]
    return lark.Lark(
        (ROOT / "grammar" / "task.lark").read_text(encoding="utf-8"), parser="lalr", start=starts
    )


GRAMMAR = _grammar()


def _terminals(start: str) -> set[str]:
    """The terminals a derivation from the rule `start` can use (from_lark refuses strategies for others)."""
    seen, todo, found = set(), [start], set()
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        for rule in GRAMMAR.rules:
            if rule.origin.name == name:
                for symbol in rule.expansion:
                    (found.add if symbol.is_term else todo.append)(symbol.name)
    return found | {"WHITESPACE", "COMMENT"}


@functools.cache
def from_grammar(start: str) -> st.SearchStrategy[str]:
    """Text derived from the grammar's rule `start`, its terminals drawn from TERMINALS (built once: a
    strategy's first validation walks the whole grammar)."""
    used = _terminals(start)
    return from_lark(GRAMMAR, start=start, explicit={k: v for k, v in TERMINALS.items() if k in used})


def _missing_pieces(text: str, data: st.DataObject) -> str:
    """`text` with, sometimes, a piece cut out or the end cut off (a statement without its value, a block
    without its brace)."""
    if not text or not data.draw(st.booleans()):
        return text
    a = data.draw(st.integers(0, len(text) - 1))
    b = data.draw(st.integers(a, min(len(text), a + 12)))
    return text[:a] + text[b:]


@st.composite
def whole_tasks(draw) -> str:
    """A `.task` file generated from the grammar's start rule, maybe with a piece missing."""
    return _missing_pieces(draw(from_grammar("start")), draw(st.data()))


SCENE_STATEMENTS = ["placed", "on_surface", "joint_value", "robot_free", "robot_config", "locked"]
BLOCK_STATEMENTS = {
    "grasps": ["allow", "forbid"],
    "probabilities": ["kind_probability", "edge_probability"],
    "planner": ["setting"],
}


@functools.cache
def _statements(starts: tuple[str, ...]) -> st.SearchStrategy[list[str]]:
    return st.lists(st.one_of([from_grammar(s) for s in starts]), max_size=3)


@st.composite
def pick_tasks(draw) -> str:
    """specs/ur5_pick_place.task with generated statements of the grammar added to its scene and goal
    blocks and new grasps, probabilities or planner blocks: names and numbers the resolver must check."""
    text = PICK
    for block in ("scene {\n", "goal {\n"):
        statements = draw(_statements(tuple(SCENE_STATEMENTS)))
        text = text.replace(block, block + "".join(f"    {s.strip()}\n" for s in statements), 1)
    for block, starts in BLOCK_STATEMENTS.items():
        lines = "".join(f"    {s.strip()}\n" for s in draw(_statements(tuple(starts))))
        if lines and block != "planner":
            text += f"\n{block} {{\n{lines}}}\n"
        elif lines:
            text = text.replace("planner {\n", "planner {\n" + lines)
    return _missing_pieces(text, draw(st.data()))


# ---- affordance files from their schema ---------------------------------------------------------------

SCHEMA = json.loads((ROOT / "docs" / "affordance.schema.json").read_text(encoding="utf-8"))
FRAMES = ["box", "table", "tool0", "wrist_3_link", "base_link", "door", "handle", "world", "boxx", ""]
BAD_NUMBERS = [math.nan, math.inf, -math.inf, 1e308, -1e308, 1e-320, 0.0, -0.0, 1e30]


def _number(schema: dict) -> st.SearchStrategy:
    finite = st.floats(-2, 2, allow_nan=False) if "minimum" not in schema else st.floats(0, 1)
    return st.one_of(finite, st.sampled_from(BAD_NUMBERS), st.integers(-3, 3))


def from_schema(schema: dict, defs: dict) -> st.SearchStrategy:
    """Values of the JSON schema `schema` (the subset pydantic writes: $ref, oneOf/anyOf, const, enum,
    objects, arrays with prefixItems, strings with a pattern, numbers), with the edge cases numbers have."""
    if "$ref" in schema:
        return from_schema(defs[schema["$ref"].rsplit("/", 1)[1]], defs)
    for key in ("oneOf", "anyOf"):
        if key in schema:
            return st.one_of([from_schema(s, defs) for s in schema[key]])
    if "const" in schema:
        return st.just(schema["const"])
    if "enum" in schema:
        return st.sampled_from(schema["enum"])
    kind = schema.get("type")
    if kind == "object":
        return _object(schema, defs)
    if kind == "array":
        if "prefixItems" in schema:
            return st.tuples(*[from_schema(s, defs) for s in schema["prefixItems"]]).map(list)
        item = from_schema(schema.get("items", {}), defs)
        return st.lists(item, min_size=schema.get("minItems", 0), max_size=min(schema.get("maxItems", 4), 4))
    if kind == "string":
        if "pattern" in schema:
            return st.one_of(
                st.from_regex(schema["pattern"], fullmatch=True).filter(lambda s: len(s) < 20),
                st.sampled_from(FRAMES),
            )
        return st.sampled_from(FRAMES)
    if kind in ("number", "integer"):
        return _number(schema)
    if kind == "boolean":
        return st.booleans()
    if kind == "null":
        return st.none()
    return st.one_of(st.none(), st.booleans(), st.sampled_from(FRAMES), _number({}))


def _object(schema: dict, defs: dict) -> st.SearchStrategy[dict]:
    required = set(schema.get("required", ()))
    properties = schema.get("properties", {})

    @st.composite
    def build(draw):
        out = {}
        for name, sub in properties.items():
            if name in required or draw(st.booleans()):
                out[name] = draw(from_schema(sub, defs))
        return out

    return build()


# real models by kind, so a generated file reaches the URDF and its names; the kinds' names replace the
# pick task's (a generated robot is `ur5`, an object `box`, an environment `table`)
URDFS = {
    "robot": "package://example-robot-data/robots/ur_description/urdf/ur5_gripper.urdf",
    "object": "../models/box.urdf",
    "environment": "../models/table.urdf",
}
PICK_NAMES = {"robot": "ur5", "object": "box", "environment": "table"}


@st.composite
def schema_affordances(draw) -> tuple[str, str]:
    """(kind, YAML text) of an affordance file drawn from the schema, its name and URDF made real."""
    data = draw(from_schema(SCHEMA, SCHEMA["$defs"]))
    kind = data["kind"]
    if draw(st.integers(0, 9)) > 0:
        data["urdf"], data["name"] = URDFS[kind], PICK_NAMES[kind]
        data.pop("srdf", None)
    return kind, yaml.safe_dump(data, sort_keys=False)


REAL_AFFORDANCES = {"robot": "ur5", "object": "box", "environment": "table"}
BAD_VALUES = [
    *BAD_NUMBERS,
    *(None, "", "x", "nan", ".inf", True, [], {}, [0, 0], [0] * 9, {"a": 1}, "../models/missing.urdf"),
    *("package://nothing/x.urdf", "/dev/zero", "../models", "x" * 500, -1, 2**70, [[[[]]]]),
]


def _leaves(data, path=()):
    """The key paths of `data`'s values (mappings and lists walked)."""
    yield path
    if isinstance(data, dict):
        for key, value in data.items():
            yield from _leaves(value, (*path, key))
    elif isinstance(data, list):
        for index, value in enumerate(data):
            yield from _leaves(value, (*path, index))


def _fresh(draw, values: list):
    """One of `values`, copied: a list or mapping put into a file's data is mutated by later draws, and the
    table itself must stay the same from case to case (Hypothesis replays a case from its draws)."""
    return copy.deepcopy(draw(st.sampled_from(values)))


def _drawn_place(draw, data) -> tuple[dict | list, str | int]:
    """A value of `data` drawn by its key path: (the mapping or list holding it, its key or index)."""
    path = draw(st.sampled_from([p for p in _leaves(data) if p]))
    parent = data
    for key in path[:-1]:
        parent = parent[key]
    return parent, path[-1]


@st.composite
def mutated_affordances(draw) -> tuple[str, str]:
    """(kind, YAML text) of a real affordance file with a value replaced, a key dropped or added."""
    kind = draw(st.sampled_from(sorted(REAL_AFFORDANCES)))
    data = yaml.safe_load(
        (SPECS / "affordances" / f"{REAL_AFFORDANCES[kind]}.yaml").read_text(encoding="utf-8")
    )
    for _ in range(draw(st.integers(1, 3))):
        parent, key = _drawn_place(draw, data)
        how = draw(st.sampled_from(["replace", "replace", "drop", "add"]))
        if how == "replace":
            parent[key] = _fresh(draw, BAD_VALUES)
        elif how == "drop":
            del parent[key]
        elif isinstance(parent, dict):
            parent[draw(st.sampled_from(["extra", "Name", "poses", "kind"]))] = _fresh(draw, BAD_VALUES)
        else:
            parent.append(_fresh(draw, BAD_VALUES))
    return kind, yaml.safe_dump(data, sort_keys=False)


# ---- bytes ----------------------------------------------------------------------------------------------

INSERTS = [
    *(b"nan", b"inf", b"1e400", b"-", b"{", b"}", b"(", b")", b'"', b"\n", b";", b"#", b"\x00", b"\xff"),
    *(
        b"\xef\xbb\xbf",
        "\u2028".encode(),
        b"\r",
        b"\t",
        b"*",
        b"&a",
        b"*a",
        b"<<",
        b"[" * 60,
        b"\\",
        b"0" * 400,
    ),
    *(b"<!--", b"/>", b"<collision>", b"&amp;", b"NaN", b"Infinity", b"null", b"[]", b"1e308"),
]


@st.composite
def mutated_bytes(draw, original: bytes) -> bytes:
    """`original` with 1 to 4 byte-level mutations: a byte flipped, a piece deleted, duplicated or moved,
    an interesting token inserted, or the end cut off."""
    data = bytearray(original)
    for _ in range(draw(st.integers(1, 4))):
        n = len(data)
        at = draw(st.integers(0, max(0, n - 1)))
        how = draw(st.sampled_from(["flip", "delete", "duplicate", "insert", "insert", "truncate", "random"]))
        length = draw(st.integers(1, 16))
        if how == "flip" and n:
            data[at] ^= 1 << draw(st.integers(0, 7))
        elif how == "delete":
            del data[at : at + length]
        elif how == "duplicate":
            data[at:at] = data[at : at + length]
        elif how == "insert":
            data[at:at] = draw(st.sampled_from(INSERTS))
        elif how == "random":
            data[at:at] = draw(st.binary(min_size=1, max_size=8))
        else:
            del data[at:]
    return bytes(data)


NUMBER_REPLACEMENTS = [math.nan, math.inf, -math.inf, 1e308, -1.0, 0, 10**30, "1", None, [], {}, True]


@st.composite
def mutated_json(draw, data) -> str:
    """A plan file's JSON with 1 to 3 values replaced (NaN, infinities, wrong types) or keys dropped."""
    data = json.loads(json.dumps(data))
    for _ in range(draw(st.integers(1, 3))):
        parent, key = _drawn_place(draw, data)
        if draw(st.integers(0, 4)) == 0:
            del parent[key]
        else:
            parent[key] = _fresh(draw, NUMBER_REPLACEMENTS)
    return json.dumps(data)
