"""`<object> on <model>.<surface> at (x, y) [yaw a]` statements: each free-flying object rests on a surface
in the scene (once), on surfaces that may carry it (an environment's, or another free-flying object's face
but the one that object rests with: a block on a block's top), at a point inside the surface's polygon."""

from __future__ import annotations

from ..affordances.models import Object
from ..errors import CompileError, Span, names_hint, written
from ..language import GOAL, SCENE
from ..parse import syntax as st
from .catalogue import Catalogue
from .models import Models
from .placements import free_flying, once, resting_surfaces
from .resolved import Rest, Surface


class Rests:
    """Resolves the `on` statements against the catalogue's surfaces and the models' objects."""

    def __init__(self, cat: Catalogue, models: Models, text: str):
        self.cat, self.models, self.text = cat, models, text
        self.objects = [n for n, item in cat.loaded.items() if isinstance(item.affordance, Object)]
        self.free = [n for n in self.objects if free_flying(cat.loaded, n)]
        self.resting: dict[str, tuple[str, ...]] = {}  # free-flying object -> its surfaces, see `surfaces`

    def surfaces(self, scene: list[st.OnSurface], goal: list[st.OnSurface], scene_span: Span | None) -> None:
        """Where each free-flying object may rest: the scene's surface (one statement per object), then the
        goal's; an object that rests nowhere in the scene, or has no face to rest on, is a mistake."""
        rests: dict[str, st.OnSurface] = {}
        for item in scene:
            once(rests, item.object.text, item, self.text)
        for name in self.free:
            if name not in rests:
                raise CompileError(
                    f"object {name!r} must rest on a surface in the scene",
                    scene_span,
                    f"write `{name} on <environment>.<surface> at (x, y)`",
                )
            if self.contact(name) is None:
                raise CompileError(
                    f"object {name!r} has no contact surface to rest on",
                    rests[name].span,
                    f"add a `contacts:` polygon to {self.cat.loaded[name].path.name}",
                )
            names = [rests[name].surface] + [g.surface for g in goal if g.object.text == name]
            found: dict[str, Surface] = {}
            for n in names:
                found.setdefault(n.text, self._surface(n, name))
            self.resting[name] = tuple(found)

    def check_stacks(self, scene: list[st.OnSurface], goal: list[st.OnSurface], held: set[str]) -> None:
        """In the scene and at the goal, an object resting on another one rests on a chain of resting
        objects that ends on an environment or an articulated object: not in a loop, not on a held one."""
        start = {item.object.text: item for item in scene}
        final = {n: i for n, i in {**start, **{i.object.text: i for i in goal}}.items() if n not in held}
        for block, items in ((SCENE, start), (GOAL, final)):
            for name, item in items.items():
                seen, below = [name], item
                while (owner := self.cat.surfaces[below.surface.text].owner) in self.free:
                    if owner not in items:
                        raise CompileError(
                            f"{name!r} rests on {item.surface.text}, but the goal holds {owner!r}",
                            item.span,
                            f"say where {name} ends: `{name} on <surface> at (x, y)` in the goal",
                        )
                    if owner in seen:
                        loop = " on ".join([*seen, owner])
                        raise CompileError(
                            f"the {block} stacks objects in a loop: {loop}",
                            item.span,
                            "put the lowest object on an environment's surface",
                        )
                    seen.append(owner)
                    below = items[owner]

    def carriers(self) -> dict[str, list[str]]:
        """The surfaces that could carry each free-flying object: those of models that are not free-flying."""
        return {name: resting_surfaces(self.cat.loaded, name) for name in self.free}

    def contact(self, name: str) -> Surface | None:
        """The object's face that rests on a surface: its first contact surface."""
        return next((s for s in self.cat.surfaces.values() if s.owner == name), None)

    def _surface(self, name: st.Name, obj: str) -> Surface:
        """The surface `name` that the free-flying object `obj` rests on: not its own, not another object's."""
        found = self.cat.surfaces.get(name.text)
        allowed = names_hint(
            "surface", name.text, resting_surfaces(self.cat.loaded, obj) or self.cat.surfaces
        )
        if found is None:
            raise CompileError(f"unknown surface {name.text!r}", name.span, allowed)
        if found.owner == obj:
            raise CompileError(f"{obj!r} cannot rest on its own surface {name.text!r}", name.span, allowed)
        if name.text not in resting_surfaces(self.cat.loaded, obj):  # a free-flying object's resting face
            raise CompileError(
                f"{name.text!r} is the face {found.owner!r} rests on: nothing can rest on it",
                name.span,
                allowed,
            )
        return found

    def rest(self, item: st.OnSurface, goal: bool = False) -> Rest:
        """The object's root put so its contact face lies on the surface at (x, y, yaw); in a `goal`, the
        region it may end in (a spot in the scene)."""
        name = self.free_object(item.object)
        surface = self.cat.surfaces[item.surface.text]  # checked by `surfaces`, which saw every statement
        if not goal and item.region is not None:
            self._scene_region(item)
        if item.x is not None:
            self._check_inside(surface, item)
        yaw = item.yaw.value if item.yaw else 0.0
        x, y = (item.x.value, item.y.value) if item.x is not None else (0.0, 0.0)
        root, contact = f"{name}/root_joint", self.contact(name).frame
        radius = item.within.value if item.within is not None else 0.0
        anywhere, any_yaw = item.x is None, item.any_yaw is not None
        tolerance = item.yaw_within.value if item.yaw_within is not None else 0.0
        frames = (root, contact, surface.frame)
        return Rest(name, surface.name, *frames, x, y, yaw, radius, anywhere, any_yaw, tolerance)

    def _scene_region(self, item: st.OnSurface) -> None:
        """The scene puts each object at one spot: a region (`within`, no `at`, `yaw any`, `yaw a within t`)
        is for the goal."""
        example = f"`{item.object.text} on {item.surface.text} at (x, y) [yaw a]`"
        if item.x is None:
            raise CompileError(
                f"the scene must say where {item.object.text!r} rests on {item.surface.text}",
                item.span,
                f"write {example}; a goal may leave out `at` (anywhere on the surface)",
            )
        what = "`within`" if item.within is not None else "`yaw any`" if item.any_yaw else "a yaw tolerance"
        raise CompileError(
            f"{what} makes a region: the scene puts {item.object.text!r} at one spot",
            item.region,
            f"write {example} in the scene; regions are for the goal",
        )

    def free_object(self, name: st.Name) -> str:
        """The free-flying object `name` names, or the located error that says what it is instead."""
        if name.text in self.free:
            return name.text
        movable = names_hint("free-flying object", name.text, self.free)
        if name.text not in self.cat.loaded:
            raise CompileError(f"unknown object {name.text!r}", name.span, movable)
        joints = self.models.joints_of(name.text) if name.text in self.objects else []
        if joints:
            example = f"{name.text}.{joints[0]}"
            raise CompileError(
                f"{name.text!r} is articulated (fixed to the world): it does not rest on a surface",
                name.span,
                f"set its joints instead, e.g. `{example} = 0`" + (f"; {movable}" if self.free else ""),
            )
        raise CompileError(f"{name.text!r} is not a free-flying object", name.span, movable)

    def _check_inside(self, surface: Surface, item: st.OnSurface) -> None:
        """(x, y) lies in the surface's convex polygon (its frame's xy plane)."""
        if _inside(surface.polygon, item.x.value, item.y.value):
            return
        xs, ys = [v[0] for v in surface.polygon], [v[1] for v in surface.polygon]
        raise CompileError(
            f"({written(self.text, item.x.span)}, {written(self.text, item.y.span)}) is outside {surface.name}",
            _tuple_span(self.text, item.x.span, item.y.span),
            f"{surface.name} spans x from {min(xs):.3g} to {max(xs):.3g} m and y from {min(ys):.3g} "
            f"to {max(ys):.3g} m, measured from its centre",
        )


def _tuple_span(text: str, first: Span, last: Span) -> Span:
    """From the `(` before `first` to the `)` after `last` when both are on its line."""
    if last.line != first.line or last.end_column is None:
        return first
    line = text.splitlines()[first.line - 1]
    start = line.rfind("(", 0, first.column - 1) + 1 or first.column  # 1-based column of `(`
    close = line.find(")", last.end_column - 1)
    return Span(first.path, first.line, start, first.line, close + 2 if close >= 0 else last.end_column)


def _inside(polygon, x: float, y: float, tol: float = 1e-9) -> bool:
    """(x, y) in the convex `polygon` (either orientation), its edges included."""
    crosses = [
        (bx - ax) * (y - ay) - (by - ay) * (x - ax)
        for (ax, ay), (bx, by) in zip(polygon, polygon[1:] + polygon[:1], strict=True)
    ]
    return all(c >= -tol for c in crosses) or all(c <= tol for c in crosses)
