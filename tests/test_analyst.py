"""The compiler as an analyst (issue 12): a corpus of infeasible or mis-stated tasks made from the specs, each
diagnosed with its cause, by the compile-time checks (exit 2, at the statement), by `plan check
--feasibility` (exit 1), or by the failure report of a `plan` run with a small budget (exit 1, the report in
the unsolved plan file). Each case asserts the cause, not only the exit code."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from leafwise.cli.main import main

SPECS = Path(__file__).resolve().parents[1] / "specs"

UR5_GOAL = "box on table.top at (-0.1, 0.25) yaw 90 deg"
UR5_START = "box on table.top at (-0.1, -0.25)\n"
GRASPS_BOX = "    allow pr2.* grasps box.top\n"

# name: (spec, [(old, new), ...], expected fragments of the message, the statement it points at or None)
STATIC = {
    "goal_spot_beyond_reach": (
        "ur5_pick_place",
        [(UR5_GOAL, "box on table.top at (0.37, 0.57)")],
        ["box.top is out of reach at its goal", "1.04 m from ur5's base", "reaches at most"],
        "box on table.top at (0.37, 0.57)",
    ),
    "start_spot_beyond_reach": (
        "ur5_pick_place",
        [(UR5_START, "box on table.top at (0.37, -0.57)\n")],
        ["box.top is out of reach where it starts", "from ur5's base"],
        "box on table.top at (0.37, -0.57)",
    ),
    "robot_five_km_away": (
        "ur5_pick_place",
        [("ur5 at (0, 0, 0.75)", "ur5 at (5000, 0, 0.75)")],
        ["out of reach where it starts", "4999.6"],
        "box on table.top at (-0.1, -0.25)",
    ),
    "start_box_in_the_robot_base": (
        "ur5_pick_place",
        [("table at (0.5, 0, 0)", "table at (0.2, 0, 0)"), (UR5_START, "box on table.top at (-0.2, 0.0)\n")],
        ["start configuration is in collision", "ur5 and box collide", "ur5/base_link_0 / box/box_0"],
        "box on table.top at (-0.2, 0.0)",
    ),
    "start_arm_folded_into_itself": (
        "ur5_pick_place",
        [("ur5.elbow_joint = 90 deg", "ur5.elbow_joint = 170 deg")],
        ["start configuration is in collision", "ur5 collides with itself"],
        "ur5.elbow_joint = 170 deg",
    ),
    "goal_box_in_the_robot_base": (
        "ur5_pick_place",
        [("table at (0.5, 0, 0)", "table at (0.2, 0, 0)"), (UR5_GOAL, "box on table.top at (-0.2, 0.0)")],
        ["goal configuration is in collision", "ur5/base_link_0 / box/box_0"],
        "box on table.top at (-0.2, 0.0)",
    ),
    "joint_beyond_its_limit": (
        "ur5_pick_place",
        [("ur5.elbow_joint = 90 deg", "ur5.elbow_joint = 400 deg")],
        ["outside the joint's limits"],
        "400 deg",
    ),
    "goal_equal_to_the_start": (
        "ur5_pick_place",
        [(UR5_GOAL, "box on table.top at (-0.1, -0.25)")],
        ["the goal is already met at the start"],
        "goal {",
    ),
    "every_joint_locked": (
        "ur5_pick_place",
        [(UR5_START, UR5_START + "    lock ur5.*\n")],
        ["`lock ur5.*` locks every joint of ur5 (6 joints)"],
        "lock ur5.*",
    ),
    "the_only_grasp_forbidden": (
        "ur5_pick_place",
        [("planner {", "grasps {\n    forbid ur5.gripper grasps box.top\n}\n\nplanner {")],
        ["the grasp rules allow no gripper to hold any handle"],
        "forbid ur5.gripper grasps box.top",
    ),
    "goal_spot_off_the_table": (
        "ur5_pick_place",
        [(UR5_GOAL, "box on table.top at (-0.1, 0.9)")],
        ["(-0.1, 0.9) is outside table.top"],
        "(-0.1, 0.9)",
    ),
    "goal_needs_a_forbidden_grasp": (
        "box_in_drawer",
        [(GRASPS_BOX, "    forbid pr2.* grasps box.top\n")],
        ["the goal moves box, but no gripper may grasp it", "`forbid pr2.* grasps box.top`"],
        "box on cabinet.inside at (0, 0)",
    ),
    "goal_needs_a_grasp_no_rule_allows": (
        "box_in_drawer",
        [(GRASPS_BOX, "")],
        ["the goal moves box, but no gripper may grasp it", "no `allow` rule names box.top"],
        "box on cabinet.inside at (0, 0)",
    ),
    "door_beyond_reach": (
        "door",
        [("ur5 at (0.75, 0.45, 0)", "ur5 at (1.95, 0.45, 0)")],
        ["door.handle is out of reach where it starts", "from ur5's base"],
        "door.hinge = 0",
    ),
    "door_goal_is_the_start": (
        "door",
        [("door.hinge = 60 deg", "door.hinge = 0 deg")],
        ["the goal is already met at the start"],
        "goal {",
    ),
    "door_goal_beyond_the_hinge_limit": (
        "door",
        [("door.hinge = 60 deg", "door.hinge = 400 deg")],
        ["outside the joint's limits"],
        "400 deg",
    ),
    "pr2_in_the_wall": (
        "pr2_door",
        [("pr2 at (", "pr2 at (-2.5, 0.5, 0) rpy (0, 0, 0) # was (")],
        ["start configuration is in collision", "pr2 and apartment collide"],
        "pr2 at (-2.5, 0.5, 0)",
    ),
    "pr2_door_goal_is_the_start": (
        "pr2_door",
        [("apartment_door.hinge = 80 deg", "apartment_door.hinge = 0")],
        ["the goal is already met at the start"],
        "goal {",
    ),
    "door_blocked_by_a_wall_at_its_goal": (
        "door",
        [
            ('"affordances/door.yaml"', '"affordances/door.yaml", "affordances/wall.yaml"'),
            ("    door at (0, 0, 0)\n", "    door at (0, 0, 0)\n    wall at (0.17, 0.3, 0)\n"),
        ],
        ["the goal configuration is in collision: door and wall collide", "door/leaf_0 / wall/wall_0"],
        "door.hinge = 60 deg",
    ),
    "box_start_in_the_pr2": (
        "box_in_drawer",
        [("pr2 at (-1.4, 0.5, 0)", "pr2 at (-1.2, -0.05, 0)")],
        ["start configuration is in collision", "pr2"],
        "box on apartment.table_top at (0.3, 0.3)",
    ),
}


# obstacles for the door: a low wall its leaf meets at 60 deg, a post it sweeps through on the way there
OBSTACLES = {"wall": "0.12 0.05 0.3", "post": "0.04 0.04 0.3"}
OBSTACLE_URDF = """<?xml version="1.0"?>
<robot name="{name}">
  <link name="{name}">
    <visual><origin xyz="0 0 0.15"/><geometry><box size="{size}"/></geometry></visual>
    <collision><origin xyz="0 0 0.15"/><geometry><box size="{size}"/></geometry></collision>
  </link>
