"""Instances of one affordance file (issue 16): `import "box.yaml" as box_a, "box.yaml" as box_b` makes two
models of one file, each under its own name; the misuses are located errors (golden)."""

from __future__ import annotations

from pathlib import Path

import pytest
from golden_util import assert_golden

from leafwise.compiler.compile import compile_task
from leafwise.errors import CompileError

SPECS = Path(__file__).resolve().parents[1] / "specs"
IMPORT = 'import "affordances/box.yaml" as box_a, "affordances/box.yaml" as box_b'

MISUSES = {
    "the_same_file_twice_unnamed": 'import "affordances/box.yaml", "affordances/box.yaml"',
    "the_same_name_twice": 'import "affordances/box.yaml" as box_a, "affordances/box.yaml" as box_a',
    "a_name_another_model_has": 'import "affordances/box.yaml" as box_a, "affordances/box.yaml" as table',
    "a_dotted_name": 'import "affordances/box.yaml" as box_a, "affordances/box.yaml" as box.b',
}


@pytest.fixture(scope="module")
def workdir(spec_folder) -> Path:
    return spec_folder


def task(workdir: Path, name: str, imports: str) -> Path:
    text = (SPECS / "ur5_two_boxes.task").read_text(encoding="utf-8").replace(IMPORT, imports)
    path = workdir / f"{name}.task"
    path.write_text(text, encoding="utf-8")
    return path


@pytest.mark.parametrize("case", sorted(MISUSES))
def test_a_misused_instance_is_one_located_error(workdir, case):
    with pytest.raises(CompileError) as info:
        compile_task(str(task(workdir, case, MISUSES[case])), visuals=False)
    assert_golden(f"errors/instances_{case}.txt", info.value.format().replace(str(workdir), "<tmp>"))


def test_two_instances_are_two_models_with_their_own_names():
    compiled = compile_task(str(SPECS / "ur5_two_boxes.task"), visuals=False)
    scene = compiled.problem.scene
    assert [s.name for s in scene.specs if s.kind == "object"] == ["box_a", "box_b"]
    assert {"box_a.top", "box_b.top"} <= {h for _, h in compiled.resolved.allowed}
    assert scene.geometry_owner["box_a/box_0"] == "box_a" and scene.geometry_owner["box_b/box_0"] == "box_b"
