"""The subcommands of `plan` that plan, compile or verify one task: run (the default), check, graph, verify,
export; each calls the compiler and the runtime and prints what they found."""

from __future__ import annotations

import math
import os
import sys
from pathlib import Path

from leafwise.compiler.compile import compile_task
from leafwise.errors import LeafwiseError, PlanFileError, UsageError

from .graph_view import render_dot, render_text
from .plan_shape import plan_problem
from .progress import Progress
from .task_inputs import not_inputs, plan_inputs, task_inputs
from .usage import (
    EXIT_SOLVED,
    EXIT_UNSOLVED,
    cluster_address,
    distinct_outputs,
    input_file,
    output_folder,
    output_path,
    positive_seconds,
    spec_path,
    writing,
)


def _say(args, text: str) -> None:
    if not getattr(args, "quiet", False):
        print(text)


def _default_out(spec: Path) -> Path:
    return Path.cwd() / f"{spec.stem}.plan.json"


def run(args) -> int:
    from leafwise.api import plan
    from leafwise.runtime.plan.writer import plan_to_json, write_plan
    from leafwise.runtime.search.observer import Observers

    spec = spec_path(args.spec)
    positive_seconds("--time-limit", args.time_limit, "30")
    if args.iterations is not None and args.iterations <= 0:
        raise UsageError(
            f"--iterations must be positive, not {args.iterations}", None, "e.g. --iterations 5000"
        )
    if args.seed is not None and args.seed < 0:
        raise UsageError(
            f"--seed must be 0 or more, not {args.seed}", None, "seeds are 0 or more, e.g. --seed 1"
        )
    if args.optimize is not None and not (math.isfinite(args.optimize) and args.optimize >= 0):
        raise UsageError(
            f"--optimize must be 0 or more seconds, not {args.optimize:g}",
            None,
            "e.g. --optimize 1, or 0: off",
        )
    out = output_path("--out", args.out or _default_out(spec), spec, f"{spec.stem}.plan.json")
    rrd = None
    if not args.no_rrd:
        rrd = output_path(
            "--rrd", args.rrd or out.with_suffix("").with_suffix(".rrd"), spec, f"{spec.stem}.rrd"
        )
    distinct_outputs(spec, [("--out", out), ("--rrd" if args.rrd else "the recording", rrd)])
    if args.portfolio is not None or args.cluster:
        return _run_portfolio(args, spec, out)
    recorder = None
    if rrd is not None:  # made first: its writer process imports rerun while the task compiles
        from leafwise.runtime.recording.recorder import RerunRecorder

        recorder = RerunRecorder(str(rrd), task=args.spec)
    progress = Progress() if sys.stderr.isatty() and not args.quiet else None
    try:
        # no visual meshes: the recording draws the collision geometry (the files, read by the viewer)
        compiled = _compiled(spec).with_settings(
            seed=args.seed,
            time_limit=args.time_limit,
            max_iterations=args.iterations,
            adaptive=True if args.adaptive else None,
            optimize=args.optimize,
        )
        not_inputs(task_inputs(compiled), [("--out", out), ("--rrd", rrd)])
        result = plan(compiled, Observers(recorder, progress))
        data = plan_to_json(
            compiled.problem, result, args.spec, compiled.resolved.text, compiled.settings.seed
        )
        with writing("--out", out):
            write_plan(out, data)
    except BaseException:  # Ctrl-C, SIGTERM, a fault: no half-written recording left behind
        if recorder is not None:
            recorder.discard()
        raise
    if recorder is not None and recorder.error:  # the plan is written, its recording is not
        print(f"plan: warning: {recorder.error}; no recording written", file=sys.stderr)
        rrd = None
    _say(args, _report(result, out, rrd))
    if result.solved:
        return _verified(data, compiled, out)
    return EXIT_UNSOLVED


def _verified(data: dict, compiled, out: Path) -> int:
    """A plan found is checked as `plan verify` checks it before `plan` says it is one: one the strict verify
    refuses is the planner's defect, said so, and exits as unsolved (the file is kept, to be reported)."""
    from leafwise.runtime.plan.verify import verify_plan

    report = verify_plan(data, compiled.problem)
    if report.ok:
        return EXIT_SOLVED
    print(
        f"plan: error: the plan found fails `plan verify` ({len(report.problems)} problem(s)), a defect of "
        f"the planner: please report it with {out} and the task",
        file=sys.stderr,
    )
    for p in report.problems:
        print(f"  {p}", file=sys.stderr)
    return EXIT_UNSOLVED


