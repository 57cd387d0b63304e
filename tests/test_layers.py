"""The layering rules, read from the source: errors below everything, runtime below the compiler, the
compiler below the command line (the runtime is the machine the compiler targets; it never imports it)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = {
    "grammar": "leafwise.grammar",
    "compiler": "leafwise.compiler",
    "runtime": "leafwise.runtime",
    "cli": "leafwise.cli",
}
# what each layer may import of leafwise (besides itself)
ALLOWED = {
    "leafwise.errors": set(),
    "leafwise.grammar": {"leafwise.errors"},
    "leafwise.runtime": {"leafwise.errors"},
    "leafwise.compiler": {"leafwise.errors", "leafwise.grammar", "leafwise.runtime"},
    "leafwise.cli": {"leafwise.errors", "leafwise.grammar", "leafwise.runtime", "leafwise.compiler"},
}


def _modules():
    """(the package a module is in, its path) for every module of the library."""
    yield "leafwise", ROOT / "leafwise" / "errors.py"
    for folder, package in PACKAGE.items():
        for path in sorted((ROOT / folder).rglob("*.py")):
            yield ".".join([package, *path.relative_to(ROOT / folder).parts[:-1]]), path


def _imports(package: str, text: str) -> set[str]:
    """The leafwise modules a module of `package` with source `text` imports (relative ones resolved)."""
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
    return {m for m in out if m.startswith("leafwise")}


def _layer(module: str) -> str:
    return next((layer for layer in ALLOWED if module == layer or module.startswith(layer + ".")), module)


@pytest.mark.parametrize("package, path", list(_modules()), ids=lambda v: getattr(v, "name", v))
def test_a_module_imports_only_the_layers_below_it(package, path):
    own = "leafwise.errors" if package == "leafwise" else _layer(package)
    for module in _imports(package, path.read_text(encoding="utf-8")):
        layer = _layer(module)
        assert layer == own or layer in ALLOWED[own], f"{path.relative_to(ROOT)} imports {module}"


def test_the_rule_would_catch_the_runtime_importing_the_compiler():
    text = "from ..compiler.compile import compile_task\nfrom .scene import Scene\n"
    found = _imports("leafwise.runtime", text)
    assert found == {"leafwise.compiler.compile", "leafwise.runtime.scene"}
    assert _layer("leafwise.compiler.compile") not in ALLOWED["leafwise.runtime"]


# the compiler's modules and sub-packages in pipeline order: each imports only those before it (or itself)
STAGES = ("errors", "language", "affordances", "parse", "resolve", "configure", "graph", "project", "compile")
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
