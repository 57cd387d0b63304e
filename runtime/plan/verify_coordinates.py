"""Coordinates of a plan: limits and unit norms per configuration, the DENSITY between consecutive ones, the
joins between segments, the joints the task locks."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..model.coordinates import unit_ranges
from ..search.problem import Problem
from .format import CONTINUITY_TOL, DENSITY, JOIN_TOL, LIMIT_TOL, LOCKED_TOL, NORM_TOL
from .verify_report import Problems


def finite(q: np.ndarray) -> bool:
    return bool(np.all(np.isfinite(q)))


class CoordinateChecks:
    """Checks of configurations against the model's coordinates, joint by joint."""

    def __init__(self, problem: Problem, problems: Problems):
        self.problems = problems
        scene = problem.scene
        self.model = scene.model
        self.units = unit_ranges(self.model)
        self.v_joint = [""] * self.model.nv  # tangent index -> joint name
        self.q_joint = [""] * self.model.nq  # configuration index -> joint name
        for name, idx_q, nq, idx_v in scene.joints():
            nv = self.model.joints[self.model.getJointId(name)].nv
            self.v_joint[idx_v : idx_v + nv] = [name] * nv
            self.q_joint[idx_q : idx_q + nq] = [name] * nq
        # (name, configuration slice, value) of the joints the task locks, at their start values
        self.locked = [
            (self.q_joint[where.start], where, problem.q_start[where].copy())
            for where in problem.graph.locked_coordinates()
        ]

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
        if d[r] > DENSITY + CONTINUITY_TOL:
            self.problems.add(
                "continuity",
                f"{at}: joint {self.v_joint[r]!r} moves {float(d[r]):.4f} from the "
                f"previous configuration (at most {DENSITY})",
            )

    def join(self, i: int, q_end: np.ndarray, q_start: np.ndarray) -> None:
        if not (finite(q_end) and finite(q_start)):
            return
        d = np.abs(pin.difference(self.model, q_end, q_start))
        if float(d.max()) > JOIN_TOL:
            r = int(np.argmax(d))
            self.problems.add(
                "continuity",
                f"segment {i} starts {float(d[r]):.3g} away from where segment "
                f"{i - 1} ends (joint {self.v_joint[r]!r})",
            )
