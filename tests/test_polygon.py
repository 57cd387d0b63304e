"""Support polygons: the offset of a point outside one, and placements that keep objects on their polygon
in the projector, the explicit forms and the planner (the README's example once set the box down in the air).
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import pytest
import scenes

from leafwise.runtime.constraints.base import Kinematics
from leafwise.runtime.constraints.complement import PlacementComplement
from leafwise.runtime.constraints.grasp import RelativePose
from leafwise.runtime.constraints.placement import Placement
from leafwise.runtime.constraints.polygon import ConvexPolygon
from leafwise.runtime.constraints.solver import ConstraintSet
from leafwise.runtime.model.sampling import sample_configuration

SQUARE = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]


@pytest.mark.parametrize("vertices", [SQUARE, SQUARE[::-1]], ids=["counter-clockwise", "clockwise"])
def test_offset_is_zero_inside_normal_at_an_edge_and_radial_at_a_vertex(vertices):
    poly = ConvexPolygon(vertices)
    offset, d = poly.outside(np.array([0.3, -0.9]))
    assert offset.tolist() == [0.0, 0.0] and not d.any()
    offset, d = poly.outside(np.array([1.5, 0.2]))  # beside the right edge
    np.testing.assert_allclose(offset, [0.5, 0.0], atol=1e-12)
    np.testing.assert_allclose(d, [[1.0, 0.0], [0.0, 0.0]], atol=1e-12)
    offset, d = poly.outside(np.array([2.0, 3.0]))  # beyond the corner (1, 1)
    np.testing.assert_allclose(offset, [1.0, 2.0])
    np.testing.assert_allclose(d, np.eye(2))
    assert poly.depth(np.array([0.0, 0.0])) == pytest.approx(-1.0)
    assert poly.distance_outside(np.array([0.0, -3.0])) == pytest.approx(2.0)


def test_offset_derivative_matches_differences_around_a_triangle():
    poly = ConvexPolygon([(0.0, 0.0), (2.0, 0.0), (0.5, 1.5)])
    rng = np.random.default_rng(5)
    for p in rng.uniform(-2.0, 3.0, size=(200, 2)):
        _, d = poly.outside(p)
        fd = np.column_stack(
            [(poly.outside(p + h)[0] - poly.outside(p - h)[0]) / 2e-7 for h in np.eye(2) * 1e-7]
        )
        np.testing.assert_allclose(d, fd, atol=1e-5)


@pytest.mark.parametrize("vertices", [[(0, 0), (1, 0)], [(0, 0), (1, 1), (2, 2)]])
def test_a_degenerate_polygon_is_refused(vertices):
    with pytest.raises(ValueError):
        ConvexPolygon(vertices)


def _box_on_table():
    scene, _ = scenes.ur5_box_table()
    model = scene.model
    frames = scene.frame_id("box/bottom"), scene.frame_id("table/top")
    top = ConvexPolygon([(x, y) for x, y, _ in scenes.TABLE_TOP])
    return (
        scene,
        Placement("placement", *frames, False, polygon=top),
        PlacementComplement("spot", *frames),
        model,
    )


def test_an_explicit_resting_spot_off_the_polygon_does_not_project():
    scene, placement, complement, model = _box_on_table()
    cs = ConstraintSet(Kinematics(model), (placement, complement))
    assert cs.forms, "placement and complement are one explicit form"
    q = sample_configuration(model, np.random.default_rng(2))  # the form writes the box from the rhs
    inside = (np.zeros(5), np.array([0.2, 0.3, 0.0]))
    outside = (np.zeros(5), np.array([-1.16, 0.0, 0.0]))  # the README's box, 78 cm past the table's edge
    assert cs.project(q, inside) is not None and cs.failure is None
    assert cs.project(q, outside) is None
    assert cs.failure.reason == "leaf" and "placement" in cs.failure.constraint


def test_a_held_box_is_put_down_inside_the_polygon():
    """Newton on the arm brings a box held beyond the table's edge back over the table."""
    scene, placement, _, model = _box_on_table()
    grasp = RelativePose(
        "grasp", scene.frame_id("ur5/gripper"), scene.frame_id("box/top"), pin.SE3.Identity(), (True,) * 6
    )
    kin = Kinematics(model)
    cs = ConstraintSet(kin, (grasp, placement))
    rng = np.random.default_rng(11)
    landed = 0
    for _ in range(40):
        q = cs.project(sample_configuration(model, rng), (np.zeros(6), np.zeros(5)))
        if q is None:  # the failure carries its evidence: why, which constraint, how far off
            assert cs.failure.reason in ("stalled", "diverged", "iterations", "bounds"), cs.failure
            assert cs.failure.reason == "bounds" or cs.failure.residual > 0
            continue
        landed += 1
        kin.update(q, jacobians=False)
        value = placement.value(kin)
        assert np.abs(value).max() <= 1e-5, value
        spot = kin.placement(placement.surface_frame).actInv(kin.placement(placement.object_frame))
        assert placement.polygon.distance_outside(spot.translation) <= 1e-5
    assert landed >= 5
