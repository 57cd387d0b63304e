"""The parser: the language's surface, the syntax tree it gives, and its error messages (golden files)."""

from __future__ import annotations

import dataclasses
import importlib.resources
import math

import lark
import pytest
from golden_util import assert_golden

from leafwise.compiler.errors import CompileError
from leafwise.compiler.language import BLOCKS, SETTINGS, planner_settings
from leafwise.compiler.parse import syntax as st
from leafwise.compiler.parse.parser import parse_file, parse_task, task_parser
from leafwise.runtime.search.problem import PlannerSettings

EXAMPLE = """\
# Pick a box from one spot of a table and place it on another.
import "affordances/ur5.yaml"
import "affordances/box.yaml", "affordances/table.yaml"      # one or several paths per import

scene {
    ur5 at (0, 0, 0.8)
    table at (0.6, 0, 0) rpy (0, 0, 90 deg)
    box on table.top at (0.1, -0.2) yaw 30 deg
    door.hinge = 0
}

goal {
    box on table.top at (0.1, 0.2)
    door.hinge = 70 deg
    ur5 free
    ur5 config home
}

grasps {
    allow ur5.gripper grasps box.*
    forbid *.gripper grasps box.side
}

probabilities {
    transit 0.5
    grasp 0.25
    "ur5.gripper grasps box.top" 0.3
}

planner {
    seed 3
    time_limit 30 s
    iterations 5000
    step 0.3
}
"""

DEG = math.pi / 180


def plain(node):
    """`node` without its spans: names as text, numbers rounded, dataclasses as (class name, fields)."""
    if isinstance(node, st.Name):
        return node.text
    if isinstance(node, st.Number):
        return round(node.value, 12)
    if isinstance(node, tuple):
        return tuple(plain(item) for item in node)
    if dataclasses.is_dataclass(node):
        fields = {f.name: plain(getattr(node, f.name)) for f in dataclasses.fields(node) if f.name != "span"}
        return (type(node).__name__, fields)
    return node


def placed(model, xyz, rpy=None, quat=None):
    return ("Placed", {"model": model, "pose": ("Pose", {"xyz": xyz, "rpy": rpy, "quat": quat})})


def on_surface(obj, surface, x, y, yaw=None):
    fields = {"object": obj, "surface": surface, "x": x, "y": y, "yaw": yaw}
    return ("OnSurface", {**fields, "within": None, "any_yaw": None, "yaw_within": None})


def joint(name, value, kind=None):
    return ("JointValue", {"joint": name, "value": round(value, 12), "kind": kind})


def robot(name, config):
    return ("RobotConfig", {"robot": name, "config": config})


def test_example_parses_into_the_expected_tree():
    task = parse_task(EXAMPLE, "pick.task")
    assert [i.path for i in task.imports] == [
        "affordances/ur5.yaml",
        "affordances/box.yaml",
        "affordances/table.yaml",
    ]
    assert plain(task.scene) == (
        placed("ur5", (0, 0, 0.8)),
        placed("table", (0.6, 0, 0), rpy=(0, 0, round(math.pi / 2, 12))),
        on_surface("box", "table.top", 0.1, -0.2, yaw=round(30 * DEG, 12)),
        joint("door.hinge", 0.0),
    )
    assert plain(task.goal) == (
        on_surface("box", "table.top", 0.1, 0.2),
        joint("door.hinge", 70 * DEG, "angle"),
        robot("ur5", None),
        robot("ur5", "home"),
    )
    assert [(r.allow, r.gripper.parts, r.handle.parts) for r in task.rules] == [
        (True, ("ur5", "gripper"), ("box", "*")),
        (False, ("*", "gripper"), ("box", "side")),
    ]
    assert [(p.kind, p.edge, p.value.value) for p in task.probabilities] == [
        ("transit", None, 0.5),
        ("grasp", None, 0.25),
        (None, "ur5.gripper grasps box.top", 0.3),
    ]
    assert [(s.key.text, s.value.value) for s in task.settings] == [
        ("seed", 3),
        ("time_limit", 30),
        ("iterations", 5000),
        ("step", 0.3),
    ]
    assert [s.keyword for s in task.sections] == ["scene", "goal", "grasps", "probabilities", "planner"]
    assert (task.path, task.text) == ("pick.task", EXAMPLE)


