"""HPP's side of the comparison: the interpreter that has pyhpp, its versions, each problem's script in
bench/hpp/ and one run of it, timed as leafwise's runs are (bench/runs.py), its JSON line read.

HPP_PYTHON is this interpreter when it can import pyhpp, else --hpp-python (default /tmp/hppvenv/bin/python).
"""

from __future__ import annotations

import importlib.util
import json
import subprocess
import sys
from pathlib import Path

from ..runs import CRASHED, SOLVED, UNSOLVED, Run, kill_after, run_process

REPO = Path(__file__).resolve().parents[2]
HPP_DIR = REPO / "bench" / "hpp"
DEFAULT_HPP_PYTHON = "/tmp/hppvenv/bin/python"
HPP_PACKAGES = (
    "hpp-python",
    "hpp-manipulation",
    "hpp-manipulation-urdf",
    "hpp-core",
    "hpp-constraints",
    "hpp-environments",
    "pin",
    "coal",
    "numpy",
)
# the HPP side of a problem: bench/hpp/<problem>.py, unless named here (script, arguments)
HPP_SCRIPTS = {f"baxter_{k}_boxes": ("baxter_boxes.py", "--boxes", str(k)) for k in (1, 2, 3)}
# what a failed path check reports, in the run's error
CHECK_KEYS = (
    "colliding_paths",
    "constraint_violations",
    "invalid_configs",
    "end_error",
    "hinge_moves_unheld",
    "hinge_lock",
)


def hpp_python(given: str | None) -> str:
    if given:
        return given
    if importlib.util.find_spec("pyhpp") is not None:
        return sys.executable
    if Path(DEFAULT_HPP_PYTHON).exists():
        return DEFAULT_HPP_PYTHON
    raise SystemExit("no pyhpp here and no /tmp/hppvenv: pip install -e '.[bench]' or give --hpp-python")


def hpp_versions(python: str) -> dict:
    code = (
        "import json; from importlib import metadata as m\n"
        "def v(n):\n    try: return m.version(n)\n    except m.PackageNotFoundError: return None\n"
        f"print(json.dumps({{n: v(n) for n in {list(HPP_PACKAGES)!r}}}))"
    )
    try:
        out = subprocess.run([python, "-c", code], capture_output=True, text=True, check=True, timeout=60)
        return {k: v for k, v in json.loads(out.stdout).items() if v}
    except (OSError, subprocess.SubprocessError, ValueError) as e:
        return {"error": str(e)}


def hpp_script(problem: str) -> list[str]:
    """The HPP script of `problem` and its arguments (before --seed ... or --write-leafwise-task)."""
    script, *args = HPP_SCRIPTS.get(problem, (f"{problem}.py",))
    return [str(HPP_DIR / script), *args]


def _json_line(log: Path) -> dict:
    """The last line of the process's output that parses as JSON, {} if none."""
    for line in reversed(log.read_text(errors="replace").splitlines()):
        try:
            return json.loads(line)
        except ValueError:
            continue
    return {}


def run_hpp(python: str, problem: str, seed: int, time_limit_s: float, log: Path) -> Run:
    """`problem`'s HPP script for `seed` in its own process: its JSON line as the Run's stats, its own
    path check (`valid`) as the Run's verified."""
    cmd = [python, *hpp_script(problem), "--seed", str(seed), "--time-limit", f"{time_limit_s:g}"]
    p = run_process(cmd, kill_after(time_limit_s), log)
    result, error = _json_line(log), ""
    if p.killed:
        result, error = {}, f"killed after {p.wall_time_s:.0f} s"
    elif not result:
        tail = [s for s in log.read_text(errors="replace").splitlines() if s.strip()][-1:]
        error = f"exit {p.exit_code}: {tail[0] if tail else 'no output'}"
    status = CRASHED if not result else (SOLVED if result.get("solved") else UNSOLVED)
    if status == UNSOLVED:
        error = result.get("error", "")
    elif status == SOLVED and not result.get("valid"):
        bad = {k: result.get(k) for k in CHECK_KEYS}
        error = f"path check failed: {bad}"
    verified = result.get("valid") if status == SOLVED else None
    return p.run(problem, seed, status, result, verified, error)
