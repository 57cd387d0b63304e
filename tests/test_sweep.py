"""`plan sweep`: every run of the grid in runs.csv, resuming, errors and dead workers recorded, the report and
the plots, through the local process pool and a real Dask scheduler on loopback."""

from __future__ import annotations

import csv
import functools
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest

from leafwise.cli.main import main
from leafwise.errors import UsageError
from leafwise.sweep.backends import LocalBackend
from leafwise.sweep.engine import execute
from leafwise.sweep.grid import RunTask, grid
from leafwise.sweep.report import paired_text
from leafwise.sweep.runs_file import RunsFile
from leafwise.sweep.worker import WORKER_DIED, run_task

SPECS = Path(__file__).resolve().parents[1] / "specs"
PICK_PLACE = SPECS / "ur5_pick_place.task"
TINY = ["--values", "0.25,0.75", "--seeds", "2", "--time-limit", "5", "--quiet"]
PLOTS = ("timeouts.png", "nodes.png", "e_distri.png", "e_foliation.png", "time.png")


def rows_of(out: Path) -> list[dict]:
    with open(out / "runs.csv", newline="") as f:
        return list(csv.DictReader(f))


def keys_of(rows: list[dict]) -> list[tuple]:
    return sorted((r["p_h_nh"], r["p_nh_h"], int(r["seed"])) for r in rows)


def tiny_tasks(seeds: int = 2) -> list[RunTask]:
    return grid(str(PICK_PLACE), (0.25, 0.75), seeds, 5.0, adaptive=False)


# -- runners the workers call (module level: a worker process imports them by name) --------------------------
def counting_runner(log: str, task: RunTask) -> dict:
    with open(log, "a") as f:
        f.write(f"{task.key}\n")
    return run_task(task)


def raising_runner(bad_seed: int, task: RunTask) -> dict:
    if task.seed == bad_seed and task.p_h_nh == task.p_nh_h == 0.25:
        raise ValueError("boom in the worker")
    return run_task(task)


def dying_runner(marker_dir: str, always: bool, task: RunTask) -> dict:
    """Kills its worker process at the run (0.25, 0.25, seed 1): the first time only, or every time."""
    if task.key == ("0.25", "0.25", 1):
        marker = Path(marker_dir) / "died-once"
        if always or not marker.exists():
            marker.touch()
            os._exit(17)
    return run_task(task)


