"""The solution's discrete shortening (LA-RRT's "less actions"), after the within-leaf shortcut:

1. Needless moves (needless.py): where the plan sets objects down, picks them up again and sets them down
   elsewhere, with nothing else moved, and the goal holds with them where they were first set down (a goal
   region), the motions between made again in one leaf and the rest of the plan kept with them there; where
   a check fails, the original stays.
2. Detours (detours.py): where the plan is twice in the same leaf of a state with a loop edge (a box picked,
   put down and picked again with the same grasp; a grasp and a release achieving nothing), or in two
   leaves that differ in a symmetric grasp's turn only, the motion between made again in one leaf; where
   that fails, the original stays.
3. Sequences: between two places in main states, where the graph has a route with fewer grasp changes than
   the plan takes (a box put down elsewhere and picked again, a handle let go and grasped again), the route
   is made again from the first and joined to the second inside its leaf (resequence.py); where that
   fails, the original stays.
4. Runs of loop motions in one leaf that changed are shortcut again (shortcut.py), then each segment
   boundary is shortcut across (crossing.py) where the two segments then take less time (the plan stops
   there).

The budget is counted in attempts (ATTEMPTS extensions per motion, CROSSINGS tries per boundary, each
candidate route once), drawn from the planner's seeded generator, so the same spec and seed give the same
plan; `cap` [s] (`--optimize`, CAP by default) is a safety cap on the wall time only, checked before every
step (an interpolation step of a motion, an extension, a TOPP-RA estimate), so it is overshot by one step
at most: when it binds the plan depends on the machine's speed, which a default tied to the planning time
would make the rule (docs/executable-plans.md)."""

from __future__ import annotations

import time
from collections.abc import Callable

import numpy as np
import pinocchio as pin

from .. import timing
from ..graph import ConstraintGraph
from .crossing import shortcut_boundaries
from .detours import Detours, in_leaf, plan_places
from .leaf_connect import leaf_connect
from .needless import NeedlessMoves
from .problem import PlannerSettings, Problem
from .resequence import MovedObjects, Resequencer, Routes, changes, guides, leads
from .roadmap import Segment
from .shortcut import shortcut
from .steering import Steering

ATTEMPTS = 16  # RRT-Connect extensions tried per detour (the straight motion first)
CROSSINGS = 4  # straight motions tried across each segment boundary
CAP = 1.0  # [s] the default safety cap on the optimiser's wall time
# what each step did, in the plan's stats["optimize"]: kept counts the tries whose original stayed
COUNTS = (
    "moves_dropped",
    "moves_kept",
    "detours_removed",
    "detours_kept",
    "sequences_replaced",
    "sequences_kept",
)


def grasp_changes(segments: list[Segment]) -> tuple[int, int]:
    """(grasps, releases): handles added to and removed from the held set (the grasps of the state the plan
    is in, waypoint states included) from the start to the end of each segment."""
    states = [segments[0].edge.source] + [s.edge.target for s in segments] if segments else []
    grasps = releases = 0
    for a, b in zip(states, states[1:], strict=False):
        held, now = ({(g.gripper, g.handle) for g in s.grasps} for s in (a, b))
        grasps, releases = grasps + len(now - held), releases + len(held - now)
    return grasps, releases


def _units(model: pin.Model, j: int) -> list[str]:
    """'m' or 'rad' for each velocity coordinate of joint j."""
    joint = model.joints[j]
    kind = joint.shortname()
    linear = {"JointModelFreeFlyer": 3, "JointModelPlanar": 2}.get(kind, 0)
    if linear:
        return ["m"] * linear + ["rad"] * (joint.nv - linear)
    return ["m" if "Prismatic" in kind or kind.startswith("JointModelP") else "rad"] * joint.nv


