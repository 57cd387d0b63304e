"""Numerical constraints f(q) = rhs with analytic Jacobians, one kind per module behind `Constraint`
(base.py): relative pose (grasp.py), placement and level (placement.py), placement complement
(complement.py), locked joint (locked.py), centre of mass (com.py); support polygons (polygon.py), the
explicit forms that compute coordinates outright (explicit.py) and the projector (solver.py)."""
