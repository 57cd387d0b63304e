"""The command line's own inputs (issue 11): a bad output path, flag or input file is one message, exit 2,
checked before anything is compiled or planned, and nothing is written; an interrupted run (Ctrl-C, SIGTERM,
a crash) leaves no plan file and no temporary recording behind."""

from __future__ import annotations

import json
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest

from leafwise.cli.main import main

SPECS = Path(__file__).resolve().parents[1] / "specs"
DOOR = SPECS / "door.task"
SLOW = SPECS / "box_in_drawer.task"  # plans for several seconds


def files(root: Path) -> set[Path]:
    """Every file and folder under `root`, hidden ones included."""
    return set(root.rglob("*"))


@pytest.fixture
def place(tmp_path, monkeypatch) -> Path:
    """A folder to run in (the default outputs land there): `d/` and `r.rrd/` folders, `f` a file,
    `empty.json` an empty file, `plan.json` the start of a plan, `door.task` a copy of the spec (so a check
    that failed would overwrite the copy, not specs/)."""
    (tmp_path / "d").mkdir()
    (tmp_path / "r.rrd").mkdir()
    (tmp_path / "f").write_text("x", encoding="utf-8")
    (tmp_path / "empty.json").touch()
    (tmp_path / "loop.task").symlink_to("loop.task")
    (tmp_path / "dangling.task").symlink_to("nothere.task")
    shutil.copy(DOOR, tmp_path / "door.task")
    for name in ("affordances/ur5.yaml", "affordances/door.yaml", "models/door.urdf"):  # what door.task reads
        (tmp_path / name).parent.mkdir(exist_ok=True)
        shutil.copy(SPECS / name, tmp_path / name)
    shutil.copy(SPECS / "models/door.urdf", tmp_path / "models/r.csv")  # the URDF of csv_urdf.json's robot
    (tmp_path / "plan.json").write_text('{"format": "leafwise.plan/2"}', encoding="utf-8")
    for name, change in TIMED_PLANS.items():
        data = timed_plan(tmp_path / "door.task")
        change(data)
        (tmp_path / f"{name}.json").write_text(json.dumps(data), encoding="utf-8")  # NaN as JSON's NaN
    monkeypatch.chdir(tmp_path)
    return tmp_path


def timed_plan(task: Path) -> dict:
    """A small `leafwise.plan/3` plan of one robot of one joint, made for `task`, that export takes."""
    import hashlib

    return {
        "format": "leafwise.plan/3",
        "task": str(task),
        "task_file": str(task),
        "task_sha256": hashlib.sha256(task.read_bytes()).hexdigest(),
        "seed": 1,
        "solved": True,
        "stats": {},
        "scene": {"models": [{"name": "r", "kind": "robot", "urdf": "models/door.urdf", "prefix": "r/"}]},
        "joints": [{"name": "r/j", "nq": 1, "nv": 1, "model": "r"}],
        "segments": [
            {"configurations": [[0.0], [0.1]], "times": [0.0, 1.0], "velocities": [[0.0], [0.0]]},
            {"configurations": [[0.1], [0.2]], "times": [1.0, 2.0], "velocities": [[0.0], [0.0]]},
        ],
    }


TIMED_PLANS = {  # name -> what breaks the plan timed_plan makes
    "timed": lambda d: None,
    "csv_urdf": lambda d: d["scene"]["models"][0].__setitem__("urdf", "models/r.csv"),
    "nan": lambda d: d["segments"][1]["configurations"][0].__setitem__(0, float("nan")),
    "backwards": lambda d: d["segments"][1].__setitem__("times", [1.0, 0.5]),
    "late_start": lambda d: d["segments"][1].__setitem__("times", [1.5, 2.0]),
    "null_segment": lambda d: d["segments"].__setitem__(0, None),
    "no_velocities": lambda d: d["segments"][0].pop("velocities"),
    "short_configuration": lambda d: d["segments"][0]["configurations"][1].clear(),
    "word_in_a_configuration": lambda d: d["segments"][0]["configurations"][1].__setitem__(0, "a"),
}


