"""The planner's observer interface: a recorder or a progress display subscribes; the default does nothing."""

from __future__ import annotations


class Observer:
    """Hooks the planner calls; every method is optional to override."""

    def on_start(self, problem) -> None:
        pass

    def on_extend(self, iteration: int, tree, node_index: int) -> None:
        pass

    def on_iteration(self, iteration: int, trees) -> None:
        pass

    def on_finish(self, result) -> None:
        pass


class Observers(Observer):
    """Several observers called in turn."""

    def __init__(self, *observers: Observer):
        self.observers = [o for o in observers if o is not None]

    def on_start(self, problem) -> None:
        for o in self.observers:
            o.on_start(problem)

    def on_extend(self, iteration: int, tree, node_index: int) -> None:
        for o in self.observers:
            o.on_extend(iteration, tree, node_index)

    def on_iteration(self, iteration: int, trees) -> None:
        for o in self.observers:
            o.on_iteration(iteration, trees)

    def on_finish(self, result) -> None:
        for o in self.observers:
            o.on_finish(result)
