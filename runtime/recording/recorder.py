"""A planner observer that writes a Rerun recording without importing rerun: a writer process (writer.py,
forked by process.py when the command line starts or when the recorder is made) imports rerun (~0.4 s)
while the task compiles, and the recorder sends it what to log as the search goes. Everything that needs
the model (the gripper's position at each node, the poses, the camera, the colliding pairs) is computed
here with pinocchio and coal; the writer only logs. One message per iteration: the nodes the trees got
since the last one (roots and what failed joins made included: every node), the attempts and the
failures; the planner waits for the writer only at the end."""

from __future__ import annotations

from collections import deque
from pathlib import Path

import numpy as np
import pinocchio as pin

from ..atomic import PendingFile
from ..model.collision import CollisionChecker
from ..search.observer import Observer
from ..search.roadmap import GOAL
from ..search.steering import RESOLUTION, Steering
from .graph_view import graph_view
from .messages import Opening
from .process import take_writer
from .summary import graph_lines, result_lines
from .world import World

STOP_TIMEOUT = 120.0  # [s] the writer's time to finish the recording once the search ended
PAIRS_ANALYSED = 60  # the last blocked paths whose colliding bodies a failed search's recording shows


class RerunRecorder(Observer):
    """Records the scene, the goal, the graph, the trees, the failures, the metrics and the solution to
    `path` (written aside by the writer process, moved into place by `on_finish`)."""

    def __init__(self, path: str, application_id: str = "leafwise", task: str | None = None):
        self.path = Path(path)
        self.application_id = application_id
        self.task = task  # shown in the summary; the planner does not know the task's file
        self._file: PendingFile | None = None  # the recording is written aside, moved into place at the end
        self.error: str | None = None  # why no recording was written, when its writer failed
        self._iteration = 0
        self._sent = [0, 0]  # per tree: the nodes already sent
        self._base = [0, 0]  # per tree: the nodes of the searches before this one (sequence.py's stages)
        self._attempts: list[tuple] = []
        self._failures: list[tuple] = []
        self._blocked: deque = deque(maxlen=PAIRS_ANALYSED)  # (edge, q_from, q_to) of the last blocked paths
        self._process, self._events = take_writer()  # already importing rerun when the CLI started it

    # -- observer hooks ------------------------------------------------------------------------------------
    def on_start(self, problem) -> None:
        self.problem = problem
        self.world = World(problem)
        self._robot = [i for i, d in enumerate(self.world.drawn) if d.kind == "robot" and not d.fixed]
        self.path.parent.mkdir(parents=True, exist_ok=True)  # as the atomic writer creates the plan's folder
        self._file = PendingFile(self.path)
        start, goal = problem.start_state.name, problem.goal.state.name
        eye, target, hidden = self.world.camera(problem.q_start, problem.goal.template)
        opening = Opening(
            self.application_id,
            self.task,
            self.world.drawn,
            self.world.poses(problem.q_start),
            self.world.poses(problem.goal.template),
            eye,
            target,
            hidden,
            self.world.moved(problem.q_start, problem.goal.template),
            self._robot,
            graph_view(problem.graph, start),
            {start: "start and goal"} if start == goal else {start: "start", goal: "goal"},
            graph_lines(problem.graph),
        )
        self._events.put(("start", str(self._file.temporary), opening))

    def on_attempt(self, tree, state_name: str, transition, reached: bool, reason) -> None:
        self._attempts.append((state_name, transition.name, reached, reason))

    def on_projection_failure(self, tree, edge, q_from) -> None:
        self._failures.append(("projection", edge.name, self.world.ee_position(q_from), None))

    def on_blocked(self, tree, edge, q_from, q_to) -> None:
        ee = self.world.ee_position
        self._failures.append(("blocked", edge.name, ee(q_from), ee(q_to)))
        self._blocked.append((edge, q_from, q_to))

    def on_iteration(self, iteration: int, trees) -> None:
        self._iteration = iteration
        if self._file is not None:
            self._send(iteration, trees)

    def on_stage(self, problem) -> None:
        """The next search of a sequence: its trees' nodes are numbered after the last one's."""
        self._base = [b + n for b, n in zip(self._base, self._sent, strict=True)]
        self._sent = [0, 0]

    def on_finish(self, result) -> None:
        if self._file is None or self._process is None:
            return
        iteration = int(result.stats.get("iterations", self._iteration))
        if result.trees is not None:
            self._send(iteration, result.trees)
        names = [f"{s.edge.name} ({len(s.configurations)} configurations)" for s in result.segments]
        solved = bool(result.solved and result.segments)
        plan = self.world.plan(result.segments) if solved else None
        ending = {
            "solved": solved,
            "iteration": iteration,
            "result": result_lines(bool(result.solved), names, dict(result.stats), _cause(result)),
            "plan": plan,
            "solution": _solution_ids(self.problem.graph, result.segments) if solved else set(),
            "collisions": [] if solved else self._colliding_pairs(),
        }
        self._events.put(("finish", ending))
        self.close()

    def _send(self, iteration: int, trees) -> None:
        """The nodes the trees got since the last message, and the attempts and failures since then."""
        nodes, roots = [], []  # roots: the robot's poses at each new goal configuration
        for tree in trees:
            for index in range(self._sent[tree.index], len(tree.nodes)):
                n = tree.nodes[index]
                base = self._base[tree.index]
                parent = None if n.parent is None else base + n.parent
                nodes.append(
                    (tree.index, base + index, self.world.ee_position(n.q), n.state.name, n.leaf, parent)
                )
                if tree.index == GOAL and n.parent is None:
                    roots.append(self.world.poses(n.q, self._robot))
            self._sent[tree.index] = len(tree.nodes)
        self._events.put(("iteration", iteration, nodes, self._attempts, self._failures, roots))
        self._attempts, self._failures = [], []

    def _colliding_pairs(self) -> list[tuple[np.ndarray, list[tuple[str, str]], str]]:
        """Where the last blocked paths stopped (the gripper there), the bodies colliding one step further,
        and the edge: (position, pairs, edge name) each."""
        if not self._blocked:
            return []
        checker = CollisionChecker(self.problem.scene)
        steer = Steering(self.problem.scene.model, checker)
        out = []
        for edge, q_from, q_to in self._blocked:
            configs, _ = steer.path(q_from, q_to, edge)
            last = configs[-1]
            motion = steer.max_motion(last, q_to)
            pairs = []
            if motion > 0:
                q = pin.interpolate(steer.model, last, q_to, min(1.0, RESOLUTION / motion))
                pairs = checker.colliding_pairs(q, edge.allowed_contacts)
            out.append((self.world.ee_position(last), pairs, edge.name))
        return out

    # -- the end -------------------------------------------------------------------------------------------
    def close(self) -> None:
        """Wait for the writer and move the recording into place (safe to call twice). When the writer
        failed, what it wrote is removed and `error` says so: the plan is worth more than its recording."""
        process, self._process = self._process, None
        if process is None:
            return
        process.join(STOP_TIMEOUT)
        code = process.exitcode
        if code == 0:
            if self._file is not None:
                self._file.commit()
            return
        process.kill()
        process.join()
        if self._file is not None:
            self._file.discard()
        self.error = "the recording's writer " + (
            f"took over {STOP_TIMEOUT:.0f} s to finish" if code is None else f"failed (exit code {code})"
        )

    def discard(self) -> None:
        """Stop recording and remove the recording's temporary file (an interrupted or failed run leaves no
        recording behind; safe to call twice, and after `close`, whose recording it leaves)."""
        process, self._process = self._process, None
        try:
            if process is not None:
                process.kill()
                process.join()
        finally:
            if self._file is not None:  # after `close` its temporary is already the recording: nothing left
                self._file.discard()


def _solution_ids(graph, segments) -> set[str]:
    """The states the solution passes through and the transitions between two states it follows (the graph
    view's ids; waypoint states are folded into their transitions)."""
    of_edge = {}
    for state, transitions in graph.transitions.items():
        for t in transitions:
            for e in t.edges:
                of_edge.setdefault(id(e), (state, t))
    ids = set()
    for seg in segments:
        state, t = of_edge.get(id(seg.edge), (seg.edge.main_state.name, None))
        ids.add(state)
        if t is not None and t.target.name != state:
            ids |= {t.target.name, f"{state} -> {t.name}"}
    return ids


def _cause(result) -> str | None:
    """The failure report's first sentence, when the run has one."""
    diagnosis = getattr(result, "diagnosis", None)
    return diagnosis.get("cause") if diagnosis else None
