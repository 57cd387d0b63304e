"""Problem families over N (issue 15): each writes the `.task` of its problem with N objects into a directory,
importing the affordance files of bench/problems/affordances (and specs/affordances for the UR5).

- `baxter_boxes` (N = 1..5): Baxter's two grippers move N boxes round N spots on a table (HPP's benchmark
  family; N = 1..3 are bench/problems/baxter_N_boxes.task, the same scene, spots and goal);
- `ur5_sort` (N = 2..8): a UR5 sorts N objects of two kinds (cubes, cylinders) from the middle of a table
  into two trays, one per kind;
- `ur5_chain` (N = 2, 3): each box goes to the next one's spot (the last to a free one): box k + 1 stands on
  box k's goal spot, so the UR5 must move them last to first;
- `ur5_swap` (N = 2, 3): the UR5 moves N objects round N spots with one gripper: each must be put down
  somewhere else first (non-monotonic: a temporary placement);
- `baxter_handover` (N = 1..3): N bars start on a table at Baxter's left, out of the right arm's reach, and
  end on a table at its right, out of the left arm's: each must be handed over;
- `ur5_shelf` (N = 1..3): N cartons stand in a row from the front to the back of a cubby open at the front
  only, each taken from the side only; the one at the back goes onto the table, the others end where they
  stand: each carton in front blocks the grasp of the ones behind it, so it is put down elsewhere first and
  put back after (non-monotonic: 2N - 1 pick-and-places at the fewest).

    python -m bench.families write [DIR]      # every family and N (default: bench/problems/families)
    python -m bench.families measure --seeds 20 --time-limit 60 --hpp /work/venv-bench/bin/python \\
        --png docs/scale.png --table docs/scale-table.md
    python -m bench.families report --runs out/families/runs.jsonl   # the table and plot again

`measure` plans each family's task for each N with every seed in one process (compiled once), verifies every
plan as `plan verify` does (a plan that does not verify counts as unsolved), appends a JSON line per run to
`--runs` (a run already there is skipped: an interrupted measurement resumes), and stops a family at the first
N that solves fewer than half of its seeds (`--sizes` measures the N it names, whatever they solve). With
`--hpp PYTHON` (an interpreter with pyhpp), HPP's Baxter boxes (bench/hpp/baxter_boxes.py) run beside for
`--hpp-seeds` seeds. The report: per solver, family and N, verified runs, the median and 90th percentile of
the planning time (an unsolved run counted at the limit), the median's growth over N - 1's and the median
grasp events of the verified plans, as a markdown table and a PNG (one panel per family, log time).
"""

from __future__ import annotations

import argparse
import io
import json
import os
import subprocess
import sys
import tempfile
import time
from collections.abc import Callable
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .machine import git_state, this_machine

ROOT = Path(__file__).resolve().parents[1]
AFFORDANCES = ROOT / "bench" / "problems" / "affordances"
SPECS_AFFORDANCES = ROOT / "specs" / "affordances"

BAXTER_SCENE = """\
    baxter at (0, 0, 0.95)
    baxter.l_gripper_l_finger_joint = 0.02
    baxter.l_gripper_r_finger_joint = -0.02
    baxter.r_gripper_l_finger_joint = 0.02
    baxter.r_gripper_r_finger_joint = -0.02
    lock baxter.*_finger_joint
    lock baxter.head_pan"""
UR5_SCENE = """\
    ur5 at (0, 0, 0.75)
    ur5.shoulder_lift_joint = -90 deg
    ur5.elbow_joint = 90 deg
    ur5.wrist_1_joint = -90 deg
    ur5.wrist_2_joint = -90 deg"""
PLANNER = "planner {\n    seed 1\n    time_limit 60 s\n}\n"

