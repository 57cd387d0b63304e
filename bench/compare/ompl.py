"""The OMPL benchmark log of one compared problem: one experiment, two planners (leafwise and HPP).

The text is ompl::tools::Benchmark::saveResultsToFile's, as bench/ompl_log.py writes it for leafwise alone
(same status enum, same value format), with a second planner block for HPP's runs. Planner Arena then
plots both planners of the problem side by side: `ompl_benchmark_statistics.py LOG -d bench.db`.
"""

from __future__ import annotations

from .. import ompl_log
from ..machine import Machine

LEAFWISE = ompl_log.PLANNER  # "leafwise_crrt"
HPP = "hpp_manipulation_planner"


def _leafwise_properties():
    props = dict(ompl_log.PROPERTIES)
    props["import time REAL"] = lambda c: c.setup.get("import_time_s")
    props["load graph time REAL"] = lambda c: c.setup.get("compile_time_s")
    return props


# what an HPP run shares with a leafwise one (the same Run record, read the same way), and its own times
SHARED = (
    "correct solution BOOLEAN",
    "cpu time REAL",
    "memory REAL",
    "nodes INTEGER",
    "overhead time REAL",
    "seed INTEGER",
    "solved BOOLEAN",
    "status ENUM",
    "time REAL",
    "wall time REAL",
)


def _hpp_properties():
    stat = ompl_log.stat
    return {k: ompl_log.PROPERTIES[k] for k in SHARED} | {
        "check time REAL": stat("check_time_s"),
        "graph time REAL": stat("graph_time_s"),
        "import time REAL": stat("import_time_s"),
        "load graph time REAL": lambda h: h.load_graph_time_s,
        "load time REAL": stat("load_time_s"),
        "path length REAL": stat("path_length"),
    }


class _LeafwiseRow:
    """A leafwise Run seen through ompl_log.PROPERTIES, with the set-up times of setup_times.py."""

    def __init__(self, run, setup: dict):
        self._run, self.setup = run, setup

    def __getattr__(self, name):
        return getattr(self._run, name)


def _planner(name: str, common: dict, props: dict, rows: list) -> list[str]:
    names = sorted(props)
    lines = [
        name,
        f"{len(common)} common properties",
        *(f"{k} = {common[k]}" for k in sorted(common)),
        f"{len(names)} properties for each run",
        *names,
        f"{len(rows)} runs",
    ]
    lines += ["".join(f"{ompl_log._value(props[p](r))}; " for p in names) for r in rows]
    return [*lines, "."]


def render(
    name: str,
    pairs: list,
    machine: Machine,
    hpp_versions: dict,
    *,
    started: str,
    time_limit_s: float,
    total_time_s: float,
    first_seed: int,
    command: str,
    tasks: dict,
) -> str:
    """`pairs`: the problem's Pair objects (main.py), one per seed, in seed order."""
    hpp = ", ".join(f"{k} {v}" for k, v in hpp_versions.items())
    setup = (
        f"leafwise vs HPP on problem {name}: leafwise task {tasks['leafwise']}, HPP script {tasks['hpp']}\n"
        f"{len(pairs)} seeds from {first_seed}, one process per run, leafwise and HPP runs alternating\n"
        f"command: {command}\nsource: git {machine.git or 'unknown'}\nHPP side: {hpp}\n"
        f"{ompl_log.MEANINGS}\n"
        "load graph time: leafwise's compile (models, graph, projectors), measured in a separate process;\n"
        "HPP's model loading + graph factory + problem settings, measured in the run. HPP's correct\n"
        "solution: its path re-checked (continuous collision, constraints every 0.01), not its edges' 0.05\n"
        "discretised check; leafwise's: `plan verify`."
    )
    lines = ompl_log.header(
        name,
        machine,
        started=started,
        setup=setup,
        first_seed=first_seed,
        time_limit_s=time_limit_s,
        runs=len(pairs),
        total_time_s=total_time_s,
        planners=2,
    )
    common = {"runs": "one process per run", "time_limit": f"{time_limit_s:g}"}
    lines += _planner(
        LEAFWISE,
        {**common, "command": "plan run --no-rrd --quiet"},
        _leafwise_properties(),
        [_LeafwiseRow(p.leafwise, p.setup) for p in pairs],
    )
    lines += _planner(
        HPP, {**common, "command": "bench/hpp/<problem>.py"}, _hpp_properties(), [p.hpp for p in pairs]
    )
    return "\n".join(lines) + "\n"
