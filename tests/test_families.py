"""The problem families of bench/families.py: the committed tasks are what the generator writes, each
family's smallest task compiles, and Baxter's boxes for N = 1..3 mean what bench/problems/baxter_N_boxes.task
says (the same start, goal and graph)."""

from __future__ import annotations

import os
from pathlib import Path

import numpy as np
import pytest

from bench.families import FAMILIES, curves, write_all
from leafwise.compiler.compile import compile_task

ROOT = Path(__file__).resolve().parents[1]
COMMITTED = ROOT / "bench" / "problems" / "families"


def test_the_committed_family_tasks_are_the_generators(tmp_path):
    """bench/problems/families holds every family's task for every N, as `python -m bench.families write`
    writes them (a change to the generator is committed with the tasks it writes)."""
    names = sorted(p.name for p in write_all(tmp_path))
    assert names == sorted(p.name for p in COMMITTED.glob("*.task"))
    for name in names:
        family, n = Path(name).stem.rsplit("_", 1)
        text = FAMILIES[family].text(int(n), lambda p: Path(os.path.relpath(p, COMMITTED)).as_posix())
        assert (COMMITTED / name).read_text(encoding="utf-8") == text, name


@pytest.mark.parametrize("family", sorted(FAMILIES))
def test_a_family_compiles_at_its_smallest(family):
    n = FAMILIES[family].sizes[0]
    compiled = compile_task(str(COMMITTED / f"{family}_{n}.task"), visuals=False)
    problem = compiled.problem
    assert problem.start_state is not problem.goal.state or not np.allclose(
        problem.q_start, problem.goal.template
    )


@pytest.mark.parametrize("n", [1, 3])
def test_baxter_boxes_are_the_hand_written_benchmark(n):
    generated = compile_task(str(COMMITTED / f"baxter_boxes_{n}.task"), visuals=False).problem
    written = compile_task(str(ROOT / "bench" / "problems" / f"baxter_{n}_boxes.task"), visuals=False).problem
    assert np.allclose(generated.q_start, written.q_start)
    assert np.allclose(generated.goal.template, written.goal.template)
    assert (generated.goal.free == written.goal.free).all()
    assert [s.name for s in generated.graph.states] == [s.name for s in written.graph.states]


def test_the_curves_count_a_run_without_a_verified_plan_at_the_time_limit():
    rows = [
        {"solver": "leafwise", "family": "f", "n": n, "seed": s, "verified": ok, "planning_s": t, "load": 1.0}
        for n, s, ok, t in [(1, 1, True, 1.0), (1, 2, True, 3.0), (2, 1, True, 2.0), (2, 2, False, 9.0)]
    ]
    one, two = curves(rows, time_limit=60.0)
    assert (one["n"], one["verified"], one["runs"], one["median_s"], one["growth"]) == (1, 2, 2, 2.0, None)
    assert (two["verified"], two["median_s"], two["growth"]) == (1, 31.0, 15.5)  # (2 + 60) / 2, over 2.0
    assert two["p90_s"] == pytest.approx(2.0 + 0.9 * 58.0)


def _fixed_to_the_hand(scene, q: np.ndarray, handle: str, other: str) -> list[str]:
    """The robot's collision geometries that the grasp of `handle` puts in a fixed pose (those on the joint
    its gripper's frame hangs on: the wrist's last link, the fingers, the palm) which collide, in that pose,
    with object `other` where it stands in `q`: whatever the arm's other joints do."""
    import coal
    import pinocchio as pin

    model, geometry = scene.model, scene.collision
    data = model.createData()
    pin.framesForwardKinematics(model, data, q)
    gripper = model.frames[scene.frame_id("ur5/gripper:gripper")]
    hand_joint = data.oMf[scene.frame_id(handle)] * gripper.placement.inverse()  # the wrist joint's pose
    hits = []
    for g in geometry.geometryObjects:
        if g.parentJoint != gripper.parentJoint:
            continue
        for o in geometry.geometryObjects:
            if o.name.startswith(f"{other}/"):
                result = coal.CollisionResult()
                coal.collide(
                    g.geometry,
                    coal.Transform3s(hand_joint * g.placement),
                    o.geometry,
                    coal.Transform3s(data.oMi[o.parentJoint] * o.placement),
                    coal.CollisionRequest(),
                    result,
                )
                if result.isCollision():
                    hits.append(g.name)
    return hits


def test_a_shelf_carton_cannot_be_grasped_while_the_one_in_front_stands():
    """ur5_shelf's non-monotonicity by geometry: the carton's one handle fixes the hand's pose (6 rows), and in
    the grasp of each carton but the front one the wrist's last link (5.5-9 cm behind the handle) intersects
    the carton 10 cm in front; the front carton's grasp is clear of those behind."""
    problem = compile_task(str(COMMITTED / "ur5_shelf_3.task"), visuals=False).problem
    q = problem.q_start
    assert _fixed_to_the_hand(problem.scene, q, "carton3/handle:side", "carton2")
    assert _fixed_to_the_hand(problem.scene, q, "carton2/handle:side", "carton1")
    assert not _fixed_to_the_hand(problem.scene, q, "carton1/handle:side", "carton2")
    assert not _fixed_to_the_hand(problem.scene, q, "carton2/handle:side", "carton3")
