"""`plan SPEC --portfolio K` (issue 15): K seeds planned at once, the first verified plan written with the
portfolio's record (members, winner, its seed), which `plan --seed` plans again; locally with processes and
on a real Dask scheduler on loopback."""

from __future__ import annotations

import json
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
