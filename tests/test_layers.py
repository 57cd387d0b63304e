"""The layering rules, read from the source: errors below everything, runtime below the compiler, the
compiler below the sweep engine, all of them below the command line (the runtime is the machine the
compiler targets; it never imports it; the sweep never imports the command line that drives it); and no
import cycle among the command line's modules (main.py dispatches, the subcommands never import it)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = {
    "grammar": "leafwise.grammar",
    "compiler": "leafwise.compiler",
    "runtime": "leafwise.runtime",
    "sweep": "leafwise.sweep",
    "cli": "leafwise.cli",
}
# what each layer may import of leafwise (besides itself)
ALLOWED = {
    "leafwise.errors": set(),
    "leafwise.grammar": {"leafwise.errors"},
    "leafwise.runtime": {"leafwise.errors"},
    "leafwise.compiler": {"leafwise.errors", "leafwise.grammar", "leafwise.runtime"},
    "leafwise.api": {
        "leafwise.errors",
        "leafwise.grammar",
        "leafwise.runtime",
        "leafwise.compiler",
        "leafwise.__init__",
    },
    "leafwise.sweep": {"leafwise.errors", "leafwise.runtime", "leafwise.compiler", "leafwise.api"},
    "leafwise.cli": {
        "leafwise.errors",
        "leafwise.grammar",
        "leafwise.runtime",
        "leafwise.compiler",
        "leafwise.api",
        "leafwise.sweep",
    },
    "leafwise.__init__": {"leafwise.errors", "leafwise.api"},  # the API's names, loaded on first use
}


def _modules():
    """(the package a module is in, its path) for every module of the library."""
    for name in ("errors", "api", "__init__"):
        yield "leafwise", ROOT / "leafwise" / f"{name}.py"
    for folder, package in PACKAGE.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            yield ".".join([package, *path.relative_to(ROOT / folder).parts[:-1]]), path


def _imports(package: str, text: str, prefix: str = "leafwise") -> set[str]:
    """The `prefix` modules (leafwise's unless told) a module of `package` with source `text` imports
    (relative ones resolved)."""
    out = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                parts = package.split(".")
                base = parts[: len(parts) - node.level + 1]
                out.add(".".join(base + ([node.module] if node.module else [])))
            else:
                out.add(node.module or "")
            if node.module == prefix:  # `from leafwise import api`: the module named, else the package's own
                out |= {
                    f"{prefix}.{a.name}"
                    if (ROOT / prefix / f"{a.name}.py").is_file()
                    else f"{prefix}.__init__"
                    for a in node.names
                }
    return {m for m in out if m.startswith(prefix) and m != prefix}


def _layer(module: str) -> str:
    return next((layer for layer in ALLOWED if module == layer or module.startswith(layer + ".")), module)


@pytest.mark.parametrize("package, path", list(_modules()), ids=lambda v: getattr(v, "name", v))
def test_a_module_imports_only_the_layers_below_it(package, path):
    own = f"leafwise.{path.stem}" if package == "leafwise" else _layer(package)
    for module in _imports(package, path.read_text(encoding="utf-8")):
        layer = _layer(module)
        assert layer == own or layer in ALLOWED[own], f"{path.relative_to(ROOT)} imports {module}"


def test_the_rule_would_catch_the_runtime_importing_the_compiler():
    text = "from ..compiler.compile import compile_task\nfrom .scene import Scene\n"
    found = _imports("leafwise.runtime", text)
    assert found == {"leafwise.compiler.compile", "leafwise.runtime.scene"}
    assert _layer("leafwise.compiler.compile") not in ALLOWED["leafwise.runtime"]


RECORDING = "leafwise.runtime.recording"  # the runtime's top: an observer the command line plugs in


def _in(package: str, parent: str) -> bool:
    return package == parent or package.startswith(parent + ".")


@pytest.mark.parametrize("package, path", list(_modules()), ids=lambda v: getattr(v, "name", v))
def test_only_the_recording_imports_rerun_and_the_rest_of_the_runtime_not_it(package, path):
    if _in(package, RECORDING):
        return
    text = path.read_text(encoding="utf-8")
    assert not {m for m in _imports(package, text, "rerun") if m.split(".")[0] == "rerun"}, path.name
    if _in(package, "leafwise.runtime"):
        assert not {m for m in _imports(package, text) if _in(m, RECORDING)}, path.name


def _siblings(package: str, text: str) -> set[str]:
    """The modules of `package` a module of it imports (`from .x import`, `from . import x`, absolute)."""
    out = set()
    for node in ast.walk(ast.parse(text)):
        if isinstance(node, ast.ImportFrom) and node.level == 1:
            out |= {node.module.split(".")[0]} if node.module else {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom) and (node.module or "").startswith(package + "."):
            out.add(node.module.split(".")[2])
        elif isinstance(node, ast.ImportFrom) and node.module == package:
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.Import):
            out |= {a.name.split(".")[2] for a in node.names if a.name.startswith(package + ".")}
    return out


def _module_graph(folder: str) -> dict[str, set[str]]:
    """module → the modules of the same package it imports, for every module of `folder`."""
    names = {p.stem: p for p in (ROOT / folder).glob("*.py") if p.stem != "__init__"}
    return {
        name: _siblings(PACKAGE[folder], path.read_text(encoding="utf-8")) & set(names)
        for name, path in names.items()
    }


def _cycle(graph: dict[str, set[str]]) -> list[str]:
    """One import cycle of `graph` ([] if there is none), depth first."""
    state: dict[str, str] = {}

    def visit(node: str, path: list[str]) -> list[str]:
        state[node] = "open"
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                return [*path[path.index(nxt) :], nxt] if nxt in path else [node, nxt]
            if nxt not in state and (found := visit(nxt, [*path, nxt])):
                return found
        state[node] = "done"
        return []

    for start in sorted(graph):
        if start not in state and (found := visit(start, [start])):
            return found
    return []


@pytest.mark.parametrize("folder", ["cli", "sweep"])
def test_the_modules_of_a_package_import_each_other_without_a_cycle(folder):
    assert _cycle(_module_graph(folder)) == []


def test_the_cycle_rule_would_catch_a_subcommand_importing_main():
    assert _cycle({"main": {"commands"}, "commands": {"main", "usage"}, "usage": set()}) == [
        "commands",
        "main",
        "commands",
    ]


# the compiler's modules and sub-packages in pipeline order: each imports only those before it (or itself)
STAGES = ("errors", "language", "affordances", "parse", "resolve", "configure", "graph", "project", "check")
STAGES += ("compile",)
STAGES += ("variants",)


@pytest.mark.parametrize("path", sorted((ROOT / "compiler").rglob("*.py")), ids=lambda p: p.name)
def test_a_compiler_stage_imports_only_the_stages_before_it(path):
    parts = path.relative_to(ROOT / "compiler").parts
    stage = parts[0].removesuffix(".py")
    if stage == "__init__":
        return
    for module in _imports(".".join(["leafwise.compiler", *parts[:-1]]), path.read_text(encoding="utf-8")):
        if module.startswith("leafwise.compiler."):
            other = module.split(".")[2]
            assert STAGES.index(other) <= STAGES.index(stage), f"{path.relative_to(ROOT)} imports {module}"
