"""The Rerun recording of a planning run: the recorder (recorder.py, the planner's observer, with world.py and
shapes.py: what needs the model) and the writer process (process.py, writer.py: the only importer of
rerun, with graph_view.py, layout.py, colors.py, summary.py and messages.py: plain data and text)."""
