"""`plan SPEC --portfolio K`: K planner runs of one task at once, seeds S, S+1, ..., S+K-1, the first plan that
passes `plan verify` returned and the others cancelled (issue 15: the tail of a hard task's time to solve).

On one machine each member is a process of its own (spawned: no state shared with the parent), terminated as
soon as a member has won; on a cluster (`--cluster tcp://HOST:PORT`) each is a Dask task, cancelled: one not
started yet never starts, one running stops within CANCEL_POLL seconds (a Dask Event the portfolio sets, which
its search polls), so it does not keep a worker busy for the rest of its time limit. A member's plan depends
on the spec and its seed only, so the winner is reproducible: the plan file records the portfolio (members,
the winner's index and seed) and `plan SPEC --seed <that seed>` plans it again."""

from __future__ import annotations

import multiprocessing
import queue as queues
import time
import uuid
from dataclasses import dataclass, replace

from leafwise.runtime.processes import child_signals
from leafwise.runtime.search.observer import Observer

from .worker import worker_signals

COMPILED: dict = {}  # spec path -> CompiledTask: a forked member plans on its parent's, compiled once
CANCEL_POLL = 0.25  # [s] how often a member running on a cluster asks whether the portfolio has ended


@dataclass(frozen=True)
class Member:
    """One run of the portfolio: the spec, its seed and the settings that override the spec's."""

    index: int
    spec: str
    seed: int
    settings: tuple  # (name, value) pairs given to CompiledTask.with_settings
    cancel: str | None = None  # on a cluster: the Dask Event that, once set, stops the member


def plan_member(member: Member) -> dict:
    """Plan one member in this process: {index, seed, solved, verified, data (the plan file's content),
    planning_time_s, problems}. A solved plan is verified here, against the task compiled afresh."""
    from leafwise.api import plan
    from leafwise.compiler.compile import compile_task
    from leafwise.runtime.plan.verify import verify_plan
    from leafwise.runtime.plan.writer import plan_to_json

    if member.spec not in COMPILED:
        COMPILED[member.spec] = compile_task(member.spec, visuals=False)
    compiled = COMPILED[member.spec].with_settings(seed=member.seed, **dict(member.settings))
    try:
        result = plan(compiled, _Cancellable(member.cancel) if member.cancel else None)
    except _Cancelled:
        return {
            "index": member.index,
            "seed": member.seed,
            "solved": False,
            "verified": False,
            "cancelled": True,
        }
    data = plan_to_json(compiled.problem, result, member.spec, compiled.resolved.text, member.seed)
    out = {"index": member.index, "seed": member.seed, "solved": result.solved, "verified": False}
    out["planning_time_s"] = float(result.stats["planning_time_s"])
    if result.solved:  # against the task as compiled, not the plan's claims of itself
        report = verify_plan(data, compiled.problem)
        out["verified"], out["problems"] = report.ok, [str(p) for p in report.problems[:5]]
    out["data"] = data
    return out


class _Cancelled(Exception):
    """The portfolio a member runs in has ended (another member won, or the portfolio was interrupted)."""


class _Cancellable(Observer):
    """Stops the search (raises _Cancelled) once the Dask Event `name` is set, asked every CANCEL_POLL s."""

    def __init__(self, name: str):
        from distributed import Event

        self.event, self.asked = Event(name), time.perf_counter()

    def _poll(self) -> None:
        now = time.perf_counter()
        if now - self.asked >= CANCEL_POLL:
            self.asked = now
            if self.event.is_set():
                raise _Cancelled

    def on_iteration(self, iteration: int, trees) -> None:
        self._poll()

    def on_stage(self, problem) -> None:
        self._poll()


def _local_member(member: Member, results) -> None:
    """A member's process: terminated quietly by its parent (SIGTERM), deaf to the terminal's Ctrl-C, which
    the parent handles for all."""
    worker_signals()  # also: ended with its parent, even one killed with SIGKILL
    try:
        results.put(plan_member(member))
    except BaseException as err:  # noqa: BLE001 -- a member's failure is reported, never raised here
        results.put({"index": member.index, "seed": member.seed, "error": f"{type(err).__name__}: {err}"})


