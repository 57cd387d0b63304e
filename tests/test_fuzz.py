"""The fuzz layer (issue 11): generated and mutated inputs given to the CLI in-process; each either succeeds
or exits 2 with ONE located message (`path:line:col: error:`, or `leafwise: error:` naming the plan file),
never a traceback, a fault (`plan: error:`) or a hang (CASE_SECONDS a case).

Generators (tests/fuzz_inputs.py): `.task` files from the grammar, the pick task with generated statements,
affordance files from their schema and real ones with values replaced, byte mutations of the specs and
the URDFs, byte and JSON mutations of a plan file (`plan verify`).

The default run tries SHORT examples per generator, derandomized (a few hundred in all, under 30 s). The
long run is `pytest -m fuzz tests/test_fuzz.py` with LEAFWISE_FUZZ_EXAMPLES (per generator, default
20 000): it records every failing input by kind instead of stopping at the first, writes them and the
counts to LEAFWISE_FUZZ_LOG (a folder, default ./fuzz-findings; every SAVE_EVERY cases, so a run stopped
early keeps them) and fails if there is any.
"""

from __future__ import annotations

import io
import json
import os
import re
import shutil
import signal
import traceback
from collections import Counter
from contextlib import contextmanager, redirect_stderr, redirect_stdout
from pathlib import Path

import fuzz_inputs as fi
import pytest
from hypothesis import HealthCheck, Phase, given, settings
from hypothesis import strategies as st

import leafwise.cli.commands  # noqa: F401  the compiler and runtime imported before the first timed case
from leafwise.cli.main import main

SHORT = 40  # examples per generator in the default run (half for plan-json)
CASE_SECONDS = 10  # a case that takes longer is a hang
SAVE_EVERY = 500  # the long run writes its counts this often
LOCATED = re.compile(r"^\S+:\d+:\d+: error: \S")
PROFILES = [pytest.param("short", id="short"), pytest.param("long", id="long", marks=pytest.mark.fuzz)]


class Hang(Exception):
    """A case ran past CASE_SECONDS."""


@contextmanager
def time_bound(seconds: float):
    def expire(signum, frame):
        raise Hang(f"still running after {seconds} s")

    previous = signal.signal(signal.SIGALRM, expire)
    signal.setitimer(signal.ITIMER_REAL, seconds)
    try:
        yield
    finally:
        signal.setitimer(signal.ITIMER_REAL, 0)
        signal.signal(signal.SIGALRM, previous)


def run_cli(argv: list[str]) -> tuple[int, str, str]:
    """(exit code, stdout, stderr) of `plan argv` run in this process; an exception escapes."""
    out, err = io.StringIO(), io.StringIO()
    with redirect_stdout(out), redirect_stderr(err), time_bound(CASE_SECONDS):
        try:
            code = main(argv)
        except SystemExit as exit_:  # argparse's --help
            code = exit_.code
    return code, out.getvalue(), err.getvalue()


def problem(code: int, err: str, exits: tuple[int, ...], plan: str | None = None) -> str | None:
    """What is wrong with an outcome (None: nothing): an exit code not in `exits`, or for exit 2 anything
    but one message located in a file (`leafwise: error: <plan>: ...` for a plan file)."""
    if code not in exits:
        return f"exit {code}: {err[:200]}"
    if code != 2:
        return None
    lines = err.rstrip("\n").split("\n")
    head = lines[0]
    if "Traceback" in err:
        return "a traceback printed"
    if head.startswith("plan: error:"):
        return f"a fault, not a user error: {head}"
    unlocated = plan is not None and head.startswith(f"leafwise: error: {plan}")
    if not (LOCATED.match(head) or unlocated):
        return f"not located: {head}"
    if any(line and not line.startswith("  ") for line in lines[1:]):
        return f"more than one message: {err[:300]}"
    return None


