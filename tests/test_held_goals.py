"""A goal with an object held (issue 16): `<robot>.<gripper> grasps <object>.<handle>` in the goal; its
misuses are located errors (golden); a plan ends with the grasp held, and `plan verify` checks that it does."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from golden_util import assert_golden

from leafwise.cli.main import main
from leafwise.compiler.compile import compile_task
from leafwise.errors import CompileError

SPECS = Path(__file__).resolve().parents[1] / "specs"
GOAL = "    box on table.top at (-0.1, 0.25) yaw 90 deg\n"
START = "    box on table.top at (-0.1, -0.25)\n"

MISUSES = {  # name: (the goal's lines instead of the box's spot, extra scene lines, extra blocks)
    "held_and_on_a_surface": ("    ur5.gripper grasps box.top\n    box on table.top at (0, 0)\n", "", ""),
    "unknown_gripper": ("    ur5.grip grasps box.top\n", "", ""),
    "unknown_handle": ("    ur5.gripper grasps box.side\n", "", ""),
    "one_gripper_twice": ("    ur5.gripper grasps box.top\n    ur5.gripper grasps box.top\n", "", ""),
    "held_at_the_start": (GOAL, "    ur5.gripper grasps box.top\n", ""),
}


@pytest.fixture(scope="module")
def workdir(spec_folder) -> Path:
    return spec_folder


def held_task(workdir: Path, name: str, goal: str, scene: str = "", blocks: str = "") -> Path:
    text = (SPECS / "ur5_pick_place.task").read_text(encoding="utf-8")
    text = text.replace(GOAL, goal).replace(START, START + scene) + blocks
    path = workdir / f"{name}.task"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("case", sorted(MISUSES))
def test_a_misused_held_goal_is_one_located_error(workdir, case):
    path = held_task(workdir, case, *MISUSES[case])
    with pytest.raises(CompileError) as info:
        compile_task(str(path), visuals=False)
    assert_golden(f"errors/held_{case}.txt", info.value.format().replace(str(workdir), "<tmp>"))


def test_the_goal_state_is_the_one_holding_the_handle(workdir):
    compiled = compile_task(
        str(held_task(workdir, "held", "    ur5.gripper grasps box.top\n")), visuals=False
    )
    problem = compiled.problem
    assert problem.goal.state.name == "ur5.gripper grasps box.top"
    box = problem.scene.model.joints[problem.scene.joint_id("box/root_joint")]
    assert problem.goal.free[box.idx_q : box.idx_q + 7].all()  # where the box ends is the grasp's


def test_a_held_goal_is_planned_and_verified(workdir, tmp_path, capsys):
    path = held_task(workdir, "held_plan", "    ur5.gripper grasps box.top\n")
    out = tmp_path / "p.json"
    assert main([str(path), "--no-rrd", "--quiet", "--out", str(out)]) == 0
    data = json.loads(out.read_text(encoding="utf-8"))
    assert data["goal"]["state"] == "ur5.gripper grasps box.top"
    assert main(["verify", str(out)]) == 0
    # the box moved 5 cm out of the gripper at the end: the goal's grasp no longer holds
    names = [j["name"] for j in data["joints"]]
    at = sum(j["nq"] for j in data["joints"][: names.index("box/root_joint")])
    data["segments"][-1]["configurations"][-1][at] += 0.05
    out.write_text(json.dumps(data), encoding="utf-8")
    capsys.readouterr()
    assert main(["verify", str(out)]) == 1
    assert "grasp" in capsys.readouterr().err


def test_the_handover_spec_needs_both_arms(capsys):
    """specs/baxter_handover.task: the right arm cannot reach the bar where it starts."""
    code, out = main(["check", "--feasibility", str(SPECS / "baxter_handover.task")]), capsys.readouterr().out
    assert code == 0
    rows = {line.split(": ")[0].strip(): line for line in out.splitlines() if line.startswith("  start")}
    assert all(
        " 0 / 30" in rows[f"start, free, baxter.r_gripper grasps bar.{end}"]
        for end in ("left_end", "right_end")
    )
    assert any(" 0 / 30" not in row for name, row in rows.items() if "l_gripper" in name)
