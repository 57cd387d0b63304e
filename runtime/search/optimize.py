"""The solution's discrete shortening (LA-RRT's "less actions"), after the within-leaf shortcut:

1. Detours: where the plan is twice in the same leaf of a state with a loop edge (a box picked, put down
   and picked again with the same grasp; a grasp and a release achieving nothing), the motion between is
   replaced by one inside that leaf, or the second grasp moved back to replace the first cycle (regrasp.py),
   the farthest pair first; every pair first with straight motions only, then with an RRT-Connect in the
   leaf (leaf_connect.py); where both fail, the original stays.
2. Sequences: between two places in main states, where the graph has a route with fewer grasp changes than
   the plan takes (a box put down elsewhere and picked again, a handle let go and grasped again), the route
   is made again from the first and joined to the second inside its leaf (resequence.py); where that
   fails, the original stays.
3. Runs of loop motions in one leaf that changed are shortcut again (shortcut.py), then each segment
   boundary is shortcut across (crossing.py) where the two segments then take less time (the plan stops
   there).

The budget is counted in attempts (ATTEMPTS extensions per motion, CROSSINGS tries per boundary, each
candidate route once), drawn from the planner's seeded generator, so the same spec and seed give the same
plan; `cap` [s] (`--optimize`, CAP by default) is a safety cap on the wall time only, checked before every
step (an interpolation step of a motion, an extension, a TOPP-RA estimate), so it is overshot by one step
at most: when it binds the plan depends on the machine's speed, which a default tied to the planning time
would make the rule (docs/executable-plans.md)."""

from __future__ import annotations

import functools
import time
from collections.abc import Callable

import numpy as np
import pinocchio as pin

from .. import timing
from ..graph import ConstraintGraph
from .crossing import shortcut_boundaries
from .leaf_connect import leaf_connect
from .problem import PlannerSettings, Problem
from .regrasp import Turner, move_chain
from .resequence import MovedObjects, Resequencer, Routes, changes, guides, leads
from .roadmap import Segment
from .shortcut import shortcut
from .steering import Steering

