"""The parse stage: `.task` text → the syntax tree of `syntax.py` with a span for every part (`parser`), lark's
errors in plain words (`errors`)."""