# (id, command line in `place`, what the message says); DOOR is the spec unless the line names door.task
CASES = [
    # inputs that are links to nothing
    ("spec_is_a_symlink_loop", ["check", "loop.task"], "loop.task: a symbolic link loop, not a .task file"),
    ("spec_is_a_dangling_symlink", ["dangling.task"], "dangling.task: a symbolic link to a missing file"),
    # output paths
    ("out_is_a_directory", [DOOR, "--out", "d"], "--out d is a directory, not a file"),
    ("out_parent_is_a_file", [DOOR, "--out", "f/p.json"], "f is a file, not a folder"),
    ("out_grandparent_is_a_file", [DOOR, "--out", "f/new/p.json"], "f is a file, not a folder"),
    ("rrd_is_a_directory", [DOOR, "--rrd", "d"], "--rrd d is a directory, not a file"),
    ("rrd_parent_is_a_file", [DOOR, "--rrd", "f/r.rrd"], "f is a file, not a folder"),
    ("default_rrd_is_a_directory", [DOOR, "--out", "r.json"], "--rrd r.rrd is a directory"),
    ("dot_is_a_directory", ["graph", DOOR, "--dot", "d"], "--dot d is a directory, not a file"),
    ("dot_parent_is_a_file", ["graph", DOOR, "--dot", "f/g.dot"], "f is a file, not a folder"),
    ("out_and_rrd_the_same", [DOOR, "--out", "x", "--rrd", "x"], "--rrd x is the same file as --out x"),
    (
        "out_is_the_default_rrd",
        [DOOR, "--out", "p.rrd"],
        "the recording p.rrd is the same file as --out p.rrd",
    ),
    ("out_is_the_spec", ["door.task", "--out", "door.task"], "--out door.task is the spec itself"),
    ("out_is_the_spec_by_another_path", ["door.task", "--out", "d/../door.task"], "is the spec itself"),
    ("rrd_is_the_spec", ["door.task", "--rrd", "door.task"], "--rrd door.task is the spec itself"),
    ("dot_is_the_spec", ["graph", "door.task", "--dot", "door.task"], "--dot door.task is the spec itself"),
    ("sweep_out_is_a_file", ["sweep", DOOR, "--out", "f"], "--out f is a file, not a folder"),
    ("sweep_out_parent_is_a_file", ["sweep", DOOR, "--out", "f/sw"], "f is a file, not a folder"),
    ("out_ends_in_a_slash", [DOOR, "--out", "new/"], "--out new/ ends in '/': it names a folder"),
    ("rrd_ends_in_a_slash", [DOOR, "--rrd", "d/"], "--rrd d/ ends in '/'"),
    ("dot_ends_in_a_slash", ["graph", DOOR, "--dot", "new/"], "--dot new/ ends in '/'"),
    ("out_name_too_long", [DOOR, "--out", "a" * 300 + ".json"], "its file name is 305 bytes long"),
    ("out_name_too_long_for_its_temporary", [DOOR, "--out", "a" * 250], "less the 14 its temporary"),
    ("rrd_folder_name_too_long", [DOOR, "--rrd", "a" * 300 + "/r.rrd"], "the folder name a"),
    ("sweep_out_name_too_long", ["sweep", DOOR, "--out", "s" * 300], "is 300 bytes long"),
    ("spec_name_too_long", ["a" * 300 + ".task"], "file name too long"),
    *[
        (f"{name}_in_{root.strip('/')}", [*argv[:-1], f"{root}/{argv[-1]}"], f"cannot write into {root}")
        for root in ("/proc", "/sys")
        if Path(root).is_dir()
        for name, argv in [
            ("out", [DOOR, "--no-rrd", "--out", "a.json"]),
            ("rrd", [DOOR, "--rrd", "a.rrd"]),
            ("dot", ["graph", DOOR, "--dot", "g.dot"]),
            ("export_out", ["export", "plan.json", "--out", "x.csv"]),
            ("sweep_out", ["sweep", DOOR, "--out", "sw"]),
        ]
    ],
    ("export_out_of_the_other_format", ["export", "plan.json", "--out", "x.jsonl"], "but --format is csv"),
    # outputs over the task's own inputs
    *[
        (name, [*argv, flag, target], f"{flag} {target} is a file the task reads ({what}")
        for name, argv, flag, target, what in [
            (
                "out_is_an_imported_file",
                ["door.task", "--no-rrd"],
                "--out",
                "affordances/door.yaml",
                "imported",
            ),
            ("out_is_a_urdf", ["door.task", "--no-rrd"], "--out", "models/door.urdf", "the URDF of door"),
            (
                "rrd_is_an_imported_file",
                ["door.task"],
                "--rrd",
                "affordances/ur5.yaml",
                "imported by door.task",
            ),
            ("dot_is_an_imported_file", ["graph", "door.task"], "--dot", "affordances/ur5.yaml", "imported"),
            (
                "portfolio_out_is_a_urdf",
                ["door.task", "--portfolio", "2"],
                "--out",
                "models/door.urdf",
                "the URDF",
            ),
            (
                "export_out_is_the_plans_urdf",
                ["export", "csv_urdf.json"],
                "--out",
                "models/r.csv",
                "the URDF of r",
            ),
        ]
    ],
    (
        "sweep_out_among_the_tasks_files",
        ["sweep", "door.task", "--out", "affordances"],
        "the task's own files",
    ),
    # plan files export refuses (what verify refuses), and verify names what is wrong
    ("export_a_nan", ["export", "nan.json"], "segments[1].configurations[0][0] is nan"),
    ("export_time_backwards", ["export", "backwards.json"], "segments[1].times[1] is 0.5 s, before times[0]"),
    ("export_a_late_segment", ["export", "late_start.json"], "the previous segment ended at 1 s"),
    (
        "export_a_null_segment",
        ["export", "null_segment.json"],
        "segments[0] is null or missing, not an object",
    ),
    ("export_no_velocities", ["export", "no_velocities.json"], "segments[0].velocities is null or missing"),
    ("export_a_short_row", ["export", "short_configuration.json"], "has 0 numbers, not 1"),
    ("export_a_word", ["export", "word_in_a_configuration.json"], "[1][0] is 'a', not a number"),
    # Dask scheduler addresses, refused before anything is compiled
    *[
        (f"{where}_cluster_{name}", [*argv, "--cluster", address], message)
        for where, argv in [("portfolio", [DOOR, "--portfolio", "2"]), ("sweep", ["sweep", DOOR])]
        for name, address, message in [
            ("http", "http://x", "http:// is not a scheme Dask connects with"),
            ("no_scheme", "localhost:8786", "--cluster wants a scheduler address"),
            ("port_too_big", "tcp://127.0.0.1:99999", "the port is not a number from 0 to 65535"),
            ("no_host", "tcp://:8786", "not tcp://HOST:PORT"),
            ("inproc", "inproc://x", "lives inside one process"),
        ]
    ],
    # empty values: a mistake, not the flag left out
    *[
        (f"{flag.strip('-')}_empty", [*argv, flag, ""], f"{flag} is empty")
        for flag, argv in [
            ("--out", [DOOR]),
            ("--rrd", [DOOR]),
            ("--dot", ["graph", DOOR]),
            ("--task", ["verify", "plan.json"]),
            ("--out", ["export", "plan.json"]),
            ("--out", ["sweep", DOOR]),
            ("--cluster", [DOOR]),
        ]
    ],
    ("spec_empty", [""], "SPEC is empty"),
    ("verify_plan_empty", ["verify", ""], "PLAN is empty"),
    # flags
    *[
        (
            f"time_limit_{v}",
            [DOOR, "--time-limit", v],
            f"--time-limit must be positive and finite (seconds), not {v}",
        )
        for v in ("nan", "inf", "-1", "0")
    ],
    *[
        (
            f"sweep_time_limit_{v}",
            ["sweep", DOOR, "--out", "sw", f"--time-limit={v}"],
            "--time-limit must be positive",
        )
        for v in ("nan", "inf", "-inf", "0")
    ],
    ("seed_negative", [DOOR, "--seed", "-1"], "--seed must be 0 or more, not -1"),
    ("iterations_0", [DOOR, "--iterations", "0"], "--iterations must be positive, not 0"),
    ("iterations_negative", [DOOR, "--iterations", "-5"], "--iterations must be positive, not -5"),
    # input files
    ("verify_a_directory", ["verify", "d"], "d: a directory, not a plan file"),
    (
        "verify_dev_null",
        ["verify", os.devnull],
        f"{os.devnull}: a device, a pipe or a socket, not a plan file",
    ),
    ("verify_an_empty_file", ["verify", "empty.json"], "empty.json: an empty file, not a plan file"),
    (
        "verify_task_is_a_directory",
        ["verify", "plan.json", "--task", "d"],
        "d: a directory, not a .task file",
    ),
    ("spec_is_a_directory", ["d"], "d: a directory, not a .task file"),
    ("check_spec_is_a_directory", ["check", "d"], "d: a directory, not a .task file"),
]


