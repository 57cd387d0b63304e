"""HPP (pyhpp 9) side of bench/problems/baxter_K_boxes.task: Baxter's two grippers move K boxes on a table.

    python bench/hpp/baxter_boxes.py --boxes 2 --seed 1 --time-limit 60

Prints one JSON line (see bench/hpp/common.py). Runs in an environment with the `bench` extra; it does not
import leafwise. HPP's own benchmark (hpp-python tests/benchmarks/baxter-manipulation-boxes.py) on the
task's scene: Baxter from example-robot-data with its SRDF's grippers at z 0.95, leafwise's table and box
models (specs/models/) with bench/hpp/models/{table,box}.srdf, transcribed from bench/problems/affordances/
(boxK.yaml's handle and contact are box.yaml's). As in HPP's benchmark: the factory over both grippers and
K boxes, every grasp allowed (Rule .* .*), the fingers locked open at +/-0.02 m and the head at 0 by
graph-wide LockedJoint constraints, the factory's graph as generated (loop transitions at weight 0).

Differences from the leafwise run that a reader of the numbers must keep in mind:
- both sides plan Baxter's 14 arm joints (and the boxes): HPP locks the head and the four finger joints with
  LockedJoints, the task with `lock baxter.*_finger_joint` and `lock baxter.head_pan` (at the scene's
  values, HPP's: head 0, fingers +/-0.02 m).
- the goal is one configuration (ManipulationPlanner takes goal configurations): the boxes at their goal
  placements and Baxter back at its start (arms at 0, fingers open). The task says `baxter free`;
  `--write-leafwise-task PATH` writes it with all 19 joints at that posture, like for like (the five locked
  ones at their locked values, which leafwise accepts: a goal may not move a locked joint).
- HPP's placement keeps a 0.1 mm gap under each box; HPP projects to 1e-4, leafwise to 1e-5.
- as for ur5_box: HPP's edges validate with a 0.05 discretised check, so common.check_path re-checks the
  path; planning alone is timed (no RandomShortcut); nodes are HPP's roadmap nodes.
"""

from __future__ import annotations

import argparse
import math
import sys
import time

import common

_pre = argparse.ArgumentParser(add_help=False)
_pre.add_argument("--boxes", type=int, choices=(1, 2, 3), default=1)
_args, _rest = _pre.parse_known_args()
K = _args.boxes
TASK = common.REPO / f"bench/problems/baxter_{K}_boxes.task"
BAXTER_BASE, TABLE_BASE = (0.0, 0.0, 0.95), (0.9, 0.0, 0.0)
REVOLUTE = ["head_pan"] + [f"{s}_{j}" for s in ("left", "right") for j in "s0 s1 e0 e1 w0 w1 w2".split()]
FINGERS = {f"{s}_gripper_{f}_finger_joint": 0.02 if f == "l" else -0.02 for s in "lr" for f in "lr"}
# The task's spots on table.top (centre (0.9, 0, 0.75)): (-0.2, 0), (-0.1, 0), (-0.2, 0.1), i.e. world
# (0.7, 0), (0.8, 0), (0.7, 0.1); the box centre 2 cm above the top, yaw 0 in the contact frame of its bottom
# face, which is world yaw -90 deg (read from leafwise's compiled start and goal).
SPOTS = [(0.7, 0.0), (0.8, 0.0), (0.7, 0.1)]
GOAL_SPOT = {1: [1], 2: [1, 0], 3: [1, 2, 0]}[K]  # box i goes to SPOTS[GOAL_SPOT[i]]
BOXES = [f"box{i + 1}" for i in range(K)]
S2 = math.sqrt(0.5)
# Free-flyer bounds as leafwise computes them (the table top's corners and Baxter's base, 1 m around; read off
# the compiled task).
BOX_BOUNDS = [-1.0, 2.28, -1.58, 1.58, -0.25, 1.95] + [-1.0001, 1.0001] * 4


