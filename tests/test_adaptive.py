"""Adaptive transition probabilities: successes follow the prior across kinds, rewards share a kind's weight."""

from __future__ import annotations

from pathlib import Path
from types import SimpleNamespace

import numpy as np
import pytest

from leafwise.compiler.compile import compile_task
from leafwise.runtime.search.adaptive import FLOOR, KIND_MAX, AdaptiveProbabilities
from leafwise.runtime.search.rrt import ConstrainedRRT

SPECS = Path(__file__).parent.parent / "specs"


def _graph(*transitions: tuple[str, str, float]):
    """One state, "free", with transitions given as (name, kind, prior)."""
    ts = tuple(SimpleNamespace(name=n, kind=k, probability=p) for n, k, p in transitions)
    return SimpleNamespace(transitions={"free": ts})


def _simulate(adaptive, success_rate, crowd=None, draws=20000, seed=0):
    """Draw by the adaptive probabilities, succeed at each transition's rate; attempts and successes."""
    rng = np.random.default_rng(seed)
    n = len(success_rate)
    attempts, successes = np.zeros(n), np.zeros(n)
    for _ in range(draws):
        k = rng.choice(n, p=adaptive.probabilities("free"))
        reached = rng.random() < success_rate[k]
        attempts[k] += 1
        successes[k] += reached
        adaptive.record("free", k, reached, crowd[k] if crowd else 0)
    return attempts, successes


def test_a_kind_that_rarely_succeeds_is_drawn_until_its_successes_keep_to_the_prior():
    adaptive = AdaptiveProbabilities(_graph(("transit", "transit", 0.5), ("grasp", "grasp", 0.5)))
    attempts, successes = _simulate(adaptive, [0.9, 0.3])
    assert attempts[1] / attempts[0] > 2.5  # p ∝ prior / rate: 3, less the floor's pull towards 1
    assert 0.8 < successes[1] / successes[0] < 1.25  # the outcomes, not the draws, follow 0.5 / 0.5


def test_the_prior_sets_the_share_of_successes():
    """Grasps owed three successes to transit's one, at half its rate: six draws to one before the floor."""
    adaptive = AdaptiveProbabilities(_graph(("transit", "transit", 0.25), ("grasp", "grasp", 0.75)))
    _, successes = _simulate(adaptive, [0.8, 0.4])
    p_grasp, p_transit = (1 - FLOOR) * 6 / 7 + FLOOR / 2, (1 - FLOOR) / 7 + FLOOR / 2
    assert successes[1] / successes[0] == pytest.approx(p_grasp * 0.4 / (p_transit * 0.8), rel=0.1)


def test_a_grasp_that_never_succeeds_is_starved_within_its_kind():
    graph = _graph(("transit", "transit", 1 / 3), ("left", "grasp", 1 / 3), ("right", "grasp", 1 / 3))
    adaptive = AdaptiveProbabilities(graph)
    _simulate(adaptive, [0.9, 0.1, 0.0], draws=5000)
    p = adaptive.probabilities("free")
    assert p[2] < 0.1 < 0.5 < p[1]  # the kind's share went to the hand that reaches
    assert p.sum() == pytest.approx(1.0)


def test_within_a_kind_a_new_leaf_pays_more_than_a_crowded_one():
    graph = _graph(("transit", "transit", 1 / 3), ("left", "grasp", 1 / 3), ("right", "grasp", 1 / 3))
    adaptive = AdaptiveProbabilities(graph)
    _simulate(adaptive, [0.9, 0.3, 0.3], crowd=[0, 0, 50], draws=5000)
    p = adaptive.probabilities("free")
    assert p[1] > 3 * p[2]


def test_a_kind_that_never_succeeds_takes_at_most_its_cap_and_none_falls_below_the_floor():
    graph = _graph(("transit", "transit", 1 / 3), ("left", "grasp", 1 / 3), ("right", "grasp", 1 / 3))
    adaptive = AdaptiveProbabilities(graph)
    for _ in range(1000):
        adaptive.record("free", 0, True, 0)
        adaptive.record("free", 1, False, 0)
        adaptive.record("free", 2, False, 0)
    p = adaptive.probabilities("free")
    assert p[1:].sum() == pytest.approx(KIND_MAX * (1 - FLOOR) + 2 * FLOOR / 3)  # without the cap: 0.98
    assert p.min() >= FLOOR / 3 - 1e-12
    assert p.sum() == pytest.approx(1.0)


def test_a_transition_of_probability_0_is_never_drawn_not_even_by_the_floor():
    graph = _graph(("transit", "transit", 0.5), ("left", "grasp", 0.5), ("right", "grasp", 0.0))
    adaptive = AdaptiveProbabilities(graph)
    attempts, _ = _simulate(adaptive, [0.9, 0.1, 0.9], draws=2000)
    assert attempts[2] == 0
    p = adaptive.probabilities("free")
    assert p[2] == 0.0 and p.sum() == pytest.approx(1.0) and p.min() == 0.0


def test_a_kind_alone_in_its_state_is_not_capped():
    adaptive = AdaptiveProbabilities(_graph(("left", "grasp", 0.5), ("right", "grasp", 0.5)))
    for _ in range(100):
        adaptive.record("free", 0, False, 0)
    assert adaptive.probabilities("free").sum() == pytest.approx(1.0)
    assert AdaptiveProbabilities(_graph(("left", "grasp", 1.0))).probabilities("free").tolist() == [1.0]


def test_the_planner_draws_grasps_far_above_their_prior_when_they_fail_far_more_than_transit():
    """PR2's grasps of the drawer's handle succeed one time in twelve to eighteen, transit eight in ten (seeds
    201-220): the rule owes the grasps twice transit's successes (prior 2/3 against 1/3), so most draws go to
    them, up to the cap (the reward rate alone, before, left them at 0.53-0.69 on these seeds)."""
    compiled = compile_task(str(SPECS / "pr2_drawer.task"), visuals=False)
    shares = []
    for seed in range(1, 7):
        settings = compiled.with_settings(seed=seed, adaptive=True, time_limit=60.0, shortcut_iterations=0)
        result = ConstrainedRRT(settings.problem, settings.settings).solve()
        assert result.solved
        learned = result.stats["adaptive_probabilities"]
        assert set(learned) == set(compiled.problem.graph.transitions)
        for state, p in learned.items():
            assert sum(p.values()) == pytest.approx(1.0, abs=1e-3), state
        shares.append(1.0 - learned["free"]["transit"])
    assert np.median(shares) > 0.75