</robot>
"""


@pytest.fixture(scope="module")
def corpus(spec_folder) -> Path:
    """A folder with the specs' affordance files and models, where the cases' tasks are written, and the
    obstacles and the big box some cases import."""
    root = spec_folder
    for name, size in OBSTACLES.items():
        (root / "models" / f"{name}.urdf").write_text(OBSTACLE_URDF.format(name=name, size=size), "utf-8")
        (root / "affordances" / f"{name}.yaml").write_text(
            f"kind: environment\nname: {name}\nurdf: ../models/{name}.urdf\n", "utf-8"
        )
    big_box(root)
    return root


def write_case(root: Path, name: str, spec: str, changes) -> Path:
    text = (SPECS / f"{spec}.task").read_text(encoding="utf-8")
    for old, new in changes:
        assert old in text, f"case {name}: {old!r} is not in {spec}.task"
        text = text.replace(old, new, 1)
    path = root / f"{name}.task"
    path.write_text(text, encoding="utf-8")
    return path


def run(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return code, out, err


@pytest.mark.parametrize("name", sorted(STATIC))
def test_compile_time_checks_name_the_cause_at_the_statement(name, corpus, capsys):
    spec, changes, fragments, at = STATIC[name]
    path = write_case(corpus, name, spec, changes)
    code, _, err = run(capsys, "check", path)
    assert code == 2, err
    head = err.splitlines()[0]
    for fragment in fragments:
        assert fragment in err, f"{fragment!r} not in {err!r}"
    m = re.match(r".*?:(\d+):(\d+): error:", head)
    assert m, head
    if at is not None:
        line = path.read_text(encoding="utf-8").splitlines()[int(m.group(1)) - 1]
        assert at in line, f"points at {line!r}, not at {at!r}"


def test_the_reach_bound_is_a_bound(corpus):
    """No configuration drawn puts the UR5's gripper further from its base than the reach says."""
    import numpy as np
    import pinocchio as pin

    from leafwise.compiler.check.reach import arm_reach
    from leafwise.compiler.compile import compile_task
    from leafwise.compiler.graph.spec import graph_spec

    compiled = compile_task(str(SPECS / "ur5_pick_place.task"), visuals=False)
    scene = compiled.problem.scene
    gripper = graph_spec(compiled.resolved, scene).grippers[0]
    reach = arm_reach(scene, gripper, compiled.problem.q_start, {})
    assert 0.9 < reach.radius < 1.1  # the UR5 reaches about 0.85 m to its flange, and the gripper is on it
    model, data = scene.model, scene.model.createData()
    rng = np.random.default_rng(7)
    fid = scene.frame_id(gripper.frame)
    for _ in range(2000):
        q = compiled.problem.q_start.copy()
        q[:6] = rng.uniform(model.lowerPositionLimit[:6], model.upperPositionLimit[:6])
        pin.framesForwardKinematics(model, data, q)
        assert np.linalg.norm(data.oMf[fid].translation - reach.base) <= reach.radius + 1e-6


