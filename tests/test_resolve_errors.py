"""Semantic mistakes in a task (names, limits, placements, rules, probabilities, collisions): each is one
located CompileError with a caret and a hint; golden files in tests/golden/errors/resolve_*.txt.

Each case is a small spec written next to copies of specs/affordances and specs/models. The xfail tests
at the end record messages that are not yet good enough; when one is fixed, drop its marker and move
the case into GOLDEN_CASES (a test of the property it checks may stay, reading the case from there).
"""

from __future__ import annotations

import re
import shutil
import time
from pathlib import Path

import pytest
from golden_util import assert_golden

from leafwise.compiler.compile import compile_task
from leafwise.compiler.errors import CompileError
from leafwise.runtime.model.collision import CollisionChecker

SPECS = Path(__file__).resolve().parents[1] / "specs"
LOCATED = re.compile(r"^\S+:\d+:\d+: error: ")

STABLE_AFFORDANCES = ("box.yaml", "door.yaml", "table.yaml", "ur5.yaml")
PICK_IMPORTS = 'import "affordances/ur5.yaml", "affordances/box.yaml", "affordances/table.yaml"'
DOOR_IMPORTS = 'import "affordances/ur5.yaml", "affordances/door.yaml"'
ARM = """\
    ur5 at (0, 0, 0.75)
    table at (0.5, 0, 0)
    ur5.shoulder_lift_joint = -90 deg
    ur5.elbow_joint = 90 deg
    ur5.wrist_1_joint = -90 deg
    ur5.wrist_2_joint = -90 deg"""
BOX = "    box on table.top at (-0.1, -0.25)"
GOAL = """\
    box on table.top at (-0.1, 0.25)
    ur5 free"""
DOOR_SCENE = """\
    ur5 at (0.75, 0.45, 0) rpy (0, 0, 180 deg)
    door at (0, 0, 0)
    ur5.shoulder_lift_joint = -90 deg
    ur5.elbow_joint = 90 deg
    ur5.wrist_1_joint = -90 deg
    ur5.wrist_2_joint = -90 deg"""


def task(scene: str = f"{ARM}\n{BOX}", goal: str = GOAL, more: str = "", imports: str = PICK_IMPORTS) -> str:
    """A pick-and-place task (by default the one of specs/ur5_pick_place.task) with some parts replaced."""
    text = f"{imports}\n\nscene {{\n{scene}\n}}\n\ngoal {{\n{goal}\n}}\n"
    return text + (f"\n{more}\n" if more else "")


def affordance(name: str, **changes: str) -> str:
    """The text of specs/affordances/<name>.yaml with `old=new` line replacements (keys are old lines)."""
    text = (SPECS / "affordances" / f"{name}.yaml").read_text(encoding="utf-8")
    for old, new in changes.items():
        assert old in text, old
        text = text.replace(old, new)
    return text


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    """A folder with copies of specs/affordances and specs/models; nothing else is written to these."""
    root = tmp_path_factory.mktemp("resolve")
    (root / "affordances").mkdir()
    for name in STABLE_AFFORDANCES:  # a fixed set: hints listing the folder's files stay the same
        shutil.copy(SPECS / "affordances" / name, root / "affordances" / name)
    shutil.copytree(SPECS / "models", root / "models")
    return root


def compile_error(workdir: Path, case: str, text: str, files: dict[str, str] | None = None) -> CompileError:
    """The CompileError of compiling `text` as `<case>.task`; `files` are extra affordance files, written
    to their own folder `more_<case>/` beside `models/` so relative URDF paths still work."""
    for name, content in (files or {}).items():
        path = workdir / f"more_{case}" / name
        path.parent.mkdir(exist_ok=True)
        path.write_text(content, encoding="utf-8")
    spec = workdir / f"{case}.task"
    spec.write_text(text.replace("more/", f"more_{case}/"), encoding="utf-8")
    with pytest.raises(CompileError) as info:
        compile_task(str(spec))
    return info.value


def stable(err: CompileError, workdir: Path) -> str:
    """The formatted error with the temporary folder written `<tmp>`."""
    text = err.format()
    for folder in {str(workdir.resolve()), str(workdir)}:
        text = text.replace(folder, "<tmp>")
    return text


