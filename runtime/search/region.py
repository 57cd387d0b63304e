"""A goal region for a resting object: where on a surface, and turned how, the goal lets it end; drawn when
goal configurations are sampled, checked by `plan verify` on the plan's last configuration."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pinocchio as pin

from ..constraints.polygon import ConvexPolygon
from ..constraints.surface import FLIP
from ..model.forest import frame_placements

REGION_TOL = 1e-4  # [m or rad] how far outside its region a verified final pose may be (projection noise)


@dataclass(frozen=True, eq=False)
class RestRegion:
    """The object whose root joint is `root` ends with its contact frame `contact` on the surface frame
    `frame` (frame ids of the composite model), its contact centre within `radius` [m] of `centre` (both
    None: anywhere inside `polygon`, the surface's, in its frame's xy plane; a radius of 0: at the centre) and
    turned by `yaw` ± `yaw_tolerance` [rad] from the surface's x axis (None: any way)."""

    object: str  # "box", for messages
    surface: str  # "shelf.top"
    root: int  # joint id
    contact: int  # frame id
    frame: int  # frame id
    polygon: ConvexPolygon
    centre: tuple[float, float] | None = None  # [m]
    radius: float | None = None  # [m]
    yaw: float | None = None  # [rad]
    yaw_tolerance: float = 0.0  # [rad] the turn may be yaw ± this

    def coordinates(self, model: pin.Model) -> slice:
        joint = model.joints[self.root]
        return slice(joint.idx_q, joint.idx_q + joint.nq)

    def draw(self, model: pin.Model, q: np.ndarray, rng: np.random.Generator) -> None:
        """Put the object of q (its root's coordinates) at a point of the region drawn uniformly, turned as
        the region says (uniformly when any way), the surface posed as q poses it."""
        x, y = self._point(rng)
        if self.yaw is None:
            yaw = float(rng.uniform(-math.pi, math.pi))
        elif self.yaw_tolerance:
            yaw = self.yaw + float(rng.uniform(-1.0, 1.0)) * self.yaw_tolerance
        else:
            yaw = self.yaw
        (surface,) = frame_placements(model, q, (self.frame,))
        target = surface * pin.SE3(pin.utils.rotate("z", yaw), np.array([x, y, 0.0]))
        contact = model.frames[self.contact].placement  # in the root joint
        q[self.coordinates(model)] = pin.SE3ToXYZQUAT(target * FLIP * contact.inverse())

    def _point(self, rng: np.random.Generator) -> tuple[float, float]:
        """(x, y) [m] drawn uniformly in the polygon, or in the disc's part inside it (the disc's centre is
        inside the polygon, so a few draws find one)."""
        v = self.polygon.vertices
        if self.centre is not None and not self.radius:
            return self.centre
        for _ in range(10_000):
            if self.centre is None:
                p = rng.uniform(v.min(axis=0), v.max(axis=0))
            else:
                r, a = self.radius * math.sqrt(rng.uniform()), rng.uniform(-math.pi, math.pi)
                p = np.array(self.centre) + r * np.array([math.cos(a), math.sin(a)])
            if self.polygon.depth(p) <= 0.0:
                return float(p[0]), float(p[1])
        return self.centre if self.centre is not None else tuple(v.mean(axis=0))

    def where(self, model: pin.Model, q: np.ndarray) -> tuple[float, float, float]:
        """(x [m], y [m], yaw [rad]) of the object's contact in the surface frame at q."""
        surface, contact = frame_placements(model, q, (self.frame, self.contact))
        m = surface.actInv(contact * FLIP)
        return (
            float(m.translation[0]),
            float(m.translation[1]),
            math.atan2(m.rotation[1, 0], m.rotation[0, 0]),
        )

    def miss(self, model: pin.Model, q: np.ndarray) -> str | None:
        """Why the object at q is outside the region (None: inside it, within REGION_TOL); that it lies on
        the surface's plane is the goal state's placement constraint, checked with the others."""
        x, y, yaw = self.where(model, q)
        here = f"{self.object} ends at ({x:.4g}, {y:.4g}) on {self.surface}"
        outside = self.polygon.distance_outside(np.array([x, y]))
        if outside > REGION_TOL:
            return f"{here}, {outside:.3g} m outside the surface"
        if self.centre is not None:
            d = math.hypot(x - self.centre[0], y - self.centre[1])
            if d > self.radius + REGION_TOL:
                centre = f"({self.centre[0]:.4g}, {self.centre[1]:.4g})"
                return f"{here}, {d:.3g} m from {centre}, beyond {self.radius:.3g} m"
        if self.yaw is not None:
            off = abs(math.remainder(yaw - self.yaw, 2 * math.pi))
            if off > self.yaw_tolerance + REGION_TOL:
                within = f" within {math.degrees(self.yaw_tolerance):.4g} deg" if self.yaw_tolerance else ""
                wanted = f"{math.degrees(self.yaw):.4g} deg{within}"
                return f"{here} turned by {math.degrees(yaw):.4g} deg, not {wanted}"
        return None
