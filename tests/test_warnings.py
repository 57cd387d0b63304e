"""The compiler's warnings (issue 16): what compiles but is likely a mistake — a handle whose approach points
away from its object — comes back with the compiled task and is printed by the cli as
`leafwise: warning: path:line:col: ...` with the line, a caret and a hint, the exit code unchanged."""

from __future__ import annotations

from pathlib import Path

import pytest
from golden_util import assert_golden
from spec_variants import spec_variant

from leafwise.cli.main import main
from leafwise.compiler.compile import compile_task
from leafwise.compiler.parse.parser import parse_file

SPECS = Path(__file__).resolve().parents[1] / "specs"
DOWN = "pose: [0, 0, 0, 0, 0.70710678, 0, 0.70710678]"  # box.yaml's top handle: x (the approach) down
UP = "pose: [0, 0, 0.02, 0, -0.70710678, 0, 0.70710678]"  # on the top face, x up: away from the box


@pytest.fixture(scope="module")
def away_task(spec_folder) -> Path:
    """ur5_pick_place with a box whose handle sits on its top face, its approach pointing up, out of it."""
    box = (spec_folder / "affordances" / "box.yaml").read_text(encoding="utf-8")
    assert DOWN in box
    (spec_folder / "affordances" / "box_up.yaml").write_text(box.replace(DOWN, UP), encoding="utf-8")
    return spec_variant(
        spec_folder, "ur5_pick_place", "away", [("affordances/box.yaml", "affordances/box_up.yaml")]
    )


def test_an_approach_pointing_away_from_its_object_is_a_located_warning(away_task):
    compiled = compile_task(str(away_task), visuals=False)
    (warning,) = compiled.warnings
    assert warning.span.path.endswith("box_up.yaml")
    text = warning.format().replace(str(away_task.parent), "<tmp>")
    assert_golden("warnings/approach_away.txt", text)


def test_the_cli_prints_the_warning_on_stderr_and_keeps_its_exit_code(away_task, capsys):
    assert main(["check", str(away_task)]) == 0
    out, err = capsys.readouterr()
    assert "ok:" in out and "warning" not in out
    assert_golden("warnings/approach_away_cli.txt", err.replace(str(away_task.parent), "<tmp>"))


def test_the_handle_as_written_compiles_without_warnings():
    assert compile_task(str(SPECS / "ur5_pick_place.task"), visuals=False).warnings == ()


@pytest.fixture(scope="module")
def bare_angle_task(spec_folder) -> Path:
    """ur5_pick_place with the box's yaw written as a bare 90 (radians) where 90 deg was meant."""
    return spec_variant(spec_folder, "ur5_pick_place", "bare_angle", [("yaw 90 deg", "yaw 90")])


def test_a_bare_angle_beyond_a_turn_is_a_located_warning(bare_angle_task, capsys):
    compiled = compile_task(str(bare_angle_task), visuals=False)
    (warning,) = compiled.warnings
    assert warning.span.path == str(bare_angle_task) and warning.span.line == 15
    assert main(["check", str(bare_angle_task)]) == 0  # radians as the language says: it compiles
    err = capsys.readouterr().err.replace(str(bare_angle_task.parent), "<tmp>")
    assert_golden("warnings/bare_angle_cli.txt", err)


@pytest.mark.parametrize("written", ["yaw 1.5", "yaw -3.1", "yaw 6.28", "yaw 90 deg", "yaw 400 deg"])
def test_angles_with_a_unit_or_within_a_turn_warn_nothing(spec_folder, written):
    task = spec_variant(spec_folder, "ur5_pick_place", "angle_ok", [("yaw 90 deg", written)])
    assert parse_file(task).warnings == ()