@pytest.mark.parametrize("argv, message", [c[1:] for c in CASES], ids=[c[0] for c in CASES])
def test_a_bad_input_is_one_message_exit_2_and_writes_nothing(capsys, place, argv, message):
    before = files(place)
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert code == 2, err
    assert "Traceback" not in err + out
    assert err.startswith("leafwise: error: ") and message in err and "\n  hint: " in err
    assert files(place) == before  # no plan, no recording, no temporary file, no folder
    assert (place / "door.task").read_bytes() == DOOR.read_bytes()


@pytest.mark.skipif(os.geteuid() == 0, reason="root writes into a read-only folder")
@pytest.mark.parametrize("flag", ["--out", "--rrd"])
def test_an_unwritable_folder_is_refused_before_planning(capsys, place, flag):
    locked = place / "locked"
    locked.mkdir(mode=0o500)
    try:
        before = files(place)
        assert main([str(DOOR), flag, str(locked / "new" / "x")]) == 2
        err = capsys.readouterr().err
        assert "permission denied" in err and "hint:" in err and "Traceback" not in err
        assert files(place) == before
    finally:
        locked.chmod(0o700)


def test_a_missing_output_folder_is_created(capsys, place):
    code = main([str(DOOR), "--out", "new/deeper/p.json", "--rrd", "other/r.rrd", "--quiet"])
    assert code in (0, 1), capsys.readouterr().err
    assert (place / "new/deeper/p.json").is_file() and (place / "other/r.rrd").is_file()
    assert not [p for p in files(place) if p.name.endswith(".tmp")]


