"""The optimiser's benchmark, from the repository root: every spec and bench problem × seeds, planned in this
process with the default optimisation, each plan verified; per problem the share of plans with the minimum
number of grasp changes before and after, median path length and execution time before and after, and the
optimisation time (docs/executable-plans.md).

    python -m bench.optimize [SPEC ...] --seeds 20 [--first-seed 1] [--time-limit 60] [--csv F]

"Before" is the same search's solution as the optimiser received it (after the within-leaf shortcut), timed
by the same TOPP-RA parameterisation; "after" is the plan file's. Figures only for plans that pass
`verify_plan` (the checks of `plan verify`).
"""

from __future__ import annotations

import argparse
import csv
import statistics
import sys
import time
from pathlib import Path

from leafwise.compiler.compile import compile_task
from leafwise.runtime import timing
from leafwise.runtime.plan.verify import verify_plan
from leafwise.runtime.plan.writer import plan_to_json
from leafwise.runtime.search import solution as solution_module
from leafwise.runtime.search.optimize import grasp_changes
from leafwise.runtime.search.sequence import sequence_planner

from .machine import this_machine

REPO = Path(__file__).resolve().parents[1]
PROBLEMS = sorted((REPO / "specs").glob("*.task")) + sorted((REPO / "bench" / "problems").glob("*.task"))

# The fewest grasp and release events a plan can have, and why: every object the goal moves (a box to
# another place, a door or drawer to another angle or opening) is grasped and released at least once;
# box_in_drawer's drawer is closed at the start and at the goal, so its handle is held once too (the box
# cannot enter it closed); ur3_spheres swaps two balls with one gripper, so one of them is put down
# elsewhere meanwhile (3). Baxter's boxes move round a cycle of spots; with two hands each box can be
# grasped once (a lower bound: a plan needs no fewer). baxter_handover ends with the right gripper holding
# the bar's right end; at the start only the left arm reaches the bar, and only its right end (`plan check
# --feasibility`: the left end's pregrasp 4 cm out of reach), and the right arm cannot place the bar on the
# table (its preplacement 0.24 m out of reach), so the left arm sets the bar down and picks it again by its
# left end before the right one takes the right end: 3 grasps, 2 releases.
# ur5_tower stacks three blocks: two move (2/2). The table's `fewest seen` column: no run has fewer.
ONE_OBJECT = ("door", "humanoid_door", "humanoid_drawer", "pr2_door", "pr2_drawer", "ur5_pick_place")
ONE_OBJECT += ("cup_upright", "panda_cylinder", "ur5_box_to_shelf")
MINIMUM = {name: (1, 1) for name in (*ONE_OBJECT, "baxter_1_boxes", "pr2_kitchen")} | {
    "box_in_drawer": (2, 2),
    "baxter_handover": (3, 2),
    "ur5_two_boxes": (2, 2),
    "baxter_2_boxes": (2, 2),
    "ur3_spheres": (3, 3),
    "ur3_spheres_hpp": (3, 3),
    "baxter_3_boxes": (3, 3),
    "ur5_tower": (2, 2),
    "baxter_occupied_tray": (2, 2),  # box_a out of the tray, box_b into it
    "baxter_occupied_tray_yaw_any": (2, 2),
}


class _Before:
    """Keeps the segments the optimiser is given (the search's solution), to time them afterwards."""

    def __init__(self):
        self.segments = None
        self.wrapped = solution_module.optimize

    def __call__(self, problem, segments, *args):
        self.segments = list(segments)
        return self.wrapped(problem, segments, *args)


def _length(lengths: dict) -> float:
    """The path length of every robot, rad and m summed (a single figure to take medians of)."""
    return sum(v for units in lengths.values() for v in units.values())