# ---- plan check --feasibility --------------------------------------------------------------------------

FEASIBILITY = {
    "goal_spot_at_the_edge_of_reach": (
        "ur5_pick_place",
        [(UR5_GOAL, "box on table.top at (0.32, 0.45)")],
        ["no transition into the goal worked", "pregrasp ur5.gripper/box.top"],
    ),
    "a_box_too_big_for_the_gripper": (
        "ur5_pick_place",
        [('"affordances/box.yaml"', '"affordances/big_box.yaml"')],
        [
            "no transition out of the start worked",
            "the furthest tries passed 1 of 4 steps",
            "box/box_0 collided",
        ],
    ),
}


def big_box(root: Path) -> None:
    """A 12 cm cube: the UR5 gripper opens 5.5 cm."""
    urdf = (root / "models" / "box.urdf").read_text(encoding="utf-8")
    (root / "models" / "big_box.urdf").write_text(urdf.replace("0.04 0.04 0.04", "0.12 0.12 0.12"), "utf-8")
    yaml = (root / "affordances" / "box.yaml").read_text(encoding="utf-8")
    yaml = yaml.replace("../models/box.urdf", "../models/big_box.urdf").replace("0.02", "0.06")
    (root / "affordances" / "big_box.yaml").write_text(yaml, encoding="utf-8")


@pytest.mark.parametrize("name", sorted(FEASIBILITY))
def test_feasibility_check_finds_the_transition_that_fails(name, corpus, capsys):
    spec, changes, fragments = FEASIBILITY[name]
    path = write_case(corpus, name, spec, changes)
    code, out, err = run(capsys, "check", "--feasibility", path)
    assert code == 1, out + err
    verdict = out.strip().splitlines()[-1]
    assert verdict.startswith("likely infeasible: ")
    for fragment in fragments:
        assert fragment in verdict, f"{fragment!r} not in {verdict!r}"


@pytest.mark.parametrize("spec", sorted(p.stem for p in SPECS.glob("*.task")))
def test_feasibility_check_passes_the_specs(spec, capsys):
    code, out, err = run(capsys, "check", "--feasibility", SPECS / f"{spec}.task")
    assert code == 0, out + err
    assert "transitions" in out and "likely infeasible" not in out


# ---- the failure report of `plan` ----------------------------------------------------------------------

REPORTED = {
    "goal_spot_at_the_edge_of_reach": (
        "ur5_pick_place",
        [(UR5_GOAL, "box on table.top at (0.32, 0.45)")],
        ["no `ur5.gripper grasps box.top` succeeded at the goal", "pregrasp ur5.gripper/box.top"],
    ),
    "a_box_too_big_for_the_gripper": (
        "ur5_pick_place",
        [('"affordances/box.yaml"', '"affordances/big_box.yaml"')],
        ["no `ur5.gripper grasps box.top` succeeded", "box/box_0 collided"],
    ),
    "door_swing_blocked_by_a_post": (
        "door",
        [
            ('"affordances/door.yaml"', '"affordances/door.yaml", "affordances/post.yaml"'),
            ("    door at (0, 0, 0)\n", "    door at (0, 0, 0)\n    post at (0.26, 0.15, 0)\n"),
        ],
        ["the two trees never met", "most blocked paths stopped on door/leaf_0 / post/post_0"],
    ),
}


