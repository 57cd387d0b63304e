"""leafwise: manipulation tasks as a language, compiled to a constraint graph and planned by a constrained RRT."""
