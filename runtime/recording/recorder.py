"""A planner observer that writes a Rerun recording (the only module importing rerun, lazily, ~0.4 s): the
scene (world.py), the graph, the trees in batches, the metrics and the solution."""

from __future__ import annotations

from pathlib import Path

import numpy as np

from ..atomic import PendingFile
from ..search.observer import Observer
from ..search.statistics import exploration_stats
from .graph_view import graph_view
from .layout import blueprint, log_series_styles
from .shapes import camera, leaf_color
from .summary import summary_markdown
from .world import World

FLUSH_EVERY = 20  # iterations between two batches of tree nodes and metrics
TREE_NAMES = ("start", "goal")
TREE_RADIUS = (0.008, 0.012)  # [m] point radii; the goal tree's points are larger
EDGE_RADIUS = 0.0025  # [m]


class RerunRecorder(Observer):
    """Records the scene, the graph, the trees (in batches), the metrics and the solution to `path`."""

    def __init__(self, path: str, application_id: str = "leafwise", task: str | None = None):
        import rerun  # here, not at module level (~0.3 s), and before the planner's clock starts

        self.rr = rerun
        self.path = Path(path)
        self.application_id = application_id
        self.task = task  # shown in the summary; the planner does not know the task's file
        self.rec = None
        self._file: PendingFile | None = None  # the recording is written aside, moved into place at the end
        self._iteration = 0
        # per state: node positions "p", colours "c", radii "r", edge strips "s" and their colours "sc"
        self._nodes: dict[str, dict[str, list]] = {}
        self._positions: tuple[dict, dict] = ({}, {})  # per tree: node index -> gripper position (3,)
        self._dirty: set[str] = set()

    # -- observer hooks ------------------------------------------------------------------------------------
    def on_start(self, problem) -> None:
        self.problem = problem
        self.world = World(self.rr, problem)
        self.path.parent.mkdir(parents=True, exist_ok=True)  # as the atomic writer creates the plan's folder
        self._file = PendingFile(self.path)
        self.rec = self.rr.RecordingStream(self.application_id)
        self.rec.save(str(self._file.temporary), default_blueprint=self._blueprint(solved=False))
        self.world.log(self.rec, problem.q_start)
        self._log_graph()
        log_series_styles(self.rr, self.rec)
        self._log_summary(None)

    def on_extend(self, iteration: int, tree, node_index: int) -> None:
        if self.rec is None:
            return
        node = tree.nodes[node_index]
        pos = self.world.ee_position(node.q)
        self._positions[tree.index][node_index] = pos
        entry = self._nodes.setdefault(node.state.name, {k: [] for k in ("p", "c", "r", "s", "sc")})
        color = leaf_color(node.state.name, node.leaf, tree.index)
        entry["p"].append(pos)
        entry["c"].append(color)
        entry["r"].append(TREE_RADIUS[tree.index])
        if node.parent is not None:
            parent = self._positions[tree.index].get(node.parent)
            if parent is None:
                parent = self.world.ee_position(tree.nodes[node.parent].q)
            entry["s"].append([parent, pos])
            entry["sc"].append(color)
        self._dirty.add(node.state.name)

    def on_iteration(self, iteration: int, trees) -> None:
        self._iteration = iteration
        if self.rec is not None and (iteration == 1 or iteration % FLUSH_EVERY == 0):
            self._flush(iteration, trees)

    def on_finish(self, result) -> None:
        if self.rec is None:
            return
        iteration = int(result.stats.get("iterations", self._iteration))
        if result.trees is not None:
            self._flush(iteration, result.trees)
        if result.solved and result.segments:
            self.world.log_plan(self.rec, result.segments)
        self._log_summary(result)
        self.rec.send_blueprint(self._blueprint(solved=bool(result.solved)))
        self.close()

    def close(self) -> None:
        """Flush, disconnect and move the recording into place (safe to call twice)."""
        if self.rec is None:
            return
        self.rec.flush()
        self.rec.disconnect()
        self.rec = None
        self._file.commit()

    def discard(self) -> None:
        """Stop recording and remove the recording's temporary file (an interrupted or failed run leaves no
        recording behind; safe to call twice, and after `close`, whose recording it leaves)."""
        rec, self.rec = self.rec, None
        try:
            if rec is not None:
                rec.disconnect()
        finally:
            if (
                self._file is not None
            ):  # after `close` its temporary is already the recording: nothing to remove
                self._file.discard()

    # -- graph and summary ---------------------------------------------------------------------------------
    def _log_graph(self) -> None:
        """States as nodes (waypoints small), one small node per transition labelled with its probability."""
        rr, view = self.rr, graph_view(self.problem.graph, self.problem.start_state.name)
        nodes = rr.GraphNodes(
            view.ids,
            positions=view.positions,
            labels=view.labels,
            colors=view.colors,
            radii=view.radii,
            show_labels=True,
        )
        self.rec.log("graph", nodes, rr.GraphEdges(view.edges, graph_type="directed"), static=True)

    def _log_summary(self, result) -> None:
        """The summary document: the result once known, then the plan, transitions and states."""
        text = summary_markdown(self.task, self.problem.graph, result)
        self.rec.log("summary", self.rr.TextDocument(text, media_type="text/markdown"), static=True)

    # -- search and metrics --------------------------------------------------------------------------------
    def _flush(self, iteration: int, trees) -> None:
        """Every state's nodes and edges so far (one batch per state) and the metrics, at `iteration`."""
        rr, rec = self.rr, self.rec
        rec.set_time("iteration", sequence=iteration)
        for state in sorted(self._dirty):
            e, path = self._nodes[state], f"search/{rr.escape_entity_path_part(state)}"
            rec.log(f"{path}/nodes", rr.Points3D(np.array(e["p"]), colors=e["c"], radii=e["r"]))
            if e["s"]:
                rec.log(f"{path}/edges", rr.LineStrips3D(np.array(e["s"]), colors=e["sc"], radii=EDGE_RADIUS))
        self._dirty.clear()
        stats = exploration_stats(trees)
        for name, tree in zip(TREE_NAMES, trees, strict=True):
            rec.log(f"metrics/nodes/{name}", rr.Scalars(len(tree.nodes)))
        rec.log("metrics/leaves", rr.Scalars(stats["leaves"]))
        rec.log("metrics/e_distri", rr.Scalars(stats["e_distri"]))
        rec.log("metrics/e_foliation", rr.Scalars(stats["e_foliation"]))

    # -- layout --------------------------------------------------------------------------------------------
    def _blueprint(self, solved: bool):
        eye, target = camera(
            self.world.placements(self.problem.q_start), [g for _, g in self.world.geometries]
        )
        return blueprint(eye, target, solved)