# Baxter's spots on table.top (centre (0.9, 0) in the world): HPP's three, (0.7, 0), (0.8, 0), (0.7, 0.1),
# then two more 10 cm away; box k goes to spot k + 1 round max(N, 2) spots (N = 1: one spot on).
BAXTER_SPOTS = [(-0.2, 0.0), (-0.1, 0.0), (-0.2, 0.1), (-0.1, 0.1), (-0.2, -0.1)]
# The UR5's start spots on sorting_table.top (world (0.35 | 0.5, -0.15 .. 0.15)), in the order objects take
# them, and the goal spots in each tray (4 per tray: N <= 8).
SORT_SPOTS = [(x, y) for y in (-0.05, 0.05, -0.15, 0.15) for x in (-0.15, 0.0)]
TRAY_SPOTS = [(0.05, -0.06), (0.05, 0.06), (-0.05, -0.06), (-0.05, 0.06)]
# The chain's and the swap's spots on table.top (table at (0.5, 0)): a row in front of the UR5.
ROW = [(-0.1, -0.2), (-0.1, -0.05), (-0.1, 0.1), (-0.1, 0.25)]
# Bars on the side tables (table frame: x along the world's y, y along the world's -x): 10 cm apart.
BAR_SPOTS = [0.0, -0.1, 0.1]
# The shelf's row on cubby.floor (cubby at (0, 0.62), open towards the UR5 at its -y): the back spot first,
# then 10 cm nearer the front each; the cartons face the opening (yaw 90 deg: their x, the approach, points
# into the cubby). The back carton's goal on table.top: world (0.6, -0.2), its x turned 30 deg from the
# world's x (about the direction from the UR5's base).
SHELF_ROW = [(0.0, 0.1), (0.0, 0.0), (0.0, -0.1)]
SHELF_GOAL = "table.top at (0.1, -0.2) yaw -30 deg"


@dataclass(frozen=True)
class Family:
    name: str
    sizes: tuple[int, ...]  # the N it is defined for
    text: Callable[[int, Callable[[Path], str]], str]  # (N, a path's import string) -> the .task text
    blurb: str


def _import(rel: Callable[[Path], str], *items: tuple[Path, str | None]) -> str:
    parts = [f'"{rel(p)}"' + (f" as {name}" if name else "") for p, name in items]
    return "".join(f"import {part}\n" for part in parts)


def _task(
    title: str, imports: str, scene: str, start: list[str], goal: list[str], robot: str, allow: tuple = ()
) -> str:
    """A family's .task text: `title` (comment lines), the imports, the scene's lines then the objects'
    `start` statements, the `goal` statements with the robot left free, a placements block of the `allow`
    rules (`* on table.top`) if any, the planner block."""
    rests = ["\n".join(f"    {line}" for line in lines) for lines in (start, goal)]
    placements = "".join(f"    allow {rule}\n" for rule in allow)
    return (
        f"{title}{imports}\nscene {{\n{scene}\n{rests[0]}\n}}\n\n"
        f"goal {{\n{rests[1]}\n    {robot} free\n}}\n\n"
        + (f"placements {{\n{placements}}}\n\n" if allow else "")
        + PLANNER
    )


def baxter_boxes(n: int, rel) -> str:
    spots = max(n, 2)
    boxes = [f"box{k + 1}" for k in range(n)]
    imports = _import(rel, (AFFORDANCES / "baxter.yaml", None), (AFFORDANCES / "table.yaml", None))
    imports += _import(rel, *((AFFORDANCES / "box.yaml", b) for b in boxes))
    title = (
        f"# bench/families.py baxter_boxes N = {n}: Baxter moves {n} box(es) round {spots} spots on a table\n"
        f"# (HPP's Baxter benchmark family): box k to the spot of box k + 1, the last to the first.\n"
    )
    start = [f"{b} on table.top at {_spot(BAXTER_SPOTS[k])}" for k, b in enumerate(boxes)]
    goal = [f"{b} on table.top at {_spot(BAXTER_SPOTS[(k + 1) % spots])}" for k, b in enumerate(boxes)]
    return _task(title, imports, f"{BAXTER_SCENE}\n    table at (0.9, 0, 0)", start, goal, "baxter")


