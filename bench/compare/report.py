"""The figures of a compared problem and the text and Markdown that show them (`python -m bench.compare`)."""

from __future__ import annotations

from ..report import spread
from ..runs import CRASHED
from .notes import COMMON_NOTES, EDGE_NOTE, PROBLEM_NOTES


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
        "checked": (sum(bool(r.verified) for r in lw), sum(bool(r.verified) for r in hp)),
        "planning": (_sp(r.planning_time_s for r in lw_ok), _sp(r.planning_time_s for r in hp_ok)),
        "planning_solved": (
            _sp(r.planning_time_s for r in lw_ok if r.solved),
            _sp(r.planning_time_s for r in hp_ok if r.solved),
        ),
        "nodes": (_sp(r.stats.get("nodes") for r in lw_ok), _sp(r.stats.get("nodes") for r in hp_ok)),
        "load_graph": (_sp(s.get("compile_time_s") for s in setups), _sp(r.load_graph_time_s for r in hp_ok)),
        "imports": (
            _sp(s.get("import_time_s") for s in setups),
            _sp(r.stats.get("import_time_s") for r in hp_ok),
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
        or (p.hpp and (not p.hpp.solved or p.hpp.verified is False))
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
    arguments), `checks` what bench/compare/check.py found different between the two sides, by problem."""
    soft = ", ".join(f"{k} {v}" for k, v in machine.versions.items())
    hsoft = ", ".join(f"{k} {v}" for k, v in hpp.items())
    out = [
        "# leafwise vs HPP",
        "",
        "Written by `python -m bench.compare` (issue 4); re-run it to refresh this page. Each problem is "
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
        "process (`python -m bench.compare.setup_times`) because the plan file does not hold it; HPP's model loading + "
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
            "Checked before the runs (`bench/compare/check.py`): both sides have the same joints, bounds, "
            "start, goal and locked joints.",
            "",
        ]
    return [
        "**The two sides differ** (`bench/compare/check.py`, before the runs):",
        "",
        *(f"- {line}" for line in found),
        "",
    ]