def assert_readable(text: str) -> None:
    """One `path:line:col: error:` line, the source line with a caret, a hint; no traceback."""
    lines = text.splitlines()
    assert "Traceback" not in text
    assert sum("error:" in line for line in lines) == 1, text
    assert LOCATED.match(lines[0]), text
    assert len(lines) >= 3 and set(lines[2].strip()) == {"^"}, text
    assert lines[-1].startswith("  hint: "), text


# ---- the cases with good messages: compared with their golden files --------------------------------

ALLOW = "grasps {{\n    allow {}\n}}"
DUPLICATE_TABLE = affordance("table")
TABLE2 = affordance("table", **{"name: table": "name: table2"})
BOX2 = affordance("box", **{"name: box": "name: box2"})
BOX_BAD_FRAME = affordance("box", **{"    frame: box\n": "    frame: boxx\n"})
# the UR5's base hangs 3 cm over the table top, so a box at (-0.2, 0) on the table is inside the base
ARM_OVER_TABLE = ARM.replace("ur5 at (0, 0, 0.75)", "ur5 at (0.3, 0, 0.78)")
NO_GOAL = f"{PICK_IMPORTS}\n\nscene {{\n{ARM}\n{BOX}\n}}\n"
CABINET = affordance("cabinet")
BOMB = (
    "kind: object\nname: bomb\nurdf: ../models/box.urdf\na: &a [lol, lol, lol, lol, lol, lol, lol, lol, lol]\n"
    + "".join(f"{n}: &{n} [{', '.join([f'*{p}'] * 9)}]\n" for p, n in zip("abcdefg", "bcdefgh", strict=True))
)

