"""Bad inputs by kind (issue 11): a table of mutations, each applied to the base files it fits (the
specs, their affordance files, their URDFs, a plan file, the command line), run through the CLI in a
folder of their own. Each case exits with the code and prints the message of its golden file
tests/golden/errors/input_<kind>__<base>.txt (`exit N` then stderr, the folder written `<tmp>`), and
writes nothing. LEAFWISE_UPDATE_GOLDEN=1 rewrites the files; each was read when it was written."""

from __future__ import annotations

import io
import json
import re
import shutil
from contextlib import redirect_stderr, redirect_stdout
from dataclasses import dataclass, field
from pathlib import Path

import pytest
from golden_util import GOLDEN, assert_golden

from leafwise.cli.main import main

SPECS = Path(__file__).resolve().parents[1] / "specs"


def sub(pattern: str, replacement: str, flags: int = re.M):
    """A mutation: the first match of `pattern` replaced (no match: the mutation does not fit the file)."""
    return lambda text: re.sub(pattern, replacement, text, count=1, flags=flags)


def _reversed_polygon(text: str) -> str:
    """The first polygon's points in the opposite order: clockwise seen from outside."""
    found = re.search(r"polygon:\n((?:\s+- \[[^\]]*\]\n)+)", text)
    if found is None:
        return text
    points = found.group(1).splitlines(keepends=True)
    return text[: found.start(1)] + "".join(reversed(points)) + text[found.end(1) :]


def _shifted_polygon(text: str) -> str:
    """The first polygon's points 5 cm higher in their link's frame: above the face they stood on, or inside
    what they belong to (a face turned downwards)."""
    found = re.search(r"polygon:\n((?:\s+- \[[^\]]*\]\n)+)", text)
    if found is None:
        return text

    def up(point: re.Match) -> str:
        x, y, z = (float(v) for v in point.group(2).split(","))
        return f"{point.group(1)}[{x:g}, {y:g}, {z + 0.05:g}]"

    points = re.sub(r"^(\s+- )\[([^\]]*)\]", up, found.group(1), flags=re.M)
    return text[: found.start(1)] + points + text[found.end(1) :]


def _srdf_of_the_urdf(text: str) -> str:
    """`srdf:` naming the file's URDF (added, or written over the file's own)."""
    urdf = re.search(r"^urdf: (.*)$", text, re.M)
    if urdf is None:
        return text
    if re.search(r"^srdf: ", text, re.M):
        return re.sub(r"^srdf: .*$", f"srdf: {urdf.group(1)}", text, count=1, flags=re.M)
    return text[: urdf.end()] + f"\nsrdf: {urdf.group(1)}" + text[urdf.end() :]


def append(more: str):
    return lambda text: text + more


def after(anchor: str, more: str):
    return lambda text: text.replace(anchor, anchor + more, 1)


# ---- the kinds of mistake, by the file they are made in ------------------------------------------------