def _run_portfolio(args, spec: Path, out: Path) -> int:
    """`plan SPEC --portfolio K [--cluster ADDRESS]`: K seeds at once, the first verified plan written."""
    from leafwise.runtime.plan.writer import write_plan
    from leafwise.sweep.portfolio import portfolio, record

    k = args.portfolio if args.portfolio is not None else 1
    if args.cluster is not None:
        cluster_address(args.cluster)
    if not 1 <= k <= 64:
        raise UsageError(
            f"--portfolio must be from 1 to 64, not {k}", None, "e.g. --portfolio 2 (one per core)"
        )
    if args.rrd:
        raise UsageError(
            "--rrd cannot be given with --portfolio: the members plan without recording",
            None,
            "record the winner afterwards with `plan SPEC --seed <its seed>`",
        )
    compiled = _compiled(spec)  # a mistake in the task is the user's: said once, here
    not_inputs(task_inputs(compiled), [("--out", out)])
    first = args.seed if args.seed is not None else compiled.settings.seed
    settings = {
        "time_limit": args.time_limit,
        "max_iterations": args.iterations,
        "adaptive": True if args.adaptive else None,
        "optimize": args.optimize,
    }
    outcome = portfolio(str(spec), k, first, settings, args.cluster, compiled)
    if not outcome.results or all("data" not in r for r in outcome.results):
        errors = (
            "; ".join(sorted({r.get("error", "no result") for r in outcome.results})) or "no member ended"
        )
        raise LeafwiseError(f"the portfolio's members failed: {errors}")
    chosen = outcome.winner or min((r for r in outcome.results if "data" in r), key=lambda r: r["index"])
    data = chosen["data"]
    data["stats"]["portfolio"] = record(outcome)
    with writing("--out", out):
        write_plan(out, data)
    w = outcome.winner
    if w is not None:
        _say(
            args,
            f"solved by member {w['index'] + 1} of {k} (seed {w['seed']}) in {w['planning_time_s']:.2f} s "
            f"of planning, {outcome.wall_s:.2f} s of wall time\n  plan it again: plan {args.spec} --seed "
            f"{w['seed']}\nplan: {out}",
        )
        return EXIT_SOLVED
    _say(args, f"no member of the portfolio ({k} seeds from {first}) found a verified plan\nplan: {out}")
    return EXIT_UNSOLVED


def _report(result, out: Path, rrd: Path | None) -> str:
    s = result.stats
    head = (
        f"solved in {s['planning_time_s']:.2f} s"
        if result.solved
        else f"no plan found within the budget ({s['planning_time_s']:.1f} s)"
    )
    lines = [f"{head}: {s['iterations']} iterations, {s['nodes']} nodes, {s['leaves']} leaves explored"]
    if result.diagnosis is not None:
        lines.insert(0, f"why: {result.diagnosis['cause']}")
        lines += _explored(result.diagnosis)
    else:
        lines += [f"  {n:6d} nodes in {state}" for state, n in s["nodes_per_state"].items()]
    if result.solved:
        lines.append(
            f"  {len(result.segments)} segments, "
            f"{sum(len(seg.configurations) for seg in result.segments)} configurations"
        )
    if result.solved and s.get("sequence"):
        lines.append("  one object at a time: " + ", ".join(_move(m) for m in s["sequence"] if m["solved"]))
    if result.solved and "optimize" in s:
        o = s["optimize"]
        lines.append(
            f"  optimised in {s['optimize_time_s']:.2f} s: grasps {o['grasps_before']} -> {o['grasps_after']}, "
            f"releases {o['releases_before']} -> {o['releases_after']}"
        )
    if result.solved:
        lines.append(f"  execution {s['execution_time_s']:.1f} s (TOPP-RA, stopping at every segment's end)")
    lines.append(f"plan: {out}")
    if rrd is not None:
        lines.append(f"recording: {rrd}")
    return "\n".join(lines)


def _move(move: dict) -> str:
    """A move of the sequence of placements (runtime/search/sequence.py), as the report names it."""
    if move["object"] == "*":
        return "the rest at once"
    return {"hold": f"{move['object']} held", "buffer": f"{move['object']} put aside"}.get(
        move["to"], f"{move['object']} to its goal"
    )