def test_a_write_that_fails_after_the_work_is_one_message_exit_2(capsys, place, monkeypatch):
    import errno

    from leafwise.runtime import atomic

    def full(path, text):
        raise OSError(errno.ENOSPC, os.strerror(errno.ENOSPC), str(path))

    monkeypatch.setattr(atomic, "write_text_atomic", full)
    assert main(["graph", str(DOOR), "--dot", "g.dot"]) == 2
    err = capsys.readouterr().err
    assert err.startswith("leafwise: error: cannot write --dot g.dot: no space left on device")
    assert "hint: " in err and "Traceback" not in err


def test_export_takes_the_timed_plan_the_bad_cases_break(capsys, place):
    assert main(["export", "timed.json", "--out", "t.csv", "--quiet"]) == 0, capsys.readouterr().err
    assert (place / "t.csv").read_text().splitlines()[0] == "time,segment,j,v:j"


def test_verify_names_what_is_wrong_in_a_plan_it_cannot_walk(capsys, place, monkeypatch):
    from leafwise.runtime.plan import verify

    def walk(data, problem):  # as verify_plan does on a segment that is null
        return data["segments"][0].get("edge")

    monkeypatch.setattr(verify, "verify_plan", walk)
    assert main(["verify", "null_segment.json"]) == 2
    err = capsys.readouterr().err
    assert (
        "not a plan file: segments[0] is null or missing, not an object" in err
        and "AttributeError" not in err
    )


def test_a_crash_while_planning_leaves_no_temporary_recording(place, monkeypatch):
    import leafwise.api

    def crash(compiled, observer):
        observer.on_start(compiled.problem)  # the recording has started
        raise RuntimeError("boom")

    monkeypatch.setattr(leafwise.api, "plan", crash)
    with pytest.raises(RuntimeError, match="boom"):
        main([str(DOOR), "--out", "o/p.json", "--rrd", "o/r.rrd", "--quiet"])
    assert not [p for p in files(place / "o") if p.is_file()]  # no .r.rrd.*.tmp, no plan, no recording


