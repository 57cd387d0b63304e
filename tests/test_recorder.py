"""The Rerun recorder: a real run recorded, read back with RrdReader, entity paths per DESIGN."""

from __future__ import annotations

import subprocess
import sys

import problems
import pytest

from leafwise.runtime.recording.recorder import RerunRecorder
from leafwise.runtime.search.problem import PlannerSettings
from leafwise.runtime.search.rrt import ConstrainedRRT


def record(path, settings: PlannerSettings):
    result = ConstrainedRRT(
        problems.ur5_box_table(), settings, RerunRecorder(str(path), task=problems.TASK_PATH)
    ).solve()
    from rerun.chunk import RrdReader

    reader = RrdReader(str(path))
    return result, reader, reader.store().schema().entity_paths()


@pytest.fixture(scope="module")
def solved(tmp_path_factory):
    folder = tmp_path_factory.mktemp("rrd")
    result, reader, paths = record(folder / "run.rrd", problems.settings(seed=1))
    assert result.solved, "the test problem must be solved within its budget"
    return folder, result, reader, paths


def test_recording_has_the_design_entity_paths(solved):
    _, _, _, paths = solved
    assert "/graph" in paths and "/summary" in paths
    for prefix in ("/world/ur5/", "/world/box/", "/world/table/", "/search/free/", "/plan/", "/metrics/"):
        assert any(p.startswith(prefix) for p in paths), (prefix, paths)
    assert {"/search/free/nodes", "/search/free/edges", "/plan/trace", "/metrics/e_foliation"} <= set(paths)


def test_recording_has_a_default_blueprint(solved):
    _, _, reader, _ = solved
    assert reader.blueprints()
    assert [r.application_id for r in reader.recordings()] == ["leafwise"]


def test_recording_is_moved_into_place_without_temporary_files(solved):
    folder, _, _, _ = solved
    assert sorted(p.name for p in folder.iterdir()) == ["run.rrd"]


def test_unsolved_run_still_records_the_search(tmp_path):
    settings = PlannerSettings(seed=1, time_limit=5.0, max_iterations=1, goal_samples=1)
    result, _, paths = record(tmp_path / "run.rrd", settings)
    assert not result.solved
    assert "/search/free/nodes" in paths
    assert not any(p.startswith("/plan/") for p in paths)


def test_the_planner_does_not_import_rerun():
    code = (
        "import sys, leafwise.runtime.search.rrt, leafwise.runtime.plan.verify; print('rerun' in sys.modules)"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "False"
