"""The model: robots, objects and environments as one pinocchio model with coal geometry (scene.py), collision
checking per set of allowed contacts (collision.py), uniform sampling (sampling.py) and what the model says
of its coordinates (coordinates.py)."""
