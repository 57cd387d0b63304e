"""Robot-wide constraints of the affordance files (a humanoid's balance) with their frames found in the
models; the project stage reads their values at the start."""

from __future__ import annotations

from ..affordances.models import Robot
from .models import Models
from .resolved import RobotWide


def robot_wide(models: Models) -> tuple[RobotWide, ...]:
    """One entry per `constraints:` entry of every robot, in file order."""
    out = []
    for robot, item in models.loaded.items():
        if not isinstance(item.affordance, Robot):
            continue
        for i, c in enumerate(item.affordance.constraints):
            ref = models.frame(robot, c.relative_to, ("constraints", i, "relative_to"))
            frame = models.frame(robot, c.frame, ("constraints", i, "frame")) if c.type == "pose" else None
            root = f"{robot}/{models.joints_of(robot)[0]}" if c.type == "com" else None
            out.append(RobotWide(f"{robot}.{c.name}", c.type, frame, ref, tuple(c.rows), c.mask(), root))
    return tuple(out)
