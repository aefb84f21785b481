"""The core's dependency graph has no cycles: no two packages ``skypilot.<pkg>`` import each
other, directly or round a loop, and no module cycle hides inside a package.

Imports are read with ``ast`` from the source, at module level and inside functions alike (a
function-level import is still a dependency; deferring it only hides a cycle until the first
call). The allowed direction of each package is written in docs/architecture.md ("Dependency
graph"); :data:`FORBIDDEN` pins the edges that the layering there rules out.
"""

from __future__ import annotations

import ast
from collections import defaultdict
from dataclasses import dataclass
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
CORE = REPO / "src" / "skypilot"

# package -> packages it must never import (the layering of docs/architecture.md)
FORBIDDEN = {
    "llm": {"planners", "train", "data", "bench", "instruction", "session", "commands", "fleet"},
    "planners": {"train", "data", "bench", "session", "commands", "fleet"},
    "train": {"bench", "data", "commands", "session"},
    "instruction": {"planners", "train", "data", "bench", "session", "commands"},
}


@dataclass(frozen=True)
class Edge:
    """``source`` imports ``target`` (both dotted module names) at ``path:line``."""

    source: str
    target: str
    path: str
    line: int

    def __str__(self) -> str:
        return f"{self.path}:{self.line} imports {self.target}"


def module_name(root: Path, path: Path) -> str:
    parts = list(path.relative_to(root.parent).with_suffix("").parts)
    return ".".join(parts[:-1] if parts[-1] == "__init__" else parts)


def imports_of(root: Path) -> list[Edge]:
    """Every import of a module inside ``root``'s package, from every ``.py`` under it."""
    files = {module_name(root, p): p for p in sorted(root.rglob("*.py"))}
    top = root.name
    edges = []
    for source, path in files.items():
        is_package = path.name == "__init__.py"
        rel = str(path.relative_to(root.parent))
        for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
            targets: list[str] = []
            if isinstance(node, ast.Import):
                targets = [alias.name for alias in node.names]
            elif isinstance(node, ast.ImportFrom):
                if node.level:
                    base = source.split(".")[: None if is_package else -1]
                    base = base[: len(base) - node.level + 1]
                    module = ".".join(base + ([node.module] if node.module else []))
                else:
                    module = node.module or ""
                # ``from pkg import mod`` depends on pkg.mod; ``from mod import name`` on mod
                targets = [f"{module}.{a.name}" if f"{module}.{a.name}" in files else module for a in node.names]
            for target in targets:
                if (target == top or target.startswith(top + ".")) and target != source:
                    edges.append(Edge(source, target, rel, node.lineno))
    return edges


def package_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 else parts[0]


def find_cycles(edges: list[Edge], node_of) -> list[list[Edge]]:
    """One cycle (as the edges round it) per strongly connected group of nodes."""
    graph: dict[str, dict[str, Edge]] = defaultdict(dict)
    for e in edges:
        a, b = node_of(e.source), node_of(e.target)
        if a != b:
            graph[a].setdefault(b, e)
    cycles = []
    seen: set[str] = set()
    for start in sorted(graph):
        if start in seen:
            continue
        path = _path_back(graph, start)
        if path:
            cycles.append(path)
            seen.update(node_of(e.source) for e in path)
    return cycles


def _path_back(graph: dict[str, dict[str, Edge]], start: str) -> list[Edge]:
    """The shortest loop from ``start`` back to itself (breadth first), or []."""
    came: dict[str, tuple[str, Edge]] = {}
    frontier = [start]
    while frontier:
        nxt = []
        for node in frontier:
            for succ, edge in sorted(graph.get(node, {}).items()):
                if succ == start:
                    loop = [edge]
                    while node != start:
                        node, back = came[node]
                        loop.append(back)
                    return loop[::-1]
                if succ not in came:
                    came[succ] = (node, edge)
                    nxt.append(succ)
        frontier = nxt
    return []


def describe(cycle: list[Edge], node_of) -> str:
    names = " -> ".join([node_of(cycle[0].source), *(node_of(e.target) for e in cycle)])
    return f"{names} ({'; '.join(str(e) for e in cycle)})"


def test_no_import_cycle_between_core_packages():
    cycles = find_cycles(imports_of(CORE), package_of)
    assert [describe(c, package_of) for c in cycles] == []


def test_no_import_cycle_between_modules():
    # Inside a package too: two modules that import each other are one concept split in two.
    cycles = find_cycles(imports_of(CORE), lambda m: m)
    assert [describe(c, lambda m: m) for c in cycles] == []


def test_layering_forbidden_edges():
    bad = sorted(
        f"{package_of(e.source)} -> {package_of(e.target)}: {e}"
        for e in imports_of(CORE)
        if package_of(e.target) in FORBIDDEN.get(package_of(e.source), ())
    )
    assert bad == []


def _write(root: Path, files: dict[str, str]) -> Path:
    for name, text in files.items():
        path = root / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_text(text)
    return root


def test_detector_names_a_cycle_through_a_function_level_import(tmp_path):
    # The check itself must be able to fail: a loop a -> b -> c -> a whose last edge is
    # deferred into a function, and a relative import.
    root = _write(tmp_path / "pkg", {
        "__init__.py": "",
        "a/__init__.py": "",
        "a/x.py": "from pkg.b.y import thing\n",
        "b/__init__.py": "",
        "b/y.py": "from ..c import z\n",
        "c/__init__.py": "",
        "c/z.py": "def late():\n    from pkg.a import x\n    return x\n",
        "d.py": "import pkg.a.x\n",
    })
    cycles = find_cycles(imports_of(root), package_of)
    assert [describe(c, package_of) for c in cycles] == [
        "a -> b -> c -> a (pkg/a/x.py:1 imports pkg.b.y; pkg/b/y.py:1 imports pkg.c.z; pkg/c/z.py:2 imports pkg.a.x)"
    ]
    modules = find_cycles(imports_of(root), lambda m: m)
    assert len(modules) == 1 and {e.source for e in modules[0]} == {"pkg.a.x", "pkg.b.y", "pkg.c.z"}


def test_detector_passes_an_acyclic_tree(tmp_path):
    root = _write(tmp_path / "pkg", {
        "__init__.py": "",
        "a.py": "from pkg import b\nfrom pkg.b import name\n",
        "b.py": "import os\n",
    })
    assert find_cycles(imports_of(root), package_of) == []
    assert find_cycles(imports_of(root), lambda m: m) == []