def ur5_sort(n: int, rel) -> str:
    objects = [(f"cube{k // 2 + 1}" if k % 2 == 0 else f"cyl{k // 2 + 1}") for k in range(n)]
    imports = _import(rel, (SPECS_AFFORDANCES / "ur5.yaml", None), (AFFORDANCES / "sorting_table.yaml", None))
    imports += _import(
        rel, *((AFFORDANCES / ("box.yaml" if o.startswith("cube") else "cylinder.yaml"), o) for o in objects)
    )
    title = (
        f"# bench/families.py ur5_sort N = {n}: a UR5 sorts {n} objects from the middle of a table into two\n"
        f"# trays by kind: the cubes into tray_a (y = +0.4), the cylinders into tray_b (y = -0.4).\n"
    )
    start = [f"{o} on sorting_table.top at {_spot(SORT_SPOTS[k])}" for k, o in enumerate(objects)]
    trays = ["tray_a" if o.startswith("cube") else "tray_b" for o in objects]
    goal = [
        f"{o} on sorting_table.{t} at {_spot(TRAY_SPOTS[k // 2])}"
        for k, (o, t) in enumerate(zip(objects, trays, strict=True))
    ]
    return _task(title, imports, f"{UR5_SCENE}\n    sorting_table at (0.5, 0, 0)", start, goal, "ur5")


def _ur5_row(n: int, rel, goal_of: Callable[[int], int], title: str) -> str:
    boxes = [f"box{k + 1}" for k in range(n)]
    imports = _import(rel, (SPECS_AFFORDANCES / "ur5.yaml", None), (AFFORDANCES / "table.yaml", None))
    imports += _import(rel, *((AFFORDANCES / "box.yaml", b) for b in boxes))
    start = [f"{b} on table.top at {_spot(ROW[k])}" for k, b in enumerate(boxes)]
    goal = [f"{b} on table.top at {_spot(ROW[goal_of(k)])}" for k, b in enumerate(boxes)]
    return _task(title, imports, f"{UR5_SCENE}\n    table at (0.5, 0, 0)", start, goal, "ur5")


def ur5_chain(n: int, rel) -> str:
    title = (
        f"# bench/families.py ur5_chain N = {n}: box k stands on box k-1's goal spot (each box goes one spot\n"
        f"# on along a row): the UR5 must move the last box first.\n"
    )
    return _ur5_row(n, rel, lambda k: k + 1, title)


def ur5_swap(n: int, rel) -> str:
    title = (
        f"# bench/families.py ur5_swap N = {n}: one gripper moves {n} boxes round {n} spots (box k to box\n"
        f"# k+1's spot, the last to the first's): every spot is taken, so one box must be put down elsewhere.\n"
    )
    return _ur5_row(n, rel, lambda k: (k + 1) % n, title)


def baxter_handover(n: int, rel) -> str:
    bars = [f"bar{k + 1}" for k in range(n)]
    imports = _import(rel, (AFFORDANCES / "baxter.yaml", None))
    imports += _import(rel, (AFFORDANCES / "table.yaml", "table_l"), (AFFORDANCES / "table.yaml", "table_r"))
    imports += _import(rel, *((SPECS_AFFORDANCES / "bar.yaml", b) for b in bars))
    title = (
        f"# bench/families.py baxter_handover N = {n}: {n} bar(s) on a table at Baxter's left (world y = 1.0,\n"
        f"# out of the right arm's reach) go to a table at its right (y = -1.0, out of the left arm's): each\n"
        f"# must be handed from the left gripper to the right.\n"
    )
    start = [f"{b} on table_l.top at (-0.3, {BAR_SPOTS[k]:g})" for k, b in enumerate(bars)]
    goal = [f"{b} on table_r.top at (0.3, {BAR_SPOTS[k]:g})" for k, b in enumerate(bars)]
    tables = (
        "    table_l at (0.2, 1.3, 0) rpy (0, 0, 90 deg)\n    table_r at (0.2, -1.3, 0) rpy (0, 0, 90 deg)"
    )
    return _task(title, imports, f"{BAXTER_SCENE}\n{tables}", start, goal, "baxter")


