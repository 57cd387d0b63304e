"""`plan SPEC --portfolio K` (issue 15): K seeds planned at once, the first verified plan written with the
portfolio's record (members, winner, its seed), which `plan --seed` plans again; locally with processes and
on a real Dask scheduler on loopback."""

from __future__ import annotations

import json
import time
from pathlib import Path

import pytest

from leafwise.cli.main import main

SPECS = Path(__file__).resolve().parents[1] / "specs"
PICK_PLACE = SPECS / "ur5_pick_place.task"


def run(capsys, *argv) -> tuple[int, str, str]:
    code = main([str(a) for a in argv])
    out, err = capsys.readouterr()
    assert "Traceback" not in out + err
    return code, out, err


def test_the_first_verified_member_wins_and_its_seed_replans_it(tmp_path, capsys):
    out = tmp_path / "p.json"
    code, printed, _ = run(capsys, PICK_PLACE, "--portfolio", 2, "--no-rrd", "--out", out)
    assert code == 0
    data = json.loads(out.read_text(encoding="utf-8"))
    record = data["stats"]["portfolio"]
    assert record["members"] == 2 and record["seed"] in (1, 2) and record["winner"] == record["seed"] - 1
    assert data["seed"] == record["seed"]
    assert f"--seed {record['seed']}" in printed
    assert run(capsys, "verify", out)[0] == 0
    again = tmp_path / "again.json"
    assert run(capsys, PICK_PLACE, "--seed", record["seed"], "--no-rrd", "--quiet", "--out", again)[0] == 0
    assert json.loads(again.read_text(encoding="utf-8"))["segments"] == data["segments"]


def test_a_portfolio_that_solves_nothing_exits_1_with_its_members(tmp_path, capsys):
    out = tmp_path / "p.json"
    code, printed, _ = run(
        capsys, SPECS / "door.task", "--portfolio", 2, "--iterations", 2, "--no-rrd", "--out", out
    )
    assert code == 1 and "no member of the portfolio" in printed
    record = json.loads(out.read_text(encoding="utf-8"))["stats"]["portfolio"]
    assert record["winner"] is None and sorted(r["seed"] for r in record["ended"]) == [1, 2]


@pytest.mark.parametrize(
    "flags, message",
    [
        (["--portfolio", "0"], "--portfolio must be from 1 to 64"),
        (["--portfolio", "2", "--rrd", "x.rrd"], "--rrd cannot be given with --portfolio"),
        (["--portfolio", "2", "--cluster", "localhost"], "--cluster wants a scheduler address"),
    ],
)
def test_bad_portfolio_flags_are_usage_errors(tmp_path, capsys, flags, message):
    code, _, err = run(capsys, PICK_PLACE, *flags, "--out", tmp_path / "p.json")
    assert code == 2 and message in err
    assert not (tmp_path / "p.json").exists()


@pytest.fixture(scope="module")
def dask_scheduler():
    """tcp://127.0.0.1:PORT of a scheduler with two worker processes."""
    distributed = pytest.importorskip("distributed")
    cluster = distributed.LocalCluster(
        n_workers=2, threads_per_worker=1, processes=True, host="127.0.0.1", dashboard_address=None
    )
    with cluster:
        yield cluster.scheduler_address


def test_a_portfolio_runs_on_a_dask_scheduler(dask_scheduler, tmp_path, capsys):
    out = tmp_path / "p.json"
    code, _, _ = run(
        capsys, PICK_PLACE, "--portfolio", 2, "--cluster", dask_scheduler, "--no-rrd", "--out", out
    )
    assert code == 0
    record = json.loads(out.read_text(encoding="utf-8"))["stats"]["portfolio"]
    assert record["members"] == 2 and record["seed"] in (1, 2)
    assert run(capsys, "verify", out)[0] == 0


def test_a_member_still_running_on_the_cluster_stops_once_another_has_won(dask_scheduler):
    """A quick member (the UR5's box) beside one that would search for its whole 60 s (the shelf with three
    cartons, seed 1: unsolved in 60 s): once the quick one has won, the other stops at its next poll of the
    portfolio's Event instead of keeping its worker busy to its time limit."""
    distributed = pytest.importorskip("distributed")
    from leafwise.sweep.portfolio import Member, run_cluster

    shelf = Path(__file__).resolve().parents[1] / "bench" / "problems" / "families" / "ur5_shelf_3.task"
    members = [
        Member(0, str(PICK_PLACE), 1, ()),
        Member(1, str(shelf), 1, (("time_limit", 60.0),)),
    ]
    outcome = run_cluster(members, dask_scheduler)
    assert outcome.winner is not None and outcome.winner["index"] == 0
    with distributed.Client(dask_scheduler) as client:
        t0 = time.perf_counter()  # each worker's one thread is free again when a task of its own runs
        on_each = [
            client.submit(time.sleep, 0, workers=[w], pure=False) for w in client.scheduler_info()["workers"]
        ]
        distributed.wait(on_each, timeout=30)
        assert time.perf_counter() - t0 < 15.0  # the shelf's member had up to 60 s left
