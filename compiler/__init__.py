"""Compiler: parse .task files, validate affordances, resolve names, build the constraint graph and its projectors."""
