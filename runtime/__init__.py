"""Runtime: the machine the compiler targets.

- `model/`: the composite scene, collision checking, sampling and what the model says of its coordinates;
- `constraints/`: one constraint kind per module behind `Constraint`, explicit forms and the projector;
- `graph.py`: the constraint graph the compiler emits (states, edges, transitions);
- `search/`: the `Planner` protocol, the constrained RRT and its parts, the problem it is given;
- `plan/`: the plan file format `leafwise.plan/3`: its contract, writer, reader and verifier;
- `recording/`: the Rerun recorder (the only package importing rerun, lazily);
- `atomic.py`: the one atomic file write.
"""
