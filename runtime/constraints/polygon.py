"""Convex support polygons: how far a point lies outside one, with the derivative of that offset.

A resting object's contact centre must lie inside the support polygon (HPP's convex-shape contact keeps it
so too). `outside(p)` is p minus the polygon's closest point: zero inside, and outside a vector whose
derivative is the projection onto the nearest edge's normal (closest point inside an edge) or the identity
(closest point at a vertex)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from leafwise.errors import ModelError


class ConvexPolygon:
    """A convex polygon of the plane, vertices (n, 2) in either winding (at least three, not collinear)."""

    def __init__(self, vertices: Sequence[Sequence[float]]):
        v = np.asarray(vertices, dtype=float).reshape(-1, 2)
        if v.shape[0] < 3:
            raise ModelError(f"a support polygon needs at least 3 vertices, not {v.shape[0]}")
        area2 = float(np.sum(v[:, 0] * np.roll(v[:, 1], -1) - np.roll(v[:, 0], -1) * v[:, 1]))
        if abs(area2) < 1e-12:
            raise ModelError("a support polygon must enclose an area")
        self.vertices = v if area2 > 0 else v[::-1].copy()  # counter-clockwise from here on
        self.edges = np.roll(self.vertices, -1, axis=0) - self.vertices  # (n, 2)
        self.lengths2 = np.einsum("ij,ij->i", self.edges, self.edges)
        self.normals = (
            np.column_stack([self.edges[:, 1], -self.edges[:, 0]]) / np.sqrt(self.lengths2)[:, None]
        )
        self.offsets = np.einsum("ij,ij->i", self.normals, self.vertices)  # n·p <= offset inside

    def depth(self, p: np.ndarray) -> float:
        """Signed distance to the boundary through the nearest edge line: <= 0 inside (the margin kept)."""
        return float(np.max(self.normals @ p[:2] - self.offsets))

    def outside(self, p: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """(p - closest point of the polygon, its derivative (2, 2) with respect to p)."""
        p = np.asarray(p[:2], dtype=float)
        if float(np.max(self.normals @ p - self.offsets)) <= 0.0:
            return np.zeros(2), np.zeros((2, 2))
        t = np.einsum("ij,ij->i", p - self.vertices, self.edges) / self.lengths2
        t = np.clip(t, 0.0, 1.0)
        closest = self.vertices + t[:, None] * self.edges  # (n, 2) on each edge
        d2 = np.einsum("ij,ij->i", p - closest, p - closest)
        k = int(np.argmin(d2))
        offset = p - closest[k]
        if 0.0 < t[k] < 1.0:  # inside edge k: only the normal component grows
            n = self.normals[k]
            return offset, np.outer(n, n)
        return offset, np.eye(2)

    def distance_outside(self, p: np.ndarray) -> float:
        return float(np.linalg.norm(self.outside(p)[0]))
