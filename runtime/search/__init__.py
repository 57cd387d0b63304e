"""The search: what a planner is asked (problem.py) and offers (planner.py: the `Planner` protocol and
`PlanResult`), the constrained RRT (rrt.py) and its parts: the trees (roadmap.py, forest.py), extension
(extension.py), goal roots (roots.py), joining the trees (joining.py), steering, shortcuts, the transition
policy (policy.py, adaptive.py), statistics and the observer interface the planner calls (observer.py)."""
