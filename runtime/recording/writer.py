"""The recording's writer: a process forked by the recorder (recorder.py), the one place rerun is imported.
It logs what the recorder sends: the scene and the goal, then as the search goes each tree node once (its
tree, index, leaf and the leaf's parameters in its label, shown on hover), the failed projections and
blocked paths in red, the graph view's counts and the metrics at every iteration; at the end the solution,
or the colliding bodies where blocked paths stopped, the summary and the layout that fits the outcome."""

from __future__ import annotations

import queue
import signal
import time

import numpy as np

from .graph_view import GraphCounts, graph_nodes
from .layout import blueprint, log_series_styles
from .shapes import leaf_color
from .summary import cell, summary_markdown

TREE_NAMES = ("start", "goal")
TREE_RADIUS = (0.006, 0.009)  # [m] point radii; the goal tree's points are larger
ROOT_RADIUS = 0.02  # [m] the trees' roots: the start, the goal configurations drawn
EDGE_RADIUS = 0.002  # [m]
FAILURE_COLOR = (230, 20, 20)
FAILURE_RADIUS = (0.006, 0.0015, 0.015)  # [m] a failed projection, a blocked path, a collision
FAILURES_DRAWN = 500  # per kind: a long failing run draws its first ones (the summary counts them all)
TRACE_RADIUS = 0.004  # [m]
GOAL_ALPHA = 110  # the objects at their goal placements: translucent
GOAL_ROBOT = (60, 170, 90, 70)  # the robot at the goal configurations: translucent green
PERIOD = 0.25  # [s] between two batches logged: the iterations since the last one, each node once


def write_recording(events) -> None:
    """The writer process: import rerun, then log the messages of `events` (a multiprocessing queue) from
    "start" until "finish" (or nothing, when the recorder is discarded before the search starts)."""
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C is the planner's to handle: it discards us
    signal.signal(signal.SIGTERM, signal.SIG_DFL)
    import rerun

    try:
        _write(rerun, events)
    except EOFError:  # the planner's process is gone: nobody is left to take the recording
        return


def _write(rerun, events) -> None:
    """Log the iterations in batches, one every PERIOD at most (fewer, larger chunks), until "finish"."""
    _, path, opening = events.get()
    writer = Writer(rerun, path, opening)
    steps, due = [], time.monotonic() + PERIOD
    while True:
        try:
            message = events.get(timeout=max(due - time.monotonic(), 0.0))
        except queue.Empty:
            message = ("tick",)
        if message[0] == "iteration":
            steps.append(message[1:])
        if message[0] != "iteration" or time.monotonic() >= due:  # a tick, the end, or the period is over
            if steps:
                writer.iterations(steps)
                steps = []
            due = time.monotonic() + PERIOD
        if message[0] == "finish":
            writer.finish(message[1])
            return


