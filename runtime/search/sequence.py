"""A task-level sequence of placements: when the goal puts several resting objects elsewhere, plan one object at
a time, each move a small problem of its own, and polish the whole plan once.

The skeleton is PDDLStream's and HBF's idea (a plan of abstract moves first, each move's motion planned by the
motion planner, the moves' poses drawn as needed); what is taken, and how it is cut down:
- the moves are placements only: an object goes to its goal when its goal pose is free (no other object's
  geometry stands there, coal says), in the task's order;
- when no object's goal is free (the objects block each other in a cycle, as Baxter's boxes rotating round
  their spots), one that blocks another goes to a buffer first: a pose drawn on the surface it rests on,
  clear of every other object where it stands and where it is going, nearest to where the object stands and
  where it goes (the temporary placement a rearrangement needs, which the whole-task search finds only by
  luck);
- each move is the constrained RRT on the same graph from where the last move ended, its goal the moved
  object's leaf with the others left where they are and the robot free (the last move: the robot as the
  task's goal says); a buffer move that fails tries the next buffer pose, and any other that fails hands
  over to the whole-task search from where the moves got, with the time left;
- the plan, raw, runs through the whole task's polishing (shortcuts, discrete shortening, timing:
  solution.finish), whose "less actions" may then turn a buffer detour into one object held while the other
  hand works.
Each move is planned with its own seed drawn from the task's: the same spec and seed give the same plan."""

from __future__ import annotations

import math
import time
import weakref
from dataclasses import dataclass, replace

import coal
import numpy as np
import pinocchio as pin

from ..graph import ConstraintGraph, Grasp, State, Transition
from ..model.collision import CollisionChecker
from ..model.sampling import sample_configuration
from .extension import ProjectionStart
from .observer import Observer
from .planner import PlanResult
from .problem import Goal, PlannerSettings, Problem
from .region import RestRegion
from .rrt import ConstrainedRRT, prepare
from .solution import finish
from .steering import Steering

HITS = 3  # collisions of a failed move's search with another object that put it in the way
MAX_MOVES = 3  # per object the goal moves: more moves than that and the whole-task search takes over
MIN_OBJECTS = 2  # objects the goal moves for a sequence (one alone is the whole-task search's)
SAME_POSE = 1e-6  # [m or rad] an object whose goal is within this of where it starts stays
BUFFER_DRAWS = 100  # poses drawn for a buffer
REGION_DRAWS = 16  # poses drawn in a goal region to tell whether the other objects cover it
BUFFER_TRIES = 3  # buffer poses tried, nearest first (those a gripper can grasp)
BUFFER_CHECKS = 12  # buffer poses checked for a grasp to find them
ROOM = 0.2  # [m] an object put aside for another is put this far from it, where it can be, first
CLEARANCE = 0.03  # [m] a buffer pose this far from every other object is preferred (room for the fingers)
MOVE_SHARE = 0.25  # the share of the time left a move may take before the whole-task search takes over
FIRST_BUDGET = 100  # [iterations] a move's first search, doubled each round its options all fail (in
# iterations, not seconds: the same seed then gives the same plan on a busy machine; a move of one object
# took 1 to 200 iterations, a median of 10, on the families of bench/families.py)
# goal configurations a move draws at first, besides the robot where the move starts (its goal leaves the robot
# free). Median CPU against the task's 4: Baxter's 2 boxes, 20 seeds, 0.55 s against 0.61 s; seeds 1-10 of
# Baxter's 2 and 4 boxes 0.24 and 0.76 s against 0.29 and 0.84 s, the UR5 sorting 4 and 8 objects 0.46 and
# 1.68 s against 0.54 and 1.42 s (the iterations within 10 %: no clear difference there)
MOVE_GOAL_SAMPLES = 1
GRASP_TRIES = (
    10  # per way of grasping: projections that tell whether a pose can be grasped (1 in 4 to 10 work)
)


@dataclass(frozen=True, eq=False)
class Placed:
    """A free-flying object the goal puts elsewhere: `name`, its root joint's coordinates `at`, its contact
    frame and the surface frame it rests on at the goal, the goal pose (7,) (None: a region, `region`)."""

    name: str
    root: int  # joint id
    at: slice
    geometries: tuple[int, ...]  # indices in the scene's collision model
    contact: int  # frame id
    surface: int  # frame id, at the goal
    pose: np.ndarray | None  # (7,) XYZQUAT at the goal, None when the goal is a region
    region: RestRegion | None
    moves: bool = True  # False: the goal leaves it where it stands (it moves only when in the way)


@dataclass(frozen=True)
class Move:
    """One step of the sequence: `placed` to its goal (`pose`, None for its goal region), to a buffer pose
    (`pose`), or grasped and held by the grasp `transition` leads to (a hand that keeps it while the others
    work, where a buffer would cost a grasp more)."""

    placed: Placed
    kind: str  # goal | buffer | hold
    pose: np.ndarray | None = None
    transition: Transition | None = None
    surface: int | None = None  # a buffer's surface frame
    freeing: Placed | None = None  # a buffer's: the object it stood in front of


