"""Adaptive transition probabilities against a spec's own fixed ones, seed by seed in one process.

    python -m bench.adaptive_ab specs/door.task bench/problems/ur3_spheres.task --seeds 20

A benchmark, not a test: per spec, both modes plan every seed in turn (fixed, then adaptive: the same machine
state for both), with no shortcutting; it prints each mode's solved count, median and mean planning time (a
run without a plan counted at the time limit), the ratio of medians and on how many seeds adaptive was
faster. Planning time is `stats.planning_time_s`, the search alone.
"""

from __future__ import annotations

import argparse
import sys

import numpy as np

from leafwise.api import plan
from leafwise.compiler.compile import compile_task
from leafwise.compiler.errors import CompileError


def compare(spec: str, seeds: range, time_limit: float) -> dict[str, np.ndarray]:
    """Planning times per mode ("fixed", "adaptive"), one per seed, unsolved runs at `time_limit`."""
    compiled = compile_task(spec, visuals=False)
    times: dict[str, list[float]] = {"fixed": [], "adaptive": []}
    for seed in seeds:
        for mode in times:
            result = plan(
                compiled, seed=seed, adaptive=mode == "adaptive", shortcut_iterations=0, time_limit=time_limit
            )
            times[mode].append(result.stats["planning_time_s"] if result.solved else time_limit)
    return {mode: np.array(t) for mode, t in times.items()}


def summary(spec: str, times: dict[str, np.ndarray], time_limit: float) -> str:
    fixed, adaptive = times["fixed"], times["adaptive"]
    parts = [
        f"{mode}: solved {int((t < time_limit).sum())}/{len(t)}, median {np.median(t):.3f} s, mean {t.mean():.3f} s"
        for mode, t in times.items()
    ]
    ratio = np.median(adaptive) / np.median(fixed)
    faster = int((adaptive < fixed).sum())
    return f"{spec}: {'; '.join(parts)}; adaptive/fixed medians {ratio:.2f}, faster on {faster}/{len(fixed)}"


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog="python -m bench.adaptive_ab", description=__doc__.splitlines()[0])
    parser.add_argument("specs", nargs="+", help=".task files")
    parser.add_argument("--seeds", type=int, default=20, help="seeds 1..N (default: 20)")
    parser.add_argument("--first-seed", type=int, default=1, help="the first seed (default: 1)")
    parser.add_argument("--time-limit", type=float, default=60.0, help="seconds per run (default: 60)")
    args = parser.parse_args(argv)
    seeds = range(args.first_seed, args.first_seed + args.seeds)
    for spec in args.specs:
        try:
            times = compare(spec, seeds, args.time_limit)
        except CompileError as error:  # a spec's mistake: its message, not a traceback
            print(error, file=sys.stderr)
            return 2
        print(summary(spec, times, args.time_limit), flush=True)
    return 0


if __name__ == "__main__":
    sys.exit(main())
