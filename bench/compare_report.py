"""The figures of a compared problem and the text and Markdown that show them (bench/compare.py)."""

from __future__ import annotations

import statistics

from .report import spread
from .runs import CRASHED

EDGE_NOTE = (
    "HPP's graph edges validate their paths with a discretised check (step 0.05, not settable from pyhpp "
    "9.0.2), so HPP's own answer is not proof of a collision-free path; each HPP path is therefore "
    "re-checked by the script (continuous Dichotomy collision check of every elementary path over every "
    "collision pair, constraints at every 0.01 of path parameter) and *validated* counts the paths that "
    "pass. leafwise's *verified* is `plan verify`, which checks every configuration of the plan file "
    "(constraints, collisions, joint limits) and the steps between them."
)

_BAXTER = (
    "leafwise task: `bench/problems/baxter_{k}_boxes.task` with `baxter free` replaced by Baxter's start "
    "posture (written by `bench/hpp/baxter_boxes.py --boxes {k} --write-leafwise-task`): the boxes at their "
    "goal spots, Baxter's 19 joints back at the start. HPP: hpp-python's baxter-manipulation-boxes benchmark "
    "on the task's scene (leafwise's table and box models), the factory over both grippers and {k} box(es), "
    "every grasp allowed, its graph as generated (loop transitions at weight 0). Both plan Baxter's 14 arm "
    "joints: HPP locks the head and the four finger joints with LockedJoints, the task with "
    "`lock baxter.*_finger_joint` and `lock baxter.head_pan`, at the same values (head 0, fingers "
    "+/-0.02 m). Still different: HPP's placement keeps a 0.1 mm gap under each box, and HPP projects to "
    "1e-4, leafwise to 1e-5."
)

PROBLEM_NOTES = {
    "ur5_box": (
        "leafwise task: `specs/ur5_pick_place.task` with `ur5 free` in the goal replaced by the arm's start "
        "posture (written by `bench/hpp/ur5_box.py --write-leafwise-task`), HPP's single goal "
        "configuration. HPP: the factory's graph as generated (its loop transitions keep weight 0)."
    ),
    "door": (
        "leafwise task: `specs/door.task` with `ur5 free` replaced by the arm's start posture (written by "
        "`bench/hpp/door.py --write-leafwise-task`): start door at 0, goal door at 60 deg, arm at its start "
        "posture at both ends. HPP: the door has a handle and no contact surface, so the factory locks the "
        "hinge with a LockedJoint among the path (complement) constraints of the free and pregrasp edges; "
        "its comparison type is Equality, so an edge takes the hinge's value from the configuration it "
        "starts at (each run checks it: `getConfigErrorForTransitionLeaf` accepts the goal on its own leaf "
        "and rejects it on the start's, and along the returned path the hinge moves only while held). The "
        "factory gives its loop transitions weight 0, which the planner never picks; no other edge moves "
        "the hinge, so both loops (`Loop | 0-0`, `Loop | f`) get weight 1 (with the grasp loop alone HPP "
        "solved 0/3 seeds in 30 s)."
    ),
    **{f"baxter_{k}_boxes": _BAXTER.format(k=k) for k in (1, 2, 3)},
    "ur3_spheres": (
        "leafwise task: `bench/problems/ur3_spheres.task` with `ur3 free` replaced by the arm's start posture "
        "(written by `bench/hpp/ur3_spheres.py --write-leafwise-task`): the two balls swapped (one gripper, so "
        "one ball is put down elsewhere meanwhile), the arm back at its start. HPP: hpp-python's ur3-spheres "
        "benchmark on the task's scene (the UR3 on a table top, leafwise's ball and table models), with the "
        "benchmark's placement: each ball's root on the top's plane (z, roll, pitch), its x, y, yaw the leaf, "
        "lifted and set down vertically as leafwise's lift and place edges do (with the factory's contact "
        "placement HPP solved 0/3 seeds of the swap in 30 s); since that placement is the plane, not the "
        "polygon, the script checks that every ball at rest lies over the top's polygon (leafwise's "
        "constraint). The loops get weight 1 (the factory gives 0), the factory's level-set transitions are "
        "kept; the UR3's joint bounds are the URDF's (+-pi, as leafwise's), not the benchmark's narrower "
        "ones; ManipulationPlanner, not the benchmark's DiffusingPlanner. Still different: both hold a ball "
        "with HPP's mask (the turn about the approach axis free), but HPP's pregrasp is masked too, while "
        "leafwise's holds all six rows and its approach keeps that turn where the pregrasp leaves it: "
        "leafwise grasps a ball at rest at one turn of the wrist relative to it, HPP at any."
    ),
    "pr2_kitchen": (
        "leafwise task: `bench/problems/pr2_kitchen.task` with `pr2 free` replaced by HPP's goal (written by "
        "`bench/hpp/pr2_kitchen.py --write-leafwise-task`): the base back at its start (`pr2 at (-3.2, -4, 0) "
        "rpy (0, 0, 0 deg)`), torso down, both arms lowered, the box on the sink counter. HPP: hpp-python's "
        "pr2-manipulation-kitchen problem on leafwise's kitchen of primitive shapes (laid out like "
        "hpp_tutorial's kitchen_area, at its coordinates), the left gripper alone grasping, the loops at "
        "weight 1 as in HPP's problem. Both lock the left gripper's two finger joints at 0.5 (LockedJoints, "
        "`lock pr2.<joint>`) and plan the same 37 coordinates (base 3, 28 PR2 joints, box 6); the base's and "
        "the box's bounds are leafwise's on both sides (x in [-6.26, -1.13], y in [-6.62, -2.2]), not HPP's "
        "problem's [-5, -2] x [-5.2, -2.7]. Still different: the graphs' shape, HPP's factory putting both "
        "surfaces in one placement constraint (one `free` state, the box on either), leafwise making one "
        "state per surface."
    ),
}