def sequence_planner(problem: Problem, settings: PlannerSettings, observer: Observer | None = None):
    """The planner for `problem`: a sequence of placements when the goal moves several resting objects and
    holds nothing (and `settings.sequence` allows it), else the whole-task constrained RRT."""
    placed = placed_objects(problem) if settings.sequence else None
    moving = [p for p in placed or () if p.moves]
    if not moving or (len(moving) < MIN_OBJECTS and len(placed) < MIN_OBJECTS):
        return ConstrainedRRT(problem, settings, observer)
    planner = SequencedPlanner(problem, settings, observer, placed)
    if len(moving) < MIN_OBJECTS:  # one object: a sequence only when another stands in its way
        q, state = problem.q_start, problem.start_state
        if not planner.obstructers(q, state, moving[0], None, np.random.default_rng(settings.seed)):
            return ConstrainedRRT(problem, settings, observer, planner.steer)  # its sets built already
    return planner


def placed_objects(problem: Problem) -> list[Placed] | None:
    """The free-flying objects resting at the start and at the goal, in the task's order, those the goal puts
    elsewhere with `moves`; None when the goal is not a rearrangement of resting objects alone (it holds
    something, or moves a joint of an articulated object)."""
    goal, scene = problem.goal, problem.scene
    model = scene.model
    if goal.state.grasps:
        return None
    rests, start = _rests(goal.state), _rests(problem.start_state)
    for surface in (*rests.values(), *start.values()):
        joint = model.frames[surface].parentJoint
        if joint > 0 and scene.owner_kind(model.names[joint]) == "object":
            return None  # something rests on an object (a stack, a drawer): the order is not a placement's
    regions = {r.root: r for r in goal.regions}
    out = []
    for spec in scene.specs:
        if spec.kind != "object":
            continue
        jid = model.getJointId(f"{spec.name}/root_joint")
        if jid >= model.njoints or model.joints[jid].nq != 7:
            if _moves(problem, spec.prefix):
                return None  # an articulated object the goal moves: not a placement
            continue
        joint = model.joints[jid]
        at = slice(joint.idx_q, joint.idx_q + 7)
        contact = next((c for c in rests if model.frames[c].parentJoint == jid), None)
        if contact is None:
            return None  # held or not resting at the goal
        region = regions.get(jid)
        stays = region is None and _same_pose(goal.template[at], problem.q_start[at])
        if region is not None and region.miss(model, problem.q_start) is None:
            stays = rests[contact] == start.get(contact)
        geometries = tuple(
            k
            for k, g in enumerate(scene.collision.geometryObjects)
            if scene.geometry_owner[g.name] == spec.name
        )
        if stays:  # its goal: where it stands
            pose = problem.q_start[at].copy()
            out.append(Placed(spec.name, jid, at, geometries, contact, start[contact], pose, None, False))
            continue
        pose = None if region is not None else goal.template[at].copy()
        out.append(Placed(spec.name, jid, at, geometries, contact, rests[contact], pose, region))
    return out