class Writer:
    """The recording of one run, written to `path` as the messages come."""

    def __init__(self, rr, path: str, opening):
        self.rr, self.opening, self.view = rr, opening, opening.view
        self.counts = GraphCounts()
        self.leaf_numbers: dict[str, dict[tuple, int]] = {}  # state -> leaf key -> its number (from 1)
        self.leaf_nodes: dict[tuple, int] = {}  # (state, leaf) -> nodes in both trees
        self.sizes = [0, 0]
        self.positions: tuple[dict, dict] = ({}, {})  # per tree: node index -> gripper position (3,)
        self.failures: dict[str, dict[str, int]] = {"projection": {}, "blocked": {}}  # edge name -> count
        self.drawn = {"projection": 0, "blocked": 0}
        self.labelled: set[str] = set()  # node entities whose labels show on hover only
        self.goal_robot = False  # whether the robot's goal shapes are logged
        self.iteration = 0
        escape = rr.escape_entity_path_part
        self.paths = [f"world/{escape(d.model)}/{escape(d.name)}" for d in opening.drawn]
        self.rec = rr.RecordingStream(opening.application_id)
        self.rec.save(path, default_blueprint=self._blueprint(solved=False))
        self._log_world()
        self.rec.log("graph", rr.GraphEdges(self.view.edges, graph_type="directed"), static=True)
        log_series_styles(rr, self.rec, self.view.states)
        hover = {"projection": rr.Points3D, "blocked": rr.LineStrips3D, "collisions": rr.Points3D}
        for kind, archetype in hover.items():
            self.rec.log(f"search/failures/{kind}", archetype.from_fields(show_labels=False), static=True)
        self._stamp(0)
        self._log_graph()
        self._log_summary(None, [])

    def _log_world(self) -> None:
        """Shapes once (static), posed at the start (static when fixed, else at iteration 0); the objects
        the goal moves also at their goal placements, translucent (`goal/...`)."""
        rr, rec, o = self.rr, self.rec, self.opening
        rec.set_time("iteration", sequence=0)
        labelled = set()  # one "goal of <object>" label per object
        for k, (path, d) in enumerate(zip(self.paths, o.drawn, strict=True)):
            pose = rr.Transform3D(translation=o.start.translations[k], quaternion=o.start.quaternions[k])
            rec.log(path, pose, static=d.fixed)
            self._log_shape(path, d, d.color)
            if k in o.moved:
                goal = "goal" + path[len("world") :]
                rec.log(
                    goal,
                    rr.Transform3D(translation=o.goal.translations[k], quaternion=o.goal.quaternions[k]),
                    static=True,
                )
                label = None if d.model in labelled else f"goal of {d.model}"
                labelled.add(d.model)
                self._log_shape(goal, d, (*d.color[:3], GOAL_ALPHA), label)

    def _log_shape(self, path: str, d, color, label: str | None = None) -> None:
        """The shape in its own frame; a mesh file (read by the viewer) under `<path>/mesh`, scaled."""
        rr, shape = self.rr, d.shape
        if shape[0] == "box":
            box = rr.Boxes3D(half_sizes=[shape[1]], colors=[color], fill_mode="solid", labels=label)
            self.rec.log(path, box, static=True)
        elif shape[0] == "cylinder":
            cylinder = rr.Cylinders3D(lengths=[shape[1]], radii=[shape[2]], colors=[color], fill_mode="solid")
            self.rec.log(path, cylinder, static=True)
        elif shape[0] == "sphere":
            sphere = rr.Ellipsoids3D(half_sizes=[[shape[1]] * 3], colors=[color], fill_mode="solid")
            self.rec.log(path, sphere, static=True)
        else:
            _, file, scale = shape
            self.rec.log(
                f"{path}/mesh",
                rr.Transform3D(scale=scale),
                rr.Asset3D(path=file, albedo_factor=color),
                static=True,
            )

    # -- the search ----------------------------------------------------------------------------------------
    def iterations(self, steps) -> None:
        """Log the nodes, attempts, failures and goal configurations of `steps` [(iteration, nodes, attempts,
        failures, the robot's poses at each new goal configuration)]."""
        nodes: dict[str, dict[str, list]] = {}  # state -> columns of its new nodes
        failed: dict[str, dict[str, list]] = {kind: _columns() for kind in self.failures}
        metrics: dict[str, list] = {"iteration": []}
        coverage: dict[str, list[tuple[int, int]]] = {}
        for iteration, new, attempts, failures, roots in steps:
            for poses in roots:
                self._log_goal_configuration(iteration, poses)
            for tree, index, pos, state, leaf, parent in new:
                self._node(nodes, coverage, iteration, tree, index, pos, state, leaf, parent)
            for state, transition, reached, reason in attempts:
                self.counts.attempt(state, transition, reached, reason)
            for kind, edge, start, end in failures:
                self._failure(failed[kind], iteration, kind, edge, start, end)
            self._metrics(metrics, iteration)
            if new or attempts:  # the graph's counts as they change, iteration by iteration
                self._stamp(iteration)
                self._log_graph()
        self.iteration = steps[-1][0]
        for state, columns in nodes.items():
            self._send_nodes(state, columns)
        for kind, columns in failed.items():
            self._send_failures(kind, columns)
        self._send_metrics(metrics, coverage)

    def _log_goal_configuration(self, iteration: int, poses) -> None:
        """The robot at the last goal configuration drawn (`goal/robot/...`, translucent): its shapes at the
        first, its poses at each."""
        rr, o = self.rr, self.opening
        paths = ["goal/robot" + self.paths[k][len("world") :] for k in o.robot]
        if not self.goal_robot:
            self.goal_robot = True
            for path, k in zip(paths, o.robot, strict=True):
                self._log_shape(path, o.drawn[k], GOAL_ROBOT)
        self._stamp(0 if iteration <= 1 else iteration)
        for j, path in enumerate(paths):
            self.rec.log(
                path, rr.Transform3D(translation=poses.translations[j], quaternion=poses.quaternions[j])
            )

    def _node(self, nodes, coverage, iteration, tree, index, pos, state, leaf, parent) -> None:
        self.positions[tree][index] = pos
        numbers = self.leaf_numbers.setdefault(state, {})
        if leaf not in numbers:
            numbers[leaf] = len(numbers) + 1
            coverage.setdefault(state, []).append((iteration, len(numbers)))
        self.leaf_nodes[(state, leaf)] = self.leaf_nodes.get((state, leaf), 0) + 1
        self.counts.node(tree, state)
        self.counts.leaves[state] = len(numbers)
        self.sizes[tree] += 1
        c = nodes.setdefault(state, _columns())
        color = leaf_color(state, leaf, tree)
        c["iteration"].append(0 if parent is None and iteration <= 1 else iteration)
        c["p"].append(pos)
        c["c"].append(color)
        c["r"].append(ROOT_RADIUS if parent is None else TREE_RADIUS[tree])
        c["l"].append(self._node_label(tree, index, parent, state, leaf, numbers[leaf]))
        if parent is not None:
            c["strips"].append([self.positions[tree][parent], pos])
            c["sc"].append(color)
            c["si"].append(c["iteration"][-1])

    def _node_label(self, tree: int, index: int, parent, state: str, leaf: tuple, number: int) -> str:
        """What hovering a node tells: its tree, index and parent, its state, its leaf and the leaf's
        parameters (the right-hand sides of the state's leaf constraints)."""
        what = "root" if parent is None else f"node {index} (from {parent})"
        head = f"{TREE_NAMES[tree]} tree, {what}\nstate: {state}\nleaf {number} of the state"
        rows = self.view.leaf_rows.get(state, [])
        if not leaf or not rows:
            return head + " (its only leaf)"
        parts, k = [], 0
        for name, n in rows:
            parts.append(f"{name} = ({', '.join(f'{v:.3f}' for v in leaf[k : k + n])})")
            k += n
        return head + ":\n" + "\n".join(parts)

    def _failure(self, columns, iteration: int, kind: str, edge: str, start, end) -> None:
        counts = self.failures[kind]
        counts[edge] = counts.get(edge, 0) + 1
        if self.drawn[kind] >= FAILURES_DRAWN:
            return
        self.drawn[kind] += 1
        columns["iteration"].append(iteration)
        if kind == "projection":
            columns["p"].append(start)
            columns["l"].append(f"projection onto {edge} failed (started here)")
        else:
            columns["strips"].append([start, end])
            columns["l"].append(f"{edge}: path blocked")

    def _metrics(self, metrics: dict[str, list], iteration: int) -> None:
        """The tree sizes and the thesis' estimators (as search/statistics.py defines them) at `iteration`."""
        counts = np.fromiter(self.leaf_nodes.values(), dtype=float, count=len(self.leaf_nodes))
        total = float(counts.sum())
        metrics["iteration"].append(iteration)
        values = {
            "metrics/nodes/start": self.sizes[0],
            "metrics/nodes/goal": self.sizes[1],
            "metrics/leaves": len(counts),
            "metrics/e_distri": float(np.var(counts / total)) if total else 0.0,
            "metrics/e_foliation": len(counts) / total if total else 0.0,
        }
        for path, value in values.items():
            metrics.setdefault(path, []).append(value)

    # -- sending -------------------------------------------------------------------------------------------
    def _times(self, iterations: list[int]):
        """Rows on the `iteration` timeline, and at `plan_time` 0 (the search comes before the motion: a
        solved run's view on `plan_time` still shows it)."""
        rr = self.rr
        return [
            rr.TimeColumn("iteration", sequence=iterations),
            rr.TimeColumn("plan_time", duration=np.zeros(len(iterations))),
        ]

    def _send_nodes(self, state: str, c: dict[str, list]) -> None:
        rr, path = self.rr, f"search/{self.rr.escape_entity_path_part(state)}"
        if path not in self.labelled:  # labels on hover only
            self.labelled.add(path)
            self.rec.log(f"{path}/nodes", rr.Points3D.from_fields(show_labels=False), static=True)
        points = rr.Points3D.columns(positions=np.array(c["p"]), colors=c["c"], radii=c["r"], labels=c["l"])
        rr.send_columns(f"{path}/nodes", self._times(c["iteration"]), points, recording=self.rec)
        if c["strips"]:
            strips = rr.LineStrips3D.columns(
                strips=np.array(c["strips"]), colors=c["sc"], radii=[EDGE_RADIUS] * len(c["sc"])
            )
            rr.send_columns(f"{path}/edges", self._times(c["si"]), strips, recording=self.rec)

    def _send_failures(self, kind: str, c: dict[str, list]) -> None:
        if not c["iteration"]:
            return
        rr, n = self.rr, len(c["iteration"])
        colors, labels = [FAILURE_COLOR] * n, c["l"]
        if kind == "projection":
            radii = [FAILURE_RADIUS[0]] * n
            columns = rr.Points3D.columns(
                positions=np.array(c["p"]), colors=colors, radii=radii, labels=labels
            )
        else:
            radii = [FAILURE_RADIUS[1]] * n
            columns = rr.LineStrips3D.columns(
                strips=np.array(c["strips"]), colors=colors, radii=radii, labels=labels
            )
        rr.send_columns(f"search/failures/{kind}", self._times(c["iteration"]), columns, recording=self.rec)

    def _send_metrics(self, metrics: dict[str, list], coverage: dict[str, list[tuple[int, int]]]) -> None:
        rr = self.rr
        iterations = [rr.TimeColumn("iteration", sequence=metrics.pop("iteration"))]
        for path, values in metrics.items():
            rr.send_columns(path, iterations, rr.Scalars.columns(scalars=values), recording=self.rec)
        for state, rows in coverage.items():
            rr.send_columns(
                f"coverage/{rr.escape_entity_path_part(state)}",
                [rr.TimeColumn("iteration", sequence=[i for i, _ in rows])],
                rr.Scalars.columns(scalars=[float(v) for _, v in rows]),
                recording=self.rec,
            )

    def _stamp(self, iteration: int) -> None:
        self.rec.set_time("iteration", sequence=iteration)
        self.rec.set_time("plan_time", duration=0.0)

    def _log_graph(self) -> None:
        labels, colors, radii = graph_nodes(self.view, self.counts, self.opening.roles)
        positions = [self.view.positions[i] for i in self.view.ids]
        nodes = self.rr.GraphNodes(
            self.view.ids, positions=positions, labels=labels, colors=colors, radii=radii, show_labels=True
        )
        self.rec.log("graph", nodes)

    # -- the end -------------------------------------------------------------------------------------------
    def finish(self, ending: dict) -> None:
        """The solution (or where blocked paths stopped and what collided there), the graph with the
        solution's path, the summary and the layout; then close the recording."""
        story = self._story()
        self.iteration = max(self.iteration, ending["iteration"])
        self.counts.solution = ending["solution"]
        self._stamp(self.iteration)
        self._log_graph()
        if ending["plan"] is not None:
            self._log_plan(ending["plan"])
        if ending["collisions"]:
            story += self._log_collisions(ending["collisions"])
        self._log_summary(ending["result"], story)
        self.rec.send_blueprint(self._blueprint(solved=ending["solved"]))
        self.rec.flush()
        self.rec.disconnect()

    def _log_plan(self, plan: dict) -> None:
        """The solution on `plan_time`, in seconds of robot time: one step per configuration, the world posed,
        the gripper traced; the segments' edges on `plan/log`."""
        rr, rec = self.rr, self.rec
        trace = plan["trace"]
        times = [rr.TimeColumn("plan_time", duration=plan["stamps"])]
        for j, k in enumerate(plan["moving"]):
            columns = rr.Transform3D.columns(
                translation=plan["translations"][:, j], quaternion=plan["quaternions"][:, j]
            )
            rr.send_columns(self.paths[k], times, columns, recording=rec)
        starts = plan["starts"]
        ends = starts[1:] + [len(trace)]
        strips = [trace[max(a - 1, 0) : b] for a, b in zip(starts, ends, strict=True)]
        rec.log("plan/trace", rr.LineStrips3D(strips, colors=plan["colors"], radii=TRACE_RADIUS), static=True)
        rec.reset_time()  # the segment names belong to plan_time only
        for name, step in zip(plan["names"], starts, strict=True):
            rec.set_time("plan_time", duration=plan["stamps"][step])
            rec.log("plan/log", rr.TextLog(name))
        rec.reset_time()

    def _log_collisions(self, collisions) -> list[str]:
        """Red points where the last blocked paths stopped, labelled with the bodies colliding one step
        further; their counts for the summary."""
        rr, pairs = self.rr, {}
        labels = []
        for _, found, edge in collisions:
            for pair in found:
                pairs[pair] = pairs.get(pair, 0) + 1
            what = "; ".join(f"{a} hits {b}" for a, b in found) or "no collision (a jump or a projection)"
            labels.append(f"{edge}: stopped here, {what}")
        n = len(collisions)
        self._stamp(self.iteration)
        self.rec.log(
            "search/failures/collisions",
            rr.Points3D(
                np.array([p for p, _, _ in collisions]),
                colors=[FAILURE_COLOR] * n,
                radii=[FAILURE_RADIUS[2]] * n,
                labels=labels,
            ),
        )
        lines = ["", f"## Colliding bodies (where the last {n} blocked paths stopped)", ""]
        lines += [f"- {a} hits {b}: {k}" for (a, b), k in sorted(pairs.items(), key=lambda kv: -kv[1])]
        return lines if pairs else lines + ["- none: the paths stopped on a jump or a failed projection"]

    def _story(self) -> list[str]:
        """The nodes and leaves per state and tree, the attempts per transition and the failures per edge,
        for the summary."""
        lines = [
            "",
            "## Nodes per state",
            "",
            "| state | start tree | goal tree | leaves |",
            "|---|---|---|---|",
        ]
        for name in self.view.states:
            start, goal = self.counts.nodes.get(name, (0, 0))
            lines.append(f"| {cell(name)} | {start} | {goal} | {self.counts.leaves.get(name, 0)} |")
        lines += ["", "## Attempts per transition", ""]
        lines += ["| from | transition | reached | attempts | failed most often |", "|---|---|---|---|---|"]
        for (state, name), (n, ok) in sorted(self.counts.attempts.items(), key=lambda kv: -kv[1][0]):
            why = sorted(self.counts.reasons.get((state, name), {}).items(), key=lambda kv: -kv[1])
            most = f"{why[0][0]} ({why[0][1]})" if why else ""
            lines.append(f"| {cell(state)} | {cell(name)} | {ok} | {n} | {cell(most)} |")
        for kind, title in (("projection", "Failed projections"), ("blocked", "Blocked paths")):
            counts = self.failures[kind]
            if counts:
                lines += ["", f"## {title} per edge", ""]
                lines += [f"- {name}: {n}" for name, n in sorted(counts.items(), key=lambda kv: -kv[1])]
        return lines

    def _log_summary(self, result: list[str] | None, story: list[str]) -> None:
        text = summary_markdown(self.opening.task, result, story, self.opening.graph_lines)
        self.rec.log("summary", self.rr.TextDocument(text, media_type="text/markdown"), static=True)

    def _blueprint(self, solved: bool):
        o = self.opening
        return blueprint(o.eye, o.target, solved, [self.paths[k] for k in o.hidden])


def _columns() -> dict[str, list]:
    return {k: [] for k in ("iteration", "p", "c", "r", "l", "strips", "sc", "si")}