GOLDEN_CASES = {
    # names
    "unknown_model_in_at": (task(scene=ARM.replace("ur5 at", "ur6 at") + "\n" + BOX),),
    "unknown_surface_lists_surfaces": (task(scene=f"{ARM}\n    box on table.topp at (-0.1, -0.25)"),),
    "unknown_joint_lists_ur5_joints_closest_first": (task(scene=f"{ARM}\n    ur5.elbow = 0\n{BOX}"),),
    "joint_of_unknown_model": (task(scene=f"{ARM}\n    ur6.elbow_joint = 0\n{BOX}"),),
    "model_given_a_joint_value": (task(scene=f"{ARM}\n    ur5 = 0\n{BOX}"),),
    "unknown_door_joint_in_goal": (
        task(imports=DOOR_IMPORTS, scene=DOOR_SCENE, goal="    door.hinj = 60 deg"),
    ),
    "named_configuration_of_an_environment": (task(goal="    table config home"),),
    "unknown_named_configuration": (task(goal="    box on table.top at (-0.1, 0.25)\n    ur5 config home"),),
    "free_of_an_unknown_robot": (task(goal="    box on table.top at (-0.1, 0.25)\n    ur6 free"),),
    "free_of_an_object": (task(goal="    box on table.top at (-0.1, 0.25)\n    box free"),),
    "unknown_object_on_a_surface": (task(scene=f"{ARM}\n{BOX}\n    crate on table.top at (0, 0)"),),
    # locked joints
    "lock_in_the_goal": (task(goal=f"{GOAL}\n    lock ur5.wrist_3_joint"),),
    "lock_of_an_unknown_joint": (task(scene=f"{ARM}\n    lock ur5.wrist_4_joint\n{BOX}"),),
    "lock_pattern_matching_nothing": (task(scene=f"{ARM}\n    lock ur5.*_finger_joint\n{BOX}"),),
    "lock_of_a_robot_not_a_joint": (task(scene=f"{ARM}\n    lock ur5\n{BOX}"),),
    "lock_of_an_object_joint": (task(scene=f"{ARM}\n    lock box.root_joint\n{BOX}"),),
    "goal_moves_a_locked_joint": (
        task(scene=f"{ARM}\n    lock ur5.wrist_*\n{BOX}", goal=f"{GOAL}\n    ur5.wrist_2_joint = 0"),
    ),
    # values
    "joint_value_outside_limits": (task(scene=f"{ARM}\n    ur5.elbow_joint = 400 deg\n{BOX}"),),
    "joint_value_on_a_free_flying_root": (task(scene=f"{ARM}\n    box.root_joint = 0\n{BOX}"),),
    # imports
    "missing_import_file": (task(imports=PICK_IMPORTS.replace("box.yaml", "boxx.yaml")),),
    "import_of_yaml_with_a_mistake": (
        task(imports=PICK_IMPORTS.replace("affordances/box.yaml", "more/box.yaml")),
        {"box.yaml": BOX_BAD_FRAME},
    ),
    "import_of_a_urdf": (task(imports=PICK_IMPORTS + ', "models/box.urdf"'),),
    "import_of_a_folder": (task(imports=PICK_IMPORTS + ', "affordances"'),),
    "two_imports_define_the_same_model": (
        task(imports=PICK_IMPORTS + ', "more/table.yaml"'),
        {"table.yaml": DUPLICATE_TABLE},
    ),
    "same_file_imported_twice": (task(imports=PICK_IMPORTS + ', "affordances/table.yaml"'),),
    "task_without_imports": ("scene {\n    ur5 at (0, 0, 0)\n}\n",),
    "empty_file": ("",),
    "task_without_a_robot": (
        task(
            imports='import "affordances/box.yaml", "affordances/table.yaml"',
            scene=f"    table at (0.5, 0, 0)\n{BOX}",
            goal="    box on table.top at (-0.1, 0.25)",
        ),
    ),
    # placements
    "free_flying_object_without_on": (task(scene=ARM),),
    "free_flying_object_placed_at_a_pose": (task(scene=f"{ARM}\n{BOX}\n    box at (0.4, 0.2, 0.77)"),),
    "model_placed_twice_at": (task(scene=f"{ARM}\n{BOX}\n    ur5 at (0, 0, 0.8)"),),
    "model_placed_twice_on": (task(scene=f"{ARM}\n{BOX}\n    box on table.top at (0.1, 0.1)"),),
    "environment_placed_on_a_surface": (task(scene=f"{ARM}\n{BOX}\n    table on table.top at (0.1, 0.1)"),),
    "articulated_object_placed_on_a_surface": (
        task(
            imports=DOOR_IMPORTS,
            scene=f"{DOOR_SCENE}\n    door on ur5.top at (0, 0)",
            goal="    door.hinge = 60 deg",
        ),
    ),
    "object_resting_on_its_own_surface": (task(scene=f"{ARM}\n    box on box.bottom at (0, 0)"),),
    "object_stacked_on_another_object": (
        task(
            imports=PICK_IMPORTS + ', "more/box2.yaml"',
            scene=f"{ARM}\n{BOX}\n    box2 on box.bottom at (0, 0)",
        ),
        {"box2.yaml": BOX2},
    ),
    "point_outside_the_surface_in_scene": (task(scene=f"{ARM}\n    box on table.top at (2, 0)"),),
    "point_outside_the_surface_in_goal": (task(goal="    box on table.top at (2, 0)"),),
    "free_in_the_scene": (task(scene=f"{ARM}\n{BOX}\n    ur5 free"),),
    "goal_places_object_with_a_full_pose": (task(goal="    box at (0.4, 0.2, 0.77)"),),
    # the goal
    "task_without_a_goal_block": (NO_GOAL,),
    "empty_goal_block": (task(goal=""),),
    # grasp rules
    "grasp_rule_matching_no_gripper_lists_grippers": (task(more=ALLOW.format("ur5.grip grasps box.*")),),
    "grasp_rule_matching_no_handle_lists_handles": (task(more=ALLOW.format("ur5.gripper grasps box.side")),),
    "forbid_rule_matching_no_handle": (task(more="grasps {\n    forbid ur5.gripper grasps box.side\n}"),),
    "grasp_rules_allowing_nothing": (
        task(more="grasps {\n    allow ur5.gripper grasps box.top\n    forbid *.gripper grasps box.*\n}"),
    ),
    # probabilities
    "unknown_edge_in_probabilities_lists_edges": (
        task(more='probabilities {\n    "ur5.gripper grabs box.top" 0.3\n}'),
    ),
    "all_probabilities_zero_by_kind": (task(more="probabilities {\n    transit 0\n    grasp 0\n}"),),
    "all_probabilities_zero_by_edge": (
        task(more='probabilities {\n    "transit" 0\n    "ur5.gripper grasps box.top" 0\n}'),
    ),
    "grasp_probability_zero_by_kind": (task(more="probabilities {\n    grasp 0\n}"),),
    "grasp_probability_zero_by_edge": (task(more='probabilities {\n    "ur5.gripper grasps box.top" 0\n}'),),
    # collisions at the start point at the scene block, in the goal at the goal block
    # inputs that would take the compiler's time or memory: refused before they are read or expanded
    "import_of_dev_zero": (task(imports=PICK_IMPORTS + ', "/dev/zero"'),),
    "import_of_a_file_over_the_size_limit": (
        task(imports=PICK_IMPORTS + ', "more/huge.yaml"'),
        {"huge.yaml": "kind: robot\n" + ("# padding\n" * 30_000)},
    ),
    "import_of_an_alias_bomb": (task(imports=PICK_IMPORTS + ', "more/bomb.yaml"'), {"bomb.yaml": BOMB}),
    "import_of_yaml_nested_200_deep": (
        task(imports=PICK_IMPORTS + ', "more/deep.yaml"'),
        {"deep.yaml": "kind: robot\nname: deep\nx: " + "[" * 200 + "]" * 200 + "\n"},
    ),
    "import_of_a_nan_pose": (
        task(imports=PICK_IMPORTS.replace("affordances/box.yaml", "more/box.yaml")),
        {
            "box.yaml": affordance(
                "box", **{"frame: box\n    pose: [0, 0, 0,": "frame: box\n    pose: [0, 0, .nan,"}
            )
        },
    ),
    # units of the wrong kind: a joint takes the unit kind of its joint (angle: revolute, length: prismatic)
    "length_for_a_revolute_joint": (task(scene=f"{ARM}\n    ur5.wrist_3_joint = 90 cm\n{BOX}"),),
    "metres_for_a_door_hinge": (task(imports=DOOR_IMPORTS, scene=DOOR_SCENE, goal="    door.hinge = 1 m"),),
    "angle_for_a_prismatic_joint": (
        task(
            imports=DOOR_IMPORTS + ', "more/cabinet.yaml"', scene=f"{DOOR_SCENE}\n    cabinet.slide = 10 deg"
        ),
        {"cabinet.yaml": CABINET},
    ),
    "millimetres_in_the_goal_for_an_arm_joint": (
        task(goal="    box on table.top at (-0.1, 0.25)\n    ur5.elbow_joint = 5 mm"),
    ),
    # contradictions: a second value for what a block already set
    "joint_set_twice_in_the_scene": (task(scene=f"{ARM}\n    ur5.elbow_joint = 80 deg\n{BOX}"),),
    "joint_set_twice_in_the_goal": (
        task(imports=DOOR_IMPORTS, scene=DOOR_SCENE, goal="    door.hinge = 60 deg\n    door.hinge = 30 deg"),
    ),
    "joint_set_twice_to_the_same_value": (task(scene=f"{ARM}\n    ur5.wrist_1_joint = -90 deg\n{BOX}"),),
    "object_with_two_goals": (task(goal=f"{GOAL}\n    box on table.top at (0.1, 0.25)"),),
    "object_with_two_goals_on_different_surfaces": (
        task(
            imports=PICK_IMPORTS + ', "more/table2.yaml"',
            scene=f"{ARM}\n    table2 at (0.5, 0.8, 0)\n{BOX}",
            goal=f"{GOAL}\n    box on table2.top at (0, 0)",
        ),
        {"table2.yaml": TABLE2},
    ),
    "start_box_inside_the_robot": (task(scene=f"{ARM_OVER_TABLE}\n    box on table.top at (-0.2, 0)"),),
    "start_robot_inside_the_table": (
        task(scene=ARM.replace("ur5 at (0, 0, 0.75)", "ur5 at (0.5, 0, 0.5)") + "\n" + BOX),
    ),
    "start_arm_folded_into_itself": (
        task(scene=ARM.replace("elbow_joint = 90", "elbow_joint = 170") + "\n" + BOX),
    ),
    "goal_box_inside_the_robot_base": (
        task(scene=f"{ARM_OVER_TABLE}\n{BOX}", goal="    box on table.top at (-0.2, 0)\n    ur5 free"),
    ),
}