def ur5_shelf(n: int, rel) -> str:
    cartons = [f"carton{k + 1}" for k in range(n)]  # carton1 at the front, carton{n} at the back
    imports = _import(rel, (SPECS_AFFORDANCES / "ur5.yaml", None), (AFFORDANCES / "table.yaml", None))
    imports += _import(rel, (AFFORDANCES / "cubby.yaml", None))
    imports += _import(rel, *((AFFORDANCES / "carton.yaml", c) for c in cartons))
    title = (
        f"# bench/families.py ur5_shelf N = {n}: {n} carton(s) in a row from the front (carton1) to the back of a\n"
        f"# cubby open at the front only; the back one goes onto the table, the others end where they stand:\n"
        f"# each carton in front blocks the grasp of those behind, so it is put down elsewhere (on the table or\n"
        f"# aside in the cubby) and put back.\n"
    )
    spots = [f"cubby.floor at {_xy(SHELF_ROW[n - 1 - k])} yaw 90 deg" for k in range(n)]
    start = [f"{c} on {spot}" for c, spot in zip(cartons, spots, strict=True)]
    goal = [*start[:-1], f"{cartons[-1]} on {SHELF_GOAL}"]
    scene = f"{UR5_SCENE}\n    table at (0.5, 0, 0)\n    cubby at (0, 0.62, 0)"
    # a carton in front may be put down on the table on the way (by default only where it starts and ends)
    return _task(title, imports, scene, start, goal, "ur5", allow=("* on table.top",))


def _spot(p: tuple[float, float]) -> str:
    """A box's spot: `(x, y) yaw -90 deg`, the objects turned as they were measured (docs/scale.md) before
    `yaw 0` lined an object's x up with its surface's (it lined up the contact polygon's first edge)."""
    return f"{_xy(p)} yaw -90 deg"


def _xy(p: tuple[float, float]) -> str:
    return f"({p[0]:g}, {p[1]:g})"


FAMILIES = {
    f.name: f
    for f in (
        Family("baxter_boxes", (1, 2, 3, 4, 5), baxter_boxes, "Baxter rotates N boxes round N spots"),
        Family("ur5_sort", (2, 3, 4, 5, 6, 7, 8), ur5_sort, "a UR5 sorts N objects into two trays"),
        Family("ur5_chain", (2, 3), ur5_chain, "a UR5 moves N boxes each onto the next one's spot"),
        Family("ur5_swap", (2, 3), ur5_swap, "a UR5 rotates N boxes round N spots (one gripper)"),
        Family("baxter_handover", (1, 2, 3), baxter_handover, "Baxter hands N bars from left to right"),
        Family("ur5_shelf", (1, 2, 3), ur5_shelf, "a UR5 takes the back one of N cartons off a shelf"),
    )
}


def write(family: str, n: int, directory: Path) -> Path:
    """Write family `family`'s task with N = n into `directory` (created); its path."""
    fam = FAMILIES[family]
    if n not in fam.sizes:
        raise ValueError(f"{family} is defined for N in {fam.sizes}, not {n}")
    directory.mkdir(parents=True, exist_ok=True)
    here = directory.resolve()
    path = directory / f"{family}_{n}.task"
    path.write_text(fam.text(n, lambda p: Path(os.path.relpath(p, here)).as_posix()), encoding="utf-8")
    return path


# -- measuring ---------------------------------------------------------------------------------------------
def measure_one(task: Path, seeds: list[int], time_limit: float):
    """Plan `task` with each seed in this process (compiled once), each plan verified as `plan verify` does;
    yields a row per seed as it ends: solved, verified, the planning time (an unsolved or unverified run
    counts at the limit)."""
    import leafwise
    from leafwise.runtime.search.optimize import grasp_changes

    t0 = time.perf_counter()
    compiled = leafwise.compile_task(str(task), visuals=False)
    compile_s = time.perf_counter() - t0
    for seed in seeds:
        cpu0 = time.process_time()
        result = leafwise.plan(compiled, seed=seed, time_limit=time_limit)
        cpu_s = time.process_time() - cpu0  # the search and the solution's post-processing, on a shared CPU
        verified = False
        if result.solved:
            report = leafwise.verify_plan(leafwise.plan_file(compiled, result, seed), compiled.problem)
            verified = report.ok
        stats = result.stats
        row = {
            "task": task.stem,
            "seed": seed,
            "solved": result.solved,
            "verified": verified,
            "planning_s": stats["planning_time_s"] if verified else time_limit,
            "cpu_s": cpu_s,
            "iterations": stats["iterations"],
            "nodes": stats.get("nodes"),
            "grasps": grasp_changes(result.segments)[0] if verified else None,  # the plan's grasp events
            "compile_s": compile_s,
            "load": os.getloadavg()[0],
        }
        yield row


