"""`plan check --feasibility`: before any search, try each transition out of the start and into the goal a
bounded number of times (project its waypoints from the start's leaf, or from goal configurations, as an
extension would, and check the projected configurations for collisions) and tell, per transition, how often it
worked and what failed most. Sampling proves nothing: a transition found infeasible is reported, not removed."""

from __future__ import annotations

import numpy as np

from ..model.collision import CollisionChecker
from ..model.sampling import sample_configuration
from .diagnosis import Attempts, Tally
from .extension import ProjectionStart
from .problem import Problem
from .roots import draw_goal, project_goal
from .steering import Steering

TRIES = 30  # per transition
GOAL_CONFIGURATIONS = 4  # goal configurations the transitions into the goal are tried from
GOAL_TRIES = 60  # draws allowed to find them


class Feasibility:
    """The tallies of one check: `goal` (the goal configurations tried), `transitions` (per transition)."""

    def __init__(self, goal: Tally, transitions: list[Tally]):
        self.goal, self.transitions = goal, transitions

    def cause(self) -> str | None:
        """A sentence when the start or the goal looks cut off: every way out of it failed every try."""
        if self.goal.reached == 0:
            why = self.goal.dominant()
            return f"no goal configuration was found in {self.goal.attempts} tries" + (
                f": {why}" if why else ""
            )
        for where in ("start", "goal"):
            out = [t for t in self.transitions if t.tree == where]
            if out and all(t.reached == 0 for t in out):
                worst = max(out, key=lambda t: (t.attempts, t.transition))
                why = worst.dominant()
                into = "out of the start" if where == "start" else "into the goal"
                return f"no transition {into} worked in {worst.attempts} tries" + (f": {why}" if why else "")
        return None


def check_feasibility(problem: Problem, tries: int = TRIES, seed: int = 0) -> Feasibility:
    checker = CollisionChecker(problem.scene)
    steer = Steering(problem.scene.model, checker)
    attempts = Attempts(checker)
    rng = np.random.default_rng(seed)
    start = ProjectionStart(problem.scene)
    goals = _goal_configurations(problem, steer, checker, attempts, rng, start)
    out = []
    for where, state, sources in (
        ("start", problem.start_state, [problem.q_start]),
        ("goal", problem.goal.state, goals),
    ):
        if not sources:
            continue
        for transition in problem.graph.transitions[state.name]:
            if transition.target is state:  # a loop stays in the leaf: nothing to learn here
                continue
            tally = Tally(where, state.name, transition.name, transition.kind, steps=len(transition.edges))
            for k in range(tries):
                q0 = sources[k % len(sources)]
                q_rand = sample_configuration(steer.model, rng)
                _try(transition, q0, start(q0, q_rand, transition), steer, attempts, tally)
            out.append(tally)
    return Feasibility(attempts.goal_tries, out)


def _try(transition, q0, q_start, steer: Steering, attempts: Attempts, tally: Tally) -> None:
    """One try of `transition` from q0: each edge's target projected in turn, each checked collision-free."""
    tally.attempts += 1
    q_prev = q0
    for k, edge in enumerate(transition.edges):
        cs = steer.constraint_set(edge.target_constraints)
        q = cs.project(q_start if k == 0 else q_prev, cs.rhs_from(q_prev))
        if q is None:
            attempts.projection_failed(tally, cs.failure, k)
            return
        pairs = steer.checker.colliding_pairs(q, edge.allowed_contacts)
        if pairs:
            attempts.collided(tally, pairs, k)
            return
        q_prev = q
    tally.reached += 1


def _goal_configurations(problem, steer, checker, attempts, rng, start) -> list[np.ndarray]:
    goal = problem.goal
    found = []
    for _ in range(GOAL_TRIES if not goal.fully_specified else 1):
        drawn = goal.template.copy() if goal.fully_specified else draw_goal(goal, steer.model, rng, start)
        q, cs = project_goal(goal, steer, drawn)
        attempts.goal_configuration(q, cs.failure, goal.state.allowed_contacts)
        if q is not None and checker.free(q, goal.state.allowed_contacts):
            found.append(q)
            if len(found) == GOAL_CONFIGURATIONS:
                break
    return found
