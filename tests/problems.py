"""Test problems built by hand (no .task compilation): a UR5 moving a box across a table."""

from __future__ import annotations

import importlib.metadata
from pathlib import Path

import numpy as np

from leafwise.compiler.graph.spec import GraphSpec, GripperInfo, HandleInfo, ObjectInfo, SurfaceInfo
from leafwise.compiler.project.bind import build_graph
from leafwise.runtime.model.scene import FrameSpec, ModelSpec, Scene
from leafwise.runtime.search.problem import Goal, PlannerSettings, Problem

ROOT = Path(__file__).resolve().parents[1]
SHARE = str(importlib.metadata.distribution("example-robot-data").locate_file("cmeel.prefix/share"))
UR5 = SHARE + "/example-robot-data/robots/ur_description/"
TASK_PATH = "tests/problems.py#ur5_box_table"  # stands for the .task file in plan files
TASK_TEXT = "ur5 moves the box from (0.45, -0.25) to (0.45, 0.25) on the table\n"

TABLE_X = 0.5  # [m] table centre; its top face is at z = 0.75
BOX_Z = 0.75 + 0.02  # [m] the 4 cm box's centre resting on the table
UR5_START = (0.0, -1.6, 1.6, -1.57, -1.57, 0.0)  # [rad] arm above the table, gripper pointing down
BOX_START = (0.45, -0.25, BOX_Z, 0.0, 0.0, 0.0, 1.0)
BOX_GOAL = (0.45, 0.25, BOX_Z, 0.0, 0.0, 0.0, 1.0)
BOX_BOUNDS = ((-0.2, -0.8, 0.5), (1.2, 0.8, 1.6))  # [m] where the box may be sampled


def models() -> list[ModelSpec]:
    return [
        ModelSpec(
            "ur5",
            "robot",
            UR5 + "urdf/ur5_gripper.urdf",
            UR5 + "srdf/ur5_gripper.srdf",
            "fixed",
            (0.0, 0.0, 0.75, 0.0, 0.0, 0.0, 1.0),
            "ur5/",
        ),
        ModelSpec("box", "object", str(ROOT / "specs/models/box.urdf"), None, "freeflyer", prefix="box/"),
        ModelSpec(
            "table",
            "environment",
            str(ROOT / "specs/models/table.urdf"),
            None,
            "fixed",
            (TABLE_X, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0),
            "table/",
        ),
    ]


GRIPPER_POSE = (0.0, 0.0, 0.055, -0.5, -0.5, -0.5, 0.5)  # in ur5/tool0 (specs/affordances/ur5.yaml)
HANDLE_POSE = (0.0, 0.0, 0.0, 0.0, 0.70710678, 0.0, 0.70710678)  # in box/box (specs/affordances/box.yaml)
FRAMES = (
    FrameSpec("ur5/gripper", "ur5/tool0", GRIPPER_POSE),
    FrameSpec("box/top", "box/box", HANDLE_POSE),
    FrameSpec("box/bottom", "box/box", (0.0, 0.0, -0.02, 1.0, 0.0, 0.0, 0.0)),  # z: outward normal (-z)
    FrameSpec("table/top", "table/table", (0.0, 0.0, 0.75, 0.0, 0.0, 0.0, 1.0)),
)


def graph_spec() -> GraphSpec:
    gripper = GripperInfo(
        "ur5.gripper",
        "ur5",
        "ur5/gripper",
        "ur5/tool0",
        GRIPPER_POSE,
        0.03,
        ("ur5/tool0_0", "ur5/tool0_1", "ur5/tool0_2"),
    )
    handle = HandleInfo(
        "box.top", "box", "box/top", "box/box", HANDLE_POSE, 0.05, (1.0, 0.0, 0.0), (True,) * 6
    )
    square = ((-0.02, -0.02), (0.02, -0.02), (0.02, 0.02), (-0.02, 0.02))
    bottom = SurfaceInfo("box.bottom", "box", "box/bottom", ("box/box_0",), square)
    table = SurfaceInfo(
        "table.top",
        "table",
        "table/top",
        tuple(f"table/table_{i}" for i in range(5)),
        ((-0.38, -0.58), (0.38, -0.58), (0.38, 0.58), (-0.38, 0.58)),
    )
    box = ObjectInfo("box", False, ("box/root_joint",), ("box/box_0",), bottom, (table,))
    return GraphSpec((gripper,), (handle,), (box,), (("ur5.gripper", "box.top"),))


def ur5_box_table() -> Problem:
    """The problem: start with the box at BOX_START, goal with it at BOX_GOAL and the arm free."""
    scene = Scene(models(), [SHARE], FRAMES)
    lo, hi = scene.model.lowerPositionLimit.copy(), scene.model.upperPositionLimit.copy()
    lo[6:9], hi[6:9] = BOX_BOUNDS
    lo[9:13], hi[9:13] = -1.0, 1.0
    scene.model.lowerPositionLimit, scene.model.upperPositionLimit = lo, hi
    graph = build_graph(graph_spec(), scene)
    free = graph.by_name["free"]
    q_start = np.array(UR5_START + BOX_START)
    template = np.array(UR5_START + BOX_GOAL)
    goal = Goal(free, template, np.array([True] * 6 + [False] * 7))
    return Problem(scene, graph, q_start, free, goal, np.ones(scene.model.nq))


def settings(seed: int = 1, time_limit: float = 5.0) -> PlannerSettings:
    # optimize: a cap no run reaches, so that the optimiser's attempt budget alone ends it (same plans)
    return PlannerSettings(
        seed=seed, time_limit=time_limit, goal_samples=2, shortcut_iterations=20, optimize=60.0
    )
