"""The files a compiled task read (the spec, its affordance files, their URDFs and SRDFs, the collision meshes),
and the check, made once the task compiles and before any planning, that no output would be written over one."""

from __future__ import annotations

import os
from pathlib import Path

from leafwise.errors import UsageError


def task_inputs(compiled) -> dict[Path, str]:
    """Every file `compiled` was made from, resolved, with what it is to the task (for a message)."""
    spec = Path(compiled.task.path)
    inputs = {spec.resolve(): "the spec"}
    for imp in compiled.task.imports:
        inputs.setdefault((spec.parent / imp.path).resolve(), f"imported by {spec.name}")
    for model in compiled.resolved.models:
        inputs.setdefault(Path(model.urdf).resolve(), f"the URDF of {model.name}")
        if model.srdf:
            inputs.setdefault(Path(model.srdf).resolve(), f"the SRDF of {model.name}")
    for geometry in compiled.problem.scene.collision.geometryObjects:
        mesh = Path(geometry.meshPath)  # a primitive's is its kind ('BOX'), no file
        if mesh.is_absolute() and mesh.is_file():
            inputs.setdefault(mesh.resolve(), f"a collision mesh of {geometry.name}")
    return inputs


def plan_inputs(data: dict) -> dict[Path, str]:
    """The task's files a plan file names (its task, its models' URDFs and SRDFs), for `plan export`, which
    compiles nothing; what is not a path is left out (the plan's own checks say what is wrong with it)."""
    inputs: dict[Path, str] = {}
    for key in ("task_file", "task"):
        if isinstance(data.get(key), str) and data[key]:
            inputs.setdefault(Path(data[key]).resolve(), "the plan's task")
    scene = data.get("scene")
    models = scene.get("models") if isinstance(scene, dict) else None
    for model in models if isinstance(models, list) else []:
        if not isinstance(model, dict):
            continue
        for kind in ("urdf", "srdf"):
            if isinstance(model.get(kind), str) and model[kind]:
                inputs.setdefault(Path(model[kind]).resolve(), f"the {kind.upper()} of {model.get('name')}")
    return inputs


def not_inputs(inputs: dict[Path, str], outputs: list[tuple[str, Path | None]]) -> None:
    """A UsageError when an output (flag, path; None: that output is off) is a file the task read: writing
    it would overwrite the task's own input. Compared by resolved path and, for a file that exists, by
    identity (a hard link)."""
    identities = {i: p for p in inputs if (i := _identity(p)) is not None}
    for flag, path in outputs:
        if path is None:
            continue
        found = path.resolve()
        if found not in inputs:
            found = identities.get(_identity(path))
        if found is None:
            continue
        raise UsageError(
            f"{flag} {path} is a file the task reads ({inputs[found]}): writing it would overwrite it",
            None,
            f"give {flag} a path of its own, none of the task's files",
        )


def _identity(path: Path) -> tuple[int, int] | None:
    try:
        st = os.stat(path)
    except OSError:
        return None
    return st.st_dev, st.st_ino


def not_among_inputs(inputs: dict[Path, str], flag: str, folder: Path) -> None:
    """A UsageError when the output `folder` (a sweep's: runs.csv, report.md, the plots) directly holds a
    file the task read: its files would go among the task's (`--out specs`)."""
    folder = folder.resolve()
    for path, what in inputs.items():
        if path.parent == folder:
            raise UsageError(
                f"{flag} {folder} is a folder of the task's own files ({path.name}, {what}): "
                "the sweep's runs.csv, report.md and plots would go among them",
                None,
                f"give {flag} a folder of its own, e.g. {flag} {folder / 'sweep'}",
            )
