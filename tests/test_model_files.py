"""Loading a URDF (runtime/model/urdf.py): pinocchio parses it, its stderr lines are captured, not shown,
and a model that does not load whole is a ModelFileError at the element (the CLI's cases are golden files
tests/golden/errors/input_urdf_*)."""

from __future__ import annotations

import os
from pathlib import Path

import pinocchio as pin
import pytest

from leafwise.errors import ModelFileError
from leafwise.runtime.model.scene import ModelSpec, Scene
from leafwise.runtime.model.urdf import _check_geometry, captured_stderr, load_checked

BOX = Path(__file__).resolve().parents[1] / "specs" / "models" / "box.urdf"


def box_spec(urdf: Path) -> ModelSpec:
    return ModelSpec("box", "object", str(urdf), None, "freeflyer", prefix="box/")


def test_a_missing_urdf_is_no_such_file_not_an_invalid_urdf(tmp_path):
    with pytest.raises(ModelFileError, match="no such file") as info:
        Scene([box_spec(tmp_path / "gone.urdf")], [], visuals=False)
    assert "valid URDF" not in str(info.value) and info.value.span() is None


def test_a_dropped_collision_is_located_and_the_parser_lines_are_not_printed(tmp_path, capfd):
    text = BOX.read_text(encoding="utf-8").replace(
        '<collision>\n      <origin xyz="0 0 0"', '<collision>\n      <origin xyz="nan 0 0"'
    )
    assert "nan" in text
    (tmp_path / "box.urdf").write_text(text, encoding="utf-8")
    with pytest.raises(ModelFileError) as info:
        Scene([box_spec(tmp_path / "box.urdf")], [], visuals=False)
    line = text.splitlines().index('      <origin xyz="nan 0 0" rpy="0 0 0"/>') + 1
    assert (info.value.line, info.value.column, info.value.width) == (line, 20, 3)
    assert "<collision> of link 'box'" in info.value.message
    out, err = capfd.readouterr()
    assert out == err == ""  # urdfdom's "Error: ... at line 105 in pose.cpp" lines were captured


def test_a_link_left_with_fewer_collision_geometries_than_declared_is_an_error():
    (model,) = pin.buildModelsFromUrdf(str(BOX), geometry_types=[])
    with pytest.raises(ModelFileError, match="link 'box' lost its collision geometry") as info:
        _check_geometry(str(BOX), model, pin.GeometryModel())
    assert BOX.read_text(encoding="utf-8").splitlines()[info.value.line - 1].strip() == "<collision>"


def test_the_whole_model_loads_without_error():
    model, collision = load_checked(
        str(BOX), lambda: pin.buildModelsFromUrdf(str(BOX), geometry_types=[pin.GeometryType.COLLISION]), 1
    )
    assert collision.ngeoms == 1 and model.nq == 0


def test_captured_stderr_restores_file_descriptor_2():
    before = os.fstat(2)
    with captured_stderr() as text:
        os.write(2, b"from C++\n")
    assert text == ["from C++\n"]
    after = os.fstat(2)
    assert (before.st_ino, before.st_dev) == (after.st_ino, after.st_dev)
