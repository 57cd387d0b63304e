"""Runtime: composite model, constraints and solver, constraint graph, constrained RRT, plan file, recorder."""
