"""A planner observer that writes a Rerun recording (the only module importing rerun, lazily, ~0.4 s)."""

from __future__ import annotations

import os
import tempfile
from pathlib import Path

import numpy as np
import pinocchio as pin

from ..search.observer import Observer
from ..search.statistics import exploration_stats
from .graph_view import graph_view
from .shapes import (
    camera,
    end_effector,
    geometry_names,
    hashed_color,
    leaf_color,
    mesh_arrays,
    rgba,
)
from .summary import summary_markdown

FLUSH_EVERY = 20  # iterations between two batches of tree nodes and metrics
TREE_NAMES = ("start", "goal")
TREE_RADIUS = (0.008, 0.012)  # [m] point radii; the goal tree's points are larger
EDGE_RADIUS = 0.0025  # [m]
TRACE_RADIUS = 0.004  # [m]


class RerunRecorder(Observer):
    """Records the scene, the graph, the trees (in batches), the metrics and the solution to `path`."""

    def __init__(self, path: str, application_id: str = "leafwise", task: str | None = None):
        import rerun  # here, not at module level (~0.3 s), and before the planner's clock starts

        self.rr = rerun
        self.path = Path(path)
        self.application_id = application_id
        self.task = task  # shown in the summary; the planner does not know the task's file
        self.rec = None
        self._tmp: str | None = None
        self._iteration = 0
        # per state: node positions "p", colours "c", radii "r", edge strips "s" and their colours "sc"
        self._nodes: dict[str, dict[str, list]] = {}
        self._positions: tuple[dict, dict] = ({}, {})  # per tree: node index -> gripper position (3,)
        self._dirty: set[str] = set()

    # -- observer hooks ------------------------------------------------------------------------------------
    def on_start(self, problem) -> None:
        self.problem, self.scene = problem, problem.scene
        self.model = self.scene.model
        self.data = self.model.createData()
        self.visual_data = pin.GeometryData(self.scene.visual)
        self.ee_frame, self.ee_offset = end_effector(problem)
        self.geometries = self._geometry_paths()
        self.rec = self.rr.RecordingStream(self.application_id)
        fd, self._tmp = tempfile.mkstemp(prefix=f".{self.path.name}.", suffix=".tmp", dir=self.path.parent)
        os.close(fd)
        os.chmod(self._tmp, 0o644)  # mkstemp makes it 0600; a recording is an ordinary file
        self.rec.save(self._tmp, default_blueprint=self._blueprint(solved=False))
        self._log_world(problem.q_start)
        self._log_graph()
        self._log_series_styles()
        self._log_summary(None)

    def on_extend(self, iteration: int, tree, node_index: int) -> None:
        if self.rec is None:
            return
        node = tree.nodes[node_index]
        pos = self._ee_position(node.q)
        self._positions[tree.index][node_index] = pos
        entry = self._nodes.setdefault(node.state.name, {k: [] for k in ("p", "c", "r", "s", "sc")})
        color = leaf_color(node.state.name, node.leaf, tree.index)
        entry["p"].append(pos)
        entry["c"].append(color)
        entry["r"].append(TREE_RADIUS[tree.index])
        if node.parent is not None:
            parent = self._positions[tree.index].get(node.parent)
            if parent is None:
                parent = self._ee_position(tree.nodes[node.parent].q)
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
            self._log_plan(result.segments)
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
        os.replace(self._tmp, self.path)

    # -- scene ---------------------------------------------------------------------------------------------
    def _geometry_paths(self) -> list[tuple[str, pin.GeometryObject]]:
        """`world/<model>/<geometry>` for every visual geometry, the model's prefix dropped from its name."""
        escape = self.rr.escape_entity_path_part
        return [
            (f"world/{escape(model)}/{escape(local)}", g) for model, local, g in geometry_names(self.scene)
        ]

    def _shape(self, g: pin.GeometryObject):
        """The rerun archetype drawing a visual geometry in its own frame, or None for unsupported shapes."""
        rr, shape, color = self.rr, g.geometry, rgba(g.meshColor)
        if isinstance(shape, pin.coal.Box):
            return rr.Boxes3D(half_sizes=[shape.halfSide], colors=[color], fill_mode="solid")
        if isinstance(shape, pin.coal.Cylinder):
            return rr.Cylinders3D(
                lengths=[2 * shape.halfLength], radii=[shape.radius], colors=[color], fill_mode="solid"
            )
        if isinstance(shape, pin.coal.Sphere):
            return rr.Ellipsoids3D(half_sizes=[[shape.radius] * 3], colors=[color], fill_mode="solid")
        if isinstance(shape, pin.coal.BVHModelBase) and shape.num_tris > 0:
            vertices, tris, normals = mesh_arrays(shape)  # pinocchio already applied meshScale
            return rr.Mesh3D(
                vertex_positions=vertices, triangle_indices=tris, vertex_normals=normals, albedo_factor=color
            )
        return None

    def _placements(self, q: np.ndarray) -> list[pin.SE3]:
        pin.updateGeometryPlacements(self.model, self.data, self.scene.visual, self.visual_data, q)
        return [pin.SE3(self.visual_data.oMg[k]) for k in range(len(self.geometries))]  # copies, not views

    def _log_world(self, q_start: np.ndarray) -> None:
        """Shapes once (static); poses at the start: static for fixed geometry, iteration 0 for the rest."""
        rr, rec = self.rr, self.rec
        rec.set_time("iteration", sequence=0)
        for (path, g), m in zip(self.geometries, self._placements(q_start), strict=True):
            shape = self._shape(g)
            if shape is not None:
                rec.log(path, shape, static=True)
            pose = rr.Transform3D(translation=m.translation, quaternion=pin.Quaternion(m.rotation).coeffs())
            rec.log(path, pose, static=g.parentJoint == 0)

    def _ee_position(self, q: np.ndarray) -> np.ndarray:
        pin.forwardKinematics(self.model, self.data, q)
        return (
            pin.updateFramePlacement(self.model, self.data, self.ee_frame) * self.ee_offset
        ).translation.copy()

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

    def _log_series_styles(self) -> None:
        rr = self.rr
        styles = {
            "metrics/nodes/start": ((31, 119, 180), "start tree nodes"),
            "metrics/nodes/goal": ((214, 39, 40), "goal tree nodes"),
            "metrics/leaves": ((44, 160, 44), "N_f leaves"),
            "metrics/e_distri": ((148, 103, 189), "e_distri"),
            "metrics/e_foliation": ((255, 127, 14), "e_foliation"),
        }
        for path, (color, name) in styles.items():
            self.rec.log(path, rr.SeriesLines(colors=[color], names=[name], widths=[2.0]), static=True)

    # -- the solution --------------------------------------------------------------------------------------
    def _log_plan(self, segments) -> None:
        """The solution on `plan_time`: one step per configuration, the world posed, the gripper traced."""
        rr = self.rr
        steps, starts = [], []
        for seg in segments:
            starts.append(len(steps))
            steps += list(seg.configurations[1:] if steps else seg.configurations)
        poses = [self._placements(q) for q in steps]  # (k, ngeoms)
        times = [rr.TimeColumn("plan_time", sequence=range(len(steps)))]
        for g_index, (path, g) in enumerate(self.geometries):
            if g.parentJoint == 0:
                continue
            translations = np.array([p[g_index].translation for p in poses])  # (k, 3)
            quaternions = np.array(
                [pin.Quaternion(p[g_index].rotation).coeffs() for p in poses]
            )  # (k, 4) xyzw
            rr.send_columns(
                path,
                times,
                rr.Transform3D.columns(translation=translations, quaternion=quaternions),
                recording=self.rec,
            )
        trace = np.array([self._ee_position(q) for q in steps])  # (k, 3)
        rr.send_columns("plan/gripper", times, rr.Points3D.columns(positions=trace), recording=self.rec)
        self._log_trace(segments, starts, trace)

    def _log_trace(self, segments, starts: list[int], trace: np.ndarray) -> None:
        """The gripper's path, a strip per segment coloured by its main state; segment names on `plan/log`."""
        rr, rec = self.rr, self.rec
        ends = starts[1:] + [len(trace)]
        strips = [trace[max(a - 1, 0) : b] for a, b in zip(starts, ends, strict=True)]
        colors = [hashed_color(seg.edge.main_state.name, 0.75) for seg in segments]
        rec.log("plan/trace", rr.LineStrips3D(strips, colors=colors, radii=TRACE_RADIUS), static=True)
        rec.log("plan/gripper", rr.Points3D.from_fields(radii=[0.012], colors=[(20, 20, 20)]), static=True)
        rec.reset_time()  # the segment names belong to plan_time only
        for seg, step in zip(segments, starts, strict=True):
            rec.set_time("plan_time", sequence=step)
            rec.log(
                "plan/log", rr.TextLog(f"{seg.edge.name}  ({seg.edge.source.name} → {seg.edge.target.name})")
            )
        rec.reset_time()

    # -- layout --------------------------------------------------------------------------------------------
    def _blueprint(self, solved: bool):
        import rerun.blueprint as rrb

        eye, target = camera(self._placements(self.problem.q_start), [g for _, g in self.geometries])
        scene = rrb.Spatial3DView(
            name="scene",
            origin="/",
            contents=["+ /world/**", "+ /search/**", "+ /plan/**"],
            background=(245, 245, 245),
            eye_controls=rrb.EyeControls3D(position=eye, look_target=target, eye_up=(0.0, 0.0, 1.0)),
        )
        side = rrb.Vertical(
            rrb.GraphView(name="constraint graph", origin="/graph"),
            rrb.TimeSeriesView(
                name="tree sizes and leaves", contents=["+ /metrics/nodes/**", "+ /metrics/leaves"]
            ),
            rrb.TimeSeriesView(name="estimators", contents=["+ /metrics/e_distri", "+ /metrics/e_foliation"]),
            rrb.TextDocumentView(name="summary", origin="/summary"),
            row_shares=[5, 2, 2, 3],
        )
        return rrb.Blueprint(
            rrb.Horizontal(scene, side, column_shares=[3, 2]),
            rrb.TimePanel(timeline="plan_time" if solved else "iteration"),
            rrb.BlueprintPanel(state="collapsed"),
            rrb.SelectionPanel(state="collapsed"),
        )