COMMON_NOTES = """\
## What differs between the two sides, for every problem

bench/compare.py compares the seven problems of issue 4 (ur5_box, door, baxter_1/2/3_boxes, ur3_spheres,
pr2_kitchen; this page holds those its command named); each problem's note above says what is particular
to it. For all of them:

- the goal is one configuration on both sides: HPP's ManipulationPlanner takes goal configurations (pyhpp
  9.0.2 exposes no task target), so each leafwise task is run as its HPP script writes it
  (`--write-leafwise-task`), the robot's `free` goal replaced by HPP's goal posture (and a mobile base's
  goal pose): the leafwise specs themselves leave the robot free at the goal, an easier problem;
- the models, start, goal, locked joints and joint bounds are the same, which bench/compare_check.py checks
  before the runs (a free body's bounds are leafwise's: the fixed surfaces' corners, the fixed robots' bases
  and the mobile bases' start and goal, 1 m around, given to HPP by each script);
- HPP's graph edges validate with their own discretised check (see the note above); its paths are re-checked
  by each script, leafwise's plans by `plan verify`;
- neither side optimises its path in the timed planning (leafwise shortcuts afterwards, outside
  planning_time_s); nodes are HPP's roadmap nodes (start and goal included) and leafwise's tree nodes;
- HPP's runs of a seed depend on Python's string hash seed (its graph factory keeps constraints in sets):
  each HPP process runs with PYTHONHASHSEED = its seed, so a seed reproduces its run.
"""


def _solved(runs) -> int:
    return sum(1 for r in runs if r is not None and r.solved)


def _sp(values):
    return spread(v for v in values if v is not None)


def figures(pairs) -> dict:
    """Both sides' figures. Spreads are over runs that gave a result (solved or not), as bench/report.py's."""
    lw = [p.leafwise for p in pairs if p.leafwise is not None]
    hp = [p.hpp for p in pairs if p.hpp is not None]
    lw_ok = [r for r in lw if r.status != CRASHED]
    hp_ok = [r for r in hp if r.status != CRASHED]
    setups = [p.setup for p in pairs if p.setup and "error" not in p.setup]
    f = {
        "n": (len(lw), len(hp)),
        "solved": (_solved(lw), _solved(hp)),
        "crashed": (len(lw) - len(lw_ok), len(hp) - len(hp_ok)),
        "checked": (sum(bool(r.verified) for r in lw), sum(bool(r.valid) for r in hp)),
        "planning": (_sp(r.planning_time_s for r in lw_ok), _sp(r.planning_time_s for r in hp_ok)),
        "planning_solved": (
            _sp(r.planning_time_s for r in lw_ok if r.solved),
            _sp(r.planning_time_s for r in hp_ok if r.solved),
        ),
        "nodes": (_sp(r.stats.get("nodes") for r in lw_ok), _sp(r.result.get("nodes") for r in hp_ok)),
        "load_graph": (_sp(s.get("compile_time_s") for s in setups), _sp(r.load_graph_time_s for r in hp_ok)),
        "imports": (
            _sp(s.get("import_time_s") for s in setups),
            _sp(r.result.get("import_time_s") for r in hp_ok),
        ),
        "overhead": (
            _sp(r.overhead_time_s - (r.shortcut_time_s or 0.0) for r in lw_ok),
            _sp(r.overhead_time_s for r in hp_ok),
        ),
        "shortcut": (_sp(r.shortcut_time_s for r in lw_ok), None),
        "wall": (_sp(r.wall_time_s for r in lw), _sp(r.wall_time_s for r in hp)),
        "cpu": (_sp(r.cpu_share for r in lw), _sp(r.cpu_share for r in hp)),
    }
    a, b = f["planning"]
    f["ratio"] = a.median / b.median if a and b and b.median > 0 else None
    a, b = f["planning_solved"]
    f["ratio_solved"] = a.median / b.median if a and b and b.median > 0 else None
    a, b = f["wall"]
    f["ratio_wall"] = a.median / b.median if a and b and b.median > 0 else None
    return f


