"""The recording's 3D world: the scene's visual geometry drawn and posed, the end-effector point the trees
are drawn at, and the solution played on the `plan_time` timeline with the gripper's trace."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .shapes import end_effector, geometry_names, hashed_color, mesh_arrays, rgba

TRACE_RADIUS = 0.004  # [m]


class World:
    """The scene of `problem` as Rerun entities `world/<model>/<geometry>`; `rr` is the rerun module."""

    def __init__(self, rr, problem):
        self.rr, self.scene = rr, problem.scene
        self.model = self.scene.model
        self.data = self.model.createData()
        self.visual_data = pin.GeometryData(self.scene.visual)
        self.ee_frame, self.ee_offset = end_effector(problem)
        self.geometries = self._geometry_paths()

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

    def placements(self, q: np.ndarray) -> list[pin.SE3]:
        pin.updateGeometryPlacements(self.model, self.data, self.scene.visual, self.visual_data, q)
        return [pin.SE3(self.visual_data.oMg[k]) for k in range(len(self.geometries))]  # copies, not views

    def log(self, rec, q_start: np.ndarray) -> None:
        """Shapes once (static); poses at the start: static for fixed geometry, iteration 0 for the rest."""
        rr = self.rr
        rec.set_time("iteration", sequence=0)
        for (path, g), m in zip(self.geometries, self.placements(q_start), strict=True):
            shape = self._shape(g)
            if shape is not None:
                rec.log(path, shape, static=True)
            pose = rr.Transform3D(translation=m.translation, quaternion=pin.Quaternion(m.rotation).coeffs())
            rec.log(path, pose, static=g.parentJoint == 0)

    def ee_position(self, q: np.ndarray) -> np.ndarray:
        pin.forwardKinematics(self.model, self.data, q)
        return (
            pin.updateFramePlacement(self.model, self.data, self.ee_frame) * self.ee_offset
        ).translation.copy()

    # -- the solution --------------------------------------------------------------------------------------
    def log_plan(self, rec, segments) -> None:
        """The solution on `plan_time`: one step per configuration at its time [s] of robot time (a step
        number when the plan is not timed), the world posed, the gripper traced."""
        rr = self.rr
        steps, starts, stamps = [], [], []
        for seg in segments:
            starts.append(len(steps))
            first = 1 if steps else 0
            steps += list(seg.configurations[first:])
            stamps += list(seg.times[first:]) if seg.times is not None else []
        poses = [self.placements(q) for q in steps]  # (k, ngeoms)
        timed = len(stamps) == len(steps)
        at = {"duration": stamps} if timed else {"sequence": range(len(steps))}
        times = [rr.TimeColumn("plan_time", **at)]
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
                recording=rec,
            )
        trace = np.array([self.ee_position(q) for q in steps])  # (k, 3)
        rr.send_columns("plan/gripper", times, rr.Points3D.columns(positions=trace), recording=rec)
        self._log_trace(rec, segments, starts, trace, stamps if timed else None)

    def _log_trace(self, rec, segments, starts: list[int], trace: np.ndarray, stamps) -> None:
        """The gripper's path, a strip per segment coloured by its main state; segment names on `plan/log`."""
        rr = self.rr
        ends = starts[1:] + [len(trace)]
        strips = [trace[max(a - 1, 0) : b] for a, b in zip(starts, ends, strict=True)]
        colors = [hashed_color(seg.edge.main_state.name, 0.75) for seg in segments]
        rec.log("plan/trace", rr.LineStrips3D(strips, colors=colors, radii=TRACE_RADIUS), static=True)
        rec.log("plan/gripper", rr.Points3D.from_fields(radii=[0.012], colors=[(20, 20, 20)]), static=True)
        rec.reset_time()  # the segment names belong to plan_time only
        for seg, step in zip(segments, starts, strict=True):
            rec.set_time("plan_time", **({"duration": stamps[step]} if stamps else {"sequence": step}))
            rec.log(
                "plan/log", rr.TextLog(f"{seg.edge.name}  ({seg.edge.source.name} → {seg.edge.target.name})")
            )
        rec.reset_time()