def write_all(directory: Path) -> list[Path]:
    """Every family's task for every N it is defined for, written into `directory`."""
    return [write(f.name, n, directory) for f in FAMILIES.values() for n in f.sizes]


def hpp_one(python: str, n: int, seed: int, time_limit: float) -> dict:
    """HPP's run of Baxter with n boxes (bench/hpp/baxter_boxes.py in the interpreter `python`, which has
    pyhpp): a row like measure_one's, solved only when its path passed the script's re-check."""
    cmd = [python, str(ROOT / "bench" / "hpp" / "baxter_boxes.py"), "--boxes", str(n), "--seed", str(seed)]
    cmd += ["--time-limit", str(time_limit)]
    done = subprocess.run(cmd, capture_output=True, text=True, check=False, timeout=4 * time_limit + 300)
    lines = [line for line in done.stdout.splitlines() if line.startswith("{")]
    out = json.loads(lines[-1]) if lines else {"solved": False, "error": done.stderr.strip()[-300:]}
    verified = bool(out.get("solved") and out.get("valid"))
    return {
        "solver": "hpp",
        "family": "baxter_boxes",
        "n": n,
        "seed": seed,
        "solved": bool(out.get("solved")),
        "verified": verified,
        "planning_s": out["planning_time_s"] if verified else time_limit,
        "nodes": out.get("nodes"),
        "load": os.getloadavg()[0],
    }


def _done(runs: Path) -> list[dict]:
    if not runs.is_file():
        return []
    return [json.loads(line) for line in runs.read_text(encoding="utf-8").splitlines() if line.strip()]


def measure(args) -> None:
    """Every family and N (each compiled once, planned with every seed in this process), HPP's Baxter boxes
    beside them; rows appended to the runs file (a run already there is not run again). A family stops growing
    at the first N where fewer than half of its seeds solve (a larger one would only time out), unless
    `args.sizes` names the N to measure."""
    runs = Path(args.runs)
    runs.parent.mkdir(parents=True, exist_ok=True)
    rows = _done(runs)
    have = {(r["solver"], r["family"], r["n"], r["seed"]) for r in rows}
    seeds = list(range(args.first_seed, args.first_seed + args.seeds))
    with tempfile.TemporaryDirectory() as work, runs.open("a", encoding="utf-8") as log:
        for name in args.families.split(","):
            sizes = FAMILIES[name].sizes if args.sizes is None else [int(n) for n in args.sizes.split(",")]
            for n in sizes:
                todo = [s for s in seeds if ("leafwise", name, n, s) not in have]
                if todo:
                    task, commit = write(name, n, Path(work)), git_state(ROOT)  # the code each N ran
                    for row in measure_one(task, todo, args.time_limit):
                        row = {"solver": "leafwise", "family": name, "n": n} | row | {"git": commit}
                        print(json.dumps(row), file=log, flush=True)
                        rows.append(row)
                        print(f"leafwise {name} N={n} seed {row['seed']}: {_outcome(row)}", file=sys.stderr)
                done = [r for r in rows if (r["solver"], r["family"], r["n"]) == ("leafwise", name, n)]
                if args.sizes is None and sum(r["verified"] for r in done) * 2 < len(done):
                    break
        if args.hpp:
            for n in FAMILIES["baxter_boxes"].sizes:
                hpp_seeds = seeds[: args.hpp_seeds]
                for seed in [s for s in hpp_seeds if ("hpp", "baxter_boxes", n, s) not in have]:
                    row = hpp_one(args.hpp, n, seed, args.time_limit) | {"git": git_state(ROOT)}
                    print(json.dumps(row), file=log, flush=True)
                    rows.append(row)
                    print(f"hpp baxter_boxes N={n} seed {seed}: {_outcome(row)}", file=sys.stderr)
                done = [r for r in rows if (r["solver"], r["family"], r["n"]) == ("hpp", "baxter_boxes", n)]
                if not any(r["verified"] for r in done):
                    break


