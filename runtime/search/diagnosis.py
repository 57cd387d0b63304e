"""Why a search failed: what each extension along each transition achieved (reached its target, stopped part
of the way inside its source leaf, its projection gave up on a constraint, its path was blocked by a pair of
bodies), the goal configurations tried, and from these a report (the unsolved plan file's `diagnosis`) whose
first sentence names the most likely cause in the task's words."""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

import numpy as np

from ..graph import Transition
from ..model.collision import CollisionChecker
from .roadmap import GOAL, START, Tree

# Blocked paths whose colliding pair is looked up (a sample: a lookup tests every pair, 2 ms on the PR2 scenes,
# 80 times a collision check), per transition and tree, and per run
PAIRS_PER_TRANSITION = 50
PAIRS_PER_RUN = 400
TREES = ("start", "goal")
DEAD = 10  # attempts without one success that make a transition a cause


@dataclass
class Tally:
    """What the extensions along one transition out of one state of one tree achieved."""

    tree: str
    state: str
    transition: str
    kind: str
    attempts: int = 0
    reached: int = 0
    partial: int = 0  # stopped inside the source leaf: a node kept there
    projection: Counter = field(default_factory=Counter)  # constraint (or reason) -> times
    closest: dict = field(default_factory=dict)  # constraint -> smallest residual seen
    blocked: Counter = field(default_factory=Counter)  # "a / b" -> times a path stopped on that pair
    other: Counter = field(default_factory=Counter)  # "jump", "constraints", "collision" (no pair looked up)
    steps: int = 1  # edges in the transition
    stage: Counter = field(default_factory=Counter)  # (edge index, failure in words) -> times

    def failures(self) -> int:
        return self.attempts - self.reached - self.partial

    def dominant(self) -> str | None:
        """The commonest failure, in words; and, when the tries that got furthest along the transition's
        edges stopped on something else, that too (a gripper that reaches its pregrasp but whose fingers
        then collide with the handle)."""
        common = self._commonest()
        if common is None or not self.stage:
            return common
        k, words = max(self.stage, key=lambda kw: (kw[0], self.stage[kw], kw[1]))
        first = max(self.stage, key=lambda kw: (self.stage[kw], -kw[0], kw[1]))
        if k == 0 or k == first[0]:
            return common
        return f"{common}; the furthest tries passed {k} of {self.steps} steps, then {words} ({self.stage[(k, words)]})"

    def _commonest(self) -> str | None:
        options = [(n, "projection", c) for c, n in self.projection.items()]
        options += [(n, "blocked", p) for p, n in self.blocked.items()]
        options += [(n, "other", o) for o, n in self.other.items()]
        if not options:
            return None
        n, what, name = max(options, key=lambda o: (o[0], o[2]))
        if what == "projection":
            residual = self.closest.get(name)
            short = f"; the closest stopped {residual:.2g} short" if residual is not None else ""
            return f"the projection onto {name} failed {n} times{short}"
        if what == "blocked":
            return f"{name} in collision {n} times"
        return {"jump": "the path jumped", "constraints": "the path left its constraints"}.get(
            name, f"the path stopped ({name})"
        ) + f" {n} times"

    def to_json(self) -> dict:
        return {
            "tree": self.tree,
            "state": self.state,
            "transition": self.transition,
            "kind": self.kind,
            "attempts": self.attempts,
            "reached": self.reached,
            "partial": self.partial,
            "projection_failed": {
                c: {"times": n, "closest": _round(self.closest.get(c))}
                for c, n in sorted(self.projection.items())
            },
            "blocked_by": dict(sorted(self.blocked.items())),
            "other": dict(sorted(self.other.items())),
        }


def _round(x):
    return None if x is None else float(f"{x:.4g}")


