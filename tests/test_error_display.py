"""What an error shows under its location: the line the parser meant (lark counts "\n" only; YAML also
breaks at NEL and U+2028), a long line clipped around the caret, a UTF-8 byte-order mark accepted."""

from __future__ import annotations

from pathlib import Path

import pytest

from leafwise.cli.main import main
from leafwise.errors import CompileError, Span

ROOT = Path(__file__).resolve().parents[1]
SPEC = (ROOT / "specs" / "ur5_pick_place.task").read_text(encoding="utf-8")
SPEC = SPEC.replace('"affordances/', f'"{ROOT}/specs/affordances/')
MISTAKE = "    box on table.top at (-0.1, -0.25)\n"
assert MISTAKE in SPEC


def _check(capsys, tmp_path: Path, text: str, encoding: str = "utf-8") -> tuple[int, str]:
    spec = tmp_path / "t.task"
    spec.write_text(text, encoding=encoding)
    code = main(["check", str(spec)])
    err = capsys.readouterr().err
    assert "Traceback" not in err
    return code, err


@pytest.mark.parametrize("odd", ["\u2028", "\x0c", "\x85", "\u2029", "\x0b", "\x1c"])
def test_a_line_break_only_python_knows_does_not_shift_the_shown_line(capsys, tmp_path, odd):
    text = SPEC.replace("# A UR5", f"# A{odd}UR5", 1).replace(MISTAKE, MISTAKE.replace("top", "topp"))
    code, err = _check(capsys, tmp_path, text)
    assert code == 2
    shown, caret = err.splitlines()[1:3]
    assert shown.strip() == "box on table.topp at (-0.1, -0.25)"
    assert shown[caret.index("^") :].startswith("table.topp")


def test_a_long_line_is_clipped_around_the_caret(capsys, tmp_path):
    long = MISTAKE.replace("top", "topp").rstrip("\n") + " " * 50_000 + "# padding\n"
    code, err = _check(capsys, tmp_path, SPEC.replace(MISTAKE, long))
    assert code == 2 and len(err) < 1000
    shown, caret = err.splitlines()[1:3]
    assert shown[caret.index("^") :].startswith("table.topp") and shown.rstrip().endswith("…")
    far = "    box on table.top at (-0.1, -0.25)" + " " * 5000 + " yaw 1 deg garbage\n"
    code, err = _check(capsys, tmp_path, SPEC.replace(MISTAKE, far))
    shown, caret = err.splitlines()[1:3]
    assert code == 2 and len(err) < 1000 and shown.lstrip().startswith("…")
    assert shown[caret.index("^") :].startswith("garbage")


def test_a_byte_order_mark_is_accepted(capsys, tmp_path):
    code, err = _check(capsys, tmp_path, SPEC, encoding="utf-8-sig")
    assert code == 0, err
    code, err = _check(capsys, tmp_path, SPEC.replace(MISTAKE, MISTAKE.replace("top", "topp")), "utf-8-sig")
    shown, caret = err.splitlines()[1:3]
    assert code == 2 and shown[caret.index("^") :].startswith("table.topp")


def test_yaml_lines_are_counted_as_yaml_counts_them():
    source = "kind: robot\nname: a\u2028urdf: x\nbad: 1\n"  # YAML: line 3 is `urdf: x`, line 4 `bad: 1`
    err = CompileError("unknown key 'bad'", Span("r.yaml", 4, 1, 4, 4), source=source)
    assert err.format().splitlines()[1].strip() == "bad: 1"
    task = CompileError("here", Span("t.task", 2, 1, 2, 4), source="a\u2028b\ncd\n")
    assert task.format().splitlines()[1].strip() == "cd"