def _t(x, digits=3) -> str:
    return "-" if x is None else f"{x:.{digits}f}"


def _rows(f) -> list[tuple[str, str, str]]:
    def med(key, digits=3):
        return tuple(_t(s.median if s else None, digits) for s in f[key])

    def part(key, attr):
        return tuple(_t(getattr(s, attr) if s else None) for s in f[key])

    n_l, n_h = f["n"]
    s_l, s_h = f["solved"]
    c_l, c_h = f["checked"]
    crash = f["crashed"]
    nodes = tuple("-" if s is None else f"{s.median:.0f}" for s in f["nodes"])
    return [
        (
            "success",
            f"{s_l}/{n_l}" + (f" ({crash[0]} crashed)" if crash[0] else ""),
            f"{s_h}/{n_h}" + (f" ({crash[1]} crashed)" if crash[1] else ""),
        ),
        ("verified (leafwise) / validated (HPP)", f"{c_l}/{s_l}", f"{c_h}/{s_h}"),
        ("planning time min [s]", *part("planning", "min")),
        ("planning time median [s]", *part("planning", "median")),
        ("planning time max [s]", *part("planning", "max")),
        ("median nodes", *nodes),
        ("median load + graph [s]", *med("load_graph")),
        ("median imports [s]", *med("imports")),
        ("median wall − planning [s]", *med("overhead", 2)),
        ("median process wall [s]", *med("wall", 2)),
        ("median cpu / wall", *med("cpu", 2)),
    ]


def text_table(problem: str, pairs) -> str:
    f = figures(pairs)
    lines = [f"== {problem}: {len(pairs)} seeds ==", f"{'':40}{'leafwise':>14}{'HPP':>14}"]
    lines += [f"{label:40}{a:>14}{b:>14}" for label, a, b in _rows(f)]
    lines.append(
        f"ratio of median planning times (leafwise / HPP): {_t(f['ratio'], 2)}"
        f" (solved runs only: {_t(f['ratio_solved'], 2)}); of median process walls: "
        f"{_t(f['ratio_wall'], 2)}"
    )
    bad = [
        p
        for p in pairs
        if (p.leafwise and (not p.leafwise.solved or p.leafwise.verified is False))
        or (p.hpp and (not p.hpp.solved or p.hpp.valid is False))
    ]
    for p in bad:
        lines.append(
            f"  seed {p.seed}: leafwise {p.leafwise.status} {p.leafwise.error}; "
            f"HPP {p.hpp.status} {p.hpp.error}"
        )
    return "\n".join(lines)


def _md_table(f) -> list[str]:
    lines = ["| | leafwise | HPP |", "|---|---:|---:|"]
    lines += [f"| {label} | {a} | {b} |" for label, a, b in _rows(f)]
    return lines