class Attempts:
    """Tallies per (tree, state, transition), filled by the extender and the goal roots as the search goes."""

    def __init__(self, checker: CollisionChecker):
        self.checker = checker
        self.tallies: dict[tuple[int, str, str], Tally] = {}
        self.goal_tries = Tally("goal", "", "goal configuration", "goal")
        self.lookups = 0  # colliding pairs looked up so far

    def tally(self, tree: Tree, transition: Transition) -> Tally:
        key = (tree.index, transition.source.name, transition.name)
        found = self.tallies.get(key)
        if found is None:
            found = self.tallies[key] = Tally(
                TREES[tree.index],
                transition.source.name,
                transition.name,
                transition.kind,
                steps=len(transition.edges),
            )
        return found

    def projection_failed(self, tally: Tally, failure, step: int = 0) -> None:
        """A projection onto the target of the transition's edge `step` gave up, as `failure` says."""
        name = failure.constraint or failure.reason if failure is not None else "unknown"
        tally.projection[name] += 1
        tally.stage[(step, f"the projection onto {name} failed")] += 1
        if failure is not None and failure.residual is not None and np.isfinite(failure.residual):
            tally.closest[name] = min(tally.closest.get(name, np.inf), float(failure.residual))

    def stopped(self, tally: Tally, stop, step: int = 0) -> None:
        """A path along edge `step` that stopped short: `stop` is Steering.last_stop (reason, configuration,
        edge)."""
        if stop is None:
            tally.other["unknown"] += 1
            return
        reason, q, edge = stop
        if reason == "projection":
            tally.projection["the path constraints"] += 1
            tally.stage[(step, "the path left its constraints")] += 1
        elif reason == "collision" and self._may_look_up(tally):
            self.collided(tally, self.checker.colliding_pairs(q, edge.allowed_contacts), step)
        else:
            tally.other[reason] += 1
            tally.stage[(step, f"the path stopped ({reason})")] += 1

    def _may_look_up(self, tally: Tally) -> bool:
        if sum(tally.blocked.values()) >= PAIRS_PER_TRANSITION or self.lookups >= PAIRS_PER_RUN:
            return False
        self.lookups += 1
        return True

    def collided(self, tally: Tally, pairs, step: int = 0) -> None:
        """A configuration along edge `step` collided: `pairs` the colliding pairs (the first is kept)."""
        pair = " / ".join(pairs[0]) if pairs else "an allowed contact deeper than its bound"
        tally.blocked[pair] += 1
        tally.stage[(step, f"{pair} collided")] += 1

    def goal_configuration(self, q, failure, allowed) -> None:
        """One goal configuration tried: `q` the projected one (None: the projection failed, `failure`)."""
        t = self.goal_tries
        t.attempts += 1
        if q is None:
            self.projection_failed(t, failure)
            return
        pairs = self.checker.colliding_pairs(q, allowed)
        if pairs:
            self.collided(t, pairs)
        else:
            t.reached += 1


def diagnose(problem, trees: tuple[Tree, Tree], attempts: Attempts, steer) -> dict:
    """The report of an unsolved search: its first sentence (`cause`), per state the nodes and leaves of each
    tree, the states neither tree reached, per transition what its extensions achieved, the goal
    configurations tried, and where the two trees came closest."""
    states = {}
    for tree in trees:
        for (state, _leaf), n in tree.leaves().items():
            entry = states.setdefault(state, {name: {"nodes": 0, "leaves": 0} for name in TREES})
            entry[TREES[tree.index]]["nodes"] += n
            entry[TREES[tree.index]]["leaves"] += 1
    unreached = [s.name for s in problem.graph.main_states() if s.name not in states]
    tallies = sorted(attempts.tallies.values(), key=lambda t: (-t.attempts, t.tree, t.state, t.transition))
    closest = _closest(trees, steer)
    report = {
        "cause": _cause(problem, trees, attempts, tallies, closest, unreached),
        "states": dict(sorted(states.items())),
        "unreached": unreached,
        "goal_configurations": attempts.goal_tries.to_json(),
        "transitions": [t.to_json() for t in tallies],
        "closest": closest,
    }
    return report


def _closest(trees: tuple[Tree, Tree], steer) -> dict | None:
    """The state where a start node and a goal node come closest (in the planner's distance)."""
    best = None
    for state in trees[START].states():
        if state not in trees[GOAL].states():
            continue
        for j, node in enumerate(trees[GOAL].nodes):
            if node.state.name != state:
                continue
            i = trees[START].nearest(state, node.q)
            if i is None:
                continue
            d = steer.max_motion(trees[START].nodes[i].q, node.q)
            if best is None or d < best[0]:
                best = (d, state, i, j, trees[START].nodes[i].leaf == node.leaf)
    if best is None:
        return None
    d, state, i, j, same_leaf = best
    return {"state": state, "distance": round(d, 4), "same_leaf": same_leaf, "start_node": i, "goal_node": j}


def _cause(problem, trees, attempts: Attempts, tallies: list[Tally], closest, unreached) -> str:
    goal = problem.goal.state.name
    tries = attempts.goal_tries
    if not trees[GOAL].nodes:
        why = tries.dominant()
        return f"no configuration of the goal was found: 0 of {tries.attempts} tries gave one" + (
            f" ({why})" if why else ""
        )
    for tree_name, state, where in (
        ("goal", goal, "at the goal"),
        ("start", problem.start_state.name, "from the start"),
    ):
        out = [t for t in tallies if t.tree == tree_name and t.state == state and t.kind != "transit"]
        out = [t for t in out if t.kind != "transfer"]
        if out and all(t.reached == 0 for t in out) and sum(t.attempts for t in out) >= DEAD:
            worst = max(out, key=lambda t: t.attempts)
            why = worst.dominant()
            return (
                f"no `{worst.transition}` succeeded {where}: 0 of {worst.attempts} attempts reached "
                f"its target" + (f"; {why}" if why else "")
            )
    if unreached:
        return f"the search never reached {len(unreached)} state(s), among them {unreached[0]!r}"
    blocked = Counter()
    for t in tallies:
        blocked.update(t.blocked)
    text = "the two trees never met"
    if closest is not None:
        leaf = "in the same leaf" if closest["same_leaf"] else "in different leaves"
        text += f": closest in state {closest['state']!r}, {closest['distance']:.2g} apart ({leaf})"
    if blocked:
        pair, n = blocked.most_common(1)[0]
        text += f"; most blocked paths stopped on {pair} ({n} times)"
    return text
