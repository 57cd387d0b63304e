"""The `plan` command-line driver."""
