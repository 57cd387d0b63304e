"""The recording's colours, stable across runs and machines (light: the writer process imports it)."""

from __future__ import annotations

import colorsys
import hashlib

TREE_VALUE = (0.85, 0.5)  # HSV value: the goal tree is drawn darker than the start tree


def hashed_color(
    key: str, value: float = 0.85, saturation: float = 0.75, hues: tuple[float, float] = (0.0, 1.0)
) -> tuple[int, int, int]:
    """A colour that depends only on `key` (stable across runs and machines), its hue within `hues`."""
    fraction = int.from_bytes(hashlib.sha1(key.encode("utf-8")).digest()[:4], "big") / 2**32
    hue = hues[0] + (hues[1] - hues[0]) * fraction
    return tuple(int(255 * c) for c in colorsys.hsv_to_rgb(hue, saturation, value))


def leaf_color(state: str, leaf, tree_index: int) -> tuple[int, int, int]:
    """The colour of a tree node: one per (state, leaf), darker in the goal tree, never red (the colour
    of failures)."""
    return hashed_color(f"{state}|{leaf!r}", TREE_VALUE[tree_index], hues=(0.1, 0.85))
