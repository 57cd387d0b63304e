"""Placement complement: where on its surface an object rests, the leaf of a placement."""

from __future__ import annotations

import numpy as np

from .base import Kinematics
from .surface import SurfaceRelative


class PlacementComplement(SurfaceRelative):
    """Where on the surface the object rests: [x, y, yaw] in the surface frame (3 leaf-parameterised rows)."""

    dim = 3
    angular_rows = (2,)

    def __init__(self, name: str, object_frame: int, surface_frame: int):
        super().__init__(name, object_frame, surface_frame, leaf=True)

    @property
    def rest(self) -> tuple[int, int]:
        return self.object_frame, self.surface_frame

    def value(self, kin: Kinematics) -> np.ndarray:
        m = self._relative(kin)
        r = m.rotation
        return np.array([m.translation[0], m.translation[1], np.arctan2(r[1, 0], r[0, 0])])

    def jacobian(self, kin: Kinematics) -> np.ndarray:
        return self.value_and_jacobian(kin)[1]

    def value_and_jacobian(self, kin: Kinematics) -> tuple[np.ndarray, np.ndarray]:
        m, (dp, dx, _) = self._derivatives(kin)
        r = m.rotation
        n2 = r[0, 0] ** 2 + r[1, 0] ** 2
        dyaw = (r[0, 0] * dx[1] - r[1, 0] * dx[0]) / n2
        value = np.array([m.translation[0], m.translation[1], np.arctan2(r[1, 0], r[0, 0])])
        return value, np.vstack([dp[0], dp[1], dyaw])
