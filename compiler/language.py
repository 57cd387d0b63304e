"""What the task language names, each declared once: the blocks of a file, the kinds of edge, the planner
settings (a table over the runtime's `PlannerSettings`) and the units numbers take. The parser, the syntax
errors, the graph builder, the settings conversion and the hints all read these tables."""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

from leafwise.runtime.search.problem import PlannerSettings

MAX_STATEMENTS = 1000  # in one block; the examples' largest has 40
# models a task imports (instances `as` included); the examples' largest has 6, the benchmarks' 11. Measured
# (`plan check` of a UR5, a table and N boxes, peak memory): N = 100, 188 MB, 3.6 s; 200, 353 MB, 8.8 s; `plan`
# of them 505 MB and 480 MB. Until the composite model's pinocchio Data went (runtime/model/forest.py), memory
# grew as nv³: N = 40 took 2 GB, 100 took 15 GB
MAX_MODELS = 200
MAX_LENGTH = 1e4  # [m] positions and lengths of a task or an affordance file: metres across, never kilometres
LENGTH_UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
ANGLE_UNITS = {"rad": 1.0, "deg": math.pi / 180.0}
TIME_UNITS = {"s": 1.0, "ms": 0.001, "min": 60.0}
JOINT_UNITS = {**ANGLE_UNITS, **LENGTH_UNITS}  # revolute joints in rad, prismatic ones in m

# The keywords that open a block (in the grammar's order), each with the `TaskFile` field of its statements.
BLOCKS = {
    "scene": "scene",
    "goal": "goal",
    "grasps": "rules",
    "placements": "placements",
    "probabilities": "probabilities",
    "planner": "settings",
    "motion": "motions",
}
SCENE, GOAL, GRASPS, PLACEMENTS, PROBABILITIES, PLANNER, MOTION = BLOCKS
MAX_TILT = 90.0  # [deg] `keep <object> upright within a`: a tilt below this (beyond it is no longer upright)

# The kinds of edge a `probabilities` block may weigh: loops without and with a grasp, grasp and release chains.
EDGE_KINDS = ("transit", "transfer", "grasp", "release")
TRANSIT, TRANSFER, GRASP, RELEASE = EDGE_KINDS


@dataclass(frozen=True)
class PlannerSetting:
    """A `planner { ... }` setting: the key written, the `PlannerSettings` field it sets (its type, int, float
    or bool, is the field's), the units it takes (None: a bare number), whether 0 is refused, an example and
    what the example does."""

    key: str
    field: str
    units: dict[str, float] | None
    positive: bool
    example: str
    note: str
    bounds: tuple[float, float] | None = None  # the values allowed, both ends included (None: any)
    why: str = ""  # why the bounds, for the hint

    @property
    def type(self) -> type:
        return type(getattr(PlannerSettings(), self.field))

    @property
    def whole(self) -> bool:
        """An int or a bool field takes whole numbers only."""
        return self.type in (int, bool)


# The settings a `planner` block may write, by key: the parser checks a value against its entry, the
# settings conversion below writes it into `PlannerSettings`, hints list the keys and show the examples.
SETTINGS = {
    s.key: s
    for s in (
        PlannerSetting("seed", "seed", None, False, "seed 3", "draws other samples"),
        PlannerSetting("time_limit", "time_limit", TIME_UNITS, True, "time_limit 30 s", "stops the search"),
        PlannerSetting("iterations", "max_iterations", None, True, "iterations 5000", "stops the search"),
        PlannerSetting(
            "step",
            "step",
            None,
            True,
            "step 0.3",
            "is the longest extension inside a leaf",
            (1e-3, 100.0),
            "a step below 1 mm would take millions of extensions to cross a leaf",
        ),
        PlannerSetting("adaptive", "adaptive", None, False, "adaptive 1", "learns the probabilities"),
        PlannerSetting("sequence", "sequence", None, False, "sequence 0", "plans every object at once"),
        PlannerSetting(
            "max_acceleration",
            "max_acceleration",
            None,
            True,
            "max_acceleration 1.5",
            "limits every joint [/s²]",
            (1e-3, 1e4),
            "every joint's acceleration limit, in rad/s² or m/s²: below 0.001 the time parameterisation "
            "(TOPP-RA) fails numerically, above 10000 no actuator follows",
        ),
    )
}


def planner_settings(written) -> PlannerSettings:
    """The `PlannerSettings` of a `planner` block's statements (`syntax.Setting`s, checked by the parser)."""
    settings = PlannerSettings()
    for s in written:
        setting = SETTINGS[s.key.text]
        settings = replace(settings, **{setting.field: setting.type(s.value.value)})
    return settings