# -- the local pool ------------------------------------------------------------------------------------------
@pytest.fixture(scope="module")
def tiny_sweep(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("sweep") / "pick.sweep"
    assert main(["sweep", str(PICK_PLACE), *TINY, "--out", str(out), "--jobs", "2"]) == 0
    return out


def test_tiny_grid_writes_every_run_once_the_report_and_the_plots(tiny_sweep):
    rows = rows_of(tiny_sweep)
    expected = sorted((a, b, s) for a in ("0.25", "0.75") for b in ("0.25", "0.75") for s in (1, 2))
    assert keys_of(rows) == expected
    assert all(r["solved"] == "true" and not r["error"] and int(r["nodes"]) > 0 for r in rows)
    assert (tiny_sweep / "runs.csv").read_text().count("spec,p_h_nh") == 1
    report = (tiny_sweep / "report.md").read_text()
    assert "| 0.75 | 0.25 | 2 | 0% |" in report and "Best: P(H→NH) = " in report
    for name in PLOTS:
        assert (tiny_sweep / name).read_bytes()[:8] == b"\x89PNG\r\n\x1a\n", name
    assert not [p for p in tiny_sweep.iterdir() if p.suffix == ".tmp"]


def test_report_and_plots_are_written_with_ordinary_permissions(tiny_sweep):
    umask = os.umask(0)
    os.umask(umask)
    for name in ("report.md", *PLOTS):  # written through runtime/atomic.py, not left at mkstemp's 0600
        assert (tiny_sweep / name).stat().st_mode & 0o777 == 0o666 & ~umask, name


def test_resume_runs_only_the_missing_runs(tiny_sweep, tmp_path):
    out = tmp_path / "resumed"
    shutil.copytree(tiny_sweep, out)
    lines = (out / "runs.csv").read_text().splitlines(keepends=True)
    assert len(lines) == 9
    kept = lines[:1] + lines[3:8] + [lines[8][:20]]  # two rows deleted, the last one cut mid-write
    (out / "runs.csv").write_text("".join(kept))
    log = tmp_path / "submitted.log"
    started = execute(
        tiny_tasks(),
        RunsFile(out / "runs.csv"),
        LocalBackend(2),
        functools.partial(counting_runner, str(log)),
    )
    assert started == 3 and len(log.read_text().splitlines()) == 3
    assert keys_of(rows_of(out)) == keys_of(rows_of(tiny_sweep))


def test_task_raising_in_the_worker_is_recorded_with_its_error(tmp_path):
    runs = RunsFile(tmp_path / "runs.csv")
    execute(tiny_tasks(1), runs, LocalBackend(2), functools.partial(raising_runner, 1))
    rows = {(r["p_h_nh"], r["p_nh_h"]): r for r in rows_of(tmp_path)}
    assert len(rows) == 4
    assert rows["0.25", "0.25"]["solved"] == "false"
    assert rows["0.25", "0.25"]["error"] == "ValueError: boom in the worker"
    assert all(r["solved"] == "true" for k, r in rows.items() if k != ("0.25", "0.25"))


def test_run_of_a_spec_that_fails_to_compile_records_the_compile_error(tmp_path):
    row = run_task(RunTask(str(tmp_path / "missing.task"), 0.5, 0.5, 1, 1.0))
    assert row["solved"] == "false" and "missing.task" in row["error"]
    assert "\n" not in row["error"]


@pytest.mark.parametrize("always", [False, True], ids=["dies_once_then_solved", "dies_twice_recorded"])
def test_worker_killed_mid_run_is_retried_once_then_recorded(tmp_path, always):
    runs = RunsFile(tmp_path / "runs.csv")
    execute(tiny_tasks(2), runs, LocalBackend(2), functools.partial(dying_runner, str(tmp_path), always))
    rows = {(r["p_h_nh"], r["p_nh_h"], int(r["seed"])): r for r in rows_of(tmp_path)}
    assert len(rows) == 8 and (tmp_path / "died-once").exists()
    victim = rows["0.25", "0.25", 1]
    assert (victim["solved"], victim["error"]) == (("false", WORKER_DIED) if always else ("true", ""))
    assert all(r["solved"] == "true" for k, r in rows.items() if k != ("0.25", "0.25", 1))


# -- flags ---------------------------------------------------------------------------------------------------
@pytest.mark.parametrize(
    "flags, message",
    [
        (["--values", "0,0.5"], "--values must lie strictly between 0 and 1"),
        (["--values", "0.5,x"], "--values wants numbers"),
        (["--seeds", "0"], "--seeds must be at least 1"),
        (["--time-limit", "-1"], "--time-limit must be positive"),
        (["--jobs", "0"], "--jobs must be at least 1"),
        (["--held-out", "0"], "--held-out must be at least 1"),
        (["--held-out", "5"], "it needs --adaptive"),
        (["--cluster", "localhost"], "--cluster wants a scheduler address"),
        (["--jobs", "100000"], "--jobs 100000 is more than"),
        (["--seeds", "99999999999999999999"], "the sweep would plan 4899999999999999999951 runs"),
        (["--values", ",".join(f"{(i + 1) / 402:.6f}" for i in range(400))], "400² grid points"),
        (["--adaptive", "--held-out", "99999999"], "2 × 99999999 held out"),
        (["--seed", "3"], "unknown flag '--seed'"),
    ],
)
def test_bad_flag_is_a_usage_error_with_a_hint(capsys, tmp_path, flags, message):
    assert main(["sweep", str(PICK_PLACE), "--out", str(tmp_path), *flags]) == 2
    err = capsys.readouterr().err
    assert message in err and "hint:" in err and "Traceback" not in err


def test_resuming_with_another_time_limit_is_refused(capsys, tiny_sweep):
    assert main(["sweep", str(PICK_PLACE), *TINY[:-3], "--time-limit", "7", "--out", str(tiny_sweep)]) == 2
    assert "holds runs with --time-limit 5" in capsys.readouterr().err


# -- a real Dask scheduler and worker on loopback -----------------------------------------------------------
@pytest.fixture(scope="module")
def dask_scheduler():
    """tcp://127.0.0.1:PORT of a scheduler with one worker process; a task that kills 2 workers errs."""
    dask = pytest.importorskip("dask")
    distributed = pytest.importorskip("distributed")
    with dask.config.set({"distributed.scheduler.allowed-failures": 1}):
        cluster = distributed.LocalCluster(
            n_workers=1, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
        )
    with cluster:
        yield cluster.scheduler_address


def test_tiny_grid_runs_on_a_dask_scheduler(dask_scheduler, tmp_path):
    assert dask_scheduler.startswith("tcp://127.0.0.1:")
    out = tmp_path / "dask.sweep"
    flags = ["--values", "0.25,0.75", "--seeds", "1", "--time-limit", "5", "--quiet"]
    assert main(["sweep", str(PICK_PLACE), *flags, "--out", str(out), "--cluster", dask_scheduler]) == 0
    rows = rows_of(out)
    assert len(rows) == 4 and all(r["solved"] == "true" for r in rows)
    assert (out / "timeouts.png").is_file()


def test_an_unreachable_scheduler_is_a_usage_error_with_a_hint(capsys, monkeypatch):
    import distributed

    from leafwise.sweep.backends import dask_client

    def refused(address, timeout):
        raise OSError(f"Timed out trying to connect to {address} after 10 s")

    monkeypatch.setattr(distributed, "Client", refused)
    with pytest.raises(UsageError, match="cannot reach the Dask scheduler at tcp://127.0.0.1:1") as err:
        dask_client("tcp://127.0.0.1:1")
    assert "`dask scheduler` starts one" in err.value.hint


@pytest.mark.parametrize("always", [False, True], ids=["dies_once_then_solved", "dies_twice_recorded"])
def test_dask_worker_killed_mid_run_is_retried_then_recorded_never_lost(dask_scheduler, tmp_path, always):
    from leafwise.sweep.backends import DaskBackend

    runs = RunsFile(tmp_path / "runs.csv")
    execute(
        tiny_tasks(1),
        runs,
        DaskBackend(dask_scheduler),
        functools.partial(dying_runner, str(tmp_path), always),
    )
    rows = {(r["p_h_nh"], r["p_nh_h"], int(r["seed"])): r for r in rows_of(tmp_path)}
    assert len(rows) == 4 and (tmp_path / "died-once").exists()
    victim = rows["0.25", "0.25", 1]
    assert (victim["solved"], victim["error"]) == (("false", WORKER_DIED) if always else ("true", ""))


def test_adaptive_sweep_reruns_the_best_point_and_adaptive_on_held_out_seeds(tmp_path):
    out = tmp_path / "adaptive.sweep"
    flags = ["--values", "0.25,0.75", "--seeds", "1", "--time-limit", "5", "--adaptive", "--quiet"]
    assert main(["sweep", str(PICK_PLACE), *flags, "--out", str(out), "--jobs", "1"]) == 0
    rows = rows_of(out)
    grid_rows = [r for r in rows if int(r["seed"]) == 1]
    held = sorted((r["p_h_nh"], r["p_nh_h"]) for r in rows if int(r["seed"]) == 2)
    assert len(grid_rows) == 5 and len(held) == 2 and ("adaptive", "adaptive") in held
    report = (out / "report.md").read_text()
    assert "## Held-out seeds 2..2" in report and "Adaptive on held-out seeds:" in report
    best = report.split("Best: P(H→NH) = ")[1].split(",")[0]
    assert any(p == best for p, _ in held if p != "adaptive")


def test_held_out_sets_how_many_fresh_seeds_the_comparison_runs(tmp_path):
    out = tmp_path / "held.sweep"
    flags = ["--values", "0.5", "--seeds", "1", "--time-limit", "5", "--adaptive", "--held-out", "2"]
    assert main(["sweep", str(PICK_PLACE), *flags, "--quiet", "--out", str(out), "--jobs", "1"]) == 0
    held = sorted((r["p_h_nh"], int(r["seed"])) for r in rows_of(out) if int(r["seed"]) > 1)
    assert held == [("0.5", 2), ("0.5", 3), ("adaptive", 2), ("adaptive", 3)]
    report = (out / "report.md").read_text()
    assert "## Held-out seeds 2..3" in report
    assert "Seed by seed (2 seeds, planning time" in report and "90 % bootstrap interval [" in report


def _timed_rows(p: str, times) -> list[dict]:
    return [
        {"p_h_nh": p, "p_nh_h": p, "seed": str(s), "planning_time_s": str(t), "solved": "true", "error": ""}
        for s, t in enumerate(times, start=2)
    ]


@pytest.mark.parametrize(
    ("adaptive_scale", "verdict"),
    [(0.5, "adaptive is faster"), (2.0, "the best grid point is faster"), (1.0, "neither is faster")],
)
def test_the_held_out_comparison_says_which_is_faster_only_beyond_the_noise(adaptive_scale, verdict):
    times = np.random.default_rng(1).lognormal(0.0, 0.5, size=40)
    noise = np.random.default_rng(2).lognormal(0.0, 0.5, size=40)
    rows = _timed_rows("0.5", times) + _timed_rows(
        "adaptive", adaptive_scale * times * (noise if adaptive_scale == 1.0 else 1.0)
    )
    text = " ".join(paired_text(rows, ("0.5", "0.5")))
    assert "Seed by seed (40 seeds" in text and verdict in text, text


def _children(pid: int) -> set[int]:
    try:
        return {int(c) for c in Path(f"/proc/{pid}/task/{pid}/children").read_text().split()}
    except OSError:
        return set()


def _running(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


@pytest.mark.skipif(not Path("/proc/self/task").is_dir(), reason="reads a process's children in /proc")
@pytest.mark.parametrize("sig", [signal.SIGTERM, signal.SIGKILL], ids=["sigterm", "sigkill"])
def test_the_workers_end_with_the_sweep_even_one_killed(tmp_path, sig):
    """SIGTERM: the sweep terminates its worker processes; SIGKILL, which it cannot see: they get SIGTERM
    from the kernel (PR_SET_PDEATHSIG), rather than plan on for up to their time limit with nobody to read."""
    spec = SPECS / "box_in_drawer.task"  # plans for several seconds
    command = [sys.executable, "-m", "leafwise.cli.main", "sweep", str(spec), "--values", "0.5"]
    command += ["--seeds", "4", "--jobs", "2", "--time-limit", "30", "--out", str(tmp_path / "sw"), "--quiet"]
    proc = subprocess.Popen(
        command, start_new_session=True, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE
    )
    workers: set[int] = set()
    try:
        deadline = time.monotonic() + 30
        while len(workers) < 2 and time.monotonic() < deadline and proc.poll() is None:
            time.sleep(0.1)
            workers = _children(proc.pid)
        assert len(workers) == 2, "the sweep started no workers"
        time.sleep(1.0)  # planning
        proc.send_signal(sig)
        proc.wait(timeout=20)
        deadline = time.monotonic() + 10
        while any(_running(w) for w in workers) and time.monotonic() < deadline:
            time.sleep(0.1)
        assert not [w for w in workers if _running(w)]
        assert proc.returncode == (143 if sig == signal.SIGTERM else -signal.SIGKILL)
    finally:
        for w in workers:  # a worker left behind by a failure above
            if _running(w):
                os.kill(w, signal.SIGKILL)
        if proc.poll() is None:
            proc.kill()
            proc.wait()
