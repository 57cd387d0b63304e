"""How long compiling a large constraint graph takes (issue 15's compile targets), from the repository root:

    python -m bench.compile_scale [--repeats 3] [--out out/compile_scale]

Writes three tasks and times `plan check` and `plan graph` on each, one process per run (the interpreter,
imports and compile included: what a user waits for), median over the repeats of the wall and of the
process's CPU time (on a loaded machine the wall is the CPU time stretched by the other jobs), with the
processes' peak memory (each its own, the largest of the repeats):
- `baxter_2x10`: one Baxter (2 grippers) and 10 boxes of one handle on a table: Σ_k C(2,k)·10!/(10−k)! = 111
  main states; target under 2 s;
- `baxters_4x8`: two Baxters facing each other across the table, 2.4 m apart (4 grippers) and 8 boxes: Σ_k
  C(4,k)·8!/(8−k)! = 3393 main states; target under 10 s;
- `ur5_100_boxes`: a UR5 and 100 boxes on a table (instances of specs/affordances/box.yaml, 7 cm apart):
  101 main states, nv = 606; a model count whose pinocchio Data alone was 7 GB (runtime/model/forest.py);
  target under 15 s and 1 GB.
In each, one box moves to a free spot (a goal the start does not meet); the Baxters' boxes are instances of
bench/problems/affordances/box1.yaml.
"""

from __future__ import annotations

import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from .machine import this_machine

REPO = Path(__file__).resolve().parents[1]
AFFORDANCES = REPO / "bench" / "problems" / "affordances"
TARGETS = {
    "baxter_2x10": 2.0,
    "baxters_4x8": 10.0,
    "ur5_100_boxes": 15.0,
}  # [s] issue 15, then the scale issue
SPECS = REPO / "specs" / "affordances"
UR5_SCENE = """\
    ur5 at (0, 0, 0.75)
    table at (0.5, 0, 0)
    ur5.shoulder_lift_joint = -90 deg
    ur5.elbow_joint = 90 deg
    ur5.wrist_1_joint = -90 deg
    ur5.wrist_2_joint = -90 deg"""

BAXTER_SCENE = """\
    {name} at {at}
    {name}.l_gripper_l_finger_joint = 0.02
    {name}.l_gripper_r_finger_joint = -0.02
    {name}.r_gripper_l_finger_joint = 0.02
    {name}.r_gripper_r_finger_joint = -0.02
    lock {name}.*_finger_joint
    lock {name}.head_pan"""


def _task(robots: list[tuple[str, str]], spots: list[tuple[float, float]], free: tuple[float, float]) -> str:
    """`robots` (name, `at ...` pose) behind the table, a box on each of `spots` (table-top frame), the first
    box moved to `free`."""
    imports = [
        f'"{AFFORDANCES / "baxter.yaml"}"' + ("" if name == "baxter" else f" as {name}") for name, _ in robots
    ]
    imports += [f'"{AFFORDANCES / "table.yaml"}"']
    imports += [f'"{AFFORDANCES / "box1.yaml"}" as box{i}' for i in range(len(spots))]
    scene = [BAXTER_SCENE.format(name=name, at=at) for name, at in robots]
    scene.append("    table at (0.9, 0, 0)")
    scene += [f"    box{i} on table.top at ({x:g}, {y:g})" for i, (x, y) in enumerate(spots)]
    goal = [f"    box0 on table.top at ({free[0]:g}, {free[1]:g})"] + [
        f"    {name} free" for name, _ in robots
    ]
    return _written("a large constraint graph to compile", imports, scene, goal)


def _written(what: str, imports: list[str], scene: list[str], goal: list[str]) -> str:
    """A task's text: its comment, imports, scene and goal statements."""
    return (
        f"# Written by bench/compile_scale.py: {what}.\n"
        + "".join(f"import {i}\n" for i in imports)
        + "\nscene {\n"
        + "\n".join(scene)
        + "\n}\n\ngoal {\n"
        + "\n".join(goal)
        + "\n}\n"
    )