TASK_KINDS = {
    "nan_in_a_position": sub(r"\bat \((-?[\d.]+)", "at (nan"),
    "overflowing_number_in_a_position": sub(r"\bat \((-?[\d.]+)", "at (1e400"),
    "position_beyond_10_km": sub(r"\bat \((-?[\d.]+)", "at (20000"),
    "angle_unit_on_a_position": sub(r"\bat \((-?[\d.]+)", r"at (\1 deg"),
    "unknown_unit": sub(r"(\d) deg\b", r"\1 degs"),
    "scene_block_not_closed": sub(r"^}\n", "", re.M),
    "unknown_model_placed": sub(r"^(\s+)(\w+) at \(", r"\1\2x at ("),
    "joint_set_twice": sub(r"^(\s+)(\w+\.\w+) = (.*)$", r"\1\2 = \3\n\1\2 = 0.123"),
    "joint_without_value": sub(r"^(\s+\w+\.\w+) = .*$", r"\1 ="),
    "joint_far_outside_its_limits": sub(r"^(\s+\w+\.\w+_joint) = .*$", r"\1 = 1000 deg"),
    "unknown_planner_setting": after("planner {\n", "    seeds 1\n"),
    "negative_time_limit": sub(r"time_limit \d+ s", "time_limit -1 s"),
    "fractional_seed": sub(r"seed \d+", "seed 1.5"),
    "placement_with_two_coordinates": sub(r"^(\s+\w+ at \()([^,)]+), ([^,)]+), ([^,)]+)\)", r"\1\2, \3)"),
    "misspelt_block": sub(r"^goal \{", "gaol {"),
    "missing_import": sub(r'\.yaml"', 'x.yaml"'),
    "goal_block_twice": append("\ngoal {\n    ur5 free\n}\n"),
    "zero_quaternion": sub(r"rpy \([^)]*\)", "quat (0, 0, 0, 0)"),
    "rpy_of_two_angles": sub(r"rpy \(([^,]*), ([^,]*), ([^)]*)\)", r"rpy (\1, \2)"),
    "yaw_in_metres": sub(r"(on \S+ at \([^)]*\))", r"\1 yaw 1 m"),
    "negative_probability": append("\nprobabilities {\n    transit -0.5\n}\n"),
    "unknown_edge_kind": append("\nprobabilities {\n    transits 0.5\n}\n"),
    "grasp_rule_for_an_unknown_gripper": append("\ngrasps {\n    allow nobody.gripper grasps *\n}\n"),
    "lock_of_an_unknown_model": after("scene {\n", "    lock nobody.joint\n"),
    "statement_of_two_keywords": after("scene {\n", "    at at\n"),
    "not_utf8": sub(r"^scene \{", "scene \udcff{"),
    "unterminated_string": sub(r'\.yaml"\s*$', ".yaml"),
    "nul_in_an_import_path": sub(r'\.yaml"', '.ya\x00ml"'),
    "block_of_1001_statements": after("scene {\n", "    ur5 free\n" * 1001),
    "unknown_escape_in_an_import": sub(r'"affordances/', r'"affordances/\\n'),
    "backslash_in_an_import_path": sub(r'"affordances/', r'"affordances\\\\'),
    "url_import": sub(r'"affordances/(\w+)\.yaml"', r'"https://example.com/\1.yaml"'),
    "imports_of_201_models": sub(
        r'"affordances/box\.yaml"', ", ".join(f'"affordances/box.yaml" as box{i}' for i in range(201))
    ),
}