class Findings:
    """The outcome of a generator's cases: how many were tried, and the failures by kind (the first input
    of each kind kept)."""

    def __init__(self, name: str):
        self.name, self.tried, self.kinds, self.first = name, 0, Counter(), {}

    def record(self, kind: str, case) -> None:
        self.kinds[kind] += 1
        self.first.setdefault(kind, case)

    def save(self) -> None:
        folder = Path(os.environ.get("LEAFWISE_FUZZ_LOG", "fuzz-findings"))
        folder.mkdir(parents=True, exist_ok=True)
        summary = {"generator": self.name, "tried": self.tried, "failures": dict(self.kinds)}
        (folder / f"{self.name}.json").write_text(json.dumps(summary, indent=1), encoding="utf-8")
        for i, (kind, case) in enumerate(self.first.items()):
            (folder / f"{self.name}-{i}.txt").write_text(f"{kind}\n----\n{case!r}\n", encoding="utf-8")


def kind_of(err: BaseException) -> str:
    """An exception's kind: its type and the innermost leafwise frame it came from."""
    frames = [f for f in traceback.extract_tb(err.__traceback__) if "/site-packages/" not in f.filename]
    where = f"{Path(frames[-1].filename).name}:{frames[-1].name}" if frames else "?"
    return f"{type(err).__name__} in {where}"


def fuzz(name: str, profile: str, strategy, check, short: int = SHORT) -> None:
    """Run `check(case)` (returns a problem or None) on `strategy`'s cases under `profile`: the short
    profile fails on the first bad case (Hypothesis shrinks it); the long one records them all."""
    findings = Findings(name)
    long = profile == "long"
    examples = int(os.environ.get("LEAFWISE_FUZZ_EXAMPLES", "20000")) if long else short

    @settings(
        max_examples=examples,
        deadline=None,  # the time bound is CASE_SECONDS, by a timer: the machine's load varies
        database=None,
        derandomize=not long,
        suppress_health_check=list(HealthCheck),
        phases=[p for p in Phase if not (long and p is Phase.shrink)],  # the long run keeps every input
    )
    @given(strategy)
    def run(case):
        findings.tried += 1
        if long and findings.tried % SAVE_EVERY == 0:  # a run stopped early keeps its counts
            findings.save()
        try:
            found = check(case)
        except Exception as err:  # a traceback, or a Hang
            if not long:
                raise
            found = kind_of(err)
        if found is not None:
            if not long:
                pytest.fail(f"{found}\ninput: {case!r}")
            findings.record(re.sub(r"\d+", "N", found)[:160], case)

    run()
    if long:
        findings.save()
    assert findings.tried > 0
    assert not findings.kinds, (
        f"{name}: {sum(findings.kinds.values())} of {findings.tried} failed: {findings.kinds}"
    )


@pytest.fixture(scope="module")
def workdir(tmp_path_factory) -> Path:
    """Copies of specs/ (tasks, affordances, models) to write generated inputs beside, and a door plan."""
    root = tmp_path_factory.mktemp("fuzz")
    for item in fi.SPECS.iterdir():
        (shutil.copytree if item.is_dir() else shutil.copy)(item, root / item.name)
    (root / "more").mkdir()
    return root


def check_task(path: Path, text: bytes) -> str | None:
    path.write_bytes(text)
    code, _, err = run_cli(["check", str(path)])
    return problem(code, err, (0, 2))


@pytest.mark.parametrize("profile", PROFILES)
def test_tasks_from_the_grammar_check_or_fail_located(workdir, profile):
    fuzz("grammar", profile, fi.whole_tasks(), lambda t: check_task(workdir / "g.task", t.encode()))


@pytest.mark.parametrize("profile", PROFILES)
def test_pick_task_with_generated_statements_checks_or_fails_located(workdir, profile):
    fuzz("statements", profile, fi.pick_tasks(), lambda t: check_task(workdir / "s.task", t.encode()))


