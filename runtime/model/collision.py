"""Collision checking per set of allowed contacts: one GeometryData (and broadphase) per set."""

from __future__ import annotations

import numpy as np
import pinocchio as pin

from ..plan.format import CONTACT_DEPTH  # [m] the plan's bound, which `plan verify` checks too
from .scene import Scene


class CollisionChecker:
    """`free(q, allowed)`: no pair collides; `allowed` is a frozenset of geometry-name pairs allowed to touch
    (fingers on what they hold, an object on its support), which collide only beyond CONTACT_DEPTH: a release
    that swept the tool through a door's handle bar was a plan that touched."""

    # The broadphase: every pair's bounding boxes tested, then the narrow phase on the overlapping ones. With
    # the 17 to 71 geometries of the scenes measured it is 1.3 to 2.5 times faster per check than the dynamic
    # AABB tree, whose refit after every configuration costs more than the pairs it prunes (2026-12-15, random
    # configurations of the seven benchmark problems and the humanoid door; the same verdict on every one).
    broadphase = pin.BroadPhaseManager_NaiveCollisionManager

    def __init__(self, scene: Scene):
        self.scene = scene
        self.model, self.geom = scene.model, scene.collision
        self.data = self.model.createData()
        self._datas: dict[frozenset, pin.GeometryData] = {}
        self._managers: dict[frozenset, tuple] = {}  # (broadphase manager, its GeometryData) per set
        self._pair_index = {}
        for k, cp in enumerate(self.geom.collisionPairs):
            a = self.geom.geometryObjects[cp.first].name
            b = self.geom.geometryObjects[cp.second].name
            self._pair_index[(a, b)] = k
            self._pair_index[(b, a)] = k
        self.checks = 0

    def geometry_data(self, allowed: frozenset) -> pin.GeometryData:
        """The GeometryData of `allowed` (every pair active, the allowed ones colliding only beyond
        CONTACT_DEPTH), built once; `plan verify` checks plans with the same one."""
        gd = self._datas.get(allowed)
        if gd is None:
            gd = pin.GeometryData(self.geom)
            for pair in allowed:
                k = self._pair_index.get(pair)
                if k is not None:
                    gd.collisionRequests[k].security_margin = -CONTACT_DEPTH
            self._datas[allowed] = gd
        return gd

    def _manager(self, allowed: frozenset) -> tuple:
        entry = self._managers.get(allowed)
        if entry is None:
            gd = self.geometry_data(allowed)
            entry = self._managers[allowed] = (self.broadphase(self.model, self.geom, gd), gd)
        return entry

    def prepare(self, allowed: frozenset) -> None:
        """Build the GeometryData and broadphase manager of `allowed` now rather than at its first check."""
        self._manager(allowed)

    def free(self, q: np.ndarray, allowed: frozenset = frozenset()) -> bool:
        """No active pair collides at q (the broadphase skips far-apart pairs; it honours inactive pairs)."""
        self.checks += 1
        manager, gd = self._manager(allowed)
        pin.updateGeometryPlacements(self.model, self.data, self.geom, gd, q)
        manager.update(False)
        return not pin.computeCollisions(manager, True)

    def colliding_pairs(self, q: np.ndarray, allowed: frozenset = frozenset()) -> list[tuple[str, str]]:
        """Every colliding active pair by geometry names (for reports and `plan verify`)."""
        gd = self.geometry_data(allowed)
        pin.computeCollisions(self.model, self.data, self.geom, gd, q, False)
        out = []
        for k, res in enumerate(gd.collisionResults):
            if gd.activeCollisionPairs[k] and res.isCollision():
                cp = self.geom.collisionPairs[k]
                out.append(
                    (self.geom.geometryObjects[cp.first].name, self.geom.geometryObjects[cp.second].name)
                )
        return out