def path_length(problem: Problem, segments: list[Segment]) -> dict[str, dict[str, float]]:
    """Per robot, the length of its joints' path: {"rad": Σ‖Δ rotations‖, "m": Σ‖Δ translations‖}."""
    scene, model = problem.scene, problem.scene.model
    groups: dict[tuple[str, str], list[int]] = {}
    for spec in scene.specs:
        if spec.kind != "robot":
            continue
        for name, _, _, iv in scene.joints():
            if spec.prefix and name.startswith(spec.prefix):
                for k, unit in enumerate(_units(model, model.getJointId(name))):
                    groups.setdefault((spec.name, unit), []).append(iv + k)
    steps = [
        pin.difference(model, s.configurations[i], s.configurations[i + 1])
        for s in segments
        for i in range(len(s.configurations) - 1)
    ]
    deltas = np.array(steps).reshape(-1, model.nv)
    out: dict[str, dict[str, float]] = {}
    for (robot, unit), dofs in sorted(groups.items()):
        out.setdefault(robot, {})[unit] = float(np.linalg.norm(deltas[:, dofs], axis=1).sum())
    return out


class Optimizer:
    """Shortens a solution of `problem` with the planner's steering and seeded generator."""

    def __init__(
        self,
        problem: Problem,
        steer: Steering,
        rng: np.random.Generator,
        settings: PlannerSettings,
        deadline: float,
        clock: Callable[[], float] = time.perf_counter,
    ):
        """`deadline`: the `clock()` reading [s] past which no step starts (the cap)."""
        self.problem, self.steer, self.rng, self.settings = problem, steer, rng, settings
        self.graph: ConstraintGraph = problem.graph
        self.deadline, self.clock = deadline, clock
        self.counts = dict.fromkeys(COUNTS, 0)
        self.routes = Routes(problem.graph)
        self.moved = MovedObjects(problem.scene)
        self.resequencer = Resequencer(steer, problem.scene, self._along)
        self.detours = Detours(steer, self.graph, problem.scene, self._along, self.more, self.counts)
        self.needless = NeedlessMoves(
            steer, self.graph, problem.scene, problem.goal, self._along, self.more, self.counts
        )

    def more(self) -> bool:
        """Whether the cap leaves time for another step (checked before every step of every motion, every
        attempt and every TOPP-RA estimate: the cap is overshot by one of those at most)."""
        return self.clock() < self.deadline

    def run(self, segments: list[Segment]) -> list[Segment]:
        done = frozenset(id(s) for s in segments)  # shortcut inside their leaves already (solution.py)
        segments = self.needless.remove(segments)
        segments = self.detours.remove(segments, ATTEMPTS)
        segments = self.resequence(segments)
        made = ("moves_dropped", "detours_removed", "sequences_replaced")
        if any(self.counts[k] for k in made):  # new motions: RRT paths
            iterations = self.settings.shortcut_iterations
            segments = shortcut(self.steer, self.graph, segments, self.rng, iterations, self.more, done)
        limits = timing.limits(self.problem.scene, self.problem.max_acceleration)

        def duration(qs: np.ndarray) -> float:
            return timing.duration(self.steer.model, qs, limits)

        return shortcut_boundaries(self.steer, segments, self.rng, CROSSINGS, self.more, duration)

    # -- sequences of transitions ------------------------------------------------------------------------
    def resequence(self, segments: list[Segment]) -> list[Segment]:
        """Between two main-state places p < r, where the graph has a route with fewer grasp changes than
        the plan takes, that route made again from p and joined to r inside r's leaf (the fewest
        transitions first, then the shortest span, then the largest saving); the original kept where it
        fails."""
        tried: set[tuple[int, int]] = set()
        while self.more():
            places = plan_places(self.steer, segments)
            for _, _, p, r, route in self._candidates(segments, places):
                if (p, r) in tried:
                    continue
                tried.add((p, r))
                shorter = self._route(segments, places, p, r, route)
                if shorter is not None:
                    segments, tried = shorter, set()
                    self.counts["sequences_replaced"] += 1
                    break
                self.counts["sequences_kept"] += 1
                if not self.more():
                    return segments
            else:
                return segments
        return segments

    def _candidates(self, segments: list[Segment], places: list[tuple]) -> list[tuple]:
        """(span, saving, p, r, route) for each pair of main-state places p < r that a route with fewer grasp
        changes joins, in the order they are tried."""
        main = [i for i, (_, state, _) in enumerate(places) if not state.waypoint]
        ran = np.cumsum([0] + [changes(a[1], b[1]) for a, b in zip(places, places[1:], strict=False)])
        out = []
        for i, p in enumerate(main):
            if not self.more():
                break
            for r in main[i + 1 :]:
                now, state_p, state_r = ran[r] - ran[p], places[p][1], places[r][1]
                if now <= changes(state_p, state_r) or self.graph.loop_edge(state_r) is None:
                    continue  # no route has fewer changes than the grasps p and r differ by
                route = self.routes.best(state_p, state_r, self.moved(places[p][0], places[r][0]))
                if route and route.transitions and route.changes < now:
                    out.append((len(route.transitions), r - p, route.changes - now, p, r, route))
        return [c[1:] for c in sorted(out, key=lambda c: c[:4])]

    def _route(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, route
    ) -> list[Segment] | None:
        """The route made from place p (or from further along the motion that leaves p's leaf) and joined
        to place r inside r's leaf, in the plan, or None."""
        q_r, state_r = places[r][0], places[r][1]
        loop = self.graph.loop_edge(state_r)
        leaf = self.steer.constraint_set(loop.path_constraints)

        def joins(q: np.ndarray) -> bool:  # in the leaf of r
            return leaf.satisfied(q_r, leaf.rhs_from(q))

        marks = guides(segments)
        for lead in leads(self.graph, segments, places, p):
            q_from = lead[-1].configurations[-1] if lead else places[p][0]
            made = self.resequencer.realise(route, q_from, q_r, marks, joins, self.more)
            if made is not None:
                join = self._connect(loop, made[-1].configurations[-1], q_r)
                if join is not None:
                    return segments[:p] + lead + made + [Segment(loop, join)] + segments[r:]
            if not self.more():
                break
        return None

    def _along(
        self, edge, rhs, qa: np.ndarray, qb: np.ndarray, extensions: int = ATTEMPTS
    ) -> np.ndarray | None:
        step, weights = self.settings.step, self.problem.weights
        return leaf_connect(self.steer, edge, rhs, qa, qb, self.rng, extensions, step, weights, self.more)

    def _connect(self, loop, qa: np.ndarray, qb: np.ndarray) -> np.ndarray | None:
        return in_leaf(self.steer, loop, qa, qb, self._along)


def optimize(
    problem: Problem,
    segments: list[Segment],
    steer: Steering,
    rng: np.random.Generator,
    settings: PlannerSettings,
    clock: Callable[[], float] = time.perf_counter,
) -> tuple[list[Segment], dict]:
    """The shortened solution and its statistics (grasp changes and path lengths before and after, time);
    with a cap of 0, the solution as it is and no statistics. `clock` [s]: what the cap is read on."""
    cap = CAP if settings.optimize is None else settings.optimize
    if cap <= 0 or not segments:
        return segments, {}
    before = grasp_changes(segments), path_length(problem, segments)
    t0 = time.perf_counter()
    optimizer = Optimizer(problem, steer, rng, settings, clock() + cap, clock)
    segments = optimizer.run(segments)
    after = grasp_changes(segments), path_length(problem, segments)
    stats = {
        "optimize_time_s": time.perf_counter() - t0,
        "optimize": {
            "cap_s": cap,
            "grasps_before": before[0][0],
            "releases_before": before[0][1],
            "grasps_after": after[0][0],
            "releases_after": after[0][1],
            "path_length_before": before[1],
            "path_length_after": after[1],
            **optimizer.counts,
        },
    }
    return segments, stats