def test_there_are_at_least_15_golden_cases():
    assert len(GOLDEN_CASES) >= 15


@pytest.mark.parametrize("case", GOLDEN_CASES)
def test_mistake_gives_one_located_error_with_hint(workdir, case):
    err = compile_error(workdir, case, *GOLDEN_CASES[case])
    text = stable(err, workdir)
    assert_readable(text)
    assert_golden(f"errors/resolve_{case}.txt", text)


# issue 11: the inputs' kinds of mistake (file limits, non-finite numbers, unit kinds, contradictions)
INPUT_CASES = [
    case
    for case in GOLDEN_CASES
    if case.startswith("import_of_")
    and case not in ("import_of_yaml_with_a_mistake", "import_of_a_urdf", "import_of_a_folder")
    or "joint_set_twice" in case
    or "two_goals" in case
    or "for_a_" in case
]


def test_every_kind_of_input_mistake_has_three_cases():
    assert len([c for c in INPUT_CASES if c.startswith("import_of_")]) >= 3
    assert len([c for c in INPUT_CASES if "for_a" in c]) >= 3
    assert len([c for c in INPUT_CASES if "twice" in c or "two_goals" in c]) >= 3


@pytest.mark.parametrize("case", INPUT_CASES)
def test_input_mistake_exits_2_with_the_located_message(workdir, case, capsys):
    from leafwise.cli.main import main

    err = compile_error(workdir, case, *GOLDEN_CASES[case])  # writes the files; the golden is checked above
    code = main([str(workdir / f"{case}.task"), "--no-rrd", "--quiet"])
    out, printed = capsys.readouterr()
    assert code == 2, printed
    assert "Traceback" not in printed + out
    assert printed.splitlines()[0] == err.format().splitlines()[0], printed


