"""The `plan` command: exit codes (0 solved, 1 not solved or a plan that fails verification, 2 a user's
mistake), what it prints, and never a traceback; in-process through main(argv), and as a real process."""

from __future__ import annotations

import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from leafwise.cli.main import main

SPECS = Path(__file__).resolve().parents[1] / "specs"
PICK_PLACE = SPECS / "ur5_pick_place.task"
DOOR = SPECS / "door.task"
QUICK = ["--no-rrd", "--quiet"]


def plan(*argv) -> subprocess.CompletedProcess:
    """`plan argv...` as its own process (the `plan` script's module), output captured."""
    command = [sys.executable, "-m", "leafwise.cli.main", *map(str, argv)]
    return subprocess.run(command, capture_output=True, text=True, timeout=120, check=False)


def run(capsys, *argv) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of main(argv) in this process; stderr never holds a traceback."""
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in err and "Traceback" not in out
    return code, out, err


@pytest.fixture(scope="module")
def solved_plan(tmp_path_factory) -> Path:
    """The plan of specs/ur5_pick_place.task, written by a real `plan` process that exits 0."""
    out = tmp_path_factory.mktemp("cli") / "p.json"
    done = plan(PICK_PLACE, "--time-limit", 20, "--out", out, *QUICK)
    assert done.returncode == 0, done.stderr
    assert "Traceback" not in done.stderr
    assert out.is_file()
    return out


# ---- real exit codes ----------------------------------------------------------------------------------


def test_solved_spec_exits_0_and_writes_the_plan(solved_plan):
    data = json.loads(solved_plan.read_text(encoding="utf-8"))
    assert data["solved"] is True and data["segments"]


def test_process_exits_1_when_the_budget_is_too_small(tmp_path):
    done = plan(DOOR, "--iterations", 1, "--no-rrd", "--out", tmp_path / "d.json")
    assert done.returncode == 1, done.stderr
    assert "Traceback" not in done.stderr


def test_process_exits_2_on_an_unknown_flag_with_no_traceback():
    done = plan(DOOR, "--sed", 3)
    assert done.returncode == 2
    assert "Traceback" not in done.stderr and "--seed" in done.stderr


# ---- planning that fails is a report, exit 1 --------------------------------------------------------


def test_unsolvable_budget_reports_iterations_nodes_per_state_and_leaves(capsys, tmp_path):
    code, out, err = run(capsys, DOOR, "--iterations", 1, "--no-rrd", "--out", tmp_path / "d.json")
    assert code == 1, err
    assert "no plan found" in out
    assert re.search(r"\b1 iterations\b", out) and "leaves" in out
    assert out.startswith("why: ")  # the failure report's first sentence
    assert re.search(r"^\s+\d+ \(\d+\) \|\s+\d+ \(\d+\)\s+free$", out, re.MULTILINE), out
    assert (tmp_path / "d.json").is_file()


# ---- a user's mistake is one message, exit 2 ----------------------------------------------------------


def test_unknown_flag_suggests_the_closest_flag_first(capsys):
    code, _, err = run(capsys, DOOR, "--sed", 3)
    assert code == 2
    assert "unknown flag '--sed'" in err
    assert re.search(r"hint: flags are: --seed\b", err), err


def test_missing_spec_file_exits_2(capsys, tmp_path):
    code, _, err = run(capsys, tmp_path / "nowhere.task", *QUICK)
    assert code == 2
    assert "error: no such file" in err and "nowhere.task" in err


def test_spec_with_a_syntax_error_exits_2_with_its_location(capsys, tmp_path):
    spec = tmp_path / "broken.task"
    spec.write_text('import "affordances/ur5.yaml"\n\nscene {\n    ur5 at (0, 0\n}\n', encoding="utf-8")
    code, _, err = run(capsys, spec, *QUICK, "--out", tmp_path / "b.json")
    assert code == 2
    assert re.match(rf"{re.escape(str(spec))}:\d+:\d+: error: ", err), err
    assert err.count("error:") == 1 and "^" in err
    assert not (tmp_path / "b.json").exists()


@pytest.mark.parametrize("value", ["-1", "0", "abc"])
def test_bad_time_limit_exits_2(capsys, tmp_path, value):
    code, _, err = run(capsys, DOOR, f"--time-limit={value}", *QUICK, "--out", tmp_path / "d.json")
    assert code == 2
    assert "--time-limit" in err and "hint:" in err
    assert not (tmp_path / "d.json").exists()


@pytest.mark.parametrize("value", ["0", "-3"])
def test_non_positive_iterations_flag_exits_2(capsys, tmp_path, value):
    code, _, err = run(capsys, DOOR, f"--iterations={value}", *QUICK, "--out", tmp_path / "d.json")
    assert code == 2 and "--iterations" in err and "hint:" in err
    assert not (tmp_path / "d.json").exists()


def test_no_arguments_exits_2_with_the_usage(capsys):
    code, _, err = run(capsys)
    assert code == 2 and "hint: usage: plan SPEC.task" in err


def test_verify_of_a_missing_file_exits_2(capsys, tmp_path):
    code, _, err = run(capsys, "verify", tmp_path / "nowhere.json")
    assert code == 2 and "error: no such file" in err


@pytest.mark.parametrize("content", ["not json", "{}"], ids=["not_json", "no_format"])
def test_verify_of_a_file_that_is_not_a_plan_exits_2(capsys, tmp_path, content):
    path = tmp_path / "x.json"
    path.write_text(content, encoding="utf-8")
    code, _, err = run(capsys, "verify", path)
    assert code == 2 and "x.json" in err and "hint:" in err


# ---- check, graph, verify -----------------------------------------------------------------------------


def test_check_prints_state_and_edge_counts(capsys):
    code, out, _ = run(capsys, "check", DOOR)
    assert code == 0
    assert re.search(r": ok: \d+ states \(\d+ with waypoints\), \d+ edges", out), out


def test_graph_writes_a_dot_file(capsys, tmp_path):
    dot = tmp_path / "out.dot"
    code, out, _ = run(capsys, "graph", DOOR, "--dot", dot)
    assert code == 0
    assert out.startswith("states (")
    assert dot.read_text(encoding="utf-8").startswith("digraph")


def test_verify_of_a_good_plan_exits_0(capsys, solved_plan):
    code, out, _ = run(capsys, "verify", solved_plan)
    assert code == 0 and ": ok" in out


def _box_offset(data: dict) -> int:
    """Index of box/root_joint's first coordinate (x) in a configuration."""
    offset = 0
    for joint in data["joints"]:
        if joint["name"] == "box/root_joint":
            return offset
        offset += joint["nq"]
    raise AssertionError("the plan has no box/root_joint")


