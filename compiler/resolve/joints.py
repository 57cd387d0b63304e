"""Joint statements: `<model>.<joint> = v` and `<robot> config <name>` (the coordinates they set, the value
inside the joint's limits), `<robot> free`, and `lock <robot>.<joint pattern>`."""

from __future__ import annotations

import fnmatch

import numpy as np
import pinocchio as pin

from ..errors import CompileError, Span, names_hint, part_span, written
from ..parse import syntax as st
from .models import Models
from .placements import place_hint
from .resolved import JointBound, Lock, SetJoints

# [rad or m] a value this close beyond a limit is the limit: URDFs round pi (3.14159265 < 180 deg by 4e-9)
LIMIT_SLACK = 1e-6


class Joints:
    """Resolves the joint statements of a task against `models`; `free_flying`: the free-flying objects."""

    def __init__(self, models: Models, free_flying, text: str):
        self.models, self.model = models, models.model
        self.free_flying = list(free_flying)
        self.text = text
        self.bounded: dict[str, JointBound] = {}  # the task's joint bounds, once `bounds` has read them

    def set(self, item: st.JointValue | st.RobotConfig) -> SetJoints:
        """The coordinates a joint value or a named configuration sets."""
        return self._value(item) if isinstance(item, st.JointValue) else self._named(item)

    def _value(self, item: st.JointValue) -> SetJoints:
        jid = self.models.joint(item.joint)
        j, v = self.model.joints[jid], item.value.value
        if j.nv == 1:
            self._check_kind(item, j)
        if j.nq == 2 and j.nv == 1:
            return SetJoints(item.span, ((self.model.names[jid], (float(np.cos(v)), float(np.sin(v)))),))
        if j.nq == 1:
            lo, hi = self.model.lowerPositionLimit[j.idx_q], self.model.upperPositionLimit[j.idx_q]
            bound = self.bounded.get(self.model.names[jid])
            if bound is not None:
                lo, hi = bound.lower, bound.upper
            if not lo - LIMIT_SLACK <= v <= hi + LIMIT_SLACK:
                what = "the task's bounds" if bound is not None else "the joint's limits"
                where = f", as bounded at line {bound.span.line}" if bound is not None else ""
                raise CompileError(
                    f"{item.joint.text} = {written(self.text, item.value.span)} is outside {what}",
                    item.value.span,
                    f"{item.joint.text} goes from {_limits(j, lo, hi, v)}{where}",
                )
            return SetJoints(item.span, ((self.model.names[jid], (float(np.clip(v, lo, hi)),)),))
        if item.joint.parts[0] in self.free_flying:
            name = item.joint.parts[0]
            raise CompileError(
                f"{item.joint.text!r} is the free-flying root of {name!r}: an object is placed on "
                "a surface, not given a joint value",
                item.span,
                place_hint(self.models.loaded, name),
            )
        raise CompileError(
            f"joint {item.joint.text!r} has {j.nq} coordinates: only a joint with one takes a value",
            item.joint.span,
            "give values to revolute and prismatic joints",
        )

    def _check_kind(self, item: st.JointValue | st.Bounded, joint) -> None:
        """A revolute or continuous joint takes an angle, a prismatic one a length: `90 cm` is not 0.9 rad."""
        kind = "length" if prismatic(joint) else "angle"
        if item.kind is None or item.kind == kind:
            return
        what, wanted, units, bare = _JOINT_KINDS[kind]
        given = _JOINT_KINDS[item.kind][1]
        if isinstance(item, st.Bounded):
            lower, upper = item.lower.span, item.upper.span
            value_span = Span(lower.path, lower.line, lower.column, upper.end_line, upper.end_column)
            shown = f"{item.joint.text} in ({written(self.text, lower)}, {written(self.text, upper)})"
        else:
            value_span, shown = item.value.span, f"{item.joint.text} = {written(self.text, item.value.span)}"
        raise CompileError(
            f"{shown}: a {what} joint takes {wanted}, not {given}",
            value_span,
            f"{item.joint.text} is a {what} joint: write its value in {units} (a bare number is in {bare})",
        )

    # -- bounds ---------------------------------------------------------------------------------------------
    def bounds(self, scene, goal) -> dict[str, JointBound]:
        """Prefixed joint name -> its bounds for the task: `<robot>.<joint> in (lower, upper)` statements of
        the scene, each narrowing a one-coordinate joint's URDF limits, once per joint."""
        for item in goal:
            raise CompileError(
                "joint bounds belong in the scene",
                item.span,
                "a joint's bounds hold all through the task: move the line into `scene`",
            )
        for item in scene:
            jid = self.models.joint(item.joint)
            j, name = self.model.joints[jid], self.model.names[jid]
            if j.nq != 1:
                raise CompileError(
                    f"joint {item.joint.text!r} has {j.nq} coordinates: only a revolute or prismatic joint "
                    "with limits takes bounds",
                    item.joint.span,
                    "bound revolute and prismatic joints (an object's pose is bounded by the workspace)",
                )
            self._check_kind(item, j)
            lo, hi = item.lower.value, item.upper.value
            if not lo < hi:
                raise CompileError(
                    f"the bounds of {item.joint.text} are empty: the lower one is not below the upper one",
                    item.lower.span,
                    "write (lower, upper) with lower < upper",
                )
            limit_lo, limit_hi = (
                self.model.lowerPositionLimit[j.idx_q],
                self.model.upperPositionLimit[j.idx_q],
            )
            for value, number in ((lo, item.lower), (hi, item.upper)):
                if not limit_lo - LIMIT_SLACK <= value <= limit_hi + LIMIT_SLACK:
                    raise CompileError(
                        f"{item.joint.text}'s bound {written(self.text, number.span)} is outside the joint's limits",
                        number.span,
                        f"a task's bounds narrow the URDF's: {item.joint.text} goes from "
                        f"{_limits(j, limit_lo, limit_hi, value)}",
                    )
            if name in self.bounded:
                first = self.bounded[name].span
                line = self.text.splitlines()[first.line - 1].strip()
                raise CompileError(
                    f"joint {item.joint.text!r} is bounded twice",
                    item.span,
                    f"it is first bounded at line {first.line}: `{line}`; keep one",
                )
            self.bounded[name] = JointBound(float(max(lo, limit_lo)), float(min(hi, limit_hi)), item.span)
        return dict(self.bounded)

    def _named(self, item: st.RobotConfig) -> SetJoints:
        """`<robot> config <name>`: the SRDF group state's coordinates of every joint of the robot."""
        name, loaded = item.robot.text, self.models.robot(item.robot)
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
        values = []
        for jid in range(1, own.njoints):
            j = own.joints[jid]
            values.append(
                (f"{name}/{own.names[jid]}", tuple(float(v) for v in ref[j.idx_q : j.idx_q + j.nq]))
            )
        return SetJoints(item.span, tuple(values))

    # -- free and locked joints ----------------------------------------------------------------------------
    def free(self, item: st.RobotConfig, block: str) -> None:
        """`<robot> free`: only the goal leaves a robot free, and it names a robot."""
        if block == "scene":
            raise CompileError(
                f"`{item.robot.text} free` belongs in the goal",
                item.span,
                f"the scene gives the start: joint values or `{item.robot.text} config <name>`",
            )
        self.models.robot(item.robot)

    def locks(self, scene, goal) -> dict[str, Lock]:
        """Prefixed joint name → the `lock` statement locking it: robot joints of one degree of freedom,
        matched by name or pattern (`lock baxter.*_finger_joint`); only the scene locks joints."""
        for item in goal:
            raise CompileError(
                "`lock` belongs in the scene",
                item.span,
                "a locked joint keeps its start value all through the task: move the line into `scene`",
            )
        out: dict[str, Lock] = {}
        for item in scene:
            for joint in self._locked(item):
                out[joint] = Lock(item.joint.text, item.span)
        return out

    def _locked(self, item: st.Locked) -> list[str]:
        name = item.joint
        robot = name.parts[0]
        self.models.robot(st.Name((robot,), part_span(name, 0)))
        prefix, joints = f"{robot}/", self.models.joints_of(robot)
        if len(name.parts) < 2:
            raise CompileError(
                f"{robot!r} is a robot, not a joint",
                name.span,
                f"write `lock {robot}.<joint>` (or a pattern: `lock {robot}.*_finger_joint`)",
            )
        pattern = ".".join(name.parts[1:])
        one_dof = [j for j in joints if self.model.joints[self.models.scene.joint_id(prefix + j)].nv == 1]
        matched = [j for j in one_dof if fnmatch.fnmatchcase(j, pattern)]
        if matched:
            return [prefix + j for j in matched]
        if pattern in joints:
            j = self.model.joints[self.models.scene.joint_id(prefix + pattern)]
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


_JOINT_KINDS = {  # the unit kind a joint takes: its joint kind, the words, the units, a bare number's unit
    "angle": ("revolute", "an angle", "deg or rad", "radians"),
    "length": ("prismatic", "a length", "m, cm or mm", "metres"),
}


def prismatic(joint) -> bool:
    kind = joint.shortname()
    return "Prismatic" in kind or kind in ("JointModelPX", "JointModelPY", "JointModelPZ")


def _limits(joint, lo: float, hi: float, value: float) -> str:
    """`lo` to `hi` with units (metres for a prismatic joint, degrees and radians for a revolute one), with
    digits enough that the limit `value` went past does not read as `value` (`180 deg` beyond 179.9998 deg)."""
    scale, unit = (1.0, "m") if prismatic(joint) else (180 / np.pi, "deg")
    near = lo if abs(value - lo) < abs(value - hi) else hi
    digits = 4
    while digits < 12 and f"{near * scale:.{digits}g}" == f"{value * scale:.{digits}g}":
        digits += 1
    text = f"{lo * scale:.{digits}g} to {hi * scale:.{digits}g} {unit}"
    return text if unit == "m" else f"{text} ({lo:.{digits}g} to {hi:.{digits}g} rad)"