def _outcome(row: dict) -> str:
    if row["verified"]:
        return f"{row['planning_s']:.2f} s"
    return "solved, NOT verified" if row["solved"] else "not solved"


def curves(rows: list[dict], time_limit: float) -> list[dict]:
    """Per solver, family and N: runs, verified plans, the median and 90th percentile of the planning time
    (a run without a verified plan counted at the time limit), the medians of the iterations, CPU time and
    grasp events (of the verified plans), and the median time's growth from N - 1."""
    out = []
    keys = sorted({(r["solver"], r["family"], r["n"]) for r in rows})
    for solver, family, n in keys:
        these = [r for r in rows if (r["solver"], r["family"], r["n"]) == (solver, family, n)]
        times = np.array([r["planning_s"] if r["verified"] else time_limit for r in these])
        loads = [r["load"] for r in these]
        out.append(
            {
                "solver": solver,
                "family": family,
                "n": n,
                "runs": len(these),
                "verified": sum(r["verified"] for r in these),
                "median_s": float(np.median(times)),
                "p90_s": float(np.percentile(times, 90)),
                "iterations": _median([r.get("iterations") for r in these]),
                "cpu_s": _median([r.get("cpu_s") for r in these]),
                "grasps": _median([r.get("grasps") for r in these]),
                "load": (min(loads), max(loads)),
            }
        )
    for c in out:
        before = next(
            (b for b in out if (b["solver"], b["family"], b["n"]) == (c["solver"], c["family"], c["n"] - 1)),
            None,
        )
        c["growth"] = c["median_s"] / before["median_s"] if before and before["median_s"] > 0 else None
    return out


def _median(values) -> float | None:
    """The median of the values given (a row of HPP's, or an older one, may lack one), or None."""
    present = [v for v in values if v is not None]
    return float(np.median(present)) if present else None


def _fmt(value, spec: str) -> str:
    return "" if value is None else format(value, spec)


def table(cs: list[dict]) -> str:
    lines = [
        "| solver | family | N | verified | median [s] | 90th pct [s] | median / N-1's | median iterations "
        "| median CPU [s] | median grasps | load (1 min) |",
        "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|",
    ]
    for c in cs:
        lines.append(
            f"| {c['solver']} | {c['family']} | {c['n']} | {c['verified']}/{c['runs']} | {c['median_s']:.2f} | "
            f"{c['p90_s']:.2f} | {_fmt(c['growth'], '.2f')} | {_fmt(c['iterations'], '.0f')} | "
            f"{_fmt(c['cpu_s'], '.2f')} | {_fmt(c['grasps'], '.0f')} | {c['load'][0]:.1f}-{c['load'][1]:.1f} |"
        )
    return "\n".join(lines) + "\n"