BOMB_20000 = "kind: robot\nname: deep\nx: " + "[" * 20_000 + "]" * 20_000 + "\n"


@pytest.mark.parametrize("text", [BOMB, BOMB_20000], ids=["alias_bomb", "nested_20000_deep"])
def test_alias_bomb_and_deep_nesting_fail_fast(tmp_path, text):
    from leafwise.compiler.affordances.loader import load_affordance

    (tmp_path / "bad.yaml").write_text(text, encoding="utf-8")
    start = time.perf_counter()
    with pytest.raises(CompileError) as info:
        load_affordance(tmp_path / "bad.yaml")
    assert time.perf_counter() - start < 0.5
    assert "alias" in info.value.message or "nested" in info.value.message


@pytest.mark.parametrize("kind", ["device", "huge"])
def test_task_file_that_is_a_device_or_too_large_is_refused_unread(tmp_path, kind):
    if kind == "device":
        path = Path("/dev/zero")
    else:
        path = tmp_path / "huge.task"
        path.write_text("# padding\n" * 30_000, encoding="utf-8")
    start = time.perf_counter()
    with pytest.raises(CompileError) as info:
        compile_task(str(path))
    assert time.perf_counter() - start < 0.5
    assert ("not a regular file" if kind == "device" else "too large") in info.value.message


def test_unknown_joint_hint_puts_the_closest_joint_first(workdir):
    err = compile_error(workdir, "closest_joint", task(scene=f"{ARM}\n    ur5.wrist1_joint = 0\n{BOX}"))
    assert err.hint.startswith("joints are: wrist_1_joint"), err.hint


def test_start_collision_error_points_at_the_statement_that_placed_the_object(workdir):
    text = GOLDEN_CASES["start_box_inside_the_robot"][0]
    err = compile_error(workdir, "collision_span", text)
    assert located(err, text, "box on table.top")
    assert "box/" in err.message and "ur5/" in err.message


def test_self_collision_at_the_start_points_at_the_joint_that_folds_the_arm(workdir):
    text = GOLDEN_CASES["start_arm_folded_into_itself"][0]
    err = compile_error(workdir, "self_collision_span", text)
    assert located(err, text, "ur5.elbow_joint = 170 deg")
    assert "ur5 collides with itself" in err.message


def test_error_inside_an_imported_yaml_points_into_that_file(workdir):
    text = task(imports=PICK_IMPORTS.replace("affordances/box.yaml", "more/box.yaml"))
    err = compile_error(workdir, "yaml_span", text, {"box.yaml": BOX_BAD_FRAME})
    assert Path(err.span.path).name == "box.yaml"
    assert err.span.line == BOX_BAD_FRAME.splitlines().index("    frame: boxx") + 1


# ---- properties of some of the cases above ------------------------------------------------------------


def located(err: CompileError, text: str, fragment: str) -> bool:
    """`err` points at the first `fragment` of `text` (its line and column)."""
    for number, line in enumerate(text.splitlines(), start=1):
        if fragment in line:
            return (err.span.line, err.span.column) == (number, line.index(fragment) + 1)
    raise AssertionError(f"{fragment!r} is not in the spec")


