"""The time parameterisation (runtime/timing.py): toppra's rest-to-rest motion is the time-optimal one on a
straight line, within the limits by finite differences, and a plan's times run on across segments."""

from __future__ import annotations

import functools

import numpy as np
import pinocchio as pin
import problems
import pytest

from leafwise.runtime import timing


@functools.cache
def problem():
    return problems.ur5_box_table()


def _line(joint: int, distance: float, k: int) -> np.ndarray:
    """(k, nq): one UR5 joint moving by `distance` from the start, the rest still."""
    q0 = problem().q_start
    qs = np.repeat(q0[None], k, axis=0)
    qs[:, joint] += np.linspace(0.0, distance, k)
    return qs


@pytest.mark.parametrize("distance", [0.05, 2.0])  # acceleration-bound (a triangle), velocity-bound
def test_a_straight_motion_takes_the_bang_bang_time(distance):
    """One joint from rest to rest: the time-optimal motion accelerates, cruises at the limit if it can,
    and brakes: t = d/v + v/a when d > v²/a, else 2·sqrt(d/a)."""
    lim = timing.limits(problem().scene, 2.0)
    v, a = lim.velocity[0], lim.acceleration[0]
    assert v == pytest.approx(3.15)  # the UR5's shoulder pan, from its URDF
    qs = _line(0, distance, 41)
    times, velocities = timing.time_segment(problem().scene.model, qs, lim)
    optimal = distance / v + v / a if distance > v * v / a else 2.0 * np.sqrt(distance / a)
    assert times[-1] == pytest.approx(optimal, rel=0.05)
    assert times[-1] >= optimal * (1 - 1e-3)  # never faster than the bound allows
    assert np.abs(velocities[[0, -1]]).max() == 0.0
    fv, fa = timing.excess(problem().scene.model, qs, times, lim)
    assert fv <= 1.0 + 1e-6 and fa <= 1.0 + 1e-6


def test_objects_have_no_limits_and_a_root_joint_gets_the_base_defaults():
    lim = timing.limits(problem().scene, 1.5)
    model = problem().scene.model
    assert lim.dofs.tolist() == list(range(6))  # the UR5's joints; the box's free-flyer is not limited
    assert (lim.acceleration == 1.5).all()
    assert model.velocityLimit[6] > 1e300  # the box's root joint: pinocchio gives no limit


def test_a_plan_is_timed_on_from_one_segment_to_the_next():
    model = problem().scene.model
    from leafwise.runtime.search.roadmap import Segment

    edge = problem().graph.edges[0]
    a, b = _line(0, 0.5, 11), _line(1, -0.3, 7)
    b = b + (a[-1] - b[0])
    timed = timing.time_plan(model, [Segment(edge, a), Segment(edge, b)], timing.limits(problem().scene))
    assert timed[0].times[0] == 0.0 and timed[1].times[0] == timed[0].times[-1]
    assert np.all(np.diff(np.concatenate([s.times for s in timed])) >= 0.0)
    assert pin.difference(model, a[0], a[-1])[0] == pytest.approx(0.5)


def test_repeated_configurations_take_no_time():
    qs = _line(0, 0.5, 11)
    qs = np.vstack([qs[:5], qs[4:5], qs[5:]])  # configuration 4 twice
    lim = timing.limits(problem().scene)
    times, _ = timing.time_segment(problem().scene.model, qs, lim)
    assert times[5] == times[4] and np.all(np.diff(times) >= 0.0)


@pytest.mark.parametrize("steps", [10, 36])
def test_a_corner_next_to_the_end_takes_a_bounded_time(steps):
    """One joint moves, then in the last interval another turns the corner: the path nearly stops at the
    corner and stops at the end, and the time stays that of a stop at the corner and a short move (toppra's
    path acceleration is constant per interval: without a gridpoint inside the last one, its time was
    2 ds / (sd + 0) with sd ~ 1e-4, 1900-2900 s)."""
    lim = timing.limits(problem().scene, 2.0)
    qs = np.vstack([_line(0, 0.06 * steps, steps + 1), _line(0, 0.06 * steps, steps + 1)[-1:]])
    qs[-1, 1] += 0.1
    times, _ = timing.time_segment(problem().scene.model, qs, lim)
    straight = timing.time_segment(problem().scene.model, qs[:-1], lim)[0][-1]
    short = timing.time_segment(problem().scene.model, qs[-2:], lim)[0][-1]
    assert times[-1] <= 1.5 * (straight + short)
    fv, fa = timing.excess(problem().scene.model, qs, times, lim)
    assert fv <= 1.0 + 1e-6 and fa <= 1.0 + 1e-6
