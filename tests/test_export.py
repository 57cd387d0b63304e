"""`plan export`: a timed plan as one trajectory per robot (CSV, JSON Lines) a controller can read back, and
a user's mistakes (a bad flag, a bad plan file, an untimed plan) as one message with exit 2."""

from __future__ import annotations

import csv
import json
from pathlib import Path

import pytest

from leafwise.cli.main import main

SPECS = Path(__file__).resolve().parents[1] / "specs"


def run(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in err
    return code, out, err


@pytest.fixture(scope="module")
def plan_file(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("export") / "box.plan.json"
    assert (
        main([str(SPECS / "ur5_pick_place.task"), "--seed", "1", "--no-rrd", "--quiet", "--out", str(out)])
        == 0
    )
    return out


def test_csv_holds_the_robots_joints_times_positions_and_velocities(plan_file, tmp_path, capsys):
    code, out, _ = run(capsys, "export", plan_file, "--out", tmp_path)
    assert code == 0 and "box.ur5.csv" in out
    rows = list(csv.reader((tmp_path / "box.ur5.csv").open(encoding="utf-8")))
    head, body = rows[0], [[float(v) for v in r] for r in rows[1:]]
    assert head[:3] == ["time", "segment", "shoulder_pan_joint"] and head[-1] == "v:wrist_3_joint"
    assert len(head) == 2 + 6 + 6  # the UR5's joints only: the box is not a robot
    data = json.loads(plan_file.read_text(encoding="utf-8"))
    segments = data["segments"]
    assert len(body) == sum(len(s["times"]) for s in segments) - (len(segments) - 1)  # boundaries once
    times = [r[0] for r in body]
    assert times[0] == 0.0 and times[-1] == pytest.approx(data["stats"]["execution_time_s"])
    assert all(b >= a for a, b in zip(times, times[1:], strict=False))
    assert body[-1][2:8] == segments[-1]["configurations"][-1][:6]
    assert body[0][8:] == [0.0] * 6 and body[-1][8:] == [0.0] * 6  # at rest at both ends


def test_jsonl_names_its_columns_then_one_sample_a_line(plan_file, tmp_path, capsys):
    target = tmp_path / "ur5.jsonl"
    assert run(capsys, "export", plan_file, "--format", "jsonl", "--out", target)[0] == 0
    lines = [json.loads(line) for line in target.read_text(encoding="utf-8").splitlines()]
    assert lines[0]["robot"] == "ur5" and len(lines[0]["positions"]) == 6
    assert all(len(s["positions"]) == 6 and len(s["velocities"]) == 6 for s in lines[1:])


@pytest.mark.parametrize(
    "edit, message",
    [
        (lambda d: {**d, "format": "leafwise.plan/2"}, "no timing"),
        (lambda d: {**d, "segments": [{"configurations": []}]}, "no times"),
        (lambda d: {**d, "format": "something/9"}, "format"),
    ],
    ids=["version 2", "no times", "not a plan"],
)
def test_an_untimed_or_broken_plan_is_one_message_with_exit_2(plan_file, tmp_path, capsys, edit, message):
    bad = tmp_path / "bad.json"
    bad.write_text(json.dumps(edit(json.loads(plan_file.read_text(encoding="utf-8")))), encoding="utf-8")
    code, _, err = run(capsys, "export", bad, "--out", tmp_path)
    assert code == 2 and message in err and err.startswith("leafwise: error:")


def test_a_bad_format_flag_exits_2(plan_file, capsys):
    code, _, err = run(capsys, "export", plan_file, "--format", "xml")
    assert code == 2 and "invalid choice" in err
