"""HPP (pyhpp 9) side of specs/door.task: a UR5 standing beside a door opens it (hinge 0 -> 60 deg).

    python bench/hpp/door.py --seed 1 --time-limit 60

Prints one JSON line (see bench/hpp/common.py). Runs in an environment with the `bench` extra; it does not
import leafwise. The scene is the task's, with leafwise's own door model (specs/models/door.urdf) and its
handle transcribed from specs/affordances/door.yaml into bench/hpp/models/door.srdf.

- The door has a handle and no contact surface, so HPP's ConstraintGraphFactory locks its hinge: a
  LockedJoint built with the device's current hinge value, put among the *complement* (path, leaf-
  parameterising) constraints of every edge that does not hold the handle, not among the states'
  constraints. Its comparison type is Equality, so an edge takes its right-hand side from the
  configuration it starts at: the hinge stays where it is (0 on the start's side, 60 deg on the goal's),
  whatever value it was built with. The script checks both (`hinge_lock`): the lock's comparison types,
  and on the returned path that the hinge moves only along paths that hold the handle.
- The goal is one configuration: the door at 60 deg and the arm back at its start posture (leafwise's task
  says `ur5 free`); `--write-leafwise-task PATH` writes the task with the arm's goal fixed to it.
- As for ur5_box: HPP's edges validate with a 0.05 discretised check, so common.check_path re-checks the
  path; planning alone is timed; nodes are HPP's roadmap nodes.
"""

from __future__ import annotations

import math
import sys

import common

UR5_BASE = (0.75, 0.45, 0.0)  # `ur5 at (0.75, 0.45, 0) rpy (0, 0, 180 deg)`
UR5_YAW = math.pi
ARM = dict(zip((f"ur5/{j}" for j in common.UR_JOINTS),
               (0.0, -math.pi / 2, math.pi / 2, -math.pi / 2, -math.pi / 2, 0.0), strict=True))
HINGE_START, HINGE_GOAL = 0.0, math.radians(60)
HINGE = "door/hinge"
GRASP_STATE = "ur5/gripper grasps door/handle"
# The factory creates the loop (transit) transitions with weight 0, so the planner never chooses them. No
# other edge moves the hinge: the door opens only along the grasp state's loop, and the goal's tree (door
# at 60 deg) grows only along the free state's loop (with the grasp loop alone, 0/3 seeds in 30 s; with
# both, 3/3 in 0.4-3 s). Both get weight 1, the weight of the factory's grasp and release transitions.
LOOPS = ("Loop | 0-0", "Loop | f")


def load(robot):
    common.load(robot, "ur5", "anchor", common.erd("ur_description", "ur5_gripper"), at=UR5_BASE, yaw=UR5_YAW)
    common.load(robot, "door", "anchor", common.own("door"))


def graph(robot):
    return common.factory_graph(robot, ["ur5/gripper"], {"door": (["handle"], [])}, loops=LOOPS)


def extra_check(robot, graph, path, q_init, q_goal) -> dict:
    """The hinge lock: Equality (leaf-parameterised) comparison, and on the path the hinge moves only
    along elementary paths whose both ends hold the handle."""
    import numpy as np

    i = robot.rankInConfiguration[HINGE]
    moved_unheld = 0
    held_moves = 0
    for sub in common.leaves(path):
        a, b = sub.initial(), sub.end()
        held = (graph.getStateFromConfiguration(a) == GRASP_STATE
                and graph.getStateFromConfiguration(b) == GRASP_STATE)
        r = sub.paramRange()
        values = [sub.eval(t)[0][i] for t in np.linspace(r.first, r.second, 21)]
        spread = max(values) - min(values)
        if spread > 1e-6:
            if held:
                held_moves += 1
            else:
                moved_unheld += 1
    lock = _lock_comparison(graph)
    # and the lock's right-hand side is the leaf's, not the value it was built with (the hinge at 0):
    # the goal (door at 60 deg) is on its own leaf of the free loop, not on the start's
    loop = graph.getTransition("Loop | f")
    leaf_ok = (graph.getConfigErrorForTransitionLeaf(loop, q_goal, q_goal)[1]
               and not graph.getConfigErrorForTransitionLeaf(loop, q_init, q_goal)[1])
    ok = moved_unheld == 0 and held_moves > 0 and lock == "Equality" and leaf_ok
    return {"valid": ok, "hinge_lock": lock, "hinge_lock_leaf_rhs": bool(leaf_ok),
            "hinge_moves_unheld": moved_unheld, "hinge_moving_paths": held_moves}


def _lock_comparison(graph) -> str:
    """The comparison type of the factory's hinge lock, as the transit edge of `free` holds it."""
    for c in graph.getNumericalConstraintsForEdge(graph.getTransition("Loop | f")):
        if HINGE in c.function().name():
            types = {str(t).rsplit(".", 1)[-1] for t in c.comparisonType()}
            return "Equality" if types == {"Equality"} else ",".join(sorted(types))
    return "not found"


PROBLEM = common.Problem(
    "door", __doc__.splitlines()[0], load, graph,
    start={**ARM, HINGE: HINGE_START}, goal={**ARM, HINGE: HINGE_GOAL},
    task=common.REPO / "specs/door.task", robot="ur5", extra_check=extra_check)

if __name__ == "__main__":
    sys.exit(common.run(PROBLEM))
