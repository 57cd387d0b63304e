"""Shortcuts across a segment boundary: from a configuration of one segment straight to one of the next,
where the motion keeps the path constraints of both (each with its own leaf) and its end lies in the first
segment's target state; the motion joins the first segment, which then ends further along the second. The
plan stops at every boundary, so a shortcut is kept only where the two segments then take less time."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import replace

import numpy as np

from .roadmap import Segment
from .shortcut import motion_length
from .steering import Steering
from .still import held_objects, keeps, still_columns


def _both(steer: Steering, a: Segment, b: Segment):
    """The edge `a` runs along with the path constraints of both, and their rhs (None if they clash)."""
    rhs: dict[int, np.ndarray] = {}
    constraints = []
    for seg in (a, b):
        cs = steer.constraint_set(seg.edge.path_constraints)
        for c, r in zip(cs.constraints, cs.rhs_from(seg.configurations[0]), strict=True):
            if id(c) in rhs:
                if not np.allclose(rhs[id(c)], r, atol=1e-9):
                    return None, None
                continue
            rhs[id(c)] = r
            constraints.append(c)
    edge = replace(a.edge, path_constraints=tuple(constraints))
    return edge, tuple(rhs[id(c)] for c in constraints)


def _across(
    steer: Steering, a: Segment, b: Segment, rng: np.random.Generator, tries: int, more, duration
) -> tuple:
    if len(a.configurations) < 2 or len(b.configurations) < 3:
        return a, b
    edge, rhs = _both(steer, a, b)
    if edge is None:
        return a, b
    target = steer.constraint_set(a.edge.target.constraints)
    still = still_columns(
        steer, held_objects(a.edge), a.configurations
    )  # what `a` leaves alone, kept (still.py)
    took = None  # the two segments' duration [s], once a shortcut is worth timing
    for _ in range(tries):
        if not more():
            break
        qa, qb = a.configurations, b.configurations
        if len(qb) < 3:
            break
        i, j = int(rng.integers(0, len(qa) - 1)), int(rng.integers(1, len(qb) - 1))  # b keeps 2 or more
        if not target.satisfied(qb[j], target.rhs_from(qb[j])):
            continue
        piece, done = steer.path(qa[i], qb[j], edge, rhs, more)
        if done and not keeps(steer, piece, still, qa[0]):
            continue  # an object the first segment leaves alone would move
        if (
            done
            and motion_length(steer, piece) < motion_length(steer, np.vstack([qa[i:], qb[1 : j + 1]])) - 1e-9
        ):
            new_a, new_b = np.vstack([qa[:i], piece]), qb[j:]
            took = duration(qa) + duration(qb) if took is None else took
            if not more():
                break
            now = duration(new_a) + duration(new_b)
            if now < took:
                a, b, took = Segment(a.edge, new_a), Segment(b.edge, new_b), now
    return a, b


def shortcut_boundaries(
    steer: Steering,
    segments: list[Segment],
    rng: np.random.Generator,
    tries: int,
    more: Callable[[], bool],
    duration: Callable[[np.ndarray], float],
) -> list[Segment]:
    """`tries` shortcuts across each boundary, first to last (while `more()`); `duration(configurations)`:
    the time [s] a segment takes, rest to rest."""
    out = list(segments)
    for k in range(len(out) - 1):
        if out[k].edge is not out[k + 1].edge:
            out[k], out[k + 1] = _across(steer, out[k], out[k + 1], rng, tries, more, duration)
    return out
