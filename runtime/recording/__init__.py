"""The Rerun recording of a planning run (recorder.py) and its rerun-free parts: the graph view, shapes and
colours, the summary text. The only package that imports rerun, and only lazily."""
