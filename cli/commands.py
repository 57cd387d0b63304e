"""The subcommands of `plan` that plan, compile or verify one task: run (the default), check, graph, verify;
each calls the compiler and the runtime and prints what they found."""

from __future__ import annotations

import sys
from pathlib import Path

from leafwise.compiler.compile import compile_task
from leafwise.errors import PlanFileError, UsageError

from .graph_view import render_dot, render_text
from .progress import Progress
from .usage import (
    EXIT_SOLVED,
    EXIT_UNSOLVED,
    distinct_outputs,
    input_file,
    output_path,
    positive_seconds,
    spec_path,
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
    out = output_path("--out", args.out or _default_out(spec), spec, f"{spec.stem}.plan.json")
    rrd = None
    if not args.no_rrd:
        rrd = output_path(
            "--rrd", args.rrd or out.with_suffix("").with_suffix(".rrd"), spec, f"{spec.stem}.rrd"
        )
    distinct_outputs(spec, [("--out", out), ("--rrd" if args.rrd else "the recording", rrd)])
    recorder = None
    if rrd is not None:  # made first: its writer process imports rerun while the task compiles
        from leafwise.runtime.recording.recorder import RerunRecorder

        recorder = RerunRecorder(str(rrd), task=args.spec)
    progress = Progress() if sys.stderr.isatty() and not args.quiet else None
    try:
        # no visual meshes: the recording draws the collision geometry (the files, read by the viewer)
        compiled = compile_task(str(spec), visuals=False).with_settings(
            seed=args.seed,
            time_limit=args.time_limit,
            max_iterations=args.iterations,
            adaptive=True if args.adaptive else None,
        )
        result = plan(compiled, Observers(recorder, progress))
        data = plan_to_json(
            compiled.problem, result, args.spec, compiled.resolved.text, compiled.settings.seed
        )
        write_plan(out, data)
    except BaseException:  # Ctrl-C, SIGTERM, a fault: no half-written recording left behind
        if recorder is not None:
            recorder.discard()
        raise
    if recorder is not None and recorder.error:  # the plan is written, its recording is not
        print(f"plan: warning: {recorder.error}; no recording written", file=sys.stderr)
        rrd = None
    _say(args, _report(result, out, rrd))
    return EXIT_SOLVED if result.solved else EXIT_UNSOLVED


def _report(result, out: Path, rrd: Path | None) -> str:
    s = result.stats
    head = (
        f"solved in {s['planning_time_s']:.2f} s"
        if result.solved
        else f"no plan found within the budget ({s['planning_time_s']:.1f} s)"
    )
    lines = [f"{head}: {s['iterations']} iterations, {s['nodes']} nodes, {s['leaves']} leaves explored"]
    lines += [f"  {n:6d} nodes in {state}" for state, n in s["nodes_per_state"].items()]
    if result.solved:
        lines.append(
            f"  {len(result.segments)} segments, "
            f"{sum(len(seg.configurations) for seg in result.segments)} configurations"
        )
    lines.append(f"plan: {out}")
    if rrd is not None:
        lines.append(f"recording: {rrd}")
    return "\n".join(lines)


def check(args) -> int:
    compiled = compile_task(str(spec_path(args.spec)), visuals=False)
    g = compiled.graph
    print(
        f"{args.spec}: ok: {len(g.main_states())} states ({len(g.states)} with waypoints), "
        f"{len(g.edges)} edges, {compiled.problem.scene.model.nq} configuration variables"
    )
    return EXIT_SOLVED


def graph(args) -> int:
    spec = spec_path(args.spec)
    dot = output_path("--dot", args.dot, spec, f"{spec.stem}.dot") if args.dot else None
    compiled = compile_task(str(spec))
    print(render_text(compiled.graph), end="")
    if dot is not None:
        from leafwise.runtime.atomic import write_text_atomic

        write_text_atomic(dot, render_dot(compiled.graph))
    return EXIT_SOLVED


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
        raise PlanFileError(
            f"{args.plan}: not a plan file: {err!r}", None, "give a plan file written by `plan SPEC`"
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
