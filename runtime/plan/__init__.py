"""The plan file `leafwise.plan/3`: its contract (format.py: name and version, constants, keys), the writer
(writer.py), the reader (reader.py) and the verifier that checks a plan against its task (verify*.py)."""
