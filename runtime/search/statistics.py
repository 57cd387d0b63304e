"""The thesis' estimators of exploration (§7.2): N_f leaves explored, e_distri, e_foliation."""

from __future__ import annotations

import numpy as np


def exploration_stats(trees) -> dict:
    """Nodes, nodes per state, N_f, e_distri = Var(n_i / N_T), e_foliation = N_f / N_T over both trees."""
    leaves: dict = {}
    per_state: dict[str, int] = {}
    for tree in trees:
        for (state, leaf), n in tree.leaves().items():
            leaves[(state, leaf)] = leaves.get((state, leaf), 0) + n
            per_state[state] = per_state.get(state, 0) + n
    counts = np.array(list(leaves.values()), dtype=float)
    total = float(counts.sum())
    n_f = len(counts)
    return {
        "nodes": int(total),
        "nodes_per_state": per_state,
        "leaves": n_f,
        "e_distri": float(np.var(counts / total)) if total else 0.0,
        "e_foliation": n_f / total if total else 0.0,
    }