def ur5_boxes(n: int) -> str:
    """A UR5 and `n` (at most 165) boxes on specs/affordances/table.yaml's top, on a grid of 7 cm from its
    corner, the first moved to (-0.1, 0.25)."""
    spots = [(-0.35 + 0.07 * i, -0.55 + 0.07 * j) for j in range(15) for i in range(11)][:n]
    imports = [f'"{SPECS / "ur5.yaml"}"', f'"{SPECS / "table.yaml"}"']
    imports += [f'"{SPECS / "box.yaml"}" as box{i}' for i in range(n)]
    scene = [UR5_SCENE] + [f"    box{i} on table.top at ({x:.2f}, {y:.2f})" for i, (x, y) in enumerate(spots)]
    goal = ["    box0 on table.top at (-0.1, 0.25)", "    ur5 free"]
    return _written("many models in one task", imports, scene, goal)


def tasks() -> dict[str, str]:
    one = [("baxter", "(0, 0, 0.95)")]
    two = one + [("baxter_b", "(2.4, 0, 0.95) rpy (0, 0, 180 deg)")]
    ten = [(x, y) for x in (-0.25, -0.15) for y in (-0.2, -0.1, 0.0, 0.1, 0.2)]
    eight = [(x, y) for x in (-0.1, 0.1) for y in (-0.15, -0.05, 0.05, 0.15)]
    return {
        "baxter_2x10": _task(one, ten, (-0.05, 0.0)),
        "baxters_4x8": _task(two, eight, (0.0, 0.3)),
        "ur5_100_boxes": ur5_boxes(100),
    }


def _timed(cmd: list[str]) -> tuple[float, float, float, str]:
    """(wall, cpu [s], peak memory [MB], the first line printed) of one process (its own rusage, from wait4:
    the children's maximum of getrusage would carry one task's peak into the next ones)."""
    with tempfile.TemporaryFile("w+") as out, tempfile.TemporaryFile("w+") as err:
        t0 = time.perf_counter()
        child = subprocess.Popen(cmd, cwd=REPO, stdout=out, stderr=err, text=True)
        _, status, used = os.wait4(child.pid, 0)
        wall = time.perf_counter() - t0
        child.returncode = os.waitstatus_to_exitcode(status)
        out.seek(0), err.seek(0)
        if child.returncode != 0:
            raise SystemExit(f"{' '.join(cmd)} exited {child.returncode}:\n{err.read()}")
        first = out.read().strip().splitlines()[0]
    return wall, used.ru_utime + used.ru_stime, used.ru_maxrss / 1024, first


def main(argv: list[str] | None = None) -> int:
    p = argparse.ArgumentParser(prog="python -m bench.compile_scale", description=__doc__.splitlines()[0])
    p.add_argument("--repeats", type=int, default=3)
    p.add_argument("--out", type=Path, default=REPO / "out" / "compile_scale", help="where the tasks go")
    args = p.parse_args(argv)
    args.out.mkdir(parents=True, exist_ok=True)
    print("\n".join(this_machine(REPO).lines()))
    print(
        "| task | command | median wall [s] | median cpu [s] | target [s] | peak memory [MB] | first line |"
    )
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for name, text in tasks().items():
        path = args.out / f"{name}.task"
        path.write_text(text)
        for command in ("check", "graph"):
            cmd = [sys.executable, "-m", "leafwise.cli.main", command, str(path)]
            runs = [_timed(cmd) for _ in range(args.repeats)]
            wall, cpu = (statistics.median(r[k] for r in runs) for k in (0, 1))
            peak, line = max(r[2] for r in runs), runs[0][3][:70]
            print(
                f"| {name} | plan {command} | {wall:.2f} | {cpu:.2f} | {TARGETS[name]:g} | {peak:.0f} | {line} |"
            )
    return 0


if __name__ == "__main__":
    sys.exit(main())
