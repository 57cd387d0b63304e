"""README's snippets run: the set-up commands are CI's, the task example is a spec, the error is real."""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import pytest

from leafwise.compiler.compile import compile_task
from leafwise.compiler.errors import CompileError
from leafwise.compiler.language import EDGE_KINDS, SETTINGS

ROOT = Path(__file__).parent.parent
README = (ROOT / "README.md").read_text()
BLOCKS = re.findall(r"```(\w*)\n(.*?)```", README, flags=re.S)


def test_readme_starts_with_the_two_setup_commands_ci_runs():
    lang, first = BLOCKS[0]
    install, test = first.strip().splitlines()
    assert "pip install -e '.[dev]'" in install
    assert test.strip() == "python -m pytest -q"
    ci = (ROOT / ".ci" / "run").read_text()
    assert "pip install --quiet -e '.[dev]'" in ci and "python -m pytest -q" in ci


def test_readme_task_example_is_the_pick_and_place_spec():
    task = next(body for _, body in BLOCKS if body.startswith("# A UR5 moves a box"))
    assert task == (ROOT / "specs" / "ur5_pick_place.task").read_text()


def test_readme_error_example_is_what_the_compiler_prints(tmp_path: Path):
    shown = next(body for _, body in BLOCKS if body.startswith("box.task:"))
    shutil.copytree(ROOT / "specs" / "affordances", tmp_path / "affordances")
    shutil.copytree(ROOT / "specs" / "models", tmp_path / "models")
    text = (
        (ROOT / "specs" / "ur5_pick_place.task")
        .read_text()
        .replace("on table.top at (-0.1, -0.25)", "on table.topp at (-0.1, -0.25)")
    )
    (tmp_path / "box.task").write_text(text)
    with pytest.raises(CompileError) as err:
        compile_task(str(tmp_path / "box.task"))
    assert err.value.format().replace(str(tmp_path) + "/", "") + "\n" == shown


def test_readme_run_output_is_what_plan_prints(tmp_path: Path, capsys):
    from leafwise.cli.main import main

    shown = next(body for _, body in BLOCKS if body.startswith("solved in"))
    code = main(
        [str(ROOT / "specs" / "ur5_pick_place.task"), "--out", str(tmp_path / "ur5_pick_place.plan.json")]
    )
    printed = capsys.readouterr().out
    assert code == 0

    def shape(text: str) -> list[str]:  # times and folders vary by machine
        text = re.sub(r"solved in [0-9.]+ s", "solved in T s", text)
        text = re.sub(r"optimised in [0-9.]+ s", "optimised in T s", text)
        return [re.sub(r"(plan|recording): .*/", r"\1: DIR/", line) for line in text.strip().splitlines()]

    assert shape(printed) == shape(shown)


def test_readme_language_table_shows_every_planner_setting_and_edge_kind():
    rows = dict(re.findall(r"^\| `(\w+)` \| (.*) \|$", README, flags=re.M))
    assert all(f"`{s.example}`" in rows["planner"] for s in SETTINGS.values())
    assert all(f"`{kind}" in rows["probabilities"] for kind in EDGE_KINDS)


def test_readme_python_example_runs(tmp_path: Path, monkeypatch, capsys):
    """The 10-line example of the public API plans, writes and verifies the pick-and-place spec."""
    code = next(body for lang, body in BLOCKS if lang == "python")
    monkeypatch.chdir(tmp_path)
    exec(compile(code.replace('"specs/', f'"{ROOT}/specs/'), "README.md", "exec"), {})
    assert capsys.readouterr().out.splitlines()[-1] == "True ()"
    assert (tmp_path / "box.plan.json").is_file()
