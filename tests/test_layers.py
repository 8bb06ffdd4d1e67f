"""The package's layering (pyproject.toml [tool.importlinter]) and its import hygiene.

- lint-imports keeps the layers contract: cli > api > reporting > studies > output > assess > io >
  fe > loads > beam > strength > model, each importing only the layers below it;
- no import cycle between any two modules of shaftfem, imports inside functions included;
- no ``except ImportError`` (a guarded sibling import that carries on would hide a broken stage);
- no private name (``_x``) imported from another shaftfem module.
"""

import ast
import subprocess
import sys
from pathlib import Path

import grimp

SRC = Path(__file__).resolve().parents[1] / "src" / "shaftfem"
ROOT = SRC.parents[1]


def test_lint_imports_keeps_the_layers():
    lint = Path(sys.executable).with_name("lint-imports")
    cmd = [str(lint)] if lint.exists() else [sys.executable, "-m", "importlinter.cli"]
    out = subprocess.run([*cmd, "--no-cache"], cwd=ROOT, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    assert "1 kept, 0 broken" in out.stdout


def _strongly_connected(graph: dict) -> list[list[str]]:
    """Tarjan's components of size > 1 (the cycles) of {module: set of imported modules}."""
    index, low, stack, on, out, n = {}, {}, [], set(), [], [0]

    def visit(v):
        index[v] = low[v] = n[0]
        n[0] += 1
        stack.append(v)
        on.add(v)
        for w in graph[v]:
            if w not in index:
                visit(w)
                low[v] = min(low[v], low[w])
            elif w in on:
                low[v] = min(low[v], index[w])
        if low[v] == index[v]:
            comp = []
            while True:
                w = stack.pop()
                on.discard(w)
                comp.append(w)
                if w == v:
                    break
            if len(comp) > 1:
                out.append(sorted(comp))

    for v in graph:
        if v not in index:
            visit(v)
    return out


def _from_package_edges(mods: set) -> dict:
    """``from shaftfem.pkg import name`` runs ``shaftfem/pkg/__init__.py``: an edge to the package
    itself (grimp records only the module imported, when ``name`` is one)."""
    out: dict = {}
    for p, tree in _sources():
        rel = p.relative_to(SRC.parent).with_suffix("")
        me = ".".join(rel.parts[:-1] if rel.name == "__init__" else rel.parts)
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and node.module in mods and node.module != me:
                out.setdefault(me, set()).add(node.module)
    return out


def test_no_import_cycles():
    g = grimp.build_graph("shaftfem", cache_dir=None)
    mods = {m for m in g.modules if m.startswith("shaftfem")}
    # every edge counts: module to module (imports inside functions included), a package's
    # __init__ to what it re-exports, and a ``from package import ...`` to the package
    graph = {m: {d for d in g.find_modules_directly_imported_by(m) if d in mods} for m in mods}
    for m, ds in _from_package_edges(mods).items():
        graph.setdefault(m, set()).update(ds)
    cycles = _strongly_connected(graph)
    assert cycles == [], f"import cycles: {cycles}"


def _sources():
    for p in sorted(SRC.rglob("*.py")):
        yield p, ast.parse(p.read_text(), str(p))


def test_no_guarded_imports():
    bad = []
    for p, tree in _sources():
        for node in ast.walk(tree):
            if isinstance(node, ast.ExceptHandler) and node.type is not None:
                names = [n.id for n in ast.walk(node.type) if isinstance(n, ast.Name)]
                if "ImportError" in names or "ModuleNotFoundError" in names:
                    bad.append(f"{p.relative_to(SRC)}:{node.lineno}")
    assert bad == []


def test_no_private_names_across_modules():
    bad = []
    for p, tree in _sources():
        for node in ast.walk(tree):
            if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("shaftfem"):
                bad += [
                    f"{p.relative_to(SRC)}:{node.lineno} {a.name}"
                    for a in node.names
                    if a.name.startswith("_") and a.name != "__version__"
                ]
            if isinstance(node, ast.Attribute) and node.attr.startswith("_") and not node.attr.startswith("__"):
                if isinstance(node.value, ast.Name) and node.value.id in _module_aliases(tree):
                    bad.append(f"{p.relative_to(SRC)}:{node.lineno} {node.value.id}.{node.attr}")
    assert bad == []


def _module_aliases(tree) -> set:
    """Names bound to shaftfem modules in a file (``from shaftfem.x import y as Y``, ``import shaftfem.x``)."""
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.ImportFrom) and (node.module or "").startswith("shaftfem"):
            for a in node.names:
                full = f"{node.module}.{a.name}"
                if (SRC.parent / (full.replace(".", "/") + ".py")).exists() or (
                    SRC.parent / full.replace(".", "/")
                ).is_dir():
                    out.add(a.asname or a.name)
    return out