def test_spans_point_at_what_was_written():
    task = parse_task(EXAMPLE, "pick.task")
    box = task.scene[2]
    assert (box.span.line, box.span.column, box.span.end_line, box.span.end_column) == (8, 5, 8, 47)
    assert (box.surface.span.column, box.surface.span.end_column) == (12, 21)
    assert (box.yaw.span.column, box.yaw.span.end_column) == (41, 47)  # the unit belongs to the number
    assert (task.imports[2].span.line, task.imports[2].span.column) == (3, 32)
    scene = task.sections[0].span
    assert (scene.line, scene.column, scene.end_line, scene.end_column) == (5, 1, 10, 2)
    assert all(node.span.path == "pick.task" for node in task.scene + task.goal + task.rules)


def test_empty_and_comment_only_files_give_empty_tuples():
    for text in ("", "\n\n", "# nothing yet\n", "  # nothing\n\n# still nothing"):
        task = parse_task(text, "empty.task")
        assert task.imports == task.scene == task.goal == task.rules == ()
        assert task.probabilities == task.settings == task.sections == ()


@pytest.mark.parametrize(
    ("written", "radians"),
    [("90 deg", math.pi / 2), ("-45deg", -math.pi / 4), ("1.5 rad", 1.5), ("2", 2.0), ("1e2 deg", 100 * DEG)],
)
def test_angles_are_stored_in_radians(written, radians):
    task = parse_task(f"goal {{\n door.hinge = {written}\n}}\n", "a.task")
    assert task.goal[0].value.value == pytest.approx(radians)


def test_degrees_round_trip_through_the_parser():
    for degrees in (0, 30, -90, 179.5, 1e-3, 360):
        task = parse_task(f"scene {{ box on table.top at (0, 0) yaw {degrees!r} deg }}", "a.task")
        assert math.degrees(task.scene[0].yaw.value) == pytest.approx(degrees)


def test_lengths_and_times_are_stored_in_metres_and_seconds():
    task = parse_task("scene { box at (10 cm, -25 mm, .5 m) }\nplanner { time_limit 2 min }\n", "a.task")
    assert [n.value for n in task.scene[0].pose.xyz] == pytest.approx([0.1, -0.025, 0.5])
    assert task.settings[0].value.value == pytest.approx(120.0)
    task = parse_task("planner { time_limit 250 ms }", "a.task")
    assert task.settings[0].value.value == pytest.approx(0.25)


def test_numbers_take_every_usual_form():
    task = parse_task("scene { p at (3, -0.25, 1e-3) quat (0, 0, +.5, -2.5E+1) }", "a.task")
    assert [n.value for n in task.scene[0].pose.xyz] == [3.0, -0.25, 0.001]
    assert [n.value for n in task.scene[0].pose.quat] == [0.0, 0.0, 0.5, -25.0]


def test_comments_blank_lines_and_semicolons_separate_statements():
    text = (
        "# header\n\nscene {   # the start\n\n    # a whole-line comment\n"
        "    ur5 at (0, 0, 0); box on table.top at (0, 0)  # trailing\n\n}\n"
        "planner { seed 1; step 0.1 }  # end without a new line"
    )
    task = parse_task(text, "a.task")
    assert [type(item).__name__ for item in task.scene] == ["Placed", "OnSurface"]
    assert [s.key.text for s in task.settings] == ["seed", "step"]


def test_windows_line_endings_parse():
    task = parse_task(EXAMPLE.replace("\n", "\r\n"), "pick.task")
    assert len(task.scene) == 4 and len(task.settings) == 4


def test_keywords_are_names_where_a_keyword_cannot_appear():
    task = parse_task("scene {\n    allow at (0, 0, 0)\n    on on rack.at at (0, 0)\n}\n", "a.task")
    assert (task.scene[0].model.text, task.scene[1].object.text) == ("allow", "on")
    assert task.scene[1].surface.parts == ("rack", "at")