def check_affordance(workdir: Path, case: tuple[str, str]) -> str | None:
    kind, text = case
    (workdir / "more" / "gen.yaml").write_text(text, encoding="utf-8")
    task = fi.PICK.replace(f"affordances/{fi.PICK_NAMES[kind]}.yaml", "more/gen.yaml")
    return check_task(workdir / "a.task", task.encode())


@pytest.mark.parametrize("profile", PROFILES)
def test_affordance_files_from_the_schema_check_or_fail_located(workdir, profile):
    fuzz("schema", profile, fi.schema_affordances(), lambda c: check_affordance(workdir, c))


@pytest.mark.parametrize("profile", PROFILES)
def test_real_affordance_files_with_bad_values_check_or_fail_located(workdir, profile):
    fuzz("affordances", profile, fi.mutated_affordances(), lambda c: check_affordance(workdir, c))


SPEC_NAMES = sorted(p.name for p in fi.SPECS.glob("*.task"))


@pytest.mark.parametrize("profile", PROFILES)
def test_byte_mutations_of_the_specs_check_or_fail_located(workdir, profile):
    assert SPEC_NAMES
    cases = st.sampled_from(SPEC_NAMES).flatmap(
        lambda n: st.tuples(st.just(n), fi.mutated_bytes((fi.SPECS / n).read_bytes()))
    )
    fuzz("spec-bytes", profile, cases, lambda c: check_task(workdir / f"m_{c[0]}", c[1]))


URDF_TASKS = {
    "box.urdf": "ur5_pick_place.task",
    "table.urdf": "ur5_pick_place.task",
    "door.urdf": "door.task",
}


def check_urdf(workdir: Path, case: tuple[str, bytes]) -> str | None:
    name, data = case
    path = workdir / "models" / name
    try:
        path.write_bytes(data)
        code, _, err = run_cli(["check", str(workdir / URDF_TASKS[name])])
    finally:
        path.write_bytes((fi.SPECS / "models" / name).read_bytes())
    return problem(code, err, (0, 2))


@pytest.mark.parametrize("profile", PROFILES)
def test_byte_mutations_of_the_urdfs_check_or_fail_located(workdir, profile):
    cases = st.sampled_from(sorted(URDF_TASKS)).flatmap(
        lambda n: st.tuples(st.just(n), fi.mutated_bytes((fi.SPECS / "models" / n).read_bytes()))
    )
    fuzz("urdf-bytes", profile, cases, lambda c: check_urdf(workdir, c))


@pytest.fixture(scope="module")
def door_plan(workdir) -> Path:
    """A solved plan of the door task (planned once, in the fuzz folder)."""
    out = workdir / "door.plan.json"
    err = io.StringIO()
    with redirect_stderr(err):  # no time bound: planning imports toppra and matplotlib, seconds under load
        code = main([str(workdir / "door.task"), "--out", str(out), "--no-rrd", "--quiet"])
    assert code == 0, err.getvalue()
    return out


def check_plan(workdir: Path, data: bytes) -> str | None:
    path = workdir / "fuzz.plan.json"
    path.write_bytes(data)
    code, _, err = run_cli(["verify", str(path), "--task", str(workdir / "door.task"), "--quiet"])
    return problem(code, err, (0, 1, 2), plan=str(path))


@pytest.mark.parametrize("profile", PROFILES)
def test_byte_mutations_of_a_plan_file_verify_or_fail_located(workdir, door_plan, profile):
    fuzz("plan-bytes", profile, fi.mutated_bytes(door_plan.read_bytes()), lambda b: check_plan(workdir, b))


@pytest.mark.parametrize("profile", PROFILES)
def test_json_mutations_of_a_plan_file_verify_or_fail_located(workdir, door_plan, profile):
    data = json.loads(door_plan.read_text(encoding="utf-8"))
    check = lambda t: check_plan(workdir, t.encode())  # noqa: E731
    fuzz("plan-json", profile, fi.mutated_json(data), check, short=SHORT // 2)  # verify times the whole plan
