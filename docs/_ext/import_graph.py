"""The import graph of the runtime's packages, drawn over its layers (``docs/dev/architecture.md``).

The layers are read from the import-linter contract in ``pyproject.toml`` (the one statement of
the architecture); the imports from the source by the AST (every ``import`` and ``from ... import``,
including those inside functions, as import-linter counts them).  :func:`package_graph` returns the
edges between the top-level parts of ``sim``; :func:`draw` renders them as an SVG: one row per
layer, top to bottom, an arrow per importing pair, red if it points upwards (the contract would
fail; the tests and ``lint-imports`` keep it from happening), or between two parts of one layer.
"""

from __future__ import annotations

import ast
import io
import tomllib
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]


def layers(pyproject: Path = ROOT / "pyproject.toml") -> list[list[str]]:
    """The layers of ``sim``, top first, each a list of its (independent) parts.

    Returns
    -------
    list of list of str
        E.g. ``[["cli"], ["report"], ["active", "montecarlo", "study"], ...]``.
    """
    config = tomllib.loads(pyproject.read_text(encoding="utf-8"))["tool"]["importlinter"]
    contract = next(c for c in config["contracts"] if c["type"] == "layers" and c.get("containers") == ["sim"])
    return [[part.strip() for part in layer.split("|")] for layer in contract["layers"]]


def _part(module: str) -> str | None:
    bits = module.split(".")
    return bits[1] if len(bits) > 1 and bits[0] == "sim" else None


def package_graph(root: Path = ROOT) -> dict[str, set[str]]:
    """Imports between the top-level parts of ``sim`` (``cli``, ``core``, ``errors``, ...).

    Returns
    -------
    dict
        ``{part: {parts it imports}}``, imports within a part left out.
    """
    graph: dict[str, set[str]] = {}
    for path in sorted((root / "sim").rglob("*.py")):
        rel = path.relative_to(root).with_suffix("").parts
        module = ".".join(rel[:-1] if rel[-1] == "__init__" else rel)
        package = module if path.name == "__init__.py" else module.rpartition(".")[0]
        here = _part(module)
        if here is None:  # sim/__init__.py: the public names, above every layer
            continue
        for node in ast.walk(ast.parse(path.read_text(encoding="utf-8"))):
            targets = []
            if isinstance(node, ast.ImportFrom):
                base = package.split(".")[: len(package.split(".")) - node.level + 1] if node.level else []
                target = ".".join([*base, node.module] if node.module else base) if node.level else node.module
                targets = [f"{target}.{a.name}" for a in node.names] if node.module is None else [target]
            elif isinstance(node, ast.Import):
                targets = [a.name for a in node.names]
            for target in targets:
                there = _part(target or "")
                if there and there != here:
                    graph.setdefault(here, set()).add(there)
    return graph


def draw(graph: dict[str, set[str]] | None = None, stack: list[list[str]] | None = None) -> str:
    """The SVG text of the graph over the layers.

    Returns
    -------
    str
        An SVG document (matplotlib, no external fonts).
    """
    import matplotlib

    matplotlib.use("Agg", force=False)
    import matplotlib.pyplot as plt
    from matplotlib.patches import FancyArrowPatch, FancyBboxPatch

    graph = package_graph() if graph is None else graph
    stack = layers() if stack is None else stack
    level = {p: i for i, layer in enumerate(stack) for p in layer}
    pos = {}
    for i, layer in enumerate(stack):
        # a single part sits off the centre line, alternately, so that long arrows do not overlap
        shift = 0.0 if len(layer) > 1 else (0.1 if i % 2 else -0.1)
        for j, part in enumerate(layer):
            pos[part] = ((j + 1) / (len(layer) + 1) + shift, 1.0 - i / max(len(stack) - 1, 1))
    fig, ax = plt.subplots(figsize=(9, 10))
    upward = 0
    for src, targets in sorted(graph.items()):
        for dst in sorted(targets):
            if src not in pos or dst not in pos or dst == "errors":  # every layer raises the typed errors
                continue
            up = level[dst] <= level[src]  # upwards, or between independent parts of one layer
            upward += up
            ax.add_patch(FancyArrowPatch(pos[src], pos[dst], arrowstyle="-|>", mutation_scale=10,
                                         connectionstyle="arc3,rad=0.12", lw=1.6 if up else 0.7,
                                         color="crimson" if up else "0.55", alpha=0.9 if up else 0.55,
                                         shrinkA=14, shrinkB=14, zorder=1))
    for part, (x, y) in pos.items():
        ax.add_patch(FancyBboxPatch((x - 0.085, y - 0.022), 0.17, 0.044, boxstyle="round,pad=0.008",
                                    fc="#dde8f3", ec="#2c5d8a", lw=1.2, zorder=2))
        ax.text(x, y, f"sim.{part}", ha="center", va="center", fontsize=10, zorder=3)
    for i, layer in enumerate(stack):
        ax.text(-0.02, 1.0 - i / max(len(stack) - 1, 1), f"layer {i + 1}", ha="right", va="center",
                fontsize=8, color="0.4")
    ax.set_xlim(-0.12, 1.02)
    ax.set_ylim(-0.06, 1.06)
    ax.axis("off")
    ax.set_title("Imports between the runtime's packages (grey: downwards; red: upwards, a broken layer;\n"
                 "all of them import sim.errors, not drawn)"
                 if upward else "Imports between the runtime's packages, layer by layer (every arrow points down;\n"
                 "all of them import sim.errors, not drawn)",
                 fontsize=11)
    buf = io.StringIO()
    with matplotlib.rc_context({"svg.hashsalt": "landing-gear", "svg.fonttype": "none"}):
        fig.savefig(buf, format="svg", bbox_inches="tight", metadata={"Date": None})  # the same bytes every build
    plt.close(fig)
    return buf.getvalue()
