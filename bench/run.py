"""Benchmark: `python bench/run.py [SPEC ...] --seeds 20 --time-limit 60 [--jobs 1 --csv F --ompl-log F]`."""

import sys
from pathlib import Path


def _main() -> int:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # so that `bench` imports as a package
    from bench.main import main

    return main()


if __name__ == "__main__":
    sys.exit(_main())
