"""The configure stage: a resolved task → its start and goal configurations, computed on the kinematic
model (`configurations`), and the runtime Scene built once, the moving roots' bounds given to it when it is
built (`workspace`)."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from leafwise.errors import ModelFileError
from leafwise.runtime.model.scene import Scene

from ..errors import CompileError, model_file_error
from ..resolve.resolved import ResolvedTask
from .configurations import Configurations
from .workspace import bounds


@dataclass(frozen=True, eq=False)
class Configured:
    """The runtime Scene (collision geometry, visual meshes when asked, the workspace bounds) and the task's
    start configuration and goal: a template and the coordinates (bool, (nq,)) the planner chooses."""

    scene: Scene
    q_start: np.ndarray
    goal_template: np.ndarray
    goal_free: np.ndarray


def configure(resolved: ResolvedTask, visuals: bool = True) -> Configured:
    """The configurations of `resolved` and its Scene (`visuals`: load the visual meshes, for a recording)."""
    kinematics = Scene(resolved.models, resolved.package_dirs, resolved.frames, visuals=False, geometry=False)
    c = Configurations(kinematics)
    q = pin.neutral(kinematics.model)
    c.set(q, resolved.start.sets)
    at_goal = q.copy()
    c.set(at_goal, resolved.goal.sets)
    limits = bounds(kinematics, q, at_goal, resolved.surfaces)
    for rest in resolved.start.rests:
        c.rest(q, rest)
    template = q.copy()
    touched = c.set(template, resolved.goal.sets)
    for rest in resolved.goal.rests:
        c.rest(template, rest)
    free = c.free(touched)
    c.keep_locked(free, resolved.locks, template, q, resolved.goal.sets)
    try:
        scene = Scene(resolved.models, resolved.package_dirs, resolved.frames, visuals, bounds=limits)
    except ModelFileError as err:
        raise model_file_error(err, resolved.scene_span) from err
    except (ValueError, RuntimeError) as err:
        raise CompileError(f"cannot load the scene's models: {err}", resolved.scene_span) from err
    return Configured(scene, q, template, free)
