"""The contract of the plan file `leafwise.plan/3`: its name and version, the constants a plan keeps and
`plan verify` checks (the writer, the planner's steering and collision checks, the verifier and bench read
them here), the keys and their types, and the format check a reader makes.

Beyond DESIGN's keys, each segment carries `allowed_contacts`: the sorted [geometry_a, geometry_b] pairs
its edge lets touch (fingers on the held object, an object on its table); `rests`, the objects resting
along it and their supports; a joint the task locks has `locked` (its coordinates, kept all along).
Version 2 adds `task_file` (the task's absolute path, which `plan verify` compiles to check the plan
against), `start` (the task's start configuration) and `goal` (its state, configuration template and the
coordinates left free). Version 3 adds the timing (runtime/timing.py): each segment's `times` (k,) [s]
from the plan's start and tangent `velocities` (k, nv) [rad/s or m/s, pinocchio's local convention for
free-flyer and planar joints], the plan stopping at every segment boundary; each joint's `nv` and `model`
(the model it belongs to, for `plan export`'s per-robot trajectories); the stat `execution_time_s`.
Version 2 files are read and verified without timing checks; version 1 files are refused with a message
saying to plan again.
"""

from __future__ import annotations

from typing import TypedDict

from typing_extensions import NotRequired

from leafwise.errors import PlanFileError

NAME = "leafwise.plan"
VERSION = 3
FORMAT = f"{NAME}/{VERSION}"
READ_FORMATS = (FORMAT, "leafwise.plan/2")  # what the reader and `plan verify` take (/2: no timing)
OLD_FORMATS = ("leafwise.plan/1",)
HINT = "give a plan file written by `plan SPEC`"

# -- what a plan keeps ---------------------------------------------------------------------------------------
DENSITY = 0.05  # [rad or m] largest joint motion between consecutive configurations of a segment
CONTACT_DEPTH = 1e-3  # [m] how deep two geometries allowed to touch (fingers and what they hold, an object
#                       and its support) may overlap; geometries not allowed to touch may not overlap at all

# -- what `plan verify` tolerates ----------------------------------------------------------------------------
START_TOL = 1e-6  # [rad or m] the first configuration's distance to the task's start
GOAL_TOL = 1e-4  # [rad or m] the last configuration's distance to what the goal sets
CONSTRAINT_TOL = 1e-4  # [m or rad] a state's or a path's constraint rows (the projector reaches 1e-5)
LIMIT_TOL = 1e-6  # [rad or m] beyond a joint limit
NORM_TOL = 1e-6  # on |quaternion| - 1 (and |(cos, sin)| - 1)
CONTINUITY_TOL = 1e-9  # [rad or m] on top of DENSITY between consecutive configurations
JOIN_TOL = 1e-6  # [rad or m] between the last configuration of a segment and the first of the next
STILL_TOL = 1e-6  # [rad or m] motion of an object nobody holds (tangent space: q and -q are equal)
GRASP_TOL = 1e-3  # on log6 of the gripper-handle error, per unmasked row [m or rad]
LOCKED_TOL = 1e-6  # [rad or m] a locked joint's drift from its start value
REST_TOL = 1e-4  # [m or rad] a resting object's height above its support, tilt, distance outside the polygon
TIME_TOL = 1e-9  # [s] between the last time of a segment and the first of the next; on the first time's 0
RATE_TOL = 1e-6  # relative: a finite-difference velocity or acceleration beyond its limit (timing.py)

# -- the keys ------------------------------------------------------------------------------------------------
STATS_FIRST = ("planning_time_s", "iterations", "nodes", "leaves", "e_distri", "e_foliation")
TIME_STATS = (
    "planning_time_s",
    "total_time_s",
    "optimize_time_s",
)  # the only values that differ between identical runs


class SceneKeys(TypedDict):
    models: list[dict]  # ModelSpec.to_json() of every model, in the scene's order
    package_dirs: list[str]


class JointKeys(TypedDict, total=False):
    name: str
    nq: int
    nv: int  # its velocity coordinates (version 3)
    model: str | None  # the model it belongs to (version 3)
    locked: list[float]  # a joint the task locks: its coordinates, kept all along


class GoalKeys(TypedDict):
    state: str
    configuration: list[float]  # (nq,) the goal's template
    free: list[bool]  # (nq,) the coordinates the goal leaves free


class RestKeys(TypedDict):
    object: str
    support_frame: str  # the URDF frame the object keeps its pose relative to


# what the task's graph says of a motion along one edge: a segment's keys but its configurations ("from" and
# "to" are Python keywords, hence the functional form)
EdgeKeys = TypedDict(
    "EdgeKeys",
    {
        "edge": str,
        "state": str,  # the main state whose constraints hold along the motion
        "from": str,  # the edge's source state
        "to": str,  # its target state
        "grasps": list[dict],  # Grasp.to_json() of the grasps that hold along the motion
        "allowed_contacts": list[list[str]],  # sorted [geometry_a, geometry_b] pairs allowed to touch
        "rests": list[RestKeys],  # sorted by object
    },
)


class SegmentKeys(EdgeKeys, total=False):
    configurations: list[list[float]]  # (k, nq)
    times: list[float]  # (k,) [s] from the plan's start (version 3)
    velocities: list[list[float]]  # (k, nv) [rad/s or m/s] (version 3)


class PlanKeys(TypedDict):
    format: str  # FORMAT
    task: str  # the task's path as given
    task_sha256: str
    seed: int
    solved: bool
    stats: dict  # STATS_FIRST in that order, then the planner's others sorted by name
    task_file: str  # the task's absolute path
    scene: SceneKeys
    joints: list[JointKeys]  # in configuration order
    start: list[float]  # (nq,)
    goal: GoalKeys
    segments: list[SegmentKeys]
    diagnosis: NotRequired[dict]  # unsolved plans only: why (runtime/search/diagnosis.py)


def check_format(data, where: str) -> None:
    """PlanFileError unless `data` is a `leafwise.plan/3` or `/2` plan (an older version says to plan
    again)."""
    found = data.get("format") if isinstance(data, dict) else type(data).__name__
    if found in OLD_FORMATS:
        raise PlanFileError(
            f"{where}: format {found!r} is from before {FORMAT!r}, which carries the task's start and "
            "goal for `plan verify`: plan the task again",
            None,
            "plan the task again: `plan SPEC.task` writes the current format",
        )
    if found not in READ_FORMATS:
        raise PlanFileError(f"{where}: format is {found!r}, expected {FORMAT!r}", None, HINT)