def plot(cs: list[dict], path: Path, title: str, time_limit: float) -> None:
    """One panel per family: the median (solid) and 90th percentile (dashed) against N, log time."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    from leafwise.runtime.atomic import write_bytes_atomic

    families = [f for f in FAMILIES if any(c["family"] == f for c in cs)]
    cols = min(3, len(families))
    rows = -(-len(families) // cols)
    fig, axes = plt.subplots(rows, cols, figsize=(4.6 * cols, 3.6 * rows), squeeze=False)
    for ax, family in zip(axes.flat, families, strict=False):
        for solver, colour in (("leafwise", "tab:blue"), ("hpp", "tab:red")):
            mine = [c for c in cs if c["family"] == family and c["solver"] == solver]
            if not mine:
                continue
            ns = [c["n"] for c in mine]
            ax.plot(ns, [c["median_s"] for c in mine], "o-", color=colour, label=f"{solver} median")
            ax.plot(
                ns, [c["p90_s"] for c in mine], "s--", color=colour, alpha=0.6, label=f"{solver} 90th pct"
            )
            for c in mine:
                ax.annotate(
                    f"{c['verified']}/{c['runs']}",
                    (c["n"], c["median_s"]),
                    fontsize=7,
                    textcoords="offset points",
                    xytext=(4, -10),
                    color=colour,
                )
        ax.axhline(time_limit, color="grey", lw=0.8, ls=":")
        ax.set_yscale("log")
        ax.set_title(f"{family}: {FAMILIES[family].blurb}", fontsize=8)
        ax.set_xlabel("N (objects)")
        ax.set_ylabel("planning time [s]")
        ax.set_xticks(FAMILIES[family].sizes)
        ax.legend(fontsize=7)
    for ax in list(axes.flat)[len(families) :]:
        ax.axis("off")
    fig.suptitle(title, fontsize=9)
    fig.tight_layout()
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=110)
    plt.close(fig)
    write_bytes_atomic(path, buf.getvalue())


def _commits(rows: list[dict], here: str) -> str:
    """The commits the rows were measured at (their `git`, as measure records it), else `here`'s."""
    commits = list(dict.fromkeys(r["git"].split()[0] for r in rows if r.get("git")))
    if not commits:
        return here.split()[0] if here else "unknown"
    return commits[0] if len(commits) == 1 else f"{commits[0]}..{commits[-1]} ({len(commits)} commits)"


def report(args) -> None:
    rows = [r for runs in args.runs.split(",") for r in _done(Path(runs))]
    cs = curves(rows, args.time_limit)
    text = table(cs)
    print(text)
    machine = this_machine(ROOT)
    seeds = sorted({r["seed"] for r in rows if r["solver"] == "leafwise"})
    hpp = sorted({r["seed"] for r in rows if r["solver"] == "hpp"})
    title = (
        f"planning time against N, {args.time_limit:g} s limit, leafwise seeds {_span(seeds)}"
        + (f", HPP seeds {_span(hpp)}" if hpp else "")
        + f"\ngit {_commits(rows, machine.git)}, {machine.cpu_model}, load {_span([round(r['load']) for r in rows])}"
    )
    if args.png:
        plot(cs, Path(args.png), title, args.time_limit)
    if args.table:
        from leafwise.runtime.atomic import write_text_atomic

        write_text_atomic(Path(args.table), "<!-- " + title.replace("\n", "; ") + " -->\n" + text)


def _span(values) -> str:
    return f"{min(values)}-{max(values)}" if values else "none"


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.families", description=__doc__.splitlines()[0])
    sub = p.add_subparsers(dest="command", required=True)
    w = sub.add_parser("write", help="write every family's tasks into a directory")
    w.add_argument("directory", nargs="?", default=str(ROOT / "bench" / "problems" / "families"))
    for name, helptext in (("measure", "plan every family and N, then report"), ("report", "report only")):
        m = sub.add_parser(name, help=helptext)
        m.add_argument("--families", default=",".join(FAMILIES), help="comma-separated (default: all)")
        m.add_argument("--sizes", help="comma-separated N to measure, past any that fails (default: all)")
        m.add_argument("--seeds", type=int, default=20)
        m.add_argument("--first-seed", type=int, default=1)
        m.add_argument("--time-limit", type=float, default=60.0, help="[s] per run")
        m.add_argument(
            "--runs", default=str(ROOT / "out" / "families" / "runs.jsonl"), help="JSON lines, resumed"
        )
        m.add_argument("--hpp", metavar="PYTHON", help="an interpreter with pyhpp: HPP's Baxter boxes beside")
        m.add_argument("--hpp-seeds", type=int, default=5, help="HPP's seeds (the first of --seeds')")
        m.add_argument("--png", default=str(ROOT / "docs" / "scale.png"))
        m.add_argument("--table", default=None, help="write the table (markdown) there too")
    args = p.parse_args(argv)
    if args.command == "write":
        for path in write_all(Path(args.directory)):
            print(path)
        return 0
    if args.command == "measure":
        measure(args)
    report(args)
    return 0


if __name__ == "__main__":
    sys.exit(main())