class SequencedPlanner:
    """Plans the moves of a sequence of placements one after the other (see the module's docstring)."""

    def __init__(
        self,
        problem: Problem,
        settings: PlannerSettings,
        observer: Observer | None,
        placed: list[Placed],
    ):
        self.problem, self.settings, self.placed = problem, settings, placed
        self.observer = observer or Observer()
        self.model = problem.scene.model
        self.checker = CollisionChecker(problem.scene)
        self.steer = Steering(self.model, self.checker)
        prepare(problem.graph, self.steer)  # as the whole-task search does, before the clock starts: the
        # moves' searches, on parts of the graph, then find their constraint sets and broadphases built
        self.rng = np.random.default_rng(settings.seed)  # buffer poses, then the polishing's draws
        self._region_rng = np.random.default_rng((settings.seed, 1))  # the draws in goal regions
        self.start = ProjectionStart(problem.scene)
        locked = np.zeros(self.model.nq, dtype=bool)
        for at in problem.graph.locked_coordinates():
            locked[at] = True
        self.robot_free = ~self.start.object_mask & ~locked  # a move's goal leaves the robot anywhere
        self._graphs: dict[tuple, ConstraintGraph] = {}  # per object moved: the graph of its moves
        self._supports: dict[str, dict] = {}  # per object: the surfaces it may rest on (_surfaces)
        self._moved: list[Placed] = []  # the object of each move made
        # an object put aside for another -> what it goes back after: the one it stood in front of, and
        # those put aside after it (they stood behind it: back before it, or it would be in their way again)
        self._waits: dict[Placed, list[Placed]] = {}
        self._stopped_for_hit = False  # the last move stopped to put aside what it kept hitting
        # the last move stopped because no hand reaches its object both where it stands and at its goal: the
        # moves that put it down where a hand that reaches its goal takes it (_relay_moves)
        self._relay: list[Move] = []
        self._hits: dict[str, list[Placed]] = {}  # per object: what its failed moves kept colliding with
        # objects a hand was found to grasp with the other resting objects where they stand now (a hold's
        # checks): nothing resting is in their way until something else is put down (_next)
        self._graspable: set[Placed] = set()
        self.grippers = {g.gripper for state in problem.graph.states for g in state.grasps}

    # -- the plan ------------------------------------------------------------------------------------------
    def solve(self) -> PlanResult:
        self.observer.on_start(self.problem)
        t0 = time.perf_counter()
        q, state = self.problem.q_start, self.problem.start_state
        segments, runs, moves = [], [], []
        remaining, holding = [p for p in self.placed if p.moves], None
        solved, diagnosis, last = True, None, None
        while remaining and solved:
            options = self._next(q, state, remaining, holding)
            stuck = (
                moves and options and options[0].kind == "buffer" and self._moved[-1:] == [options[0].placed]
            )
            if stuck or len(self._moved) > MAX_MOVES * len(self.placed):
                options = []  # a cycle a buffer did not break: the whole task's search from here on
            last = self._plan_move(q, state, options, holding, len(remaining) == 1, t0, runs, moves)
            if last is None and options and options[0].kind == "hold":  # no hand keeps it: a buffer then
                placed = options[0].placed
                options = self.buffer_moves(q, state, placed, remaining, None)
                last = self._plan_move(q, state, options, holding, False, t0, runs, moves)
            if last is None and self._relay:  # put down where a hand that reaches its goal takes it
                options, self._relay = self._relay, []
                last = self._plan_move(q, state, options, holding, False, t0, runs, moves)
            if last is None and self._stopped_for_hit:
                self._stopped_for_hit = False
                continue  # the next step puts aside what the search kept hitting
            if last is None:
                last = self._whole(q, state, t0, runs)  # the whole task's search from here on
                moves.append({"object": "*", "to": "goal", "solved": last.solved, **_times(last)})
                solved, remaining, diagnosis = last.solved, [], last.diagnosis
            else:
                move, last = last
                self._moved.append(move.placed)
                if move.kind != "hold":
                    self._graspable.clear()  # an object put down may stand in the way of a grasp now
                if move.kind == "hold":
                    holding = (move.placed, move.transition.target.grasps[0])
                elif move.kind == "buffer" and move.placed not in remaining:
                    remaining.append(move.placed)  # out of the way for now, back to its goal later
                if move.freeing is not None:
                    for after in self._waiting(remaining):
                        self._waits[after].append(move.placed)
                    self._waits[move.placed] = [move.freeing]
                elif move.kind == "goal":
                    remaining.remove(move.placed)
                    holding = None if holding and holding[0] is move.placed else holding
            if last.solved:
                segments += last.segments
                q, state = last.segments[-1].configurations[-1], last.segments[-1].edge.target
        planning_time = time.perf_counter() - t0
        stats, found_stats = _merged(runs), {}
        if solved:
            segments, found_stats = finish(self.problem, segments, self.steer, self.rng, self.settings)
        else:
            segments = []
        stats.update(found_stats)
        stats.update(
            planning_time_s=planning_time,
            total_time_s=time.perf_counter() - t0,
            collision_checks=self.checker.checks,
            sequence=moves,
        )
        result = PlanResult(solved, segments, stats, last.trees if last else None, diagnosis)
        self.observer.on_finish(result)
        return result

    def _plan_move(self, q, state: State, options: list[Move], holding, last: bool, t0, runs, moves):
        """(the move, its solved search) for one of `options` (None: none solved within the move's share of
        the time left), each tried in turn with an iteration budget doubled each round from FIRST_BUDGET (restarts with
        new seeds, as for a search's heavy tail): a move is a
        small problem, and the pose it is to reach may be one the robot cannot reach, which only a search
        tells. `last`: the last move, whose goal leaves the robot as the task's goal does."""
        share = MOVE_SHARE * (self.settings.time_limit - (time.perf_counter() - t0))
        started, budget = time.perf_counter(), FIRST_BUDGET
        goals = [(m, self._goal(q, state, m, holding, last and m.kind == "goal")) for m in options]
        goals = [(m, g) for m, g in goals if g is not None]
        while goals:
            for move, goal in goals:
                spent = time.perf_counter() - started
                left = self.settings.time_limit - (time.perf_counter() - t0)
                if spent >= share or left <= 0.0 or self._iterations(runs) <= 0:
                    return None
                keep = holding[1] if holding and holding[0] is not move.placed else None
                graph = self._graph(move.placed, keep, state)
                problem = replace(_from(self.problem, q, state, goal), graph=graph)
                final = last and move.kind == "goal"  # its goal the task's: met by the start tree, it is met
                result = self._run(problem, min(share - spent, left), runs, budget, final)
                moves.append(_move_stats(move, result))
                if result.solved:
                    return move, result
                if move.kind == "goal" and budget == FIRST_BUDGET and self._hit(move.placed, result, state):
                    self._stopped_for_hit = True
                    return None  # it keeps hitting another object: that one is put aside first
                if move.kind == "goal" and budget == FIRST_BUDGET and holding is None:
                    self._relay = self._relay_moves(q, state, move.placed)
                    if self._relay:
                        return None  # no hand carries it all the way: a relay placement first
            budget *= 2
        return None

    def _iterations(self, runs: list[PlanResult]) -> int:
        """The iterations the settings leave to the next search."""
        return self.settings.max_iterations - sum(int(r.stats.get("iterations", 0)) for r in runs)

    def _whole(self, q, state: State, t0: float, runs: list[PlanResult]) -> PlanResult:
        left = self.settings.time_limit - (time.perf_counter() - t0)
        return self._run(_from(self.problem, q, state, self.problem.goal), left, runs)

    def _run(
        self,
        problem: Problem,
        limit: float,
        runs: list[PlanResult],
        budget: int | None = None,
        goal_check: bool = True,
    ):
        """One search, with its own seed (the task's and the search's index), `limit` [s] and at most
        `budget` iterations (None: those left); kept in `runs`. `goal_check` off (a move but the last): only
        the trees' joining ends it, so the robot retreats to where the move started (rrt.py)."""
        seed = int(np.random.SeedSequence((self.settings.seed, len(runs))).generate_state(1)[0])
        iterations = max(0, min(self._iterations(runs), budget or self.settings.max_iterations))
        settings = replace(
            self.settings,
            seed=seed,
            time_limit=max(0.0, limit),
            max_iterations=iterations,
            goal_samples=min(self.settings.goal_samples, MOVE_GOAL_SAMPLES),
        )
        self.observer.on_stage(problem)
        offset = sum(int(r.stats.get("iterations", 0)) for r in runs)
        observer = _Later(self.observer, offset)
        result = ConstrainedRRT(problem, settings, observer, self.steer, goal_check).search()
        runs.append(result)
        return result

    def _goal(self, q: np.ndarray, state: State, move: Move, holding, final: bool) -> Goal | None:
        """`move`'s goal from q in `state`: the object grasped as its transition says (a hold), or at the
        move's pose (or in its region) resting on the goal's surface (a buffer: where it rests now); the
        other objects where they are (one held still held); the robot free, or as the task's goal says
        when `final`. None when the graph has no state for it."""
        placed = move.placed
        template, free = q.copy(), self.robot_free.copy()
        if move.kind == "hold":
            free[placed.at] = True
            return Goal(move.transition.target, template, free)
        if final:
            template[self.robot_free] = self.problem.goal.template[self.robot_free]
            free[self.robot_free] = self.problem.goal.free[self.robot_free]
        rests, grasps = _rests(state), ()
        if holding and holding[0] is not placed:
            grasps, free[holding[0].at] = (holding[1],), True
        regions: tuple[RestRegion, ...] = ()
        if move.pose is not None:
            template[placed.at] = move.pose
        else:
            regions, free[placed.at] = (placed.region,), True
        if move.kind == "goal":
            rests[placed.contact] = placed.surface
        elif move.surface is not None:
            rests[placed.contact] = move.surface
        target = self._state_for(grasps, rests)
        return None if target is None else Goal(target, template, free, regions)

    # -- the skeleton ----------------------------------------------------------------------------------
    def _next(self, q: np.ndarray, state: State, remaining: list[Placed], holding) -> list[Move]:
        """The next move, as the options to try for it in turn: the object held, when its goal is free, and
        every object whose goal no other object stands on (one may still be out of reach while another
        stands in front of it); else (a cycle) one that stands on another's goal, held by a hand while
        another one is free, else to buffer poses (of the first two such objects)."""
        held = holding[0] if holding else None
        waiting = self._waiting(remaining)
        ready = [
            Move(p, "goal", p.pose)
            for p in ([held] if held is not None else []) + [p for p in remaining if p is not held]
            if p not in waiting and not self._goal_blockers(q, p, held)
        ]
        if ready:
            first = ready[0].placed
            standing = _rests(state)
            hits = [o for o in self._hits.get(first.name, []) if o.contact in standing]
            ahead = hits or (
                [] if first in self._graspable else self.obstructers(q, state, first, held, self.rng)
            )
            ahead = [o for o in ahead if o not in waiting]  # already put aside where it frees its object
            for _ in range(len(self.placed)):  # what stands in front of what stands in front...
                if not ahead:
                    break
                further = [
                    o for o in self.obstructers(q, state, ahead[0], held, self.rng) if o not in waiting
                ]
                if not further:
                    return self.buffer_moves(q, state, ahead[0], remaining, held, first) + ready
                first, ahead = ahead[0], further
            return self._region_goals(q, state, ready[0], remaining) + ready
        resting = [p for p in remaining if p is not held]
        in_the_way = [b for o in remaining for b in self._goal_blockers(q, o, held)]
        blocking = [p for p in resting if p in in_the_way]
        blocking = blocking or resting
        if held is None and len(self.grippers) >= 2:
            for placed in blocking:
                holds = self._holds(q, state, placed, remaining)
                if holds:
                    return holds
        return [m for placed in blocking[:2] for m in self.buffer_moves(q, state, placed, remaining, held)]

    def _region_goals(self, q: np.ndarray, state: State, move: Move, remaining: list[Placed]) -> list[Move]:
        """For a goal move to a region, with two grippers or more and nothing held: moves to up to BUFFER_TRIES
        poses of the region that a gripper which grasps the object where it stands grasps there too (drawn as
        buffer poses are: clear of the other objects where they stand and where they go, CLEARANCE clear
        first, then the nearest), tried before the region itself. A move's goal tree is rooted at one pose drawn in the
        region, which only another hand may reach: its search then set the object down on the way for that
        hand (Baxter's box out of a tray onto the table: 3 grasps), or failed round after round."""
        placed = move.placed
        if placed.region is None or move.pose is not None or len(self.grippers) < 2 or state.grasps:
            return []
        rests = {c: f for c, f in _rests(state).items() if c != placed.contact}
        there = self._state_for(state.grasps, rests | {placed.contact: placed.surface})
        hands = self._hands(q, state, placed) if there is not None else frozenset()
        if not hands:
            return []
        grasps = [
            t
            for t in self._graph(placed, None, there).transitions[there.name]
            if t.kind == "grasp" and {g.gripper for g in t.target.grasps if g not in there.grasps} & hands
        ]
        standing = [o for o in self.placed if o is not placed]
        going = [o for o in remaining if o is not placed and o.pose is not None]
        here, scored = q[placed.at][:3], []
        for k in range(BUFFER_DRAWS):
            test = q.copy()
            placed.region.draw(self.model, test, self._region_rng)
            if not self.checker.free(test, there.allowed_contacts):
                continue
            clearance = self._clear_of(test, placed, standing, going)
            if clearance > 0.0:
                distance = float(np.linalg.norm(test[placed.at][:3] - here))
                scored.append((clearance < CLEARANCE, distance, k, test))
        scored.sort(key=lambda s: s[:3])
        out = []
        for *_, test in scored[:BUFFER_CHECKS]:
            if any(self._feasible(test, t) for t in grasps):
                out.append(Move(placed, "goal", test[placed.at].copy()))
                if len(out) == BUFFER_TRIES:
                    break
        return out

    def _waiting(self, remaining: list[Placed]) -> set[Placed]:
        """The objects put aside for another that may not go back yet: one of those they wait for is yet to
        move (_waits)."""
        return {p for p, after in self._waits.items() if any(o in remaining for o in after)}

    def buffer_moves(
        self,
        q,
        state: State,
        placed: Placed,
        remaining: list[Placed],
        held,
        freeing: Placed | None = None,
        hands: tuple[frozenset[str], frozenset[str]] | None = None,
    ) -> list[Move]:
        """Moves of `placed` to buffer poses (_buffers; `freeing`: the object it stands in front of; `hands`:
        a relay's, one of the first grippers puts it down where one of the second grasps it)."""
        return [
            Move(placed, "buffer", pose, surface=surface, freeing=freeing)
            for pose, surface in self._buffers(q, state, placed, remaining, held, freeing, hands)
        ]

    def _relay_moves(self, q: np.ndarray, state: State, placed: Placed) -> list[Move]:
        """Buffer moves of `placed` to poses where a gripper that grasps it where it stands puts it down and
        one that grasps it at its goal takes it, when no gripper does both (the right arm picks the can up,
        only the left reaches its goal: HPP's and MoveIt's regrasp through a placement); none otherwise, or
        when no such pose is found (a handover in the air is then the move's own search's). A few
        projections per gripper (_feasible): asked only when a move failed its first round."""
        if len(self.grippers) < 2 or placed.pose is None:
            return []
        here = self._hands(q, state, placed)
        rests = {c: f for c, f in _rests(state).items() if c != placed.contact}
        goal_state = self._state_for(state.grasps, rests | {placed.contact: placed.surface})
        if not here or goal_state is None:
            return []
        there_q = q.copy()
        there_q[placed.at] = placed.pose
        standing = frozenset(o.name for o in self._blockers(q, placed, placed.pose, None))
        there = self._hands(there_q, goal_state, placed, standing)
        if not there or here & there:
            return []
        return self.buffer_moves(
            q, state, placed, list(self.placed), None, hands=(here, there)
        )  # clear of every goal

    def _hands(self, q, state: State, placed: Placed, ignore: frozenset[str] = frozenset()) -> frozenset[str]:
        """The grippers one of whose grasps of `placed` a try finds feasible at q (ignoring the models
        `ignore` names: objects that will have moved away)."""
        found = set()
        for t in self._graph(placed, None, state).transitions[state.name]:
            if t.kind != "grasp" or len(t.target.grasps) != len(state.grasps) + 1:
                continue
            hand = next(g.gripper for g in t.target.grasps if g not in state.grasps)
            if hand not in found and self._feasible(q, t, ignore):
                found.add(hand)
        return frozenset(found)

    def _hit(self, placed: Placed, result: PlanResult, state: State) -> bool:
        """Whether the failed search of a move of `placed` collided HITS times or more with another resting
        object not yet recorded (the failure report's blocked-by pairs): it is then recorded as in the way."""
        owner, counts = self.problem.scene.geometry_owner, {}
        standing = _rests(state)
        others = {o.name: o for o in self.placed if o is not placed and o.contact in standing}
        for tally in (result.diagnosis or {}).get("transitions", ()):
            for pair, n in tally.get("blocked_by", {}).items():
                for name in {owner.get(g.strip()) for g in pair.split(" / ")}:
                    if name in others:
                        counts[name] = counts.get(name, 0) + n
        known = self._hits.get(placed.name, [])
        fresh = [others[n] for n in sorted(counts, key=lambda n: -counts[n]) if counts[n] >= HITS]
        fresh = [o for o in fresh if o not in known]
        self._hits[placed.name] = fresh + known
        return bool(fresh)

    def obstructers(self, q, state: State, placed: Placed, held, rng) -> list[Placed]:
        """The other objects in the way of every grasp of `placed` as q poses it (the robot or the object
        collides with them on each try, GRASP_TRIES per way of grasping), most often first; none when a try
        works or nothing else is in the way."""
        keep = self._held_grasp(state, held)
        seen: dict[str, int] = {}
        for transition in self._graph(placed, keep, state).transitions[state.name]:
            if transition.kind == "grasp" and self._feasible(q, transition, rng=rng, seen=seen):
                return []
        owner = {o.name: o for o in self.placed if o is not placed and o is not held}
        return [owner[n] for n in sorted(seen, key=lambda n: -seen[n]) if n in owner]

    def _blockers(self, q: np.ndarray, placed: Placed, pose: np.ndarray, held: Placed | None) -> list[Placed]:
        """The other resting objects (as q poses them) that `placed` at `pose` would collide with."""
        test = q.copy()
        test[placed.at] = pose
        others = [o for o in self.placed if o is not placed and o is not held]
        return [o for o in others if self._clearance(test, placed, [o]) <= 0.0]

    def _goal_blockers(self, q: np.ndarray, placed: Placed, held: Placed | None) -> list[Placed]:
        """The other resting objects (as q poses them) in the way of `placed`'s goal: those it would collide
        with at its goal pose; for a goal region, none when one of REGION_DRAWS poses drawn in it is clear of
        them all, else those the draws collided with, most often first (a box standing in the middle of
        another's region)."""
        if placed.pose is not None:
            return self._blockers(q, placed, placed.pose, held)
        others = [o for o in self.placed if o is not placed and o is not held]
        counts = dict.fromkeys(others, 0)
        test = q.copy()
        for _ in range(REGION_DRAWS):
            placed.region.draw(self.model, test, self._region_rng)
            hit = [o for o in others if self._clearance(test, placed, [o]) <= 0.0]
            if not hit:
                return []
            for o in hit:
                counts[o] += 1
        return sorted((o for o in others if counts[o]), key=lambda o: -counts[o])

    def _holds(self, q: np.ndarray, state: State, placed: Placed, remaining: list[Placed]) -> list[Move]:
        """The move that grasps `placed` with one hand and keeps it: the first grasp a try finds feasible
        whose hand leaves another that grasps each other remaining object where it stands and where it goes
        (none: the caller's buffers; the checks of a second hold cost as much as its move, and one that
        fails falls back to a buffer anyway)."""
        others = [o for o in remaining if o is not placed]
        free_hands: dict[str, bool] = {}  # per hand: whether another one grasps the others (_other_hand)
        for transition in self._graph(placed, None, state).transitions[state.name]:
            if transition.kind != "grasp" or len(transition.target.grasps) != 1:
                continue
            hand = transition.target.grasps[0].gripper
            if free_hands.get(hand) is False or not self._feasible(q, transition):
                continue
            if hand not in free_hands:
                free_hands[hand] = all(self._other_hand(q, state, o, hand) for o in others)
            if free_hands[hand]:
                self._graspable.update(others)
                return [Move(placed, "hold", transition=transition)]
        return []

    def _other_hand(self, q: np.ndarray, state: State, placed: Placed, hand: str) -> bool:
        """Whether a gripper but `hand` grasps `placed` where it stands and at its goal pose (a region:
        where it stands only)."""
        grasps = [
            t
            for t in self._graph(placed, None, state).transitions[state.name]
            if t.kind == "grasp" and all(g.gripper != hand for g in t.target.grasps)
        ]
        if not any(self._feasible(q, t) for t in grasps):
            return False
        if placed.pose is None:
            return True
        there = q.copy()
        there[placed.at] = placed.pose
        standing = frozenset(o.name for o in self._blockers(q, placed, placed.pose, None))
        return any(self._feasible(there, t, standing) for t in grasps)

    def _buffers(
        self,
        q: np.ndarray,
        state: State,
        placed: Placed,
        remaining: list[Placed],
        held: Placed | None,
        freeing: Placed | None = None,
        hands: tuple[frozenset[str], frozenset[str]] | None = None,
    ) -> list[tuple[np.ndarray, int]]:
        """Up to BUFFER_TRIES (pose, surface frame) for `placed` on the surfaces it may rest on, turned on
        each as it is on its own, that a gripper can grasp: clear of every other resting object where it
        stands and (the remaining ones) where it goes, not covering their goal regions, out of the way of
        grasping `freeing` (the object it stands in front of, if any), those CLEARANCE clear first, then the
        nearest to where it stands plus to where it goes; `hands` (a relay's): a gripper of the first set and
        one of the second grasp it there."""
        here_surface = _rests(state)[placed.contact]
        surfaces = self._surfaces(placed)
        _, _, yaw = RestRegion(placed.name, "", placed.root, placed.contact, here_surface, None).where(
            self.model, q
        )
        regions = [
            RestRegion(placed.name, "", placed.root, placed.contact, f, polygon, yaw=yaw)
            for f, polygon in surfaces.items()
        ]
        here = q[placed.at][:3]
        goal = placed.pose[:3] if placed.pose is not None and freeing is None else here
        standing = [o for o in self.placed if o is not placed and o is not held]
        going = [o for o in remaining if o is not placed and o.pose is not None]
        regions_going = [o for o in remaining if o is not placed and o.pose is None]
        scored = []
        for k in range(BUFFER_DRAWS):
            region = regions[k % len(regions)]
            test = q.copy()
            region.draw(self.model, test, self.rng)
            if not self.checker.free(test, state.allowed_contacts):
                continue
            clearance = self._clear_of(test, placed, standing, going)
            if clearance <= 0.0:
                continue
            xyz = test[placed.at][:3]
            cost = float(np.linalg.norm(xyz - here) + np.linalg.norm(xyz - goal))
            room = 0.0 if freeing is None else -min(ROOM, self._clearance(test, placed, [freeing]))
            scored.append((clearance < CLEARANCE, room, cost, k, test, region.frame))
        scored.sort(key=lambda s: s[:4])
        keep = self._held_grasp(state, held)
        out = []
        for *_, test, surface in scored[:BUFFER_CHECKS]:
            rests = {c: f for c, f in _rests(state).items() if c != placed.contact}
            there = self._state_for(state.grasps, rests | {placed.contact: surface})
            if there is None:
                continue
            graph = self._graph(placed, keep, there)
            grasps = [t for t in graph.transitions[there.name] if t.kind == "grasp"]
            if hands is not None:
                by = [{g.gripper for g in t.target.grasps if g not in there.grasps} for t in grasps]
                if not all(
                    any(self._feasible(test, t) for t, b in zip(grasps, by, strict=True) if b & side)
                    for side in hands
                ):
                    continue
            elif not any(self._feasible(test, t) for t in grasps):
                continue
            if freeing is not None and placed in self.obstructers(test, there, freeing, held, self.rng):
                continue  # in its way there too (another may still be: it is put aside next)
            if any(placed in self._goal_blockers(test, o, held) for o in regions_going):
                continue  # it would cover another's goal region
            out.append((test[placed.at].copy(), surface))
            if len(out) == BUFFER_TRIES:
                break
        return out

    def _surfaces(self, placed: Placed) -> dict[int, object]:
        """surface frame -> support polygon of every surface the graph lets `placed` rest on."""
        if placed.name not in self._supports:
            found = {}
            for st in self.problem.graph.states:
                for c in st.constraints + st.leaf_constraints:
                    polygon = getattr(c, "polygon", None)
                    if polygon is not None and c.object_frame == placed.contact:
                        found.setdefault(c.surface_frame, polygon)
            self._supports[placed.name] = found
        return self._supports[placed.name]

    def _held_grasp(self, state: State, held: Placed | None) -> Grasp | None:
        return next((g for g in state.grasps if held is not None and g.object == held.name), None)

    def _feasible(
        self,
        q: np.ndarray,
        transition: Transition,
        ignore: frozenset[str] = frozenset(),
        rng: np.random.Generator | None = None,
        seen: dict[str, int] | None = None,
    ) -> bool:
        """Whether a try of `transition` from q works: its waypoints projected from q's leaf in turn, the
        robot started at random (GRASP_TRIES tries, drawn by `rng`, default the planner's), each
        collision-free but for the models `ignore` names (objects that will have moved away). `seen`
        counts, per model, the tries that collided with it at one of their waypoints: a try that collides
        goes on projecting the waypoints after (the pregrasp may graze one object and the grasp stand in
        another: both are in the way)."""
        owner = self.problem.scene.geometry_owner
        rng = rng or self.rng
        for _ in range(GRASP_TRIES):
            q_prev, hit, blocked = q, set(), False
            robot = self.start(q, sample_configuration(self.model, rng), transition)
            for k, edge in enumerate(transition.edges):
                cs = self.steer.constraint_set(edge.target_constraints)
                q_next = cs.project(robot if k == 0 else q_prev, cs.rhs_from(q_prev))
                if q_next is None:
                    blocked = True
                    break
                if not ignore and seen is None:
                    if not self.checker.free(q_next, edge.allowed_contacts):
                        blocked = True
                        break
                else:
                    pairs = self.checker.colliding_pairs(q_next, edge.allowed_contacts)
                    hit.update(owner[g] for pair in pairs for g in pair)
                    if any(owner[a] not in ignore and owner[b] not in ignore for a, b in pairs):
                        blocked = True
                        if seen is None:
                            break
                q_prev = q_next
            for name in hit if seen is not None else ():
                seen[name] = seen.get(name, 0) + 1
            if not blocked:
                return True
        return False

    def _graph(self, placed: Placed, keep: Grasp | None, state: State) -> ConstraintGraph:
        """The graph of `placed`'s moves from `state` while `keep` holds (holding_only: the other objects
        resting as in `state`), built once."""
        rests = {c: surface for c, surface in _rests(state).items() if c != placed.contact}
        key = (placed.name, keep, tuple(sorted(rests.items())))
        graph = self._graphs.get(key)
        if graph is None:
            graph = self._graphs[key] = holding_only(self.problem.graph, placed.name, keep, rests)
        return graph

    def _clear_of(self, test: np.ndarray, placed: Placed, standing, going) -> float:
        """The clearance [m] of `placed` as `test` poses it from the objects `standing` where they stand and
        from those `going` at their goal poses (a buffer pose, a pose of a goal region)."""
        ahead = test.copy()
        for o in going:
            ahead[o.at] = o.pose
        return min(self._clearance(test, placed, standing), self._clearance(ahead, placed, going))

    def _clearance(self, q: np.ndarray, placed: Placed, others) -> float:
        """The least distance between the geometries of `placed` and of the objects `others` at q (negative:
        they penetrate; inf: no others)."""
        collision = self.problem.scene.collision
        placement = self.checker.placements(q).oMg
        request, best = coal.DistanceRequest(), math.inf
        for i in placed.geometries:
            gi, mi = collision.geometryObjects[i].geometry, _transform(placement[i])
            for other in others:
                for j in other.geometries:
                    gj, mj = collision.geometryObjects[j].geometry, _transform(placement[j])
                    best = min(best, coal.distance(gi, mi, gj, mj, request, coal.DistanceResult()))
        return best

    # -- the graph's states ------------------------------------------------------------------------------
    def _state_for(self, grasps: tuple[Grasp, ...], rests: dict[int, int]) -> State | None:
        """The main state holding `grasps` alone where the objects rest as `rests` (contact frame ->
        surface frame), if the graph has it."""
        for state in self.problem.graph.main_states():
            if set(state.grasps) == set(grasps) and _rests(state) == rests:
                return state
        return None


