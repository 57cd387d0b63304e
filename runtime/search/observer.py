"""The planner's observer interface: a recorder or a progress display subscribes; the default does nothing."""

from __future__ import annotations


class Observer:
    """Hooks the planner calls; every method is optional to override.

    Every node the trees get (roots, extensions, what failed joins made) is in `trees` at the next
    `on_iteration` (or in the result's trees at `on_finish`); `on_extend` tells of extensions as they come."""

    def on_start(self, problem) -> None:
        pass

    def on_extend(self, iteration: int, tree, node_index: int) -> None:
        pass

    def on_attempt(self, tree, state_name: str, transition, reached: bool, reason: str | None) -> None:
        """An extension of `tree` out of `state_name` along `transition`: whether it reached the
        transition's target, and if not why (None when unknown)."""

    def on_projection_failure(self, tree, edge, q_from) -> None:
        """The projection on `edge`'s target, started from configuration `q_from`, did not converge."""

    def on_blocked(self, tree, edge, q_from, q_to) -> None:
        """The path along `edge` from `q_from` towards `q_to` stopped short (a collision, a jump)."""

    def on_iteration(self, iteration: int, trees) -> None:
        pass

    def on_stage(self, problem) -> None:
        """A plan made of several searches (sequence.py) starts the next one, on `problem`, with new trees."""

    def on_finish(self, result) -> None:
        pass


HOOKS = ("on_start", "on_extend", "on_attempt", "on_projection_failure", "on_blocked")
HOOKS += ("on_iteration", "on_stage", "on_finish")


class Observers(Observer):
    """Several observers called in turn (each hook of Observer forwarded to every one)."""

    def __init__(self, *observers: Observer):
        self.observers = [o for o in observers if o is not None]


def _forward(name: str):
    def hook(self, *args) -> None:
        for o in self.observers:
            getattr(o, name)(*args)

    hook.__name__ = name
    return hook


for _name in HOOKS:
    setattr(Observers, _name, _forward(_name))
