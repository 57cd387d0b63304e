"""The transition-probability sweep (the thesis' experiment, §7.3): plans over a grid of P(H→NH) × P(NH→H)
× seeds, resumable from runs.csv, locally or on a Dask cluster, then the report and the heat maps.

```
grid.py       the runs: one RunTask per grid point and seed, its runs.csv row (the file format)
worker.py     one run, in a worker process: plan a RunTask, its row (an exception becomes the row's error)
runs_file.py  DIR/runs.csv: rows appended as runs end, read back to resume
backends.py   where runs execute: a local process pool or a Dask scheduler
cells.py      the runs of each grid point summed up (timeouts, means), the best point
config.py     a sweep's definition (SweepConfig) and whether runs.csv in its folder may be resumed
engine.py     running what runs.csv lacks: the grid, then the held-out comparison
report.py     report.md: the grid's table and verdict, the held-out comparison
plots.py      the figures as PNG heat maps (needs matplotlib)
```

The command line (`plan sweep`, leafwise.cli.sweep) parses the flags into a SweepConfig and prints; this
package never imports it.
"""