@pytest.mark.parametrize(
    "sig, code, line",
    [(signal.SIGINT, 130, "plan: interrupted"), (signal.SIGTERM, 143, "plan: terminated")],
    ids=["sigint", "sigterm"],
)
def test_a_signal_while_planning_exits_cleanly_and_leaves_nothing(tmp_path, sig, code, line):
    folder = tmp_path / "o"
    command = [sys.executable, "-m", "leafwise.cli.main", str(SLOW), "--time-limit", "60"]
    command += ["--out", str(folder / "p.json"), "--rrd", str(folder / "r.rrd"), "--quiet"]
    proc = subprocess.Popen(command, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 10
        while not list(folder.glob(".r.rrd.*.tmp")) and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.05)  # until the recording has started: the planner is searching
        assert proc.poll() is None, "the spec planned too fast to be interrupted"
        time.sleep(0.5)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    assert proc.returncode == code, err
    assert err.strip() == line and "Traceback" not in err
    assert not [p for p in files(folder) if p.is_file()]  # no plan, no recording, no temporary file


# A driver that sends the process its own signal at one moment of a run, then runs `plan`: while the CLI
# imports the compiler, when the first model is loaded, when planning starts, when a file is committed.
DRIVER = """
import os, signal, sys
moment, name, *argv = sys.argv[1:]
def fire():
    os.kill(os.getpid(), getattr(signal, name))
def before(owner, attribute):
    original = getattr(owner, attribute)
    def fired(*args, **kwargs):
        setattr(owner, attribute, original)
        fire()
        return original(*args, **kwargs)
    setattr(owner, attribute, fired)
if moment == "imports":
    class Finder:
        def find_spec(self, module, path=None, target=None):
            if module == "leafwise.cli.commands":
                sys.meta_path.remove(self)
                fire()
            return None
    sys.meta_path.insert(0, Finder())
elif moment == "loading":
    from leafwise.runtime.model import scene
    before(scene.Scene, "__init__")
elif moment == "planning":
    import leafwise.api
    before(leafwise.api, "plan")
elif moment == "writing":
    from leafwise.runtime import atomic
    before(atomic.PendingFile, "commit")
from leafwise.cli.main import main
sys.exit(main(argv))
"""
MOMENTS = ("imports", "loading", "planning", "writing")
SIGNALS = {"SIGINT": (130, "plan: interrupted"), "SIGTERM": (143, "plan: terminated")}


def test_a_signal_at_each_moment_of_a_run_exits_cleanly_and_leaves_nothing(tmp_path):
    """SIGINT and SIGTERM while importing, loading models, planning and writing: the exit code, one line,
    no temporary file and no partial plan (a plan written whole before the signal may stay)."""
    runs = {}
    for moment in MOMENTS:
        for name in SIGNALS:
            folder = tmp_path / f"{moment}-{name}"
            folder.mkdir()
            command = [sys.executable, "-c", DRIVER, moment, name, str(DOOR), "--quiet"]
            command += ["--out", str(folder / "p.json"), "--rrd", str(folder / "r.rrd")]
            pipes = {"stdout": subprocess.PIPE, "stderr": subprocess.PIPE, "text": True}
            # its own process group: a run that hangs is killed below with what it forked
            proc = subprocess.Popen(command, cwd=folder, start_new_session=True, **pipes)
            runs[moment, name] = folder, proc
    try:
        outcomes = {key: proc.communicate(timeout=120) for key, (_, proc) in runs.items()}
    finally:
        for _, proc in runs.values():
            if proc.poll() is None:
                os.killpg(proc.pid, signal.SIGKILL)
                proc.wait()
    for (moment, name), (folder, proc) in runs.items():
        out, err = outcomes[moment, name]
        code, line = SIGNALS[name]
        assert (proc.returncode, err.strip(), out) == (code, line, ""), (moment, name, err)
        left = {p.name for p in files(folder) if p.is_file()}
        assert not [n for n in left if n.endswith(".tmp")], (moment, name, left)
        assert left <= {"p.json", "r.rrd"}, (moment, name, left)
        if "p.json" in left:  # written whole before the signal: a plan that reads back
            assert moment == "writing" and json.loads((folder / "p.json").read_text())["format"]
