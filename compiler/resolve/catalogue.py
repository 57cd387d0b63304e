"""What the imports offer, by full name (`ur5.gripper`, `box.top`, `table.top`): grippers, handles, and
contact surfaces with their polygons in their own frame."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from leafwise.runtime.model.scene import pose_to_se3

from ..affordances.loader import LoadedAffordance
from ..affordances.models import ContactSurface
from ..errors import Span
from .imports import frame_name
from .resolved import Surface


@dataclass(frozen=True)
class Catalogue:
    """The imported files by model name, each gripper's robot, each handle's object, each surface."""

    loaded: dict[str, LoadedAffordance]
    grippers: dict[str, str]
    handles: dict[str, str]
    surfaces: dict[str, Surface]
    approaches: dict[str, Span]  # handle -> where its `approach` is written (its file's start for an SRDF's)


def flat_polygon(contact: ContactSurface) -> tuple[tuple[float, float], ...]:
    """The vertices of a contact polygon in its surface frame's xy plane [m]."""
    frame = pose_to_se3(contact.frame())
    return tuple(tuple(frame.actInv(np.array(v))[:2]) for v in contact.polygon)


def catalogue(loaded: dict[str, LoadedAffordance]) -> Catalogue:
    grippers, handles, surfaces, approaches = {}, {}, {}, {}
    for name, item in loaded.items():
        a = item.affordance
        grippers.update({f"{name}.{g.name}": name for g in getattr(a, "grippers", ())})
        handles.update({f"{name}.{h.name}": name for h in getattr(a, "handles", ())})
        for k, h in enumerate(getattr(a, "handles", ())):
            approaches[f"{name}.{h.name}"] = item.span("handles", k, "approach")
        for k, c in enumerate(a.contacts):
            link, frame = f"{name}/{c.link}", frame_name(name, "contact", c.name)
            span, polygon = item.span("contacts", k, "link"), item.span("contacts", k, "polygon")
            surfaces[f"{name}.{c.name}"] = Surface(
                f"{name}.{c.name}", name, link, frame, flat_polygon(c), span, polygon
            )
    return Catalogue(loaded, grippers, handles, surfaces, approaches)