def _explored(diagnosis: dict, shown: int = 6) -> list[str]:
    """The failure report's tables: nodes and leaves per state and tree, the transitions tried most."""
    lines = ["  nodes (leaves) per state: start tree | goal tree"]
    for state, trees in diagnosis["states"].items():
        start, goal = trees["start"], trees["goal"]
        lines.append(
            f"  {start['nodes']:6d} ({start['leaves']}) | {goal['nodes']:6d} ({goal['leaves']})  {state}"
        )
    for state in diagnosis["unreached"]:
        lines.append(f"       - | -       {state}  (never reached)")
    lines.append("  transitions tried most: tree, state, transition: reached / tried")
    for t in diagnosis["transitions"][:shown]:
        failures = {
            **{k: v["times"] for k, v in t["projection_failed"].items()},
            **t["blocked_by"],
            **t["other"],
        }
        worst = max(failures.items(), key=lambda kv: kv[1], default=None)
        why = f"; mostly {worst[0]} ({worst[1]})" if worst else ""
        lines.append(
            f"    {t['tree']}, {t['state']}, {t['transition']}: {t['reached']} / {t['attempts']}"
            f" (+{t['partial']} part way){why}"
        )
    return lines


def _compiled(spec, visuals: bool = False):
    """`compile_task`, its warnings printed on stderr (planning goes on)."""
    compiled = compile_task(str(spec), visuals=visuals)
    for warning in compiled.warnings:
        print(warning.format(), file=sys.stderr)
    return compiled


def check(args) -> int:
    compiled = _compiled(spec_path(args.spec))
    g = compiled.graph
    print(
        f"{args.spec}: ok: {len(g.main_states())} states ({len(g.states)} with waypoints), "
        f"{len(g.edges)} edges, {compiled.problem.scene.model.nq} configuration variables"
    )
    pairs = {n: r for n, r in compiled.problem.scene.pairs.items() if r.checked or r.total_disabled()}
    if pairs:
        print("self-collision pairs of links:")
        for name, report in pairs.items():
            print(f"  {name}: {report.summary()}")
    if not getattr(args, "feasibility", False):
        return EXIT_SOLVED
    from leafwise.runtime.search.feasibility import check_feasibility

    found = check_feasibility(compiled.problem, seed=compiled.settings.seed)
    goal = found.goal
    print(f"goal configurations: {goal.reached} of {goal.attempts} tries" + _mostly(goal))
    print("transitions (from the start's leaf, and from goal configurations): worked / tried")
    for t in found.transitions:
        print(f"  {t.tree}, {t.state}, {t.transition}: {t.reached} / {t.attempts}" + _mostly(t))
    cause = found.cause()
    if cause is None:
        return EXIT_SOLVED
    print(f"likely infeasible: {cause}")
    return EXIT_UNSOLVED


def _mostly(tally) -> str:
    why = tally.dominant() if tally.reached < tally.attempts else None
    return f"; {why}" if why else ""


def graph(args) -> int:
    spec = spec_path(args.spec)
    dot = output_path("--dot", args.dot, spec, f"{spec.stem}.dot") if args.dot else None
    compiled = _compiled(spec)  # the graph needs no meshes to show
    not_inputs(task_inputs(compiled), [("--dot", dot)])
    print(render_text(compiled.graph), end="")
    print(_pruned(compiled.pruned))
    if dot is not None:
        from leafwise.runtime.atomic import write_text_atomic

        with writing("--dot", dot):
            write_text_atomic(dot, render_dot(compiled.graph))
    return EXIT_SOLVED


def _pruned(pruned) -> str:
    """What pruning removed: states and transitions on no start-to-goal path."""
    (m0, s0, e0, t0), (m1, s1, e1, t1) = pruned.before, pruned.after
    if not pruned.removed:
        return (
            f"pruned: nothing; all {m0} states and {t0} transitions lie on a path from the start to the goal"
        )
    return (
        f"pruned: states on no path from the start to the goal: {m0} -> {m1} states ({s0} -> {s1} with "
        f"waypoints), {t0} -> {t1} transitions, {e0} -> {e1} edges"
    )


