"""Re-check a `leafwise.plan/1` plan from the file alone: limits, continuity, collisions, objects, grasps."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from .plan_file import FORMAT
from .scene import ModelSpec, Scene, pose_to_se3
from .steering import CONTINUITY
from .verify_joints import object_joints, unit_ranges
from .verify_report import Problems, VerifyReport

LIMIT_TOL = 1e-6  # [rad or m] beyond a joint limit
NORM_TOL = 1e-6  # on |quaternion| - 1 (and |(cos, sin)| - 1)
CONTINUITY_TOL = 1e-9  # [rad or m] on top of CONTINUITY between consecutive configurations
JOIN_TOL = 1e-6  # [rad or m] between the last configuration of a segment and the first of the next
STILL_TOL = 1e-6  # [rad or m] motion of an object nobody holds (tangent space: q and -q are equal)
GRASP_TOL = 1e-3  # on log6 of the gripper-handle error, per unmasked row [m or rad]
PENETRATION = 1e-3  # [m] accepted penetration depth between geometries
LOCKED_TOLERANCE = 1e-6  # [rad or m] a locked joint's drift from its value


class _Verifier:
    """Checks segment after segment against the scene rebuilt from the plan's `scene` key."""

    def __init__(self, scene: Scene, problems: Problems):
        self.scene, self.problems = scene, problems
        self.model, self.geom = scene.model, scene.collision
        self.data = self.model.createData()
        self.units = unit_ranges(self.model)
        self.objects = object_joints(scene)
        self.v_joint = [""] * self.model.nv  # tangent index -> joint name
        self.q_joint = [""] * self.model.nq  # configuration index -> joint name
        for name, idx_q, nq, idx_v in scene.joints():
            nv = self.model.joints[self.model.getJointId(name)].nv
            self.v_joint[idx_v : idx_v + nv] = [name] * nv
            self.q_joint[idx_q : idx_q + nq] = [name] * nq
        self.pair_index = {}
        for k, cp in enumerate(self.geom.collisionPairs):
            a, b = self.geom.geometryObjects[cp.first].name, self.geom.geometryObjects[cp.second].name
            self.pair_index[(a, b)] = self.pair_index[(b, a)] = k
        self._geometry_datas: dict[frozenset, pin.GeometryData] = {}
        self.locked: list[tuple[str, slice, np.ndarray]] = []
        self.checked = {"segments": 0, "configurations": 0, "collision_checks": 0, "grasp_checks": 0}

    # -- the plan ------------------------------------------------------------------------------------------
    def joints(self, joints: list) -> None:
        expected = [{"name": n, "nq": nq} for n, _, nq, _ in self.scene.joints()]
        found = [{"name": j.get("name"), "nq": j.get("nq")} for j in joints]
        if found != expected:
            self.problems.add(
                "joints", f"the plan lists {_joint_text(found)}, the model has {_joint_text(expected)}"
            )
            return
        self.locked = [  # (name, configuration slice, value) of the joints the task locks
            (j["name"], slice(iq, iq + nq), np.asarray(j["locked"], dtype=float))
            for j, (_, iq, nq, _) in zip(joints, self.scene.joints(), strict=True)
            if j.get("locked") is not None
        ]

    def segments(self, segments: list) -> None:
        previous = None
        for i, seg in enumerate(segments):
            try:
                qs = np.asarray(seg["configurations"], dtype=float)  # (k, nq)
                if qs.ndim != 2 or qs.shape[0] == 0 or qs.shape[1] != self.model.nq:
                    raise ValueError(f"configurations of shape {qs.shape}, expected (k, {self.model.nq})")
                self.segment(i, seg, qs)
            except (KeyError, TypeError, ValueError, IndexError) as err:
                self.problems.add("format", f"segment {i}: {type(err).__name__}: {err}")
                previous = None
                continue
            if previous is not None:
                self.join(i, previous, qs[0])
            previous = qs[-1]

    def segment(self, i: int, seg: dict, qs: np.ndarray) -> None:
        where = f"segment {i} ({seg['edge']})"
        gd = self.geometry_data(seg.get("allowed_contacts", []))
        grasps = [self.grasp_frames(where, g) for g in seg["grasps"]]
        for k, q in enumerate(qs):
            at = f"{where} configuration {k}"
            if not self.limits(at, q):
                continue  # FK on a non-finite or unnormalised configuration says nothing useful
            if k:
                self.continuity(at, qs[k - 1], q)
            self.collisions(at, q, gd)
            self.grasps(at, grasps)
            self.kept_locked(at, q)
        self.still(where, seg["grasps"], qs, seg.get("rests", []))
        self.checked["segments"] += 1
        self.checked["configurations"] += len(qs)

    # -- per configuration ---------------------------------------------------------------------------------
    def kept_locked(self, at: str, q: np.ndarray) -> None:
        for name, where, value in self.locked:
            if np.max(np.abs(q[where] - value)) > LOCKED_TOLERANCE:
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
        d = np.abs(pin.difference(self.model, q_end, q_start))
        if float(d.max()) > JOIN_TOL:
            r = int(np.argmax(d))
            self.problems.add(
                "continuity",
                f"segment {i} starts {float(d[r]):.3g} away from where segment "
                f"{i - 1} ends (joint {self.v_joint[r]!r})",
            )

    def geometry_data(self, allowed: list) -> pin.GeometryData:
        key = frozenset(tuple(p) for p in allowed)
        gd = self._geometry_datas.get(key)
        if gd is None:
            gd = pin.GeometryData(self.geom)  # created once the pair list is final (DESIGN facts)
            for k in range(len(self.geom.collisionPairs)):
                gd.collisionRequests[k].security_margin = -PENETRATION  # touching is not colliding
            for a, b in key:
                if (a, b) in self.pair_index:
                    gd.deactivateCollisionPair(self.pair_index[(a, b)])
            self._geometry_datas[key] = gd
        return gd

    def collisions(self, at: str, q: np.ndarray, gd: pin.GeometryData) -> None:
        """Forward kinematics (frames too, for the grasps) and every active colliding pair."""
        pin.computeCollisions(self.model, self.data, self.geom, gd, q, False)
        pin.updateFramePlacements(self.model, self.data)
        self.checked["collision_checks"] += 1
        for k, res in enumerate(gd.collisionResults):
            if gd.activeCollisionPairs[k] and res.isCollision():
                cp = self.geom.collisionPairs[k]
                a, b = self.geom.geometryObjects[cp.first].name, self.geom.geometryObjects[cp.second].name
                self.problems.add("collision", f"{at}: {a!r} and {b!r} collide")

    def grasp_frames(self, where: str, grasp: dict):
        """(name, gripper frame id, pose in it, handle frame id, pose in it, row mask) or None."""
        ids = [self.model.getFrameId(grasp[k]) for k in ("gripper_frame", "handle_frame")]
        missing = [
            grasp[k]
            for k, fid in zip(("gripper_frame", "handle_frame"), ids, strict=True)
            if fid >= self.model.nframes
        ]
        if missing:
            self.problems.add("grasp", f"{where}: no frame named {missing[0]!r} in the model")
            return None
        name = f"{grasp['gripper']} grasps {grasp['handle']}"
        mask = np.asarray(grasp["mask"], dtype=bool)
        return (
            name,
            ids[0],
            pose_to_se3(grasp["gripper_pose"]),
            ids[1],
            pose_to_se3(grasp["handle_pose"]),
            mask,
        )

    def grasps(self, at: str, grasps: list) -> None:
        for g in grasps:
            if g is None:
                continue
            name, gf, gp, hf, hp, mask = g
            error = pin.log6((self.data.oMf[gf] * gp).actInv(self.data.oMf[hf] * hp)).vector[mask]
            self.checked["grasp_checks"] += 1
            if error.size and float(np.max(np.abs(error))) > GRASP_TOL:
                self.problems.add(
                    "grasp",
                    f"{at}: {name} is off by {float(np.max(np.abs(error))):.4g} (log6, at most {GRASP_TOL})",
                )

    # -- per segment ---------------------------------------------------------------------------------------
    def held(self, grasps: list) -> set[str]:
        """Objects with a handle in `grasps`: by the handle frame's joint, or by the handle's name."""
        out = set()
        for g in grasps:
            fid = self.model.getFrameId(g["handle_frame"])
            joint = self.model.frames[fid].parentJoint if fid < self.model.nframes else -1
            for name, joints in self.objects.items():
                if joint in joints or str(g["handle"]).split(".")[0] == name:
                    out.add(name)
        return out

    def still(self, where: str, grasps: list, qs: np.ndarray, rests: list) -> None:
        """Objects nobody holds keep their joints, or, when they rest on a support, their pose relative to
        it: measured on the Lie group, so q and -q are one rotation."""
        held = self.held(grasps)
        on = {r["object"]: r["support_frame"] for r in rests}
        for name in [n for n in on if n not in held]:
            self.rests_on(where, name, on[name], qs)
        moving = [
            (name, j)
            for name, joints in self.objects.items()
            if name not in held and name not in on
            for j in joints
        ]
        if not moving:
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

    def rests_on(self, where: str, name: str, support: str, qs: np.ndarray) -> None:
        """The object's root keeps its pose in the support's frame along the segment."""
        root = self.model.getFrameId(f"{name}/root_joint", pin.JOINT)
        frame = self.model.getFrameId(support)
        if root >= self.model.nframes or frame >= self.model.nframes:
            self.problems.add("still", f"{where}: {name!r} rests on unknown frame {support!r}")
            return
        poses = []
        for q in qs:
            pin.framesForwardKinematics(self.model, self.data, q)
            poses.append(self.data.oMf[frame].actInv(self.data.oMf[root]))
        for k, pose in enumerate(poses):
            moved = float(np.max(np.abs(pin.log6(poses[0].actInv(pose)).vector)))
            if moved > STILL_TOL:
                self.problems.add(
                    "still",
                    f"{where} configuration {k}: {name!r} rests on {support!r} but "
                    f"moved {moved:.4g} relative to it",
                )
                return


def _joint_text(joints: list[dict]) -> str:
    return "[" + ", ".join(f"{j['name']}({j['nq']})" for j in joints) + "]"


def _scene(data: dict, problems: Problems) -> Scene | None:
    try:
        scene_data = data["scene"]
        specs = [ModelSpec.from_json(m) for m in scene_data["models"]]
        return Scene(specs, scene_data["package_dirs"], visuals=False)
    except Exception as err:  # noqa: BLE001 - pinocchio raises several types for unloadable models
        problems.add("scene", f"cannot rebuild the scene: {type(err).__name__}: {err}")
        return None


def verify_plan(data: dict) -> VerifyReport:
    """Every problem of the plan `data` (as read_plan returns it), the first few of each kind."""
    problems = Problems()
    if data.get("format") != FORMAT:
        problems.add("format", f"format is {data.get('format')!r}, expected {FORMAT!r}")
        return problems.report({})
    scene = _scene(data, problems)
    if scene is None:
        return problems.report({})
    verifier = _Verifier(scene, problems)
    verifier.joints(data.get("joints", []))
    segments = data.get("segments", [])
    if data.get("solved") and not segments:
        problems.add("format", "the plan says solved but has no segments")
    verifier.segments(segments)
    return problems.report(verifier.checked)