class _Later(Observer):
    """A move's observer: `observer`'s hooks, the move's iterations numbered after the moves before it."""

    def __init__(self, observer: Observer, offset: int):
        self.observer, self.offset = observer, offset

    def on_extend(self, iteration: int, tree, node_index: int) -> None:
        self.observer.on_extend(iteration + self.offset, tree, node_index)

    def on_attempt(self, *args) -> None:
        self.observer.on_attempt(*args)

    def on_projection_failure(self, *args) -> None:
        self.observer.on_projection_failure(*args)

    def on_blocked(self, *args) -> None:
        self.observer.on_blocked(*args)

    def on_iteration(self, iteration: int, trees) -> None:
        self.observer.on_iteration(iteration + self.offset, trees)


def holding_only(
    graph: ConstraintGraph, name: str, keep: Grasp | None = None, rests: dict[int, int] | None = None
) -> ConstraintGraph:
    """The part of `graph` a move of the object `name` searches: the transitions through states where
    nothing else is held, but for the grasp `keep` (an object a hand keeps meanwhile), which every state
    holds, and where the objects `rests` names (contact frame -> surface frame) rest as it says. The other
    objects stay where they rest, so grasping one is a detour; without the cut a move's search grows with
    the objects it leaves alone (sorting 8 objects: 256 states where nothing is held, one per way the
    objects rest)."""
    rests = rests or {}

    def alone(state: State) -> bool:
        if keep is not None and keep not in state.grasps:
            return False
        if not all(g.object == name or g == keep for g in state.grasps):
            return False
        here = _rests(state)
        return all(here.get(contact) == surface for contact, surface in rests.items())

    verdict: dict[int, bool] = {}

    def ok(state: State) -> bool:
        if id(state) not in verdict:
            verdict[id(state)] = alone(state)
        return verdict[id(state)]

    kept = set()
    for transitions in graph.transitions.values():
        for t in transitions:
            if all(ok(e.source) and ok(e.target) for e in t.edges):
                kept.update(t.edges)
    edges = tuple(e for e in graph.edges if e in kept)
    ends = {id(e.source) for e in edges} | {id(e.target) for e in edges}
    states = tuple(s for s in graph.states if id(s) in ends)
    return ConstraintGraph(states, edges, graph.global_constraints)