FIRST_NUMBER = r"^([^#\n]*?\[\s*)(-?\d+(?:\.\d+)?)(?=[,\]])"  # the first in a list, outside comments
AFFORDANCE_KINDS = {
    "nan_number": sub(FIRST_NUMBER, r"\g<1>.nan"),
    "infinite_number": sub(FIRST_NUMBER, r"\g<1>.inf"),
    "overflowing_number": sub(FIRST_NUMBER, r"\g<1>1e400"),
    "coordinate_beyond_10_km": sub(FIRST_NUMBER, r"\g<1>20000"),
    "unknown_top_level_key": append("colour: red\n"),
    "missing_name": sub(r"^name: .*\n", ""),
    "misspelt_kind": sub(r"^kind: (\w+)", r"kind: \1s"),
    "missing_urdf_file": sub(r"^urdf: .*$", "urdf: ../models/nothing.urdf"),
    "alias": append("extra: &a 1\nmore: *a\n"),
    "duplicate_key": sub(r"^(name: .*)$", r"\1\n\1"),
    "tab_indentation": sub(r"^  - ", "\t- "),
    "name_given_a_list": sub(r"^name: (.*)$", r"name: [\1]"),
    "empty_file": lambda text: "",
    "not_utf8": sub(r"^# ", "# \udcff"),
    "urdf_path_too_long": sub(r"^urdf: .*$", "urdf: " + "x" * 300),
    "nul_in_the_urdf_path": sub(r"^urdf: (.*)$", r'urdf: "\1\\0"'),
    "unknown_frame": sub(r"frame: (\w+)", r"frame: \1_typo"),
    "unknown_link": sub(r"link: (\w+)", r"link: \1_typo"),
    "short_pose": sub(r"pose: \[[^\]]*\]", "pose: [0, 0, 0]"),
    "quaternion_not_normalised": sub(r"pose: \[[^\]]*\]", "pose: [0, 0, 0, 0, 0, 0, 2]"),
    "negative_clearance": sub(r"clearance: [\d.]+", "clearance: -0.1"),
    "zero_approach": sub(r"approach: \[[^\]]*\]", "approach: [0, 0, 0]"),
    "mask_of_no_row": sub(r"mask: \[[^\]]*\]", "mask: [false, false, false, false, false, false]"),
    "clockwise_polygon": _reversed_polygon,
    "polygon_off_its_face": _shifted_polygon,
    "collision_pair_of_an_unknown_link": append("collisions:\n  disable:\n    - [no_such_link, world]\n"),
    "collision_pair_of_one_link_twice": append("collisions:\n  check:\n    - [a, a]\n"),
    "collision_pair_of_three_links": append("collisions:\n  disable:\n    - [a, b, c]\n"),
    "collision_pair_disabled_and_checked": append(
        "collisions:\n  disable:\n    - [a, b]\n  check:\n    - [b, a]\n"
    ),
    "control_character": sub(r"^name: (\w)", "name: \\1\x07"),
    "integer_of_5000_digits": sub(FIRST_NUMBER, r"\g<1>" + "9" * 5000),
    "number_as_a_key": append("1: 2\n"),
    "null_as_a_key": append("~: 2\n"),
    "srdf_that_is_a_urdf": _srdf_of_the_urdf,
    "boolean_for_a_number": sub(r"clearance: [\d.]+", "clearance: true"),
    "urdf_given_a_number": sub(r"^urdf: .*$", "urdf: 5"),
    "list_given_null": sub(r"^(grippers|handles|contacts):.*\n(?:[ -].*\n)*", r"\1:\n"),
    "link_list_given_a_string": sub(r"contact_links: \[([^\],]*)\]", r"contact_links: \1"),
    "polygon_of_two_points": sub(r"(polygon:\n(\s+- \[[^\]]*\]\n){2})(\s+- \[[^\]]*\]\n)+", r"\1"),
}

URDF_KINDS = {
    "nan_in_a_collision_origin": sub(r'(<collision>\s*<origin xyz=")[^ "]+', r"\1nan"),
    "word_in_a_box_size": sub(r'(<collision>.*?size=")[^ "]+', r"\1wide", re.S),
    "mass_not_a_number": sub(r'<mass value="[^"]*"', '<mass value="heavy"'),
    "robot_element_not_closed": sub(r"</robot>", ""),
    "empty_file": lambda text: "",
    "missing_mesh": sub(
        r"(<collision>.*?<geometry>).*?(</geometry>)", r'\1<mesh filename="nothere.stl"/>\2', re.S
    ),
    "collision_without_geometry": sub(r"(<collision>.*?)<geometry>.*?</geometry>", r"\1", re.S),
    "infinite_sphere_radius": sub(
        r"(<collision>.*?<geometry>).*?(</geometry>)", r'\1<sphere radius="inf"/>\2', re.S
    ),
    "nan_in_a_joint_origin": sub(r'(<joint [^>]*>.*?<origin xyz=")[^ "]+', r"\1nan", re.S),
    "unknown_joint_type": sub(r'type="(revolute|prismatic)"', 'type="spinning"'),
    "limits_the_wrong_way_round": sub(r'lower="([^"]*)" upper="([^"]*)"', r'lower="\2" upper="\1"'),
    "negative_velocity_limit": sub(r'velocity="', 'velocity="-'),
    "zero_joint_axis": sub(r'<axis xyz="[^"]*"', '<axis xyz="0 0 0"'),
    "negative_box_size": sub(r'(<collision>.*?<box size=")', r"\1-", re.S),
    "zero_sphere_radius": sub(
        r"(<collision>.*?<geometry>).*?(</geometry>)", r'\1<sphere radius="0"/>\2', re.S
    ),
}

