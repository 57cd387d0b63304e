"""The scene and goal blocks, statement by statement: each kind of statement goes to its handler (joints,
rests, placements) in the order their mistakes are reported, and comes back as what it sets."""

from __future__ import annotations

from ..errors import CompileError
from ..language import GOAL, SCENE
from ..parse import syntax as st
from .catalogue import Catalogue
from .joints import Joints
from .models import Models
from .placements import base_pose, goal_pose, mobile_bases, once
from .resolved import Block, SetJoints
from .rests import Rests


def of(items, kind: type) -> list:
    """The statements of one kind, in the order written."""
    return [item for item in items if isinstance(item, kind)]


def _sets_joints(item) -> bool:
    """A joint value or a named configuration (`<robot> free` sets nothing)."""
    return isinstance(item, st.JointValue) or (isinstance(item, st.RobotConfig) and item.config is not None)


class Blocks:
    """Resolves the scene's and the goal's statements of a task whose models are `models`."""

    def __init__(self, models: Models, cat: Catalogue, text: str):
        self.text = text
        self.rests = Rests(cat, models, text)
        self.joints = Joints(models, self.rests.free, text)
        self.mobile = mobile_bases(models.scene.specs)
        self.kinds = {spec.name: spec.kind for spec in models.scene.specs}

    def scene(self, items) -> Block:
        """The start: joint values and named configurations, mobile bases, objects on their surfaces."""
        for item in of(items, st.RobotConfig):
            if item.config is None:
                self.joints.free(item, SCENE)
        sets = [self.joints.set(item) for item in items if _sets_joints(item)]
        self._set_once(sets, SCENE)
        placed = [item for item in of(items, st.Placed) if item.model.text in self.mobile]
        sets += [base_pose(item, self.mobile[item.model.text]) for item in placed]
        rests = [self.rests.rest(item) for item in of(items, st.OnSurface)]
        return Block(tuple(sets), tuple(rests))

    def goal(self, items) -> Block:
        """The goal: joint values and named configurations, then in the order written objects on surfaces,
        robots left free and mobile bases' poses."""
        sets: list[SetJoints] = [self.joints.set(item) for item in items if _sets_joints(item)]
        self._set_once(sets, GOAL)
        rests, placed = [], {}
        for item in items:
            if isinstance(item, st.OnSurface):
                rests.append(self.rests.rest(item, goal=True))
                once(placed, item.object.text, item, self.text, GOAL)
            elif isinstance(item, st.RobotConfig) and item.config is None:
                self.joints.free(item, GOAL)
            elif isinstance(item, st.Placed):
                sets.append(goal_pose(item, self.mobile, self.kinds))
                once(placed, item.model.text, item, self.text, GOAL)
        return Block(tuple(sets), tuple(rests))

    def _set_once(self, sets: list[SetJoints], block: str) -> None:
        """Each joint set by one statement of `block`: a second value is a contradiction (which would win?)."""
        first: dict[str, SetJoints] = {}
        for item in sets:
            for joint in item.joints:
                if joint in first:
                    span = first[joint].span
                    line = self.text.splitlines()[span.line - 1].strip()
                    raise CompileError(
                        f"joint {joint.replace('/', '.', 1)!r} is set twice in the {block}",
                        item.span,
                        f"it is first set at line {span.line}: `{line}`; keep one",
                    )
                first[joint] = item