@dataclass
class Outcome:
    """What a portfolio found: the winner's result (None: no member solved), every member's result in the
    order they ended, and the wall time until the winner (or the last member) ended [s]."""

    winner: dict | None
    results: list[dict]
    wall_s: float
    members: int


def run_local(members: list[Member]) -> Outcome:
    """Every member in a process of its own (forked where the system can: it starts with the parent's imports
    and compiled task, in milliseconds rather than the 2-3 s of a fresh interpreter); the first verified plan
    wins, the others are terminated."""
    methods = multiprocessing.get_all_start_methods()
    ctx = multiprocessing.get_context("fork" if "fork" in methods else "spawn")
    results = ctx.Queue()
    t0 = time.perf_counter()
    procs = [ctx.Process(target=_local_member, args=(m, results), daemon=True) for m in members]
    ended: list[dict] = []
    try:
        with child_signals():
            for p in procs:
                p.start()
        while len(ended) < len(members):
            try:
                r = results.get(timeout=0.5)
            except queues.Empty:
                if not any(p.is_alive() for p in procs) and results.empty():
                    break  # a member died without a word (killed): the others are done too
                continue
            ended.append(r)
            if r.get("verified"):
                return Outcome(r, ended, time.perf_counter() - t0, len(members))
        return Outcome(None, ended, time.perf_counter() - t0, len(members))
    finally:
        for p in procs:
            if p.is_alive():
                p.terminate()
        for p in procs:
            p.join(timeout=5)


def run_cluster(members: list[Member], address: str) -> Outcome:
    """Every member as a task on the Dask scheduler at `address`; the first verified plan wins."""
    from .backends import _distributed, dask_client

    as_completed = _distributed()[1]
    from distributed import Event

    ended: list[dict] = []
    with dask_client(address) as client:
        t0 = time.perf_counter()
        stop = Event(f"leafwise-portfolio-{uuid.uuid4().hex}", client=client)
        futures = [client.submit(plan_member, replace(m, cancel=stop.name), pure=False) for m in members]
        try:
            for fut in as_completed(futures):
                if fut.status != "finished":
                    ended.append({"error": str(fut.exception())})
                    continue
                r = fut.result()
                ended.append(r)
                if r.get("verified"):
                    return Outcome(r, ended, time.perf_counter() - t0, len(members))
        finally:
            stop.set()  # the members still running stop at their next poll
            client.cancel(futures)
    return Outcome(None, ended, time.perf_counter() - t0, len(members))


def portfolio(
    spec: str, k: int, first_seed: int, settings: dict, cluster: str | None = None, compiled=None
) -> Outcome:
    """K members of `spec` with seeds first_seed .. first_seed + k - 1, on this machine or on `cluster`
    (`compiled`: the task already compiled here, which forked members reuse)."""
    if compiled is not None:
        COMPILED[spec] = compiled
    if not cluster:  # what every member imports, imported once before the members are forked
        import leafwise.api  # noqa: F401
        import leafwise.runtime.plan.verify  # noqa: F401
        from leafwise.runtime import timing

        timing.load()
    pairs = tuple(sorted((n, v) for n, v in settings.items() if v is not None))
    members = [Member(i, spec, first_seed + i, pairs) for i in range(k)]
    return run_cluster(members, cluster) if cluster else run_local(members)


def record(outcome: Outcome) -> dict:
    """The plan file's `stats.portfolio`: how many members, which won with which seed, what the others did."""
    w = outcome.winner
    return {
        "members": outcome.members,
        "winner": None if w is None else w["index"],
        "seed": None if w is None else w["seed"],
        "wall_s": round(outcome.wall_s, 3),
        "ended": [
            {
                k: r.get(k)
                for k in ("index", "seed", "solved", "verified", "planning_time_s", "cancelled", "error")
                if k in r
            }
            for r in outcome.results
        ],
    }