# the spec each affordance file and URDF is tried with
AFFORDANCE_BASES = {
    "box": "ur5_pick_place.task",
    "table": "ur5_pick_place.task",
    "ur5": "door.task",
    "door": "door.task",
    "cabinet": "pr2_drawer.task",
    "apartment": "pr2_door.task",
    "apartment_door": "pr2_door.task",
    "pr2": "pr2_door.task",
}
URDF_BASES = {"box": "ur5_pick_place.task", "table": "ur5_pick_place.task", "door": "door.task"}
URDF_BASES["cabinet"] = "pr2_drawer.task"
TASK_BASES = ("ur5_pick_place", "door", "pr2_door", "box_in_drawer", "humanoid_door")


@dataclass(frozen=True)
class Case:
    """A command line run in a folder holding copies of specs/, `files` (relative path -> text) written
    over them, then `links` (relative path -> target) made symbolic links."""

    argv: tuple[str, ...]
    files: dict[str, str] = field(default_factory=dict)
    links: dict[str, str] = field(default_factory=dict)


def _mutated(kind: str, mutate, relative: str) -> str | None:
    original = (SPECS / relative).read_text(encoding="utf-8")
    text = mutate(original)
    return None if text == original else text


def _file_cases() -> dict[str, Case]:
    cases = {}
    for kind, mutate in TASK_KINDS.items():
        for base in TASK_BASES:
            text = _mutated(kind, mutate, f"{base}.task")
            if text is not None:
                cases[f"{kind}__{base}"] = Case(("check", f"{base}.task"), {f"{base}.task": text})
    for kind, mutate in AFFORDANCE_KINDS.items():
        for base, spec in AFFORDANCE_BASES.items():
            text = _mutated(kind, mutate, f"affordances/{base}.yaml")
            if text is not None:
                cases[f"affordance_{kind}__{base}"] = Case(
                    ("check", spec), {f"affordances/{base}.yaml": text}
                )
    for kind, mutate in URDF_KINDS.items():
        for base, spec in URDF_BASES.items():
            text = _mutated(kind, mutate, f"models/{base}.urdf")
            if text is not None:
                cases[f"urdf_{kind}__{base}"] = Case(("check", spec), {f"models/{base}.urdf": text})
    return cases


FLAG_KINDS = {
    "unknown_flag": ["--sed", "1"],
    "seed_not_a_number": ["--seed", "one"],
    "iterations_not_an_integer": ["--iterations", "1.5"],
    "time_limit_not_a_number": ["--time-limit", "soon"],
    "flag_without_its_value": ["--out"],
    "misspelt_subcommand": None,  # `plan chek SPEC`: a spec that is not a file
}
FLAG_SPECS = ("door.task", "ur5_pick_place.task")


def _flag_cases() -> dict[str, Case]:
    cases = {}
    for kind, flags in FLAG_KINDS.items():
        for spec in FLAG_SPECS:
            argv = ("chek", spec) if flags is None else (spec, *flags)
            cases[f"flags_{kind}__{Path(spec).stem}"] = Case(argv)
    for command in ("check", "graph", "verify", "run"):
        cases[f"flags_missing_file__{command}"] = Case((command, "nothing.task"))
        cases[f"flags_no_argument__{command}"] = Case((command,))
        cases[f"flags_unknown_flag__{command}"] = Case((command, "door.task", "--verbose"))
    cases["flags_nothing_to_do__plan"] = Case(())
    cases["flags_graph_dot_is_the_spec__graph"] = Case(("graph", "door.task", "--dot", "door.task"))
    return cases


