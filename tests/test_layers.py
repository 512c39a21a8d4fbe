"""The layers of docs/architecture.md hold: import-linter's contract, no import cycle among
twin's modules, and every top-level module placed in a layer."""

from __future__ import annotations

import subprocess
import sys
import tomllib
from pathlib import Path

import pytest

grimp = pytest.importorskip("grimp")

ROOT = Path(__file__).resolve().parents[1]


def _layers() -> list[str]:
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["importlinter"]
    (contract,) = [c for c in config["contracts"] if c["type"] == "layers"]
    return [m.strip() for line in contract["layers"] for m in line.replace(":", "|").split("|")]


def _cycles(graph) -> list[list[str]]:
    """Strongly connected components of more than one module (Tarjan, iterative)."""
    modules = sorted(m for m in graph.modules if m.startswith("twin"))
    edges = {m: sorted(graph.find_modules_directly_imported_by(m)) for m in modules}
    index: dict[str, int] = {}
    low: dict[str, int] = {}
    stack: list[str] = []
    on_stack: set[str] = set()
    out: list[list[str]] = []
    for root in modules:
        if root in index:
            continue
        work = [(root, iter(edges[root]))]
        index[root] = low[root] = len(index)
        stack.append(root)
        on_stack.add(root)
        while work:
            v, it = work[-1]
            for w in it:
                if w not in edges:
                    continue
                if w not in index:
                    index[w] = low[w] = len(index)
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(edges[w])))
                    break
                if w in on_stack:
                    low[v] = min(low[v], index[w])
            else:
                work.pop()
                if work:
                    low[work[-1][0]] = min(low[work[-1][0]], low[v])
                if low[v] == index[v]:
                    comp = []
                    while True:
                        w = stack.pop()
                        on_stack.discard(w)
                        comp.append(w)
                        if w == v:
                            break
                    if len(comp) > 1:
                        out.append(sorted(comp))
    return out


def test_the_import_linter_contracts_are_kept():
    lint = Path(sys.executable).with_name("lint-imports")
    if not lint.exists():
        pytest.skip("import-linter is not installed (pip install -e '.[test]')")
    done = subprocess.run(
        [str(lint), "--no-cache"], cwd=ROOT, capture_output=True, text=True, check=False
    )
    assert done.returncode == 0, done.stdout[-3000:] + done.stderr[-2000:]


def test_no_import_cycle_among_twin_modules():
    # Every import counts, those inside functions too (grimp reads them all).
    graph = grimp.build_graph("twin", cache_dir=None)
    cycles = _cycles(graph)
    chains = [
        " -> ".join(graph.find_shortest_chain(importer=c[0], imported=c[1]) or c) for c in cycles
    ]
    assert not cycles, "import cycles: " + "; ".join(
        f"{c} ({p})" for c, p in zip(cycles, chains, strict=True)
    )


def test_the_cycle_finder_finds_a_cycle():
    class Graph:
        modules = {"twin.a", "twin.b", "twin.c"}

        def find_modules_directly_imported_by(self, m):
            return {"twin.a": {"twin.b"}, "twin.b": {"twin.a"}, "twin.c": {"twin.a"}}[m]

    assert _cycles(Graph()) == [["twin.a", "twin.b"]]


def test_every_top_level_module_has_a_layer():
    placed = set(_layers())
    top = {
        f"twin.{p.stem if p.is_file() else p.name}"
        for p in (ROOT / "twin").iterdir()
        if (p.suffix == ".py" and p.stem != "__init__") or (p / "__init__.py").exists()
    }
    assert top - placed == set(), f"not in a layer of pyproject's contract: {top - placed}"
    assert placed - top == set(), f"layers naming no module: {placed - top}"


def _function_level_imports():
    """(path, line, text) of each import of a twin module inside a function."""
    import ast

    for path in sorted((ROOT / "twin").rglob("*.py")):
        tree = ast.parse(path.read_text())
        for fn in ast.walk(tree):
            if not isinstance(fn, ast.FunctionDef | ast.AsyncFunctionDef):
                continue
            for node in ast.walk(fn):
                if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("twin"):
                    yield path, node.lineno
                elif isinstance(node, ast.Import) and any(
                    a.name.startswith("twin") for a in node.names
                ):
                    yield path, node.lineno


def test_an_import_inside_a_function_says_it_is_there_for_start_up_time():
    # The commands import their stages inside run() so that `twin --help` is quick
    # (twin/commands/__init__.py); anywhere else a function-level import of a twin module
    # is there for start-up time and says so in the comment above its run of imports.
    bare = []
    for path, line in _function_level_imports():
        if path.parent.name == "commands":
            continue
        lines = path.read_text().splitlines()
        i = line - 1
        while i > 0 and lines[i - 1].strip().startswith(("from twin", "import twin")):
            i -= 1
        if "start-up" not in lines[i - 1] and "start-up" not in lines[line - 1]:
            bare.append(f"{path.relative_to(ROOT)}:{line}")
    assert not bare, f"function-level imports without a start-up reason: {bare}"
