"""Transition probabilities: the weights a task writes (by transition name, else by edge kind, else 1),
normalised over the transitions out of each main state."""

from __future__ import annotations

from itertools import chain

from ..errors import CompileError, names_hint
from .data import TransitionSpec
from .spec import GraphSpec


def transitions(chains: dict[str, list], spec: GraphSpec) -> dict[str, tuple[TransitionSpec, ...]]:
    """Per state, its `chains` (edge indices, name, kind) with their probabilities; a weight naming no
    transition, or a state whose transitions all weigh 0, is a mistake of the task."""
    names = [name for _, name, _ in chain.from_iterable(chains.values())]
    for name, w in spec.edge_weights.items():
        if name not in names:
            raise CompileError(f"no edge is named {name!r}", w.span, names_hint("edge", name, names))
    out = {}
    for state, ts in chains.items():
        weights = [_weight(spec, name, kind) for _, name, kind in ts]
        total = sum(value for value, _ in weights)
        if total <= 0:  # every weight was written: point at the last statement, the one that zeroed it
            span = max(
                (s for _, s in weights if s is not None), key=lambda s: (s.line, s.column), default=None
            )
            listed = ", ".join(f'"{name}" ({kind})' for _, name, kind in ts)
            raise CompileError(
                f"every transition out of state {state!r} has probability 0",
                span,
                f"its transitions are: {listed}; give one a probability above 0",
            )
        out[state] = tuple(
            TransitionSpec(name, kind, tuple(edges), value / total)
            for (edges, name, kind), (value, _) in zip(ts, weights, strict=True)
        )
    return out


def _weight(spec: GraphSpec, name: str, kind: str) -> tuple[float, object]:
    """A transition's probability weight and the span of the statement that set it (None: default)."""
    w = spec.edge_weights.get(name) or spec.kind_weights.get(kind)
    return (w.value, w.span) if w is not None else (1.0, None)