def case_error(workdir: Path, case: str) -> tuple[CompileError, str]:
    """The error of GOLDEN_CASES[case] and the spec's text."""
    return compile_error(workdir, case, *GOLDEN_CASES[case]), GOLDEN_CASES[case][0]


def test_unknown_named_configuration_says_the_srdf_defines_none(workdir):
    err, text = case_error(workdir, "unknown_named_configuration")
    assert "home" in err.message and "group_state" in err.hint
    assert located(err, text, "home")


@pytest.mark.parametrize("case", ["all_probabilities_zero_by_kind", "all_probabilities_zero_by_edge"])
def test_all_probabilities_zero_out_of_a_state_hints_its_transitions(workdir, case):
    err, text = case_error(workdir, case)
    assert "transit" in err.hint and "grasp" in err.hint
    assert located(err, text, "grasp" if case.endswith("kind") else '"ur5.gripper grasps box.top" 0')


@pytest.mark.parametrize("case", ["grasp_probability_zero_by_kind", "grasp_probability_zero_by_edge"])
def test_a_goal_that_moves_an_object_no_allowed_way_grasps_is_refused_at_its_statement(workdir, case):
    """The box moves on the table it stands on: its goal is the start's own state, reached by standing still,
    but it only leaves its leaf held, and every grasp of it has probability 0 (`plan check` said ok, and
    `plan` searched to its limit)."""
    err, text = case_error(workdir, case)
    assert "the goal moves box" in err.message and "probability above 0" in err.hint
    assert located(err, text, "box on table.top at (-0.1, 0.25)")


def test_joint_limit_error_states_units(workdir):
    err, _ = case_error(workdir, "joint_value_outside_limits")
    assert "400 deg" in err.message
    assert "rad" in err.hint and "deg" in err.hint


def test_scene_pose_of_a_free_flying_object_is_rejected(workdir):
    err, text = case_error(workdir, "free_flying_object_placed_at_a_pose")
    assert located(err, text, "box at") and "box on <surface>" in err.hint


@pytest.mark.parametrize("case", ["free_of_an_unknown_robot", "free_of_an_object"])
def test_free_of_a_name_that_is_not_a_robot_is_rejected(workdir, case):
    err, text = case_error(workdir, case)
    name = "ur6" if "unknown" in case else "box"
    assert "ur5" in err.hint and located(err, text, f"{name} free")


def test_free_in_the_scene_is_rejected(workdir):
    err, text = case_error(workdir, "free_in_the_scene")
    assert "goal" in err.message and located(err, text, "ur5 free")


@pytest.mark.parametrize("how", ["at", "on"])
def test_model_placed_twice_is_rejected_at_the_second(workdir, how):
    err, text = case_error(workdir, f"model_placed_twice_{how}")
    second = "ur5 at (0, 0, 0.8)" if how == "at" else "box on table.top at (0.1, 0.1)"
    first = "ur5 at (0, 0, 0.75)" if how == "at" else BOX.strip()
    assert located(err, text, second)
    assert f"line {text.splitlines().index('    ' + first) + 1}" in err.hint


@pytest.mark.parametrize("where", ["scene", "goal"])
def test_point_outside_the_surface_is_rejected(workdir, where):
    err, text = case_error(workdir, f"point_outside_the_surface_in_{where}")
    assert located(err, text, "(2, 0)")
    assert (err.span.end_column - err.span.column) == len("(2, 0)")
    assert "-0.38 to 0.38" in err.hint and "-0.58 to 0.58" in err.hint


def test_goal_box_inside_the_robot_base_is_rejected(workdir):
    err, text = case_error(workdir, "goal_box_inside_the_robot_base")
    assert "goal" in err.message and "box/" in err.message and "ur5/base_link" in err.message
    assert "shoulder" not in err.message  # the free arm moves away; only its base stays
    assert located(err, text, "box on table.top at (-0.2, 0)")


