"""Affordance files: the pydantic models of what a robot, object or environment offers (`models`), loading
and validating a file into located errors (`loader`, `validation`), HPP's SRDF tags (`srdf`), and where model
files live (`packages`)."""
