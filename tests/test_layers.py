"""The import graph of the package: layers with one-way arrows, and no cycles.

Every ``import upsetlab...`` in a module, at module level or inside a function, is an arrow.
An arrow may point within a subpackage or down the layers below; none points up (in
particular nothing below the front ends imports ``upsetlab.cli`` or ``upsetlab.ui``), and
neither the subpackages nor the modules inside one import each other in a cycle (imports that
only serve type annotations, under ``if TYPE_CHECKING:``, do not count).
"""

from __future__ import annotations

import ast
import functools
from pathlib import Path

import pytest

import upsetlab

ROOT = Path(upsetlab.__file__).parent

#: Layer of each top-level part; an arrow goes from a higher number to a lower or equal one.
LAYERS = {
    "errors": 0,
    "_threads": 0,
    "results": 0,
    "stability": 0,  # the one eigenvalue stability convention (pure NumPy)
    "viz": 1,  # presentation helpers over plain result data (duck-typed, imports no analysis)
    "model": 2,
    "reference": 3,  # loaders of published data into specs
    "catalog": 4,
    "modifications": 4,
    "continuation": 4,  # generic engine: knows nothing of aircraft
    "sim": 5,
    "analysis": 5,
    "ident": 5,
    "bifurcation": 6,
    "control": 7,
    "scenario": 8,
    "store": 9,
    "exchange": 9,
    "plugins": 10,
    "cli": 11,
    "ui": 11,
}


def _module_name(path: Path) -> str:
    rel = path.relative_to(ROOT.parent).with_suffix("")
    parts = list(rel.parts)
    if parts[-1] == "__init__":
        parts.pop()
    return ".".join(parts)


def _in_type_checking(node: ast.AST, parents: dict[ast.AST, ast.AST]) -> bool:
    while node in parents:
        node = parents[node]
        if isinstance(node, ast.If) and "TYPE_CHECKING" in ast.unparse(node.test):
            return True
    return False


def _imports(path: Path) -> set[str]:
    """Every upsetlab module that ``path`` imports (absolute names)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    parents = {child: node for node in ast.walk(tree) for child in ast.iter_child_nodes(node)}
    me = _module_name(path)
    package = me if path.name == "__init__.py" else me.rpartition(".")[0]
    out: set[str] = set()
    for node in ast.walk(tree):
        if _in_type_checking(node, parents):
            continue
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names if a.name.split(".")[0] == "upsetlab"}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - (node.level - 1)]
                mod = ".".join(base + ([node.module] if node.module else []))
            else:
                mod = node.module or ""
            if mod.split(".")[0] == "upsetlab":
                out.add(mod)
    return out


def _graph() -> dict[str, set[str]]:
    return dict(_graph_cached(tuple(sorted(ROOT.rglob("*.py")))))


@functools.cache
def _graph_cached(paths: tuple[Path, ...]) -> tuple[tuple[str, frozenset[str]], ...]:
    return tuple((_module_name(p), frozenset(_imports(p))) for p in paths)


def _part(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else ""


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One cycle of ``graph`` (a list of nodes) or None (depth-first search)."""
    state: dict[str, int] = {}
    stack: list[str] = []

    def visit(n: str) -> list[str] | None:
        state[n] = 1
        stack.append(n)
        for m in sorted(graph.get(n, ())):
            if state.get(m) == 1:
                return stack[stack.index(m) :] + [m]
            if m not in state and (found := visit(m)):
                return found
        stack.pop()
        state[n] = 2
        return None

    for n in sorted(graph):
        if n not in state and (found := visit(n)):
            return found
    return None


def test_every_part_has_a_layer():
    parts = {_part(m) for m in _graph()} - {""}
    assert parts <= set(LAYERS), f"parts without a layer: {sorted(parts - set(LAYERS))}"


def test_no_upward_import():
    upward = []
    for mod, targets in _graph().items():
        src = _part(mod)
        for t in targets:
            dst = _part(t)
            if dst and src and dst != src and LAYERS[dst] > LAYERS[src]:
                upward.append(f"{mod} -> {t}")
    assert not upward, "upward imports: " + "; ".join(sorted(upward))


def test_no_cycle_between_parts():
    graph: dict[str, set[str]] = {}
    for mod, targets in _graph().items():
        src = _part(mod)
        graph.setdefault(src, set()).update(_part(t) for t in targets if _part(t) not in ("", src))
    assert _cycle(graph) is None, f"cycle between parts: {' -> '.join(_cycle(graph) or [])}"


@pytest.mark.parametrize("part", sorted(p for p in LAYERS if (ROOT / p).is_dir()))
def test_no_cycle_between_modules_of_a_part(part):
    """Inside one subpackage, modules do not import each other in a cycle (a module's import
    of its own parent package, which Python runs first anyway, is not an arrow)."""
    graph = {
        m: {t for t in ts if _part(t) == part and t != m and not m.startswith(t + ".")}
        for m, ts in _graph().items()
        if _part(m) == part
    }
    graph = {m: {t for t in ts if t in graph} for m, ts in graph.items()}
    assert _cycle(graph) is None, f"cycle in {part}: {' -> '.join(_cycle(graph) or [])}"


def test_detects_an_upward_import(tmp_path):
    """The checker itself sees a function-level import of the CLI from a library module."""
    f = ROOT / "model" / "_layer_probe_tmp.py"
    f.write_text("def g():\n    from upsetlab.cli import main\n", encoding="utf-8")
    try:
        graph = _graph()
        assert "upsetlab.cli" in graph["upsetlab.model._layer_probe_tmp"]
    finally:
        f.unlink()
