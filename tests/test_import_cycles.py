"""Static import structure of the ``sim`` runtime: no import cycles, no SymPy or ``derive`` import.

Every module under ``sim/`` is parsed with :mod:`ast`; every ``import`` / ``from ... import``
statement counts, at module level *and* inside functions or classes (a lazy import is still a
dependency), as does ``importlib.import_module("...")`` with a constant string.  Dynamic imports
with computed names (``importlib.import_module(f"{__name__}.{name}")``) are not seen.

Edges of the module graph:

* ``import sim.a.b`` and ``from sim.a.b import name`` (or the relative ``from .b import name``)
  → ``sim.a.b``, the module that executes the import;
* ``from sim.a import b`` (or ``from . import b``) → the submodule ``sim.a.b`` when ``b`` is a
  module of the package, else the package ``sim.a`` (its ``__init__``).

The parent packages that Python also initialises on an import are not edges (every package
``__init__`` re-exporting its submodules would otherwise be in a cycle with them).
"""

from __future__ import annotations

import ast
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = "sim"
FORBIDDEN = ("sympy", "derive")


def _modules(root: Path = ROOT) -> dict[str, Path]:
    """Dotted module name → file, for every module of the ``sim`` package under ``root``."""
    out = {}
    for path in sorted((root / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(root).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _is_package(path: Path) -> bool:
    return path.name == "__init__.py"


def _imports(name: str, path: Path):
    """``(line, imported module, imported names)`` of every import statement in the module.

    Relative imports are resolved against the module's package; ``names`` is the tuple of
    names of a ``from`` import (empty for ``import x`` and ``import_module("x")``).
    """
    tree = ast.parse(path.read_text(), filename=str(path))
    package = name.split(".") if _is_package(path) else name.split(".")[:-1]
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                yield node.lineno, alias.name, ()
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                if node.level - 1 >= len(package):
                    raise AssertionError(f"{path}:{node.lineno}: relative import beyond the top-level package")
                base = package[:len(package) - (node.level - 1)]
                target = ".".join([*base, *([node.module] if node.module else [])])
            else:
                target = node.module
            yield node.lineno, target, tuple(a.name for a in node.names)
        elif (isinstance(node, ast.Call) and node.args and isinstance(node.args[0], ast.Constant)
              and isinstance(node.args[0].value, str)
              and (isinstance(node.func, ast.Attribute) and node.func.attr == "import_module"
                   or isinstance(node.func, ast.Name) and node.func.id in ("import_module", "__import__"))):
            yield node.lineno, node.args[0].value, ()


def import_graph(root: Path = ROOT) -> dict[str, set[str]]:
    """Module → the ``sim`` modules it imports (see the module docstring)."""
    modules = _modules(root)
    graph: dict[str, set[str]] = {m: set() for m in modules}
    for name, path in modules.items():
        for _, target, names in _imports(name, path):
            if target != PACKAGE and not target.startswith(PACKAGE + "."):
                continue
            if names:
                for n in names:
                    sub = f"{target}.{n}"
                    if sub in modules:
                        graph[name].add(sub)
                    elif target in modules:
                        graph[name].add(target)
            elif target in modules:
                graph[name].add(target)
    return graph


def strongly_connected_components(graph: dict[str, set[str]]) -> list[list[str]]:
    """Tarjan's algorithm (iterative); components in a deterministic order, members sorted."""
    index, low, on_stack, stack, out = {}, {}, set(), [], []
    counter = 0
    for root in sorted(graph):
        if root in index:
            continue
        work = [(root, iter(sorted(graph[root])))]
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        on_stack.add(root)
        while work:
            v, children = work[-1]
            for w in children:
                if w not in index:
                    index[w] = low[w] = counter
                    counter += 1
                    stack.append(w)
                    on_stack.add(w)
                    work.append((w, iter(sorted(graph[w]))))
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
                    out.append(sorted(comp))
    return sorted(out)


def elementary_cycles(graph: dict[str, set[str]], component: list[str], limit: int = 200) -> list[list[str]]:
    """The simple cycles inside one strongly connected component (at most ``limit``).

    Each cycle starts at its smallest module name, so every cycle is listed once.
    """
    members = set(component)
    cycles: list[list[str]] = []
    for start in sorted(members):
        allowed = {m for m in members if m >= start}
        path, stack = [start], [iter(sorted(graph[start] & allowed))]
        while stack and len(cycles) < limit:
            for w in stack[-1]:
                if w == start:
                    cycles.append(list(path))
                elif w not in path:
                    path.append(w)
                    stack.append(iter(sorted(graph[w] & allowed)))
                    break
            else:
                stack.pop()
                path.pop()
    return cycles


def _file(module: str) -> str:
    return _modules()[module].relative_to(ROOT).as_posix()


def test_graph_sees_lazy_relative_and_submodule_imports(tmp_path):
    """The parser on a small package: function-level, relative, absolute and ``from . import x`` imports."""
    files = {
        "__init__.py": "from .a import f\n",
        "a.py": "def f():\n    from . import b, VERSION\n    from .pkg.c import g\n",
        "b.py": "import sim.pkg.c\nimport numpy\n",
        "pkg/__init__.py": "",
        "pkg/c.py": "class K:\n    def m(self):\n        from .. import a\n        from ..pkg import c, helper\n",
        "pkg/d.py": "import importlib\nimportlib.import_module('sim.b')\nfrom sim import a\n",
    }
    for name, text in files.items():
        (tmp_path / PACKAGE / name).parent.mkdir(parents=True, exist_ok=True)
        (tmp_path / PACKAGE / name).write_text(text)
    graph = import_graph(tmp_path)
    assert graph == {
        "sim": {"sim.a"},
        "sim.a": {"sim", "sim.b", "sim.pkg.c"},  # VERSION is no module: the package itself
        "sim.b": {"sim.pkg.c"},
        "sim.pkg": set(),
        "sim.pkg.c": {"sim.a", "sim.pkg", "sim.pkg.c"},
        "sim.pkg.d": {"sim.a", "sim.b"},
    }
    comps = strongly_connected_components(graph)
    assert ["sim", "sim.a", "sim.b", "sim.pkg.c"] in comps
    cycles = elementary_cycles(graph, ["sim", "sim.a", "sim.b", "sim.pkg.c"])
    assert sorted(cycles) == [["sim", "sim.a"], ["sim.a", "sim.b", "sim.pkg.c"], ["sim.a", "sim.pkg.c"],
                              ["sim.pkg.c"]]  # a module importing itself


def test_no_import_cycles_in_sim():
    graph = import_graph()
    cyclic = [c for c in strongly_connected_components(graph) if len(c) > 1 or c[0] in graph[c[0]]]
    if not cyclic:
        return
    lines = [f"{len(cyclic)} import cycle group(s) (strongly connected components) under sim/:"]
    for comp in cyclic:
        lines.append(f"- component of {len(comp)} modules: {', '.join(_file(m) for m in comp)}")
        cycles = elementary_cycles(graph, comp)
        for cyc in cycles:
            lines.append("    " + " -> ".join(_file(m) for m in [*cyc, cyc[0]]))
        if len(cycles) >= 200:
            lines.append("    ... (first 200 cycles shown)")
    raise AssertionError("\n".join(lines))


def test_sim_imports_neither_sympy_nor_derive():
    """The runtime runs on CasADi and NumPy only: the derivation (SymPy, ``derive``) is not imported."""
    bad = []
    for name, path in _modules().items():
        for line, target, _ in _imports(name, path):
            if target.split(".")[0] in FORBIDDEN:
                bad.append(f"{path.relative_to(ROOT).as_posix()}:{line}: imports {target}")
    assert not bad, "sim modules must not import SymPy or derive:\n" + "\n".join(bad)


def test_the_unit_package_imports_pint_and_the_standard_library_only():
    """``gearunits`` sits below both ``derive`` and ``sim``: it may import neither, nor SymPy or CasADi."""
    import sys

    root = Path(__file__).resolve().parent.parent / "gearunits"
    found = set()
    for path in root.rglob("*.py"):
        for node in ast.walk(ast.parse(path.read_text())):
            if isinstance(node, ast.Import):
                found |= {a.name.split(".")[0] for a in node.names}
            elif isinstance(node, ast.ImportFrom) and node.level == 0:
                found.add(node.module.split(".")[0])
    assert found - set(sys.stdlib_module_names) == {"pint"}