def run_problem(spec: Path, seeds: list[int], time_limit: float) -> list[dict]:
    compiled = compile_task(str(spec), visuals=False)
    rows = []
    before = _Before()
    solution_module.optimize = before
    try:
        for seed in seeds:
            run = compiled.with_settings(seed=seed, time_limit=time_limit)
            result = sequence_planner(run.problem, run.settings).solve()
            row = {"problem": spec.stem, "seed": seed, "solved": result.solved}
            if result.solved:
                data = plan_to_json(run.problem, result, str(spec), compiled.resolved.text, seed)
                report = verify_plan(data, run.problem)
                lim = timing.limits(run.problem.scene, run.problem.max_acceleration)
                untimed = timing.time_plan(run.problem.scene.model, before.segments, lim)
                o, s = result.stats["optimize"], result.stats
                row.update(
                    verified=report.ok,
                    planning_time_s=s["planning_time_s"],
                    optimize_time_s=s["optimize_time_s"],
                    grasps_before=o["grasps_before"],
                    releases_before=o["releases_before"],
                    grasps_after=o["grasps_after"],
                    releases_after=o["releases_after"],
                    length_before=_length(o["path_length_before"]),
                    length_after=_length(o["path_length_after"]),
                    execution_before_s=float(untimed[-1].times[-1]),
                    execution_after_s=s["execution_time_s"],
                    detours_removed=o["detours_removed"],
                    sequences_replaced=o["sequences_replaced"],
                )
                assert grasp_changes(result.segments) == (o["grasps_after"], o["releases_after"])
            rows.append(row)
            print(f"  {spec.stem} seed {seed}: {row}", file=sys.stderr, flush=True)
    finally:
        solution_module.optimize = before.wrapped
    return rows


def _median(rows: list[dict], key: str) -> float:
    return statistics.median(r[key] for r in rows) if rows else float("nan")


def table(all_rows: list[dict]) -> str:
    head = (
        "| problem | minimum (grasps/releases) | solved, verified | at the minimum before → after | "
        "fewest seen | median path length before → after [rad+m] | median execution before → after [s] | "
        "median / max optimisation [s] | median planning [s] |"
    )
    lines = [head, "|" + " --- |" * 9]
    for name in dict.fromkeys(r["problem"] for r in all_rows):
        rows = [r for r in all_rows if r["problem"] == name]
        ok = [r for r in rows if r.get("verified")]
        g, rl = MINIMUM[name]
        at_before = sum((r["grasps_before"], r["releases_before"]) == (g, rl) for r in ok)
        at_after = sum((r["grasps_after"], r["releases_after"]) == (g, rl) for r in ok)
        fewest = min(
            ((r[f"grasps_{w}"], r[f"releases_{w}"]) for r in ok for w in ("before", "after")), default=None
        )
        seen = f"{fewest[0]}/{fewest[1]}" if fewest else "-"
        opt = [r["optimize_time_s"] for r in ok]
        lines.append(
            f"| {name} | {g}/{rl} | {sum(r['solved'] for r in rows)}/{len(rows)}, {len(ok)} | "
            f"{at_before}/{len(ok)} → {at_after}/{len(ok)} | {seen} | "
            f"{_median(ok, 'length_before'):.1f} → {_median(ok, 'length_after'):.1f} | "
            f"{_median(ok, 'execution_before_s'):.1f} → {_median(ok, 'execution_after_s'):.1f} | "
            f"{statistics.median(opt) if opt else float('nan'):.2f} / {max(opt, default=float('nan')):.2f} | "
            f"{_median(ok, 'planning_time_s'):.2f} |"
        )
    return "\n".join(lines)


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.optimize", description=__doc__.splitlines()[0])
    p.add_argument("specs", nargs="*", metavar="SPEC", help="default: specs/*.task and bench/problems/*.task")
    p.add_argument("--seeds", type=int, default=20)
    p.add_argument("--first-seed", type=int, default=1)
    p.add_argument("--time-limit", type=float, default=60.0, metavar="SECONDS")
    p.add_argument("--csv", metavar="FILE", help="write one row per run")
    args = p.parse_args(argv)
    specs = [Path(s) for s in args.specs] or PROBLEMS
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    machine, t0 = this_machine(REPO), time.perf_counter()  # the load and the source when the run starts
    rows = [row for spec in specs for row in run_problem(spec, seeds, args.time_limit)]
    if args.csv:
        keys = list(dict.fromkeys(k for r in rows for k in r))
        with open(args.csv, "w", newline="", encoding="utf-8") as f:
            writer = csv.DictWriter(f, fieldnames=keys)
            writer.writeheader()
            writer.writerows(rows)
    print("\n".join(machine.lines()))
    print(
        f"seeds {seeds[0]}-{seeds[-1]}, time limit {args.time_limit:g} s, {time.perf_counter() - t0:.0f} s in all"
    )
    print(table(rows))
    return 0


if __name__ == "__main__":
    sys.exit(main())
