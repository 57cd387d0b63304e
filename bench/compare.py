"""leafwise vs HPP, problem by problem (issue 4):

    python bench/compare.py --seeds 20 --time-limit 60                   # every problem
    python bench/compare.py --problems ur5_box,door --seeds 20 --time-limit 60

Problems: ur5_box, door, baxter_1_boxes, baxter_2_boxes, baxter_3_boxes, ur3_spheres, pr2_kitchen (the
default: all of them). Writes docs/benchmarks.md and one OMPL log per problem (out/compare/<problem>.log);
see compare_main.py.
"""

import sys
from pathlib import Path


def _main() -> int:
    sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # so that `bench` imports as a package
    from bench.compare_main import main

    return main()


if __name__ == "__main__":
    sys.exit(_main())