def _plan_cases() -> dict[str, Case]:
    """Plan files for `plan verify` (the door task's, in the case folder)."""
    good = {"format": "leafwise.plan/2", "task": "door.task", "solved": True}
    texts = {
        "not_json": "this is not JSON\n",
        "truncated": '{"format": "leafwise.plan/2", "task": "do',
        "a_list": "[1, 2, 3]\n",
        "null": "null\n",
        "an_empty_object": "{}\n",
        "older_format": json.dumps({**good, "format": "leafwise.plan/1"}),
        "unknown_format": json.dumps({**good, "format": "something-else"}),
        "nested_100000_deep": "[" * 100_000 + "]" * 100_000,
        "binary": "\x00\x01\x02\x03",
        "not_utf8": '{"format": "\udcff"}',
        "format_of_the_wrong_type": json.dumps({**good, "format": 2}),
        "task_sha_of_another_task": json.dumps({**good, "task_sha256": "0" * 64}),
        "integer_of_5000_digits": json.dumps({**good, "seed": 1}, indent=1).replace(
            ": 1\n", ": " + "9" * 5000 + "\n"
        ),
        "integer_beyond_a_float": json.dumps({**good, "start": [0, 1]}).replace("1]", "9" * 400 + "]"),
    }
    return {
        f"plan_{kind}__door": Case(("verify", "p.plan.json", "--task", "door.task"), {"p.plan.json": text})
        for kind, text in texts.items()
    }


def _link_cases() -> dict[str, Case]:
    """Files that are symbolic links leading back to themselves: an import, a URDF, an SRDF."""
    task = (SPECS / "ur5_pick_place.task").read_text(encoding="utf-8")
    box = (SPECS / "affordances/box.yaml").read_text(encoding="utf-8")
    srdf = box.replace("root_joint: freeflyer", "root_joint: freeflyer\nsrdf: ../models/loop.srdf")
    files = {
        "import": {"ur5_pick_place.task": task.replace("affordances/table.yaml", "affordances/loop.yaml")},
        "urdf": {"affordances/box.yaml": re.sub(r"^urdf: .*$", "urdf: ../models/loop.urdf", box, flags=re.M)},
        "srdf": {"affordances/box.yaml": srdf},
    }
    links = {"import": "affordances/loop.yaml", "urdf": "models/loop.urdf", "srdf": "models/loop.srdf"}
    return {
        f"link_{what}_that_is_a_symlink_loop__ur5_pick_place": Case(
            ("check", "ur5_pick_place.task"), files[what], {links[what]: Path(links[what]).name}
        )
        for what in files
    }


CASES = {**_file_cases(), **_flag_cases(), **_plan_cases(), **_link_cases()}


def files(root: Path) -> dict[Path, bytes]:
    return {p: p.read_bytes() for p in root.rglob("*") if p.is_file()}


def test_there_are_300_golden_bad_input_cases():
    """With the hand-written ones (the parser's, the resolver's, the affordance files', the display's)."""
    written = {p.name for p in (GOLDEN / "errors").glob("*.txt") if not p.name.startswith("input_")}
    assert len(written) + len(CASES) >= 300, (len(written), len(CASES))
    for prefix in ("", "affordance_", "urdf_", "flags_", "plan_"):  # every kind of file has its cases
        assert sum(c.startswith(prefix) for c in CASES) >= 10, prefix


@pytest.mark.parametrize("name", sorted(CASES))
def test_bad_input_exits_2_with_its_golden_message_and_writes_nothing(tmp_path, monkeypatch, name):
    case = CASES[name]
    folder = tmp_path / "c"
    shutil.copytree(SPECS, folder)
    for relative, text in case.files.items():
        (folder / relative).write_bytes(text.encode("utf-8", "surrogateescape"))
    for relative, target in case.links.items():
        (folder / relative).symlink_to(target)
    monkeypatch.chdir(folder)
    before = files(folder)
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err):
        code = main(list(case.argv))
    text = err.getvalue().replace(str(folder.resolve()), "<tmp>").replace(str(folder), "<tmp>")
    assert "Traceback" not in text
    assert files(folder) == before, "the command wrote a file"
    assert out.getvalue() == "", out.getvalue()
    assert code == 2, text
    assert_golden(f"errors/input_{name}.txt", f"exit {code}\n{text}")