def test_lock_takes_a_joint_or_a_pattern_and_a_name_may_start_with_lock():
    task = parse_task("scene {\n    lock pr2.*_finger_joint\n    locker at (0, 0, 0)\n}\n", "a.task")
    assert isinstance(task.scene[0], st.Locked) and task.scene[0].joint.parts == ("pr2", "*_finger_joint")
    assert task.scene[1].model.text == "locker"


def test_wildcards_may_be_part_of_a_name_part():
    task = parse_task("grasps { allow *.gripper grasps box.h* }", "a.task")
    assert task.rules[0].handle.parts == ("box", "h*")


def test_quoted_edge_names_keep_escaped_quotes():
    task = parse_task('probabilities { "a \\"b\\" c" 0.1 }', "a.task")
    assert task.probabilities[0].edge == 'a "b" c'


def test_parse_file_reads_the_file_and_keeps_its_path(tmp_path):
    path = tmp_path / "pick.task"
    path.write_text(EXAMPLE, encoding="utf-8")
    task = parse_file(path)
    assert task.path == str(path) and task.scene[0].span.path == str(path)


def test_missing_file_is_a_compile_error_without_span(tmp_path):
    with pytest.raises(CompileError) as caught:
        parse_file(tmp_path / "nowhere.task")
    assert caught.value.span is None and caught.value.hint
    assert caught.value.format().startswith("leafwise: error: no such task file")


def test_a_directory_is_not_a_task_file(tmp_path):
    with pytest.raises(CompileError, match="is a directory"):
        parse_file(tmp_path)


def test_parser_is_built_once():
    assert task_parser() is task_parser()


def test_grammar_is_strict_lalr():
    pytest.importorskip("interegular", reason="lark's strict mode needs lark[interegular]")
    grammar = importlib.resources.files("leafwise.grammar").joinpath("task.lark").read_text(encoding="utf-8")
    lark.Lark(grammar, parser="lalr", propagate_positions=True, strict=True)


def test_the_blocks_table_names_the_grammars_blocks_in_order():
    rules = [r.origin.name for r in task_parser().rules if r.origin.name in BLOCKS]
    assert list(dict.fromkeys(rules)) == list(BLOCKS)
    assert set(BLOCKS.values()) <= {f.name for f in dataclasses.fields(st.TaskFile)}


def test_each_planner_setting_sets_a_field_of_the_runtimes_settings():
    fields = {f.name: f for f in dataclasses.fields(PlannerSettings)}
    for setting in SETTINGS.values():
        assert setting.field in fields and setting.example.startswith(f"{setting.key} ")
        task = parse_task(f"planner {{\n    {setting.example}\n}}\n", "s.task")
        assert getattr(planner_settings(task.settings), setting.field) != fields[setting.field].default


# ---- mistakes: each one gives a single CompileError, compared with tests/golden/errors/<case>.txt ----

SYNTAX_MISTAKES = {
    "unclosed_block": "scene {\n    ur5 at (0, 0, 0.8)\n",
    "section_inside_block": "scene {\n    ur5 at (0, 0, 0.8)\ngoal {\n    ur5 free\n}\n",
    "extra_closing_brace": "scene {\n    ur5 at (0, 0, 0.8)\n}\n}\n",
    "unterminated_string": 'import "affordances/ur5.yaml\n',
    "missing_number": "scene {\n    ur5 at (0, , 0.8)\n}\n",
    "missing_parenthesis": "scene {\n    ur5 at 0, 0, 0.8\n}\n",
    "unexpected_character": "scene {\n    ur5 at (0, 0, 0.8) @\n}\n",
    "misspelt_section": "scen {\n    ur5 at (0, 0, 0.8)\n}\n",
    "misspelt_keyword": "goal {\n    ur5 confg home\n}\n",
    "import_without_comma": 'import "affordances/box.yaml" "affordances/table.yaml"\n',
    "import_without_path": "import\nscene {\n}\n",
    "import_at_end_of_file": "import",
    "rule_without_grasps": "grasps {\n    allow ur5.gripper box.*\n}\n",
    "unknown_rule_word": "grasps {\n    permit ur5.gripper grasps box.*\n}\n",
    "unit_without_number": "planner {\n    time_limit s\n}\n",
    "missing_comma": "scene {\n    box on table.top at (0.1 0.2)\n}\n",
    "sections_on_one_line": "scene { ur5 at (0, 0, 0.8) } goal { ur5 free }\n",
    "joint_without_value": "goal {\n    door.hinge =\n}\n",
    "name_ending_in_dot": "scene {\n    table. at (0, 0, 0)\n}\n",
    "statement_split_over_lines": "scene {\n    ur5 at\n        (0, 0, 0.8)\n}\n",
}