def _from(problem: Problem, q: np.ndarray, state: State, goal: Goal) -> Problem:
    """`problem` from q in `state` to `goal`."""
    return replace(problem, q_start=q.copy(), start_state=state, goal=goal)


def _rests(state: State) -> dict[int, int]:
    """contact frame -> surface frame of every object resting in `state` (a copy, read once per state: the
    graph cuts and state lookups read every state of graphs of thousands)."""
    found = _REST_ITEMS.get(state)
    if found is None:
        constraints = state.constraints + state.leaf_constraints
        found = _REST_ITEMS[state] = tuple(c.rest for c in constraints if c.rest is not None)
    return dict(found)


_REST_ITEMS: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()  # State -> its rests (_rests)


def _same_pose(a: np.ndarray, b: np.ndarray) -> bool:
    return bool(np.abs(pin.log6(pin.XYZQUATToSE3(a).actInv(pin.XYZQUATToSE3(b))).vector).max() <= SAME_POSE)


def _moves(problem: Problem, prefix: str) -> bool:
    """Whether the goal sets a joint of the model `prefix` names elsewhere than where it starts."""
    for name, idx_q, nq, _ in problem.scene.joints():
        if name.startswith(prefix):
            at = slice(idx_q, idx_q + nq)
            if not problem.goal.free[at].all() and not np.allclose(
                problem.goal.template[at], problem.q_start[at]
            ):
                return True
    return False


def _transform(m: pin.SE3) -> coal.Transform3s:
    return coal.Transform3s(m.rotation, m.translation)


def _times(result: PlanResult) -> dict:
    return {
        "planning_time_s": float(result.stats.get("planning_time_s", 0.0)),
        "iterations": int(result.stats.get("iterations", 0)),
    }


def _move_stats(move: Move, result: PlanResult) -> dict:
    return {
        "object": move.placed.name,
        "to": move.kind,
        "solved": result.solved,
        **_times(result),
    }


def _merged(runs: list[PlanResult]) -> dict:
    """The runs' statistics added up (the counters and node counts; per-state node counts per state)."""
    out: dict = {}
    for run in runs:
        for key, value in run.stats.items():
            if isinstance(value, bool) or key in ("e_distri", "e_foliation"):
                continue
            if isinstance(value, (int, float)):
                out[key] = out.get(key, 0) + value
            elif isinstance(value, dict) and all(isinstance(v, (int, float)) for v in value.values()):
                merged = out.setdefault(key, {})
                for k, v in value.items():
                    merged[k] = merged.get(k, 0) + v
    total = out.get("nodes", 0)
    out["e_foliation"] = out.get("leaves", 0) / total if total else 0.0
    return out
