"""Plans every spec and bench problem for a few seeds and writes them without their times, to check that a
refactoring changed no plan byte for byte:

    python -m bench.same_plans --out /tmp/before      # on the commit before
    python -m bench.same_plans --out /tmp/after       # on the commit after
    diff -r /tmp/before /tmp/after                    # nothing: the same plans

In one process (a plan depends on the spec and the seed only); a run that reaches --time-limit would
depend on the machine, so the limit is generous and such a run is reported.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from leafwise.api import plan
from leafwise.compiler.compile import compile_task
from leafwise.runtime.plan.format import TIME_STATS
from leafwise.runtime.plan.writer import plan_to_json, write_plan

REPO = Path(__file__).resolve().parents[1]
SPECS = sorted((REPO / "specs").glob("*.task")) + sorted((REPO / "bench" / "problems").glob("*.task"))


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.same_plans", description=__doc__.splitlines()[0])
    p.add_argument("--out", type=Path, required=True)
    p.add_argument("--seeds", type=int, default=2)
    p.add_argument("--time-limit", type=float, default=120.0)
    p.add_argument("--skip", default="baxter_3_boxes,box_in_drawer", help="slow problems left out")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    skip = set(args.skip.split(","))
    for spec in [s for s in SPECS if s.stem not in skip]:
        compiled = compile_task(str(spec), visuals=False)
        for seed in range(1, args.seeds + 1):
            run = compiled.with_settings(seed=seed, time_limit=args.time_limit)
            result = plan(run)
            data = plan_to_json(run.problem, result, str(spec.relative_to(REPO)), run.resolved.text, seed)
            for key in TIME_STATS:
                data["stats"].pop(key, None)
            data.pop("task_file", None)
            text = json.dumps(data).replace(str(REPO), "<repo>").replace(sys.prefix, "<prefix>")
            data = json.loads(text)  # work trees and environments differ in paths, not in plans
            write_plan(args.out / f"{spec.stem}.{seed}.json", data)
            late = result.stats["planning_time_s"] >= args.time_limit
            print(f"{spec.stem} seed {seed}: solved {result.solved}{' (time limit!)' if late else ''}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