CHECKED_MISTAKES = {
    "section_twice": "scene {\n}\nplanner {\n}\nscene {\n    ur5 at (0, 0, 0)\n}\n",
    "unknown_setting": "planner {\n    time_limt 30 s\n}\n",
    "setting_twice": "planner {\n    seed 1\n    seed 2\n}\n",
    "unknown_edge_kind": "probabilities {\n    transits 0.3\n}\n",
    "probability_above_one": "probabilities {\n    transit 1.5\n}\n",
    "probability_with_unit": "probabilities {\n    grasp 0.3 s\n}\n",
    "edge_probability_twice": 'probabilities {\n    "a grasps b" 0.1\n    "a grasps b" 0.2\n}\n',
    "negative_time_limit": "planner {\n    time_limit -3 s\n}\n",
    "fractional_seed": "planner {\n    seed 3.5\n}\n",
    "fractional_iterations": "planner {\n    iterations 2500.5\n}\n",
    "zero_iterations": "planner {\n    iterations 0\n}\n",
    "acceleration_too_small_to_time": "planner {\n    max_acceleration 1e-9\n}\n",
    "step_below_a_millimetre": "planner {\n    step 1e-6\n}\n",
    "unknown_angle_unit": "scene {\n    box on table.top at (0.1, 0.2) yaw 30 degrees\n}\n",
    "unknown_time_unit": "planner {\n    time_limit 30 sec\n}\n",
    "unknown_length_unit": "scene {\n    ur5 at (0, 0, 31 in)\n}\n",
    "three_numbers_on_a_surface": "goal {\n    box on table.top at (0.1, 0.2, 0)\n}\n",
    "wildcard_in_scene": "scene {\n    box.* at (0.1, 0.2, 0)\n}\n",
    "zero_quaternion": "scene {\n    ur5 at (0, 0, 0) quat (0, 0, 0, 0)\n}\n",
    "tiny_quaternion": "scene {\n    ur5 at (0, 0, 0) quat (1e-200, 0, 0, 0)\n}\n",
    "number_too_large": "scene {\n    ur5 at (1e400, 0, 0)\n}\n",
    "joint_value_too_large": "goal {\n    door.hinge = -1e999 deg\n}\n",
    "number_too_large_in_its_unit": "planner {\n    time_limit 1e308 min\n}\n",
    "position_beyond_any_workspace": "scene {\n    table at (1e308, 0, 0)\n}\n",
    "surface_spot_beyond_any_workspace": "scene {\n    box on table.top at (0.1, 20000)\n}\n",
    "length_beyond_any_workspace_in_its_unit": "scene {\n    ur5 at (0, 0, 2e6 cm)\n}\n",
}


def error_of(text: str, name: str) -> CompileError:
    with pytest.raises(CompileError) as caught:
        parse_task(text, f"{name}.task")
    return caught.value


def test_there_are_mistakes_to_check():
    assert len(SYNTAX_MISTAKES) >= 10 and len(CHECKED_MISTAKES) >= 10


@pytest.mark.parametrize("name", sorted({**SYNTAX_MISTAKES, **CHECKED_MISTAKES}))
def test_mistake_message_matches_golden(name):
    text = {**SYNTAX_MISTAKES, **CHECKED_MISTAKES}[name]
    assert_golden(f"errors/{name}.txt", error_of(text, name).format())


@pytest.mark.parametrize("name", sorted(SYNTAX_MISTAKES))
def test_syntax_errors_speak_human_not_lark(name):
    err = error_of(SYNTAX_MISTAKES[name], name)
    assert isinstance(err.__cause__, lark.exceptions.UnexpectedInput)
    assert err.span is not None and err.hint
    for terminal in ("__ANON", "NAME", "NUMBER", "STRING", "_SEP", "$END", "LBRACE", "RPAR"):
        assert terminal not in err.format()