@pytest.mark.parametrize("name", sorted(REPORTED))
def test_failure_report_names_the_cause_and_is_in_the_plan_file(name, corpus, capsys):
    spec, changes, fragments = REPORTED[name]
    path = write_case(corpus, name, spec, changes)
    out_file = corpus / f"{name}.plan.json"
    code, out, err = run(capsys, path, "--iterations", 200, "--time-limit", 10, "--no-rrd", "--out", out_file)
    assert code == 1, out + err
    first = out.splitlines()[0]
    assert first.startswith("why: ")
    for fragment in fragments:
        assert fragment in first, f"{fragment!r} not in {first!r}"
    data = json.loads(out_file.read_text(encoding="utf-8"))
    report = data["diagnosis"]
    assert report["cause"] == first.removeprefix("why: ")
    assert set(report) >= {"states", "unreached", "transitions", "goal_configurations", "closest"}
    assert report["transitions"] and all(
        t["attempts"] >= t["reached"] + t["partial"] for t in report["transitions"]
    )
    nodes = sum(v["start"]["nodes"] + v["goal"]["nodes"] for v in report["states"].values())
    assert nodes == data["stats"]["nodes"]


def test_a_solved_plan_has_no_diagnosis(tmp_path, capsys):
    out_file = tmp_path / "p.json"
    code, _, _ = run(capsys, SPECS / "ur5_pick_place.task", "--no-rrd", "--quiet", "--out", out_file)
    assert code == 0
    assert "diagnosis" not in json.loads(out_file.read_text(encoding="utf-8"))


# ---- pruning --------------------------------------------------------------------------------------------


def test_states_reached_only_through_weight_0_transitions_are_pruned(corpus, capsys):
    zero = "".join(
        f'    "pr2.l_gripper grasps box.top | {where}" 0\n'
        for where in (
            "box on apartment.table_top",
            "box on cabinet.inside",
            "pr2.r_gripper grasps cabinet.handle, box on apartment.table_top",
            "pr2.r_gripper grasps cabinet.handle, box on cabinet.inside",
        )
    )
    path = write_case(
        corpus, "zero", "box_in_drawer", [("planner {", f"probabilities {{\n{zero}}}\n\nplanner {{")]
    )
    code, out, _ = run(capsys, "graph", path)
    assert code == 0
    assert out.strip().splitlines()[-1] == (
        "pruned: states on no path from the start to the goal: 10 -> 8 states (40 -> 25 with waypoints), "
        "38 -> 26 transitions, 98 -> 60 edges"
    )
    assert "pr2.l_gripper grasps box.top  [priority" not in out  # the state where only the left hand holds it


def test_nothing_is_pruned_from_the_specs(capsys):
    code, out, _ = run(capsys, "graph", SPECS / "box_in_drawer.task")
    assert code == 0
    assert out.strip().splitlines()[-1].startswith("pruned: nothing; all 10 states")


def test_a_surface_on_a_link_without_collision_geometry_is_named(corpus, capsys):
    """A contact on a geometry-less link (a URDF frame): nothing could be allowed to touch it, so the start
    collided for a reason nothing named; now the affordance file's `link:` is pointed at."""
    urdf = (corpus / "models" / "table.urdf").read_text(encoding="utf-8")
    frame = '<link name="top_frame"/><joint name="top_joint" type="fixed"><parent link="table"/>'
    frame += '<child link="top_frame"/><origin xyz="0 0 0.75"/></joint></robot>'
    (corpus / "models" / "framed_table.urdf").write_text(urdf.replace("</robot>", frame), "utf-8")
    yaml = (corpus / "affordances" / "table.yaml").read_text(encoding="utf-8")
    yaml = yaml.replace("../models/table.urdf", "../models/framed_table.urdf").replace(
        "link: table", "link: top_frame"
    )
    yaml = yaml.replace(", 0.75]", ", 0.0]")
    (corpus / "affordances" / "framed_table.yaml").write_text(yaml, encoding="utf-8")
    path = write_case(
        corpus, "framed", "ur5_pick_place", [('"affordances/table.yaml"', '"affordances/framed_table.yaml"')]
    )
    code, _, err = run(capsys, "check", path)
    assert code == 2
    assert "contact surface 'table.top' is on link 'top_frame', which has no collision geometry" in err
    assert "framed_table.yaml:" in err.splitlines()[0]