def test_goal_box_where_the_free_arm_starts_compiles(workdir):
    """With `elbow_joint = 150 deg` the UR5's tool0 is inside a box at (-0.38, 0.06): the arm moves away."""
    arm = ARM.replace("elbow_joint = 90", "elbow_joint = 150")
    spec = workdir / "goal_under_arm.task"
    spec.write_text(task(scene=f"{arm}\n{BOX}", goal="    box on table.top at (-0.38, 0.06)\n    ur5 free"))
    compiled = compile_task(str(spec))
    box = compiled.problem.scene.model.joints[compiled.problem.scene.joint_id("box/root_joint")]
    q = compiled.problem.goal.template
    pairs = CollisionChecker(compiled.problem.scene).colliding_pairs(q)
    assert any("tool0" in a + b for a, b in pairs), "the case no longer tests a goal under the arm"
    assert q[box.idx_q] == pytest.approx(0.5 - 0.38)


def test_on_in_a_task_without_free_flying_objects(workdir):
    err, text = case_error(workdir, "articulated_object_placed_on_a_surface")
    assert located(err, text, "door on") and "door.hinge" in err.hint


@pytest.mark.parametrize("case", ["object_resting_on_its_own_surface", "object_stacked_on_another_object"])
def test_object_resting_on_an_object_is_rejected(workdir, case):
    err, text = case_error(workdir, case)
    assert located(err, text, "box.bottom") and err.hint == "surfaces are: table.top"


def test_unknown_object_on_a_surface_says_unknown(workdir):
    err, _ = case_error(workdir, "unknown_object_on_a_surface")
    assert err.message == "unknown object 'crate'" and "box" in err.hint


def test_model_given_a_joint_value_names_the_mistake(workdir):
    err, _ = case_error(workdir, "model_given_a_joint_value")
    assert "''" not in err.message and "ur5.<joint>" in err.format()


def test_unknown_model_of_a_joint_points_at_the_model_only(workdir):
    err, text = case_error(workdir, "joint_of_unknown_model")
    assert located(err, text, "ur6.elbow_joint") and err.span.end_column - err.span.column == len("ur6")


def test_joint_value_on_a_free_flying_root_says_how_to_place_it(workdir):
    err, _ = case_error(workdir, "joint_value_on_a_free_flying_root")
    assert "box on" in err.format()


def test_same_file_imported_twice_says_so(workdir):
    err, text = case_error(workdir, "same_file_imported_twice")
    assert "twice" in err.message and "name:" not in err.hint
    assert err.span.column == text.splitlines()[0].rindex('"affordances/table.yaml"') + 1


def test_import_of_a_folder_hints_its_affordance_files(workdir):
    err, _ = case_error(workdir, "import_of_a_folder")
    assert "Errno" not in err.message and "box.yaml" in err.hint


@pytest.mark.parametrize("case", ["task_without_a_robot", "task_without_imports", "empty_file"])
def test_task_level_mistakes_point_at_the_first_line(workdir, case):
    err, _ = case_error(workdir, case)
    assert err.span.line == 1


@pytest.mark.parametrize("case", ["task_without_a_goal_block", "empty_goal_block"])
def test_task_without_a_goal_is_rejected(workdir, case):
    err, text = case_error(workdir, case)
    assert err.message == "the task has no goal" and "goal {" in err.hint
    line = text.splitlines().index("goal {" if case == "empty_goal_block" else "}") + 1
    assert err.span.line == line


def test_goal_on_another_surface_compiles_with_a_state_per_surface(workdir):
    """Moving an object between surfaces is a task, not a mistake: free states per surface, one release each."""
    text = task(
        imports=PICK_IMPORTS + ', "more/table2.yaml"',
        scene=f"{ARM}\n    table2 at (-0.5, 0, 0)\n{BOX}",
        goal="    box on table2.top at (0, 0)",
    )
    folder = workdir / "more_another_surface"
    folder.mkdir(exist_ok=True)
    (folder / "table2.yaml").write_text(TABLE2, encoding="utf-8")
    path = workdir / "another_surface.task"
    path.write_text(
        text.replace('"more/table2.yaml"', '"more_another_surface/table2.yaml"'), encoding="utf-8"
    )
    compiled = compile_task(str(path))
    names = [s.name for s in compiled.graph.main_states()]
    assert names == ["ur5.gripper grasps box.top", "box on table.top", "box on table2.top"]
    assert compiled.problem.start_state.name == "box on table.top"
    assert compiled.problem.goal.state.name == "box on table2.top"
    releases = [
        t.name for t in compiled.graph.transitions["ur5.gripper grasps box.top"] if t.kind == "release"
    ]
    assert len(releases) == 2