def build():
    import numpy as np
    from pinocchio import SE3
    from pyhpp.constraints import LockedJoint
    from pyhpp.manipulation import Device, Graph, Problem
    from pyhpp.manipulation.constraint_graph_factory import ConstraintGraphFactory, Rule
    from pyhpp.manipulation.urdf import loadModel

    t0 = time.perf_counter()
    robot = Device(f"baxter-{K}-boxes")
    erd = f"{common.ERD}/baxter_description"
    loadModel(robot, 0, "baxter", "anchor", f"{erd}/urdf/baxter.urdf", f"{erd}/srdf/baxter_manipulation.srdf",
              SE3(np.identity(3), np.array(BAXTER_BASE)))
    loadModel(robot, 0, "table", "anchor", str(common.REPO / "specs/models/table.urdf"),
              str(common.MODELS / "table.srdf"), SE3(np.identity(3), np.array(TABLE_BASE)))
    for box in BOXES:
        loadModel(robot, 0, box, "freeflyer", str(common.REPO / "specs/models/box.urdf"),
                  str(common.MODELS / "box.srdf"), SE3.Identity())
        robot.setJointBounds(f"{box}/root_joint", BOX_BOUNDS)
    load_time = time.perf_counter() - t0

    t0 = time.perf_counter()
    problem = Problem(robot)
    graph = Graph("graph", robot, problem)
    graph.errorThreshold(1e-4)
    graph.maxIterations(40)
    factory = ConstraintGraphFactory(graph)
    factory.setGrippers(["baxter/r_gripper", "baxter/l_gripper"])
    factory.environmentContacts(["table/top"])
    factory.setObjects(BOXES, [[f"{b}/top"] for b in BOXES], [[f"{b}/bottom"] for b in BOXES])
    factory.setRules([Rule([".*"], [".*"], True)])
    factory.generate()
    locks = {**FINGERS, "head_pan": 0.0}
    graph.addNumericalConstraintsToGraph(
        [LockedJoint(robot, f"baxter/{n}", np.array([v])) for n, v in locks.items()])
    common.configure(robot, problem, graph)
    graph_time = time.perf_counter() - t0
    return robot, problem, graph, {"load_time_s": load_time, "graph_time_s": graph_time}


def configurations(robot, graph):
    """Start and goal (Baxter at 0, fingers open; the boxes on their spots), projected onto `free`."""
    import pinocchio as pin

    model = robot.model()
    main = [s for s in graph.getStateNames() if " > " not in s]  # waypoint states are named "g > h | ..."
    print(f"{len(graph.getStateNames())} states, {len(main)} main: {main}", file=sys.stderr)

    def q_with(spots):
        q = pin.neutral(model)
        for n, v in FINGERS.items():
            q[model.idx_qs[model.getJointId(f"baxter/{n}")]] = v
        for box, (x, y) in zip(BOXES, spots, strict=True):
            i = model.idx_qs[model.getJointId(f"{box}/root_joint")]
            q[i:i + 7] = [x, y, 0.77, 0.0, 0.0, -S2, S2]
        return common.in_state(graph, "free", q)

    return q_with(SPOTS[:K]), q_with([SPOTS[g] for g in GOAL_SPOT])


def write_leafwise_task(out):
    """The task with `baxter free` replaced by Baxter's start posture (all 19 joints; the task locks the
    head and the fingers at these values), imports absolute."""
    common.leafwise_task(TASK, out, "baxter", "bench/hpp/baxter_boxes.py", "HPP's goal, Baxter back at its start.",
                         angles=dict.fromkeys(REVOLUTE, 0.0), lengths=FINGERS)


PROBLEM = common.Problem(f"baxter_{K}_boxes", __doc__.splitlines()[0], build, configurations,
                         write_leafwise_task)


if __name__ == "__main__":
    sys.exit(common.run(PROBLEM, _rest))
