"""Collision checking under sets of allowed contacts: a bounded pool of GeometryDatas (and broadphases), a set
selected by the pairs' margins."""

from __future__ import annotations

from collections import OrderedDict

import numpy as np
import pinocchio as pin

from ..plan.format import CONTACT_DEPTH  # [m] the plan's bound, which `plan verify` checks too
from .scene import Scene

PAIR_BUDGET = 20_000  # collision pairs held across a checker's GeometryDatas (~4.4 kB each: 90 MB at most)


class _Slot:
    """A GeometryData, the pairs (indices) it lets touch now, and its broadphase (built at its first check)."""

    def __init__(self, geom: pin.GeometryModel):
        self.gd = pin.GeometryData(geom)
        self.allowed: frozenset[int] = frozenset()
        self.manager = None


class CollisionChecker:
    """`free(q, allowed)`: no pair collides; `allowed` is a frozenset of geometry-name pairs allowed to touch
    (fingers on what they hold, an object on its support), which collide only beyond CONTACT_DEPTH: a release
    that swept the tool through a door's handle bar was a plan that touched.

    A GeometryData (with its broadphase) per allowed set, as many as PAIR_BUDGET pairs allow: a scene of a
    few hundred pairs keeps one for each set it meets; beyond, the least recently used one is turned into the
    set asked for by changing the security margins of the pairs in which the two differ (a few between a
    state and its edges). One per set grew as sets × pairs: with 100 boxes, 201 sets of 7000 pairs, 6 GB.
    The kinematics are the scene's forest's (forest.py)."""

    # The broadphase: every pair's bounding boxes tested, then the narrow phase on the overlapping ones. With
    # the 17 to 71 geometries of the scenes measured it is 1.3 to 2.5 times faster per check than the dynamic
    # AABB tree, whose refit after every configuration costs more than the pairs it prunes (2026-12-15, random
    # configurations of the seven benchmark problems and the humanoid door; the same verdict on every one).
    broadphase = pin.BroadPhaseManager_NaiveCollisionManager

    def __init__(self, scene: Scene):
        self.scene = scene
        self.model, self.geom = scene.model, scene.collision
        self.kinematics = scene.forest.data()
        self.capacity = max(1, PAIR_BUDGET // max(1, len(self.geom.collisionPairs)))
        self._slots: OrderedDict[frozenset[int], _Slot] = OrderedDict()  # by the pairs they let touch
        self._indices: dict[frozenset, frozenset[int]] = {}  # allowed set -> its pairs' indices
        self._pair_index = {}
        for k, cp in enumerate(self.geom.collisionPairs):
            a = self.geom.geometryObjects[cp.first].name
            b = self.geom.geometryObjects[cp.second].name
            self._pair_index[(a, b)] = k
            self._pair_index[(b, a)] = k
        self.checks = 0

    def _slot(self, allowed: frozenset) -> _Slot:
        indices = self._indices.get(allowed)
        if indices is None:
            found = (self._pair_index.get(pair) for pair in allowed)
            indices = self._indices[allowed] = frozenset(k for k in found if k is not None)
        slot = self._slots.get(indices)
        if slot is not None:
            self._slots.move_to_end(indices)
            return slot
        if len(self._slots) < self.capacity:
            slot = _Slot(self.geom)
        else:
            _, slot = self._slots.popitem(last=False)
        requests = slot.gd.collisionRequests
        for k in slot.allowed - indices:
            requests[k].security_margin = 0.0
        for k in indices - slot.allowed:
            requests[k].security_margin = -CONTACT_DEPTH
        slot.allowed = indices
        self._slots[indices] = slot
        return slot

    def geometry_data(self, allowed: frozenset) -> pin.GeometryData:
        """A GeometryData of `allowed`: every pair active, the allowed ones colliding only beyond CONTACT_DEPTH
        (`plan verify` checks plans with the same rule); valid until another set is asked for."""
        return self._slot(allowed).gd

    def prepare(self, allowed: frozenset) -> None:
        """Build the GeometryData and broadphase manager of `allowed` now rather than at its first check."""
        self._manager(self._slot(allowed))

    def _manager(self, slot: _Slot):
        if slot.manager is None:
            slot.manager = self.broadphase(self.model, self.geom, slot.gd)
        return slot.manager

    def _place(self, q: np.ndarray, gd: pin.GeometryData) -> None:
        self.kinematics.place_geometry(self.geom, gd, q)

    def free(self, q: np.ndarray, allowed: frozenset = frozenset()) -> bool:
        """No active pair collides at q (the broadphase skips far-apart pairs; it honours inactive pairs)."""
        self.checks += 1
        slot = self._slot(allowed)
        manager = self._manager(slot)
        self._place(q, slot.gd)
        manager.update(False)
        return not pin.computeCollisions(manager, True)

    def collisions(self, q: np.ndarray, allowed: frozenset = frozenset()) -> list[tuple[str, str, bool]]:
        """Every colliding active pair at q: (geometry names, whether the two may touch and so overlap beyond
        CONTACT_DEPTH rather than collide outright)."""
        slot = self._slot(allowed)
        gd = slot.gd
        self._place(q, gd)
        pin.computeCollisions(self.geom, gd, False)
        out = []
        for k, res in enumerate(gd.collisionResults):
            if gd.activeCollisionPairs[k] and res.isCollision():
                cp = self.geom.collisionPairs[k]
                a, b = self.geom.geometryObjects[cp.first].name, self.geom.geometryObjects[cp.second].name
                out.append((a, b, k in slot.allowed))
        return out

    def colliding_pairs(self, q: np.ndarray, allowed: frozenset = frozenset()) -> list[tuple[str, str]]:
        """Every colliding active pair by geometry names (for reports and `plan verify`)."""
        return [(a, b) for a, b, _ in self.collisions(q, allowed)]

    def placements(self, q: np.ndarray) -> pin.GeometryData:
        """A GeometryData with every geometry placed at q (its `oMg`), for distances of one's own."""
        gd = self._slot(frozenset()).gd
        self._place(q, gd)
        return gd
