"""HPP (pyhpp 9) side of specs/ur5_pick_place.task: a UR5 moves a 4 cm box across a table.

    python bench/hpp/ur5_box.py --seed 1 --time-limit 60

Prints one JSON line (see bench/hpp/common.py). Runs in an environment with the `bench` extra (hpp-python,
hpp-manipulation, ... on pin 4.1.0 / coal 3.0.3); it does not import leafwise. The scene is the task's, with
leafwise's own models (specs/models/) and HPP semantics for the box and the table transcribed from
specs/affordances/ into bench/hpp/models/*.srdf.

Differences from the leafwise run that a reader of the numbers must keep in mind:
- the goal is one configuration (HPP's ManipulationPlanner takes goal configurations, and pyhpp 9.0.2
  exposes no task target): the box at its goal placement and the arm back at its start posture. leafwise's
  task says `ur5 free` (any arm posture, an easier goal); `--write-leafwise-task PATH` writes the task with
  the arm's goal fixed to that posture too, for a like-for-like leafwise run.
- HPP's graph edges validate paths with their own discretised check (step 0.05, not settable from these
  bindings); the script therefore re-checks the returned path itself (common.check_path).
- no path optimisation: planning alone is timed (pyhpp 9.0.2's RandomShortcut is reported to crash on
  multi-object paths, and leafwise's planning_time_s leaves its shortcutting out too).
- nodes are HPP's roadmap nodes (start and goal included); leafwise counts the nodes of its trees.
"""

from __future__ import annotations

import math
import sys
import time

import common

# The task's numbers (specs/ur5_pick_place.task), resolved as leafwise resolves them.
TASK = common.REPO / "specs/ur5_pick_place.task"
UR5_BASE = (0.0, 0.0, 0.75)
TABLE_BASE = (0.5, 0.0, 0.0)
HOME = [0.0, -math.pi / 2, math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0]  # shoulder_pan .. wrist_3
UR5_JOINTS = ["shoulder_pan_joint", "shoulder_lift_joint", "elbow_joint", "wrist_1_joint", "wrist_2_joint",
              "wrist_3_joint"]
# Box root poses [x y z qx qy qz qw]. The table's surface frame is the top's centre (0.5, 0, 0.75); the box
# centre is 2 cm above its bottom face. leafwise's `yaw` is measured in the contact frame of the box's bottom
# face, which is turned -90 deg about z from the box's own frame: `at (-0.1, -0.25)` (yaw 0) is the box at
# world yaw -90 deg, `at (-0.1, 0.25) yaw 90 deg` is world yaw 0. (Read from a leafwise plan's first and
# last configurations; for a cube only the handle's orientation, hence the wrist's, depends on it.)
S2 = math.sqrt(0.5)
BOX_START = [0.4, -0.25, 0.77, 0.0, 0.0, -S2, S2]
BOX_GOAL = [0.4, 0.25, 0.77, 0.0, 0.0, 0.0, 1.0]
# Free-flyer bounds as leafwise computes them (the table top's corners and the UR5's base, 1 m around; read
# off the compiled task).
BOX_BOUNDS = [-1.0, 1.88, -1.58, 1.58, -0.25, 1.75] + [-1.0001, 1.0001] * 4


def build():
    """The device, problem and constraint graph; the times of the model loading and of the graph."""
    import numpy as np
    from pinocchio import SE3
    from pyhpp.manipulation import Device, Graph, Problem
    from pyhpp.manipulation.constraint_graph_factory import ConstraintGraphFactory
    from pyhpp.manipulation.urdf import loadModel

    t0 = time.perf_counter()
    robot = Device("ur5-box")
    erd = f"{common.ERD}/ur_description"
    loadModel(robot, 0, "ur5", "anchor", f"{erd}/urdf/ur5_gripper.urdf", f"{erd}/srdf/ur5_gripper.srdf",
              SE3(np.identity(3), np.array(UR5_BASE)))
    loadModel(robot, 0, "box", "freeflyer", str(common.REPO / "specs/models/box.urdf"),
              str(common.MODELS / "box.srdf"), SE3.Identity())
    loadModel(robot, 0, "table", "anchor", str(common.REPO / "specs/models/table.urdf"),
              str(common.MODELS / "table.srdf"), SE3(np.identity(3), np.array(TABLE_BASE)))
    robot.setJointBounds("box/root_joint", BOX_BOUNDS)
    load_time = time.perf_counter() - t0

    t0 = time.perf_counter()
    problem = Problem(robot)
    graph = Graph("graph", robot, problem)
    graph.errorThreshold(1e-4)
    graph.maxIterations(40)
    factory = ConstraintGraphFactory(graph)
    factory.setGrippers(["ur5/gripper"])
    factory.environmentContacts(["table/top"])
    factory.setObjects(["box"], [["box/top"]], [["box/bottom"]])
    factory.generate()
    common.configure(robot, problem, graph)
    graph_time = time.perf_counter() - t0
    return robot, problem, graph, {"load_time_s": load_time, "graph_time_s": graph_time}


def configurations(robot, graph):
    """Start and goal, projected onto the `free` state. HPP's placement keeps a 0.1 mm gap between the faces
    (ConvexShapeContact's normal margin), so the projection lifts the box by about that."""
    return [common.in_state(graph, "free", HOME + box) for box in (BOX_START, BOX_GOAL)]


def write_leafwise_task(out):
    """The leafwise task with `ur5 free` replaced by the arm's start posture, imports made absolute."""
    common.leafwise_task(TASK, out, "ur5", "bench/hpp/ur5_box.py", "HPP's goal, the arm back at its start.",
                         angles=dict(zip(UR5_JOINTS, HOME, strict=True)))


PROBLEM = common.Problem("ur5_box", __doc__.splitlines()[0], build, configurations, write_leafwise_task)

if __name__ == "__main__":
    sys.exit(common.run(PROBLEM))