def markdown(
    results: dict,
    machine,
    hpp: dict,
    *,
    python: str,
    loads,
    end_load,
    args,
    command,
    work,
    repo,
    specs,
    hpp_commands,
    checks,
) -> str:
    """The page: `specs` and `hpp_commands` name each problem's leafwise spec and HPP script (with its
    arguments), `checks` what bench/compare_check.py found different between the two sides, by problem."""
    soft = ", ".join(f"{k} {v}" for k, v in machine.versions.items())
    hsoft = ", ".join(f"{k} {v}" for k, v in hpp.items())
    out = [
        "# leafwise vs HPP",
        "",
        "Written by `python bench/compare.py` (issue 4); re-run it to refresh this page. Each problem is "
        "planned by both from the same models, start and goal configuration, with the same time limit, "
        f"for seeds {args.first_seed}-{args.first_seed + args.seeds - 1}, **one process per run**, "
        "leafwise and HPP runs alternating (the order flips every seed) and one process at a time.",
        "",
        "## Machine and versions",
        "",
        "```",
        *machine.lines(),
        f"load avg  {end_load[0]:.2f} {end_load[1]:.2f} {end_load[2]:.2f} (1/5/15 min, at the end); "
        f"1-min load seen while waiting to start: {' '.join(f'{x:.2f}' for x in loads)}",
        f"HPP       {hsoft} (interpreter {python})",
        f"command   {command}",
        "```",
        "",
        f"leafwise: {soft}.",
        "",
        "## How the figures are measured",
        "",
        "- **planning time**: leafwise's plan file `stats.planning_time_s` (the search alone, no "
        "shortcutting); HPP's `ManipulationPlanner.solve()` timed around the call (no path optimisation: "
        "pyhpp 9.0.2's RandomShortcut crashes on multi-object paths). Both leave out the interpreter start, "
        "imports, model loading and graph building. min / median / max are over every run that gave a "
        "result, an unsolved run counting at the time it gave up (the time limit).",
        "- **load + graph**: leafwise's `compile_task` (parse, resolve, load the models, build the graph "
        "and its projectors) without visual meshes, as `plan run --no-rrd` compiles, and the planner's "
        "construction (every edge's constraint set and broadphase, as HPP's graph `initialize` builds its "
        "solvers), timed in a separate "
        "process (`bench/compare_setup.py`) because the plan file does not hold it; HPP's model loading + "
        "graph factory + problem settings, timed in the run.",
        "- **imports**: leafwise's `leafwise.compiler.compile` + `leafwise.runtime.search.rrt`; HPP's pyhpp, "
        "pinocchio, numpy.",
        "- **wall − planning**: the process's wall time minus its planning time (leafwise: minus its "
        "shortcutting too; HPP: minus the script's own path check): interpreter start, imports, load, "
        "graph, writing. The HPP script starts the interpreter twice (it re-executes itself with "
        "LD_LIBRARY_PATH for pyhpp's libraries and PYTHONHASHSEED for a reproducible run).",
        "- **nodes**: leafwise's `stats.nodes` (both trees, every state); HPP's roadmap nodes (start and "
        "goal included).",
        "- **ratio of medians** = leafwise's median planning time / HPP's: below 1 leafwise is faster.",
        "- **cpu / wall** about 1: the run had a CPU to itself (2 cores here; other jobs may run).",
        "",
        f"OMPL benchmark logs, one per problem with both planners (`leafwise_crrt`, "
        f"`hpp_manipulation_planner`) in one experiment: `{work}/<problem>.log` "
        "(`ompl_benchmark_statistics.py LOG -d bench.db`, then Planner Arena).",
        "",
    ]
    for problem, (pairs, task) in results.items():
        f = figures(pairs)
        out += [
            f"## {problem}",
            "",
            f"leafwise spec `{specs.get(problem, '?')}`, run as `{task}`; HPP `{hpp_commands[problem]}`; "
            f"time limit {args.time_limit:g} s, {len(pairs)} seeds.",
            "",
            *_check_lines(checks.get(problem)),
            *_md_table(f),
            "",
            f"**Ratio of median planning times (leafwise / HPP): {_t(f['ratio'], 2)}** (solved runs only: "
            f"{_t(f['ratio_solved'], 2)}); ratio of median process wall times: {_t(f['ratio_wall'], 2)}.",
            "",
            f"> Note: {EDGE_NOTE}",
            "",
            PROBLEM_NOTES.get(problem, ""),
            "",
        ]
        bad = text_table(problem, pairs).splitlines()[len(_rows(f)) + 3 :]
        if bad:
            out += ["Runs to look at:", "", "```", *bad, "```", ""]
    out += [COMMON_NOTES]
    return "\n".join(out)


def _check_lines(found) -> list[str]:
    if found is None:
        return []
    if not found:
        return [
            "Checked before the runs (`bench/compare_check.py`): both sides have the same joints, bounds, "
            "start, goal and locked joints.",
            "",
        ]
    return [
        "**The two sides differ** (`bench/compare_check.py`, before the runs):",
        "",
        *(f"- {line}" for line in found),
        "",
    ]


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None