ATTEMPTS = 16  # RRT-Connect extensions tried per detour (the straight motion first)
CROSSINGS = 4  # straight motions tried across each segment boundary
CAP = 1.0  # [s] the default safety cap on the optimiser's wall time
# Where between a symmetric grasp's two turns (0: the first, 1: the second) one grasp is tried (_one_leaf):
# the way round the axis from one to the other (False: the short way, True: the long way), its fraction.
TURNS = tuple(
    (way, t) for ts in ((0.5, 0.25, 0.75), (0.125, 0.375, 0.625, 0.875)) for way in (False, True) for t in ts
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
        self.counts = {"detours_removed": 0, "detours_kept": 0, "sequences_replaced": 0, "sequences_kept": 0}
        self.routes = Routes(problem.graph)
        self.moved = MovedObjects(problem.scene)
        self.resequencer = Resequencer(steer, problem.scene, self._along)
        self.turner = Turner(steer, problem.scene)
        self._turned: dict[tuple, tuple | None] = {}  # _one_leaf's ends, by the segments they replace
        self.turns = {id(c) for e in problem.graph.edges for c in e.level_set}  # symmetric grasps' turns

    def more(self) -> bool:
        """Whether the cap leaves time for another step (checked before every step of every motion, every
        attempt and every TOPP-RA estimate: the cap is overshot by one of those at most)."""
        return self.clock() < self.deadline

    def run(self, segments: list[Segment]) -> list[Segment]:
        done = frozenset(id(s) for s in segments)  # shortcut inside their leaves already (solution.py)
        segments = self.remove_detours(segments)
        segments = self.resequence(segments)
        if self.counts["detours_removed"] or self.counts["sequences_replaced"]:  # new motions: RRT paths
            iterations = self.settings.shortcut_iterations
            segments = shortcut(self.steer, self.graph, segments, self.rng, iterations, self.more, done)
        limits = timing.limits(self.problem.scene, self.problem.max_acceleration)

        def duration(qs: np.ndarray) -> float:
            return timing.duration(self.steer.model, qs, limits)

        return shortcut_boundaries(self.steer, segments, self.rng, CROSSINGS, self.more, duration)

    # -- detours -----------------------------------------------------------------------------------------
    def _places(self, segments: list[Segment]) -> list[tuple]:
        """(configuration, state, leaf key) before the first segment and after each one."""
        out = [(segments[0].configurations[0], segments[0].edge.source)]
        out += [(s.configurations[-1], s.edge.target) for s in segments]
        return [(q, state, self.steer.leaf_key(state, q)) for q, state in out]

    def remove_detours(self, segments: list[Segment]) -> list[Segment]:
        """Detours removed with straight motions only (cheap: the moved regrasp mostly needs no more), then
        with RRT-Connect in the leaf for the pairs that are left (a failing one costs the most: a UR5's
        leaf holding the door handle is a curve per branch of its inverse kinematics, and 16 extensions
        that cannot join two branches took 0.6-1 s of the door's 1 s cap)."""
        for extensions in (0, ATTEMPTS):
            segments = self._detours(segments, extensions)
        return segments

    def _detours(self, segments: list[Segment], extensions: int) -> list[Segment]:
        connect = functools.partial(self._along, extensions=extensions)
        p, tried, apart = 0, set(), set()
        while p < len(segments) and self.more():
            places = self._places(segments)
            for r in range(len(segments), p + 1, -1):
                if (p, r, len(segments)) in tried or not self._pair(segments, places, p, r):
                    continue
                tried.add((p, r, len(segments)))
                shorter = self._detour(segments, places, p, r, connect, apart)
                if shorter is not None:
                    segments = shorter
                    self.counts["detours_removed"] += 1
                    break
                self.counts["detours_kept"] += extensions > 0
            else:
                p += 1
        return segments

    def _pair(self, segments: list[Segment], places: list[tuple], p: int, r: int) -> bool:
        """Whether the plan is at places p and r in one state with a loop edge and in one leaf, or in leaves
        that differ in a level set only (a symmetric handle grasped with another turn about its axis), with
        a detour between (not only loop motions: those are the shortcut's business)."""
        (q_p, state, key), (q_r, state_r, key_r) = places[p], places[r]
        if state_r is not state or (key_r != key and not self._but_turns(state, q_p, q_r)):
            return False
        loop = self.graph.loop_edge(state)
        return loop is not None and not all(s.edge is loop for s in segments[p:r])

    def _but_turns(self, state, qa: np.ndarray, qb: np.ndarray) -> bool:
        """Whether `state`'s leaf has level-set rows and `qa` and `qb` lie in one leaf but for those."""
        rest = tuple(c for c in state.leaf_constraints if id(c) not in self.turns)
        if len(rest) == len(state.leaf_constraints):
            return False
        cs = self.steer.constraint_set(rest)
        return cs.satisfied(qb, cs.rhs_from(qa))

    def _detour(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, connect, apart: set
    ) -> list[Segment] | None:
        """The plan with the detour between places p and r replaced by a motion inside their leaf, else by
        the second grasp moved back (`_regrasp`); None where both fail. `apart`: the (p, first place of a
        run of loop motions) that did not connect (a motion to another place of the run would be one to
        r), to which no motion is tried again."""
        loop = self.graph.loop_edge(places[p][1])
        joined = (p, _joined(segments, r, loop), len(segments))
        if places[p][2] == places[r][2] and joined not in apart:
            motion = self._connect(loop, places[p][0], places[r][0], connect)
            if motion is not None:
                return segments[:p] + [Segment(loop, motion)] + segments[r:]
            apart.add(joined)
            return self._regrasp(segments, places, p, r, connect)
        return self._regrasp(segments, places, p, r, connect) or self._one_leaf(
            segments, places, p, r, connect, apart
        )

    def _one_leaf(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, connect, apart: set
    ) -> list[Segment] | None:
        """Where the plan grasps an object (the chain a..p from the main place a), lets go and grasps it again
        in a leaf of the same state that differs in a level set only (a symmetric handle held with another
        turn about its axis: p and r), then lets go for good (the chain s..e from the state's last place s),
        the two holding periods made one: the first grasp made again with a turn between the two, and the
        last release with that turn, the object set down where the plan set it (each turn reached one end,
        a turn between may reach both: the Panda's cylinder grasped at its start, released at its goal).
        The turns tried: `TURNS` of the way from p's to r's, the motions made for the first whose ends all
        project, free. None where it fails (and for a, e tried already: `apart`)."""
        state = places[p][1]
        a = max((i for i in range(p) if not places[i][1].waypoint), default=None)
        e = next(
            (i for i in range(r, len(places)) if not places[i][1].waypoint and places[i][1] is not state),
            None,
        )
        if a is None or e is None or any(places[i][1] is state for i in range(a, p)) or (a, e) in apart:
            return None
        apart.add((a, e))  # the same for every pair between
        if not self.moved(places[a][0], places[e][0]) <= {g.object for g in state.grasps}:
            return None  # the plan moves another object meanwhile (a ball put down to free another's spot)
        s = max(i for i in range(r, e) if places[i][1] is state)
        key = tuple(id(seg) for seg in segments[a:e])  # the scan's ends, kept for the pass with RRT-Connect
        if key not in self._turned:
            self._turned[key] = self._turned_ends(segments, places, (a, p, r, s, e))
        if self._turned[key] is None:
            return None
        grasp, release = self._turned[key]
        made = self.turner.motions(segments[a:p], places[a][0], grasp, connect)
        rest = None if made is None else self.turner.motions(segments[s:e], grasp[-1], release, connect)
        if rest is None:
            return None
        out = segments[:a] + made + rest
        if not np.allclose(release[-1], places[e][0]):  # the release ends elsewhere in e's leaf
            loop_e = self.graph.loop_edge(places[e][1])
            join = self._connect(loop_e, release[-1], places[e][0], connect)
            if join is None:
                return None
            out.append(Segment(loop_e, join))
        return out + segments[e:]

    def _turned_ends(self, segments: list[Segment], places: list[tuple], at: tuple) -> tuple | None:
        """The ends of the grasp a..p and of the release s..e made again with the first of `TURNS` (between
        p's turn and r's) for which they all project, free: (grasp ends, release ends), or None."""
        a, p, r, s, e = at
        level = tuple(c for c in places[p][1].leaf_constraints if id(c) in self.turns)
        cs = self.steer.constraint_set(level)
        first, second = cs.rhs_from(places[p][0]), cs.rhs_from(places[r][0])
        for way, t in TURNS:
            if not self.more():
                return None
            turns = {id(c): x + t * _way(y - x, way) for c, x, y in zip(level, first, second, strict=True)}
            grasp = self.turner.ends(segments[a:p], places[a][0], turns)
            release = None if grasp is None else self.turner.ends(segments[s:e], grasp[-1], turns)
            if release is not None:
                return grasp, release
        return None

    # -- sequences of transitions ------------------------------------------------------------------------
    def resequence(self, segments: list[Segment]) -> list[Segment]:
        """Between two main-state places p < r, where the graph has a route with fewer grasp changes than
        the plan takes, that route made again from p and joined to r inside r's leaf (the fewest
        transitions first, then the shortest span, then the largest saving); the original kept where it
        fails."""
        tried: set[tuple[int, int]] = set()
        while self.more():
            places = self._places(segments)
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

    def _regrasp(
        self, segments: list[Segment], places: list[tuple], p: int, r: int, connect
    ) -> list[Segment] | None:
        """Where the plan is at p and r in one state but the leaf does not connect them (another branch of
        the arm's inverse kinematics), the chain of waypoint segments into r moved back to the leaf of the
        last place a <= p in the chain's source state: segments a..r become a loop motion to the moved
        chain, the chain, and a loop motion to r. None where a loop motion leads into r (no grasp to move:
        the pair's other places joined to r by loop motions have their own try)."""
        if segments[r - 1].edge.source is segments[r - 1].edge.target:
            return None
        b = r
        while b > p and segments[b - 1].edge.source.waypoint:
            b -= 1  # b: where the chain into r starts
        b -= 1
        if b <= p or places[b][1].waypoint or segments[b].edge.source is not places[b][1]:
            return None
        a = next((i for i in range(p, -1, -1) if places[i][1] is places[b][1]), None)
        loop_a, loop_r = self.graph.loop_edge(places[b][1]), self.graph.loop_edge(places[r][1])
        if a is None or loop_a is None or loop_r is None:
            return None
        chain = move_chain(self.steer, segments[b:r], places[a][0], connect, _earlier(segments, b, r))
        if chain is None:
            return None
        before = self._connect(loop_a, places[a][0], chain[0].configurations[0], connect)
        after = None
        if before is not None:
            after = self._connect(loop_r, chain[-1].configurations[-1], places[r][0], connect)
        if after is None:
            return None
        return segments[:a] + [Segment(loop_a, before), *chain, Segment(loop_r, after)] + segments[r:]

    def _along(
        self, edge, rhs, qa: np.ndarray, qb: np.ndarray, extensions: int = ATTEMPTS
    ) -> np.ndarray | None:
        step, weights = self.settings.step, self.problem.weights
        return leaf_connect(self.steer, edge, rhs, qa, qb, self.rng, extensions, step, weights, self.more)

    def _connect(self, loop, qa: np.ndarray, qb: np.ndarray, connect=None) -> np.ndarray | None:
        """A motion along `loop` from `qa` to `qb` in `qa`'s leaf (`connect`: the motion's maker, `_along`
        by default), or None."""
        cs = self.steer.constraint_set(loop.path_constraints)
        rhs = cs.rhs_from(qa)
        if not cs.satisfied(qb, rhs):
            return None  # the same leaf to the key's rounding, not to the solver's tolerance
        return (connect or self._along)(loop, rhs, qa, qb)


def _way(d: np.ndarray, long: bool) -> np.ndarray:
    """The turn [rad] from one angle to another `d` apart: the short way (d wrapped into [-pi, pi]), or the
    long way round."""
    short = (d + np.pi) % (2 * np.pi) - np.pi
    return short - np.sign(short) * 2 * np.pi if long else short


def _joined(segments: list[Segment], r: int, loop) -> int:
    """The first place of the run of `loop` motions that ends at place r (r itself if none ends there)."""
    while r > 0 and segments[r - 1].edge is loop:
        r -= 1
    return r


def _earlier(segments: list[Segment], b: int, r: int) -> list[np.ndarray] | None:
    """Where the plan's latest run of segments before b along the same edges as segments b..r ends, segment by
    segment (None if it has none)."""
    edges = [s.edge for s in segments[b:r]]
    for k in range(b - len(edges), -1, -1):
        if all(s.edge is e for s, e in zip(segments[k : k + len(edges)], edges, strict=True)):
            return [s.configurations[-1] for s in segments[k : k + len(edges)]]
    return None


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
