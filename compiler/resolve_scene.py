"""Start and goal configurations from the scene and goal blocks: joint values, named configurations, objects
on surfaces; free-flyer bounds from the workspace."""

from __future__ import annotations

import fnmatch

import numpy as np
import pinocchio as pin

from leafwise.runtime.model.scene import pose_to_se3

from . import syntax as st
from .affordances import Robot
from .errors import CompileError, Span, names_hint, part_span
from .placements import place_hint, pose_of

_FLIP = pin.SE3(pin.utils.rotate("x", np.pi), np.zeros(3))
WORKSPACE_MARGIN = 1.0  # [m] around the surfaces and robot bases, for free-flying objects


class ConfigurationBuilder:
    def __init__(self, task: st.TaskFile, cat, scene, objects):
        self.task, self.cat, self.scene, self.objects = task, cat, scene, objects
        self.model = scene.model
        self.data = self.model.createData()

    # -- joints --------------------------------------------------------------------------------------------
    def _joint(self, name: st.Name) -> int:
        model_name, *rest = name.parts
        if model_name not in self.cat.loaded:
            raise CompileError(
                f"unknown model {model_name!r}",
                part_span(name, 0),
                names_hint("model", model_name, self.cat.loaded),
            )
        full = f"{model_name}/{'.'.join(rest)}"
        joints = [j[len(model_name) + 1 :] for j, *_ in self.scene.joints() if j.startswith(f"{model_name}/")]
        if not rest:
            raise CompileError(
                f"{model_name!r} is a model, not a joint",
                name.span,
                f"write `{model_name}.<joint> = value`; joints are: {', '.join(joints) or 'none'}",
            )
        if full not in [j for j, *_ in self.scene.joints()]:
            raise CompileError(
                f"model {model_name!r} has no joint {'.'.join(rest)!r}",
                name.span,
                names_hint("joint", ".".join(rest), joints),
            )
        return self.scene.joint_id(full)

    def _set_joint(self, q: np.ndarray, item: st.JointValue) -> list[int]:
        jid = self._joint(item.joint)
        j = self.model.joints[jid]
        v = item.value.value
        if j.nq == 2 and j.nv == 1:
            q[j.idx_q : j.idx_q + 2] = (np.cos(v), np.sin(v))
        elif j.nq == 1:
            lo, hi = self.model.lowerPositionLimit[j.idx_q], self.model.upperPositionLimit[j.idx_q]
            if not lo - 1e-9 <= v <= hi + 1e-9:
                raise CompileError(
                    f"{item.joint.text} = {_written(self.task.text, item.value.span)} is outside "
                    "the joint's limits",
                    item.value.span,
                    f"{item.joint.text} goes from {_limits(j, lo, hi)}",
                )
            q[j.idx_q] = v
        elif item.joint.parts[0] in [o.name for o in self.objects if not o.articulated]:
            name = item.joint.parts[0]
            raise CompileError(
                f"{item.joint.text!r} is the free-flying root of {name!r}: an object is placed on "
                "a surface, not given a joint value",
                item.span,
                place_hint(self.cat.loaded, name),
            )
        else:
            raise CompileError(
                f"joint {item.joint.text!r} has {j.nq} coordinates: only a joint with one takes a value",
                item.joint.span,
                "give values to revolute and prismatic joints",
            )
        return list(range(j.idx_q, j.idx_q + j.nq))

    def _robot(self, name: st.Name):
        """The loaded affordance of the robot `name`."""
        loaded = self.cat.loaded.get(name.text)
        if loaded is None or not isinstance(loaded.affordance, Robot):
            robots = [n for n, v in self.cat.loaded.items() if isinstance(v.affordance, Robot)]
            message = (
                f"unknown robot {name.text!r}"
                if loaded is None
                else f"{name.text!r} is an {loaded.affordance.kind}, not a robot"
            )
            raise CompileError(message, name.span, names_hint("robot", name.text, robots))
        return loaded

    def _named(self, q: np.ndarray, item: st.RobotConfig) -> list[int]:
        name, loaded = item.robot.text, self._robot(item.robot)
        own = pin.buildModelFromUrdf(str(loaded.urdf))
        if loaded.srdf is not None:
            pin.loadReferenceConfigurations(own, str(loaded.srdf), False)
        configs = [entry.key() for entry in own.referenceConfigurations]  # a StdMap: no .keys()
        if item.config.text not in configs:
            raise CompileError(
                f"robot {name!r} has no configuration {item.config.text!r}",
                item.config.span,
                names_hint("configuration", item.config.text, configs)
                if configs
                else "its SRDF defines no <group_state>; give joint values instead",
            )
        ref = own.referenceConfigurations[item.config.text]
        touched = []
        for jid in range(1, own.njoints):
            j, target = own.joints[jid], self.model.joints[self.scene.joint_id(f"{name}/{own.names[jid]}")]
            q[target.idx_q : target.idx_q + j.nq] = ref[j.idx_q : j.idx_q + j.nq]
            touched += list(range(target.idx_q, target.idx_q + j.nq))
        return touched

    # -- locked joints -------------------------------------------------------------------------------------
    def locked(self) -> dict[int, st.Locked]:
        """Joint id → the `lock` statement locking it: robot joints of one degree of freedom, matched by
        name or pattern (`lock baxter.*_finger_joint`)."""
        for item in self.task.goal:
            if isinstance(item, st.Locked):
                raise CompileError(
                    "`lock` belongs in the scene",
                    item.span,
                    "a locked joint keeps its start value all through the task: move the line into `scene`",
                )
        out: dict[int, st.Locked] = {}
        for item in self.task.scene:
            if isinstance(item, st.Locked):
                for jid in self._locked_joints(item):
                    out[jid] = item
        return out

    def _locked_joints(self, item: st.Locked) -> list[int]:
        name = item.joint
        robot = name.parts[0]
        self._robot(st.Name((robot,), part_span(name, 0)))
        prefix = f"{robot}/"
        joints = [j[len(prefix) :] for j, *_ in self.scene.joints() if j.startswith(prefix)]
        if len(name.parts) < 2:
            raise CompileError(
                f"{robot!r} is a robot, not a joint",
                name.span,
                f"write `lock {robot}.<joint>` (or a pattern: `lock {robot}.*_finger_joint`)",
            )
        pattern = ".".join(name.parts[1:])
        one_dof = [j for j in joints if self.model.joints[self.scene.joint_id(prefix + j)].nv == 1]
        matched = [j for j in one_dof if fnmatch.fnmatchcase(j, pattern)]
        if matched:
            return [self.scene.joint_id(prefix + j) for j in matched]
        if pattern in joints:
            j = self.model.joints[self.scene.joint_id(prefix + pattern)]
            raise CompileError(
                f"joint {name.text!r} has {j.nv} degrees of freedom: only a joint with one can be locked",
                name.span,
                "lock revolute, prismatic and continuous joints",
            )
        raise CompileError(
            f"robot {robot!r} has no joint {pattern!r}"
            if "*" not in pattern
            else f"pattern {pattern!r} matches no joint of {robot!r}",
            name.span,
            names_hint("joint", pattern, one_dof),
        )

    # -- objects on surfaces -------------------------------------------------------------------------------
    def _object_root(self, name: st.Name):
        obj = next((o for o in self.objects if o.name == name.text), None)
        if obj is not None and not obj.articulated:
            return obj, self.model.joints[self.scene.joint_id(f"{obj.name}/root_joint")]
        free = [o.name for o in self.objects if not o.articulated]
        movable = names_hint("free-flying object", name.text, free)
        if name.text not in self.cat.loaded:
            raise CompileError(f"unknown object {name.text!r}", name.span, movable)
        if obj is not None and obj.joints:
            example = obj.joints[0].replace("/", ".", 1)
            raise CompileError(
                f"{name.text!r} is articulated (fixed to the world): it does not rest on a surface",
                name.span,
                f"set its joints instead, e.g. `{example} = 0`" + (f"; {movable}" if free else ""),
            )
        raise CompileError(f"{name.text!r} is not a free-flying object", name.span, movable)

    def _place(self, q: np.ndarray, item: st.OnSurface) -> str:
        """Put the object's root so its contact face lies on the surface at (x, y, yaw); returns the surface."""
        obj, root = self._object_root(item.object)
        surface_info = obj.surface(item.surface.text)  # the object's surfaces come from these statements
        self._check_inside(surface_info, item)
        pin.framesForwardKinematics(self.model, self.data, q)
        surface = self.data.oMf[self.scene.frame_id(surface_info.frame)]
        yaw = item.yaw.value if item.yaw else 0.0
        target = pin.SE3(pin.utils.rotate("z", yaw), np.array([item.x.value, item.y.value, 0.0]))
        contact = self.model.frames[self.scene.frame_id(obj.contact.frame)].placement  # in the root joint
        root_pose = surface * target * _FLIP * contact.inverse()
        q[root.idx_q : root.idx_q + 7] = pin.SE3ToXYZQUAT(root_pose)
        return surface_info.name

    def _check_inside(self, surface, item: st.OnSurface) -> None:
        """(x, y) lies in the surface's convex polygon (its frame's xy plane)."""
        if _inside(surface.polygon, item.x.value, item.y.value):
            return
        xs, ys = [v[0] for v in surface.polygon], [v[1] for v in surface.polygon]
        raise CompileError(
            f"({_written(self.task.text, item.x.span)}, {_written(self.task.text, item.y.span)}) "
            f"is outside {surface.name}",
            _tuple_span(self.task.text, item.x.span, item.y.span),
            f"{surface.name} spans x from {min(xs):.3g} to {max(xs):.3g} m and y from {min(ys):.3g} "
            f"to {max(ys):.3g} m, measured from its centre",
        )

    def _bound_roots(self, q: np.ndarray) -> None:
        """Free-flying objects and mobile robot bases move inside the workspace around surfaces and robots."""
        pin.framesForwardKinematics(self.model, self.data, q)
        moving = {name for name, _, _ in self._moving_roots()}
        points = [
            self.data.oMf[self.scene.frame_id(s.frame)].act(np.array([x, y, 0.0]))
            for s in self.cat.surfaces.values()
            if s.owner not in moving  # not a free object's own faces (placed later) nor a mobile base's
            for x, y in s.polygon
        ]  # the corners of the surfaces that stay where the scene puts them
        points += [
            np.asarray(s.placement[:3])
            for s in self.scene.specs
            if s.kind == "robot" and s.root_joint == "fixed"
        ]
        goal = q.copy()
        self._place_robots(goal, self.task.goal)
        kinds = {s.name: s.kind for s in self.scene.specs}
        for name, j, kind in self._moving_roots():  # where mobile bases start and end
            if kinds[name] != "robot":
                continue  # objects rest on the surfaces above
            for at in (q, goal):
                xyz = (
                    at[j.idx_q : j.idx_q + 3]
                    if kind == "freeflyer"
                    else np.append(at[j.idx_q : j.idx_q + 2], 0)
                )
                points.append(xyz)
        lo = np.min(points, axis=0) - WORKSPACE_MARGIN
        hi = np.max(points, axis=0) + WORKSPACE_MARGIN
        lower, upper = self.model.lowerPositionLimit.copy(), self.model.upperPositionLimit.copy()
        for _, j, kind in self._moving_roots():
            n = 3 if kind == "freeflyer" else 2  # translation coordinates, then a quaternion or (cos, sin)
            lower[j.idx_q : j.idx_q + n], upper[j.idx_q : j.idx_q + n] = lo[:n], hi[:n]
            lower[j.idx_q + n : j.idx_q + j.nq], upper[j.idx_q + n : j.idx_q + j.nq] = -1.0, 1.0
        self.model.lowerPositionLimit, self.model.upperPositionLimit = lower, upper

    def _moving_roots(self):
        """(model name, root joint, freeflyer | planar) for every model whose root moves."""
        out = []
        for spec in self.scene.specs:
            if spec.root_joint != "fixed":
                out.append(
                    (
                        spec.name,
                        self.model.joints[self.scene.joint_id(f"{spec.prefix}root_joint")],
                        spec.root_joint,
                    )
                )
        return out

    def _place_robots(self, q: np.ndarray, items) -> list[int]:
        """`<robot> at <pose>` for a robot with a free-flying or planar base sets its root coordinates
        (a planar base takes x, y and the yaw); returns the configuration indices set."""
        roots = {name: (j, kind) for name, j, kind in self._moving_roots()}
        touched = []
        for item in items:
            if isinstance(item, st.Placed) and item.model.text in roots:
                j, kind = roots[item.model.text]
                pose = pose_to_se3(pose_of(item.pose))
                if kind == "freeflyer":
                    q[j.idx_q : j.idx_q + 7] = pin.SE3ToXYZQUAT(pose)
                else:
                    yaw = float(np.arctan2(pose.rotation[1, 0], pose.rotation[0, 0]))
                    q[j.idx_q : j.idx_q + 4] = (
                        pose.translation[0],
                        pose.translation[1],
                        np.cos(yaw),
                        np.sin(yaw),
                    )
                touched += list(range(j.idx_q, j.idx_q + j.nq))
        return touched

    # -- the two configurations ----------------------------------------------------------------------------
    def _apply(self, q: np.ndarray, items) -> list[int]:
        """Joint values and named configurations; returns the configuration indices they set."""
        touched = []
        for item in items:
            if isinstance(item, st.JointValue):
                touched += self._set_joint(q, item)
            elif isinstance(item, st.RobotConfig) and item.config is not None:
                touched += self._named(q, item)
        return touched

    def start(self) -> np.ndarray:
        for item in self.task.scene:
            if isinstance(item, st.RobotConfig) and item.config is None:
                raise CompileError(
                    f"`{item.robot.text} free` belongs in the goal",
                    item.span,
                    f"the scene gives the start: joint values or `{item.robot.text} config <name>`",
                )
        q = pin.neutral(self.model)
        self._apply(q, self.task.scene)
        self._place_robots(q, self.task.scene)
        self._bound_roots(q)
        self.start_rests = {}
        for item in self.task.scene:
            if isinstance(item, st.OnSurface):
                self.start_rests[item.object.text] = self._place(q, item)
        return q

    def goal(self, q_start: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        template = q_start.copy()
        touched = set(self._apply(template, self.task.goal))
        touched |= set(self._place_robots(template, self.task.goal))
        kinds = {s.name: s.kind for s in self.scene.specs}
        mobile = {name for name, _, _ in self._moving_roots() if kinds[name] == "robot"}
        self.goal_rests = dict(self.start_rests)
        for item in self.task.goal:
            if isinstance(item, st.OnSurface):
                self.goal_rests[item.object.text] = self._place(template, item)
            elif isinstance(item, st.RobotConfig) and item.config is None:
                self._robot(item.robot)
            elif isinstance(item, st.Placed) and item.model.text not in mobile:
                name = item.model.text
                raise CompileError(
                    f"{name!r} cannot be given a pose in the goal: only a mobile robot's base can",
                    item.span,
                    f"an object rests on a surface: `{name} on <model>.<surface> at (x, y) [yaw a]`; "
                    "a joint takes a value: `door.hinge = 70 deg`",
                )
        free = np.zeros(self.model.nq, dtype=bool)
        for spec in self.scene.specs:
            if spec.kind != "robot":
                continue
            for name, iq, nq, _ in self.scene.joints():
                if name.startswith(spec.prefix):
                    for k in range(iq, iq + nq):
                        free[k] = k not in touched
        for jid, lock in self.locked().items():
            j = self.model.joints[jid]
            at = slice(j.idx_q, j.idx_q + j.nq)
            free[at] = False
            if not np.allclose(template[at], q_start[at], atol=1e-9):
                self._locked_in_goal(jid, lock)
        return template, free

    def _locked_in_goal(self, jid: int, lock: st.Locked):
        """The error for a goal that moves a locked joint, at the goal statement that does."""
        name = self.model.names[jid].replace("/", ".", 1)
        idx_q = self.model.joints[jid].idx_q
        for item in self.task.goal:
            if idx_q in self._apply(pin.neutral(self.model), [item]):
                raise CompileError(
                    f"{name} is locked (line {lock.span.line}): the goal cannot move it",
                    item.span,
                    f"remove this value, or the `lock {lock.joint.text}` line",
                )
        raise AssertionError("a locked joint moved by no goal statement")


def _written(text: str, span: Span) -> str:
    """The source text of a one-line `span` (a number as written: `400 deg`)."""
    line = text.splitlines()[span.line - 1]
    return (
        line[span.column - 1 : span.end_column - 1] if span.end_line == span.line else line[span.column - 1 :]
    )


def _tuple_span(text: str, first: Span, last: Span) -> Span:
    """From the `(` before `first` to the `)` after `last` when both are on its line."""
    if last.line != first.line or last.end_column is None:
        return first
    line = text.splitlines()[first.line - 1]
    start = line.rfind("(", 0, first.column - 1) + 1 or first.column  # 1-based column of `(`
    close = line.find(")", last.end_column - 1)
    return Span(first.path, first.line, start, first.line, close + 2 if close >= 0 else last.end_column)


def _limits(joint, lo: float, hi: float) -> str:
    """`lo` to `hi` with units: metres for a prismatic joint, degrees and radians for a revolute one."""
    kind = joint.shortname()
    if "Prismatic" in kind or kind in ("JointModelPX", "JointModelPY", "JointModelPZ"):
        return f"{lo:.4g} to {hi:.4g} m"
    return f"{np.degrees(lo):.4g} to {np.degrees(hi):.4g} deg ({lo:.4g} to {hi:.4g} rad)"


def _inside(polygon, x: float, y: float, tol: float = 1e-9) -> bool:
    """(x, y) in the convex `polygon` (either orientation), its edges included."""
    crosses = [
        (bx - ax) * (y - ay) - (by - ay) * (x - ax)
        for (ax, ay), (bx, by) in zip(polygon, polygon[1:] + polygon[:1], strict=True)
    ]
    return all(c >= -tol for c in crosses) or all(c <= tol for c in crosses)
