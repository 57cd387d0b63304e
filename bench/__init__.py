"""Benchmark of the `plan` CLI: every spec for N seeds, one process per run, tables, CSV and an OMPL log."""