def _task_of(args, data: dict) -> Path:
    """The task a plan is checked against: --task, else the plan's `task_file`, else its `task`."""
    import hashlib

    if args.task:  # a directory, a device or a missing file is said as such
        spec_path(args.task)
    given = args.task or data.get("task_file") or data.get("task")
    path = Path(str(given)) if given else None
    if path is None or not path.is_file():
        raise UsageError(
            f"{args.plan}: cannot find the task the plan was made for ({given!r})",
            None,
            "give it with `plan verify PLAN --task SPEC.task`: a plan is checked against its task",
        )
    text = path.read_bytes()
    if hashlib.sha256(text).hexdigest() != data.get("task_sha256"):
        raise UsageError(
            f"{args.plan}: {path} is not the task the plan was made for (its sha256 differs)",
            None,
            "plan the task again, or give the task it was made from with --task",
        )
    return path


def verify(args) -> int:
    from leafwise.runtime.plan.reader import read_plan
    from leafwise.runtime.plan.verify import verify_plan

    path = input_file(args.plan, "a plan file", "give a plan file written by `plan SPEC`")
    data = read_plan(path)  # PlanFileError: not JSON, not a plan, an older format
    compiled = compile_task(str(_task_of(args, data)), visuals=False)
    try:
        report = verify_plan(data, compiled.problem)
    except (KeyError, TypeError, ValueError, AttributeError, IndexError) as err:  # a key of the wrong kind
        why = plan_problem(data) or f"{type(err).__name__}: {err}"
        raise PlanFileError(
            f"{args.plan}: not a plan file: {why}", None, "give a plan file written by `plan SPEC`"
        ) from err
    if report.ok and not data.get("solved"):
        print(f"{args.plan}: the plan is unsolved: it holds no motion to verify", file=sys.stderr)
        return EXIT_UNSOLVED
    if report.ok:
        _say(args, f"{args.plan}: ok ({report.checked})")
        return EXIT_SOLVED
    print(f"{args.plan}: {len(report.problems)} problem(s):", file=sys.stderr)
    for p in report.problems:
        print(f"  {p}", file=sys.stderr)
    return EXIT_UNSOLVED


def export(args) -> int:
    from leafwise.runtime.plan.export import export as write_trajectories
    from leafwise.runtime.plan.reader import read_plan

    path = input_file(args.plan, "a plan file", "give a plan file written by `plan SPEC`")
    stem = path.name.removesuffix(".json").removesuffix(".plan")
    out = _export_out(args, path, stem)
    data = read_plan(path)
    if not data.get("solved"):
        print(f"{args.plan}: the plan is unsolved: it holds no trajectory to export", file=sys.stderr)
        return EXIT_UNSOLVED
    problem = plan_problem(data)  # a NaN, time running backwards: what `plan verify` refuses
    if problem is not None:
        raise PlanFileError(
            f"{args.plan}: not a plan to export: {problem}",
            None,
            "export a plan written by `plan SPEC` (`plan verify PLAN` checks it against its task)",
        )
    robots = [m.get("name") for m in data["scene"]["models"] if m.get("kind") == "robot"]
    files = [out] if out.suffix == f".{args.format}" else [out / f"{stem}.{r}.{args.format}" for r in robots]
    not_inputs(plan_inputs(data), [("--out", f) for f in files])
    with writing("--out", out):
        for written in write_trajectories(data, args.plan, args.format, out, stem):
            _say(args, f"trajectory: {written}")
    return EXIT_SOLVED


def _export_out(args, plan: Path, stem: str) -> Path:
    """Where `plan export` writes: a file named with --format's extension, else a folder (one ending in `/`,
    or any other name); a name with the other format's extension (`--format csv --out x.jsonl`) is a mistake,
    not a folder named x.jsonl."""
    from leafwise.runtime.plan.export import FORMATS as EXPORT_FORMATS

    fmt = args.format
    if args.out is None:
        return output_folder("--out", plan.parent, "trajectories/")
    suffix = Path(args.out).suffix
    if args.out.endswith(("/", os.sep)) or suffix != f".{fmt}":
        others = [f for f in EXPORT_FORMATS if f != fmt and suffix == f".{f}"]
        if others and not args.out.endswith(("/", os.sep)):
            raise UsageError(
                f"--out {args.out} is a .{others[0]} file name, but --format is {fmt}",
                None,
                f"--format {others[0]} --out {args.out}, or --out {Path(args.out).with_suffix('.' + fmt)}"
                f" (a folder: --out {Path(args.out).with_suffix('')}/)",
            )
        return output_folder("--out", args.out, "trajectories/")
    return output_path("--out", args.out, plan, f"{stem}.{fmt}")
