"""Check a `leafwise.plan/2` plan against the task it claims to solve (`problem`, compiled from the task):
the task's scene, start and goal, the task's graph and its constraints, collisions beyond the graph's
allowed contacts, objects resting on their supports, limits, continuity, finite numbers.

Nothing the file says about itself is trusted: a segment's grasps, allowed contacts and rests are compared
with what the task's graph says of its edge, and the checks use the graph's."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..constraints.base import Kinematics
from ..constraints.locked import LockedJoint
from ..model.coordinates import object_joints, unit_ranges
from ..search.problem import Problem
from ..search.steering import CONTINUITY
from .verify_report import Problems, VerifyReport
from .verify_rest import Supports
from .verify_task import TaskChecks, non_finite
from .writer import FORMAT, PlanFileError, check_format

LIMIT_TOL = 1e-6  # [rad or m] beyond a joint limit
NORM_TOL = 1e-6  # on |quaternion| - 1 (and |(cos, sin)| - 1)
CONTINUITY_TOL = 1e-9  # [rad or m] on top of CONTINUITY between consecutive configurations
JOIN_TOL = 1e-6  # [rad or m] between the last configuration of a segment and the first of the next
STILL_TOL = 1e-6  # [rad or m] motion of an object nobody holds (tangent space: q and -q are equal)
GRASP_TOL = 1e-3  # on log6 of the gripper-handle error, per unmasked row [m or rad]
LOCKED_TOL = 1e-6  # [rad or m] a locked joint's drift from its start value
PENETRATION = 1e-3  # [m] how deep two geometries allowed to touch (fingers and what they hold, an object
#                     and its support) may overlap; geometries not allowed to touch may not overlap at all


class _Verifier:
    """Checks segment after segment against the task's scene and graph."""

    def __init__(self, problem: Problem, problems: Problems):
        self.problem, self.problems = problem, problems
        self.scene = problem.scene
        self.model, self.geom = self.scene.model, self.scene.collision
        self.kin = Kinematics(self.model)
        self.task = TaskChecks(problem, problems)
        self.supports = Supports(problem)
        self.units = unit_ranges(self.model)
        self.objects = object_joints(self.scene)
        self.v_joint = [""] * self.model.nv  # tangent index -> joint name
        self.q_joint = [""] * self.model.nq  # configuration index -> joint name
        for name, idx_q, nq, idx_v in self.scene.joints():
            nv = self.model.joints[self.model.getJointId(name)].nv
            self.v_joint[idx_v : idx_v + nv] = [name] * nv
            self.q_joint[idx_q : idx_q + nq] = [name] * nq
        self.pair_index = {}
        for k, cp in enumerate(self.geom.collisionPairs):
            a, b = self.geom.geometryObjects[cp.first].name, self.geom.geometryObjects[cp.second].name
            self.pair_index[(a, b)] = self.pair_index[(b, a)] = k
        self._geometry_datas: dict[frozenset, pin.GeometryData] = {}
        self.locked = self._locked()
        self.checked = {"segments": 0, "configurations": 0, "collision_checks": 0, "grasp_checks": 0}

    def _locked(self) -> list[tuple[str, slice, np.ndarray]]:
        """(name, configuration slice, value) of the joints the task locks, at their start values."""
        out = []
        for c in self.problem.graph.global_constraints:
            if isinstance(c, LockedJoint) and not c.leaf:
                name = next(n for n, iq, _, _ in self.scene.joints() if iq == c.idx_q)
                where = slice(c.idx_q, c.idx_q + c.nq)
                out.append((name, where, self.problem.q_start[where].copy()))
        return out

    # -- the plan ------------------------------------------------------------------------------------------
    def segments(self, segments: list) -> None:
        previous = None
        self.task.chain(segments)
        for i, seg in enumerate(segments):
            try:
                qs = np.asarray(seg["configurations"], dtype=float)  # (k, nq)
                if qs.ndim != 2 or qs.shape[0] == 0 or qs.shape[1] != self.model.nq:
                    raise ValueError(f"configurations of shape {qs.shape}, expected (k, {self.model.nq})")
            except (KeyError, TypeError, ValueError) as err:
                self.problems.add("format", f"segment {i}: {type(err).__name__}: {err}")
                previous = None
                continue
            if i == 0:
                self.task.start(qs[0])
            if previous is not None:
                self.join(i, previous, qs[0])
            edge = self.task.edge(i, seg)
            if edge is not None:
                self.segment(i, edge, qs)
            previous = qs[-1]
        if previous is not None and self._finite(previous):
            self.task.goal(previous)

    def segment(self, i: int, edge, qs: np.ndarray) -> None:
        where = f"segment {i} ({edge.name})"
        gd = self.geometry_data(edge.allowed_contacts)
        grasps = [self.grasp_frames(g) for g in edge.grasps]
        held = {g.object for g in edge.grasps}
        resting = [n for n in self.supports.objects() if n not in held]
        path = self.task.constraint_set(edge.path_constraints)
        rhs = None
        for k, q in enumerate(qs):
            at = f"{where} configuration {k}"
            if not self.limits(at, q):
                continue  # FK on a non-finite or unnormalised configuration says nothing useful
            if k:
                self.continuity(at, qs[k - 1], q)
            self.kin.update(q, jacobians=False)
            self.collisions(at, gd)
            self.grasps(at, grasps)
            self.kept_locked(at, q)
            for name in resting:
                message = self.supports.unsupported(self.kin, name)
                if message:
                    self.problems.add("support", f"{at}: {message}")
            if rhs is None:
                rhs = path.rhs_from(q)  # the leaf the motion keeps: read where it starts
            self.task.rows("constraint", at, path, q, rhs)
        self.end_states(where, edge, qs)
        self.still(where, held, qs)
        self.checked["segments"] += 1
        self.checked["configurations"] += len(qs)

    def end_states(self, where: str, edge, qs: np.ndarray) -> None:
        """The motion leaves its source state's manifold and arrives on its target's."""
        for state, q, end in ((edge.source, qs[0], "first"), (edge.target, qs[-1], "last")):
            if self._finite(q):
                cs = self.task.constraint_set(state.constraints)
                at = f"{where} {end} configuration, state {state.name!r}"
                self.task.rows("constraint", at, cs, q, cs.rhs_from(q))

    def _finite(self, q: np.ndarray) -> bool:
        return bool(np.all(np.isfinite(q)))

    # -- per configuration ---------------------------------------------------------------------------------
    def kept_locked(self, at: str, q: np.ndarray) -> None:
        for name, where, value in self.locked:
            if np.max(np.abs(q[where] - value)) > LOCKED_TOL:
                self.problems.add(
                    "locked", f"{at}: locked joint {name} at {q[where].tolist()}, not {value.tolist()}"
                )

    def limits(self, at: str, q: np.ndarray) -> bool:
        if not np.all(np.isfinite(q)):
            self.problems.add("limits", f"{at}: non-finite coordinates")
            return False
        ok = True
        lo, hi = self.model.lowerPositionLimit, self.model.upperPositionLimit
        for r in np.flatnonzero((q < lo - LIMIT_TOL) | (q > hi + LIMIT_TOL)):
            self.problems.add(
                "limits",
                f"{at}: joint {self.q_joint[r]!r} coordinate {q[r]!r} outside [{lo[r]!r}, {hi[r]!r}]",
            )
            ok = False
        for name, a, b in self.units:
            norm = float(np.linalg.norm(q[a:b]))
            if abs(norm - 1.0) > NORM_TOL:
                self.problems.add("limits", f"{at}: joint {name!r} unit coordinates have norm {norm!r}")
                ok = False
        return ok

    def continuity(self, at: str, q0: np.ndarray, q1: np.ndarray) -> None:
        d = np.abs(pin.difference(self.model, q0, q1))  # (nv,)
        r = int(np.argmax(d))
        if d[r] > CONTINUITY + CONTINUITY_TOL:
            self.problems.add(
                "continuity",
                f"{at}: joint {self.v_joint[r]!r} moves {float(d[r]):.4f} from the "
                f"previous configuration (at most {CONTINUITY})",
            )

    def join(self, i: int, q_end: np.ndarray, q_start: np.ndarray) -> None:
        if not (self._finite(q_end) and self._finite(q_start)):
            return
        d = np.abs(pin.difference(self.model, q_end, q_start))
        if float(d.max()) > JOIN_TOL:
            r = int(np.argmax(d))
            self.problems.add(
                "continuity",
                f"segment {i} starts {float(d[r]):.3g} away from where segment "
                f"{i - 1} ends (joint {self.v_joint[r]!r})",
            )

    def geometry_data(self, allowed: frozenset) -> pin.GeometryData:
        """Every pair active: those allowed to touch collide only beyond PENETRATION, the others at any
        overlap."""
        gd = self._geometry_datas.get(allowed)
        if gd is None:
            gd = pin.GeometryData(self.geom)  # created once the pair list is final (DESIGN facts)
            for k in range(len(self.geom.collisionPairs)):
                gd.collisionRequests[k].security_margin = 0.0
            for pair in allowed:
                if pair in self.pair_index:
                    gd.collisionRequests[self.pair_index[pair]].security_margin = -PENETRATION
            self._geometry_datas[allowed] = gd
        return gd

    def collisions(self, at: str, gd: pin.GeometryData) -> None:
        """Every colliding pair at the kinematics' configuration (frames already placed)."""
        pin.updateGeometryPlacements(self.model, self.kin.data, self.geom, gd)
        pin.computeCollisions(self.geom, gd, False)
        self.checked["collision_checks"] += 1
        for k, res in enumerate(gd.collisionResults):
            if res.isCollision():
                cp = self.geom.collisionPairs[k]
                a, b = self.geom.geometryObjects[cp.first].name, self.geom.geometryObjects[cp.second].name
                if gd.collisionRequests[k].security_margin < 0:
                    self.problems.add(
                        "penetration",
                        f"{at}: {a!r} and {b!r} may touch but overlap by more than {PENETRATION} m",
                    )
                else:
                    self.problems.add("collision", f"{at}: {a!r} and {b!r} collide")

    def grasp_frames(self, grasp):
        name = f"{grasp.gripper} grasps {grasp.handle}"
        return (
            name,
            self.model.getFrameId(grasp.gripper_frame),
            pin.XYZQUATToSE3(np.asarray(grasp.gripper_pose)),
            self.model.getFrameId(grasp.handle_frame),
            pin.XYZQUATToSE3(np.asarray(grasp.handle_pose)),
            np.asarray(grasp.mask, dtype=bool),
        )

    def grasps(self, at: str, grasps: list) -> None:
        data = self.kin.data
        for name, gf, gp, hf, hp, mask in grasps:
            error = pin.log6((data.oMf[gf] * gp).actInv(data.oMf[hf] * hp)).vector[mask]
            self.checked["grasp_checks"] += 1
            if error.size and float(np.max(np.abs(error))) > GRASP_TOL:
                self.problems.add(
                    "grasp",
                    f"{at}: {name} is off by {float(np.max(np.abs(error))):.4g} (log6, at most {GRASP_TOL})",
                )

    # -- per segment ---------------------------------------------------------------------------------------
    def still(self, where: str, held: set[str], qs: np.ndarray) -> None:
        """Articulated objects nobody holds keep their joints (free-flying ones keep their leaf: the path
        constraints, checked per configuration)."""
        moving = [
            (name, j)
            for name, joints in self.objects.items()
            if name not in held and name not in self.supports.by_object
            for j in joints
        ]
        if not moving or not all(self._finite(q) for q in qs):
            return
        tangents = np.array([pin.difference(self.model, qs[0], q) for q in qs])  # (k, nv)
        for name, j in moving:
            a, n = self.model.joints[j].idx_v, self.model.joints[j].nv
            moved = np.max(np.abs(tangents[:, a : a + n]), axis=1)  # (k,)
            bad = np.flatnonzero(moved > STILL_TOL)
            if bad.size:
                self.problems.add(
                    "still",
                    f"{where} configuration {int(bad[0])}: {name!r} is not held but "
                    f"joint {self.model.names[j]!r} moved {float(moved[bad[0]]):.4g}",
                )


def verify_plan(data: dict, problem: Problem) -> VerifyReport:
    """Every problem of the plan `data` (as read_plan returns it) against the task compiled to `problem`,
    the first few of each kind."""
    problems = Problems()
    try:
        check_format(data, "the plan")
    except PlanFileError as err:
        problems.add("format", str(err))
        return problems.report({})
    for message in non_finite(data):
        problems.add("finite", message)
    verifier = _Verifier(problem, problems)
    if not verifier.task.scene(data):
        return problems.report(verifier.checked)
    segments = data.get("segments", [])
    if not isinstance(segments, list):
        problems.add("format", "`segments` is not a list")
        return problems.report(verifier.checked)
    if data.get("solved") and not segments:
        problems.add("format", "the plan says solved but has no segments")
    if segments and not data.get("solved"):
        problems.add("format", "the plan says unsolved but has segments")
    verifier.segments(segments)
    return problems.report(verifier.checked)


__all__ = ["FORMAT", "verify_plan"]