def test_verify_of_a_plan_with_a_moved_box_exits_1(capsys, solved_plan, tmp_path):
    data = json.loads(solved_plan.read_text(encoding="utf-8"))
    segment = next(s for s in data["segments"] if s["state"] == "free")  # nobody holds the box
    assert len(segment["configurations"]) > 2
    middle = segment["configurations"][len(segment["configurations"]) // 2]
    middle[_box_offset(data)] += 0.05  # [m]
    tampered = tmp_path / "tampered.json"
    tampered.write_text(json.dumps(data), encoding="utf-8")
    code, _, err = run(capsys, "verify", tampered)
    assert code == 1
    assert "problem" in err and "box" in err


def test_verify_finds_the_task_by_the_plan_or_by_the_flag(capsys, solved_plan, tmp_path):
    data = json.loads(solved_plan.read_text(encoding="utf-8"))
    moved = tmp_path / "moved.json"
    moved.write_text(json.dumps({**data, "task_file": "/nowhere/x.task", "task": "x.task"}), encoding="utf-8")
    code, _, err = run(capsys, "verify", moved)
    assert code == 2 and "cannot find the task" in err and "--task" in err
    code, out, _ = run(capsys, "verify", moved, "--task", PICK_PLACE)
    assert code == 0 and ": ok" in out


def test_verify_against_a_changed_task_exits_2(capsys, solved_plan, tmp_path):
    spec = tmp_path / "changed.task"
    spec.write_text(PICK_PLACE.read_text(encoding="utf-8") + "# edited\n", encoding="utf-8")
    code, _, err = run(capsys, "verify", solved_plan, "--task", spec)
    assert code == 2 and "not the task the plan was made for" in err


def test_verify_of_a_version_1_plan_says_to_plan_again(capsys, solved_plan, tmp_path):
    data = json.loads(solved_plan.read_text(encoding="utf-8"))
    old = tmp_path / "old.json"
    old.write_text(json.dumps({**data, "format": "leafwise.plan/1"}), encoding="utf-8")
    code, _, err = run(capsys, "verify", old)
    assert code == 2 and "plan the task again" in err


def test_verify_of_an_unsolved_plan_says_so_and_exits_1(tmp_path, capsys):
    out = tmp_path / "unsolved.json"
    spec = str(SPECS / "door.task")
    assert main([spec, "--iterations", "1", "--no-rrd", "--quiet", "--out", str(out)]) == 1
    capsys.readouterr()
    assert main(["verify", str(out)]) == 1
    assert "unsolved" in capsys.readouterr().err


# ---- locked joints ------------------------------------------------------------------------------------


def _offset(data: dict, name: str) -> int:
    offset = 0
    for joint in data["joints"]:
        if joint["name"] == name:
            return offset
        offset += joint["nq"]
    raise AssertionError(f"the plan has no {name}")


BAXTER_1_BOX = SPECS.parent / "bench" / "problems" / "baxter_1_boxes.task"  # locks the fingers and the head


@pytest.fixture(scope="module")
def locked_plan(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("locked") / "p.json"
    assert main([str(BAXTER_1_BOX), "--time-limit", "30", "--out", str(out), *QUICK]) == 0
    return out


def test_a_locked_joint_keeps_its_start_value_all_along_the_plan(locked_plan):
    data = json.loads(locked_plan.read_text(encoding="utf-8"))
    locked = {j["name"]: j["locked"] for j in data["joints"] if "locked" in j}
    assert locked == {
        "baxter/head_pan": [0.0],
        "baxter/l_gripper_l_finger_joint": [0.02],
        "baxter/l_gripper_r_finger_joint": [-0.02],
        "baxter/r_gripper_l_finger_joint": [0.02],
        "baxter/r_gripper_r_finger_joint": [-0.02],
    }
    for name, (value,) in locked.items():
        i = _offset(data, name)
        values = [q[i] for s in data["segments"] for q in s["configurations"]]
        assert values and max(abs(v - value) for v in values) < 1e-9, name


def test_verify_of_a_plan_that_moves_a_locked_joint_exits_1(capsys, locked_plan, tmp_path):
    data = json.loads(locked_plan.read_text(encoding="utf-8"))
    data["segments"][0]["configurations"][-1][_offset(data, "baxter/head_pan")] += 0.01
    tampered = tmp_path / "tampered.json"
    tampered.write_text(json.dumps(data), encoding="utf-8")
    code, _, err = run(capsys, "verify", tampered)
    assert code == 1 and "locked joint baxter/head_pan" in err


def test_graph_lists_the_constraints_of_every_state_once(capsys):
    code, out, _ = run(capsys, "graph", BAXTER_1_BOX)
    assert code == 0
    assert out.splitlines()[0].startswith("in every state: locked baxter.head_pan, ")
    assert out.count("locked baxter.head_pan") == 1


def test_a_reader_that_leaves_early_gets_no_traceback():
    """`plan graph SPEC | head -1`: the pipe closes under the writer, which exits as a shell tool does."""
    cmd = [sys.executable, "-m", "leafwise.cli.main", "graph", str(SPECS / "box_in_drawer.task")]
    proc = subprocess.Popen(cmd, cwd=SPECS.parent, stdout=subprocess.PIPE, stderr=subprocess.PIPE)
    proc.stdout.close()  # the reader leaves before the first line: every write then fails, whatever the speed
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141, err
    assert "Traceback" not in err


def test_a_plan_the_strict_verify_refuses_is_not_called_solved(capsys, tmp_path, monkeypatch):
    """`plan` verifies what it found before it exits 0: a plan the verifier refuses (here, a verifier made
    to refuse everything) is said to be a defect of the planner, and the command exits 1."""
    from leafwise.runtime.plan import verify
    from leafwise.runtime.plan.verify_report import VerifyReport

    def refuse(data, problem):
        report = real(data, problem)
        planted = "support: box: resting outside its polygon (a planted problem)"
        return VerifyReport(False, (*report.problems, planted), report.checked)

    real = verify.verify_plan
    monkeypatch.setattr(verify, "verify_plan", refuse)
    code, _, err = run(capsys, DOOR, "--time-limit", 20, "--out", tmp_path / "d.json", *QUICK)
    assert code == 1
    assert "fails `plan verify`" in err and "a planted problem" in err
    assert (tmp_path / "d.json").is_file()  # kept, to be reported
