"""The tail of time to solve with a portfolio (issue 15): for K in --k, N trials of `plan SPEC --portfolio K`
(trial t takes the seeds 1 + t*K .. t*K + K: no seed is shared between trials of one K), each a process of
its own; per K the solved share, the median and the 90th percentile of the wall time to the winner (the
portfolio's `stats.portfolio.wall_s`, an unsolved trial counting at the time limit). Every plan counted
passed `plan verify` in its member; it is verified again here from the file.

    python -m bench.portfolio bench/problems/baxter_3_boxes.task --k 1,2,4 --trials 10 --time-limit 60
    python -m bench.portfolio SPEC --k 1,2,4 --cluster tcp://127.0.0.1:8786 --cluster-from 4  # K=4 on Dask
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
from pathlib import Path

import numpy as np

from .machine import this_machine


def trial(spec: str, k: int, t: int, time_limit: float, work: Path, cluster: str | None = None) -> dict:
    out = work / f"k{k}_t{t}.json"
    cmd = [sys.executable, "-m", "leafwise.cli.main", spec, "--portfolio", str(k), "--seed", str(1 + t * k)]
    cmd += ["--no-rrd", "--quiet", "--time-limit", str(time_limit), "--out", str(out)]
    cmd += ["--cluster", cluster] if cluster else []
    done = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if done.returncode not in (0, 1) or not out.is_file():
        return {"k": k, "trial": t, "error": done.stderr.strip()[-300:]}
    record = json.loads(out.read_text(encoding="utf-8"))["stats"]["portfolio"]
    solved = done.returncode == 0
    verified = (
        solved
        and subprocess.run(
            [sys.executable, "-m", "leafwise.cli.main", "verify", str(out), "--quiet"],
            capture_output=True,
            check=False,
        ).returncode
        == 0
    )
    return {
        "k": k,
        "trial": t,
        "solved": solved,
        "verified": verified,
        "seed": record["seed"],
        "wall_s": record["wall_s"] if verified else time_limit,
    }


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.portfolio", description=__doc__.splitlines()[0])
    p.add_argument("spec")
    p.add_argument("--k", default="1,2,4", help="portfolio sizes, comma-separated")
    p.add_argument("--trials", type=int, default=10)
    p.add_argument("--time-limit", type=float, default=60.0)
    p.add_argument("--cluster", help="a Dask scheduler's address (tcp://host:port): the members run there")
    p.add_argument(
        "--cluster-from", type=int, default=0, help="the smallest K run on --cluster (others local)"
    )
    args = p.parse_args(argv)
    ks = [int(k) for k in args.k.split(",")]
    machine = this_machine(Path(__file__).resolve().parents[1])
    print(f"# {args.spec}: {args.trials} trials per K, time limit {args.time_limit:g} s")
    print(f"# {machine.cpu_model}, git {machine.git}; load at start {os.getloadavg()[0]:.1f}")
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for t in range(args.trials):  # K alternate inside a trial: a change of load hits every K alike
            for k in ks:
                on = args.cluster if args.cluster and k >= args.cluster_from else None
                rows.append(trial(args.spec, k, t, args.time_limit, Path(work), on) | {"cluster": bool(on)})
                print(json.dumps(rows[-1]), flush=True)
    print(f"# load at the end {os.getloadavg()[0]:.1f}")
    print("| K | verified | median wall to the winner [s] | 90th percentile [s] |")
    print("|---:|---:|---:|---:|")
    for k in ks:
        walls = np.array([r["wall_s"] for r in rows if r["k"] == k and "wall_s" in r])
        ok = sum(bool(r.get("verified")) for r in rows if r["k"] == k)
        med, p90 = (np.median(walls), np.percentile(walls, 90)) if len(walls) else (float("nan"),) * 2
        print(f"| {k} | {ok}/{args.trials} | {med:.2f} | {p90:.2f} |")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
