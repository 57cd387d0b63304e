"""Start and goal configurations from the scene and goal blocks: joint values, named configurations, objects
on surfaces; free-flyer bounds from the workspace."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from . import syntax as st
from .affordances import Robot
from .errors import CompileError, names_hint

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
            raise CompileError(f"unknown model {model_name!r}", name.span,
                               names_hint("model", model_name, self.cat.loaded))
        full = f"{model_name}/{'.'.join(rest)}"
        joints = [j[len(model_name) + 1:] for j, *_ in self.scene.joints() if j.startswith(f"{model_name}/")]
        if not rest or full not in [j for j, *_ in self.scene.joints()]:
            raise CompileError(f"model {model_name!r} has no joint {'.'.join(rest)!r}", name.span,
                               names_hint("joint", ".".join(rest), joints))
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
                raise CompileError(f"{item.joint.text} = {v:.4g} is outside the joint's limits", item.value.span,
                                   f"limits are [{lo:.4g}, {hi:.4g}]")
            q[j.idx_q] = v
        else:
            raise CompileError(f"joint {item.joint.text!r} has {j.nq} coordinates: set it with a pose",
                               item.joint.span)
        return list(range(j.idx_q, j.idx_q + j.nq))

    def _named(self, q: np.ndarray, item: st.RobotConfig) -> list[int]:
        name = item.robot.text
        loaded = self.cat.loaded.get(name)
        if loaded is None or not isinstance(loaded.affordance, Robot):
            robots = [n for n, v in self.cat.loaded.items() if isinstance(v.affordance, Robot)]
            raise CompileError(f"unknown robot {name!r}", item.robot.span, names_hint("robot", name, robots))
        own = pin.buildModelFromUrdf(str(loaded.urdf))
        if loaded.srdf is not None:
            pin.loadReferenceConfigurations(own, str(loaded.srdf), False)
        configs = list(own.referenceConfigurations.keys())
        if item.config.text not in configs:
            raise CompileError(f"robot {name!r} has no configuration {item.config.text!r}", item.config.span,
                               names_hint("configuration", item.config.text, configs) if configs
                               else "its SRDF defines no <group_state>; give joint values instead")
        ref = own.referenceConfigurations[item.config.text]
        touched = []
        for jid in range(1, own.njoints):
            j, target = own.joints[jid], self.model.joints[self.scene.joint_id(f"{name}/{own.names[jid]}")]
            q[target.idx_q : target.idx_q + j.nq] = ref[j.idx_q : j.idx_q + j.nq]
            touched += list(range(target.idx_q, target.idx_q + j.nq))
        return touched

    # -- objects on surfaces -------------------------------------------------------------------------------
    def _object_root(self, name: st.Name):
        obj = next((o for o in self.objects if o.name == name.text), None)
        if obj is None or obj.articulated:
            movable = [o.name for o in self.objects if not o.articulated]
            raise CompileError(f"{name.text!r} is not a free-flying object", name.span,
                               names_hint("object", name.text, movable))
        return obj, self.model.joints[self.scene.joint_id(f"{obj.name}/root_joint")]

    def _place(self, q: np.ndarray, item: st.OnSurface, expected=None) -> None:
        obj, root = self._object_root(item.object)
        if item.surface.text != obj.rests_on.name:
            raise CompileError(f"{obj.name!r} rests on {obj.rests_on.name!r} in the scene; moving it to another "
                               "surface is not supported yet", item.surface.span,
                               f"use {obj.rests_on.name} here")
        pin.framesForwardKinematics(self.model, self.data, q)
        surface = self.data.oMf[self.scene.frame_id(obj.rests_on.frame)]
        yaw = item.yaw.value if item.yaw else 0.0
        target = pin.SE3(pin.utils.rotate("z", yaw), np.array([item.x.value, item.y.value, 0.0]))
        contact = self.model.frames[self.scene.frame_id(obj.contact.frame)].placement  # in the root joint
        root_pose = surface * target * _FLIP * contact.inverse()
        q[root.idx_q : root.idx_q + 7] = pin.SE3ToXYZQUAT(root_pose)

    def _bound_objects(self, q: np.ndarray) -> None:
        pin.framesForwardKinematics(self.model, self.data, q)
        points = [self.data.oMf[self.scene.frame_id(s.frame)].translation for s in self.cat.surfaces.values()]
        points += [np.asarray(s.placement[:3]) for s in self.scene.specs if s.kind == "robot"]
        lo = np.min(points, axis=0) - WORKSPACE_MARGIN
        hi = np.max(points, axis=0) + WORKSPACE_MARGIN
        lower, upper = self.model.lowerPositionLimit.copy(), self.model.upperPositionLimit.copy()
        for o in self.objects:
            if not o.articulated:
                root = self.model.joints[self.scene.joint_id(f"{o.name}/root_joint")]
                lower[root.idx_q : root.idx_q + 3], upper[root.idx_q : root.idx_q + 3] = lo, hi
                lower[root.idx_q + 3 : root.idx_q + 7], upper[root.idx_q + 3 : root.idx_q + 7] = -1.0, 1.0
        self.model.lowerPositionLimit, self.model.upperPositionLimit = lower, upper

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
        q = pin.neutral(self.model)
        self._apply(q, self.task.scene)
        self._bound_objects(q)
        for item in self.task.scene:
            if isinstance(item, st.OnSurface):
                self._place(q, item)
        return q

    def goal(self, q_start: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        template = q_start.copy()
        touched = set(self._apply(template, self.task.goal))
        for item in self.task.goal:
            if isinstance(item, st.OnSurface):
                self._place(template, item)
            elif isinstance(item, st.Placed):
                raise CompileError("a goal places objects on surfaces (`<object> on <surface> at (x, y)`)",
                                   item.span, "or sets joint values (`door.hinge = 70 deg`)")
        free = np.zeros(self.model.nq, dtype=bool)
        for spec in self.scene.specs:
            if spec.kind != "robot":
                continue
            for name, iq, nq, _ in self.scene.joints():
                if name.startswith(spec.prefix):
                    for k in range(iq, iq + nq):
                        free[k] = k not in touched
        return template, free
