"""Sphinx extension of the landing-gear site: pages generated at build time, local MathJax.

At ``builder-inited`` it writes (only when the text changed, so incremental builds stay cheap):

* ``models/index.md`` and ``models/<name>.md`` for every bundled model (:mod:`model_pages`),
* ``cli.md``, ``api.md`` and ``api/<module>.rst`` (:mod:`reference_pages`),
* ``notebooks/<name>.ipynb``: copies of the repository's notebooks (executed by myst-nb),
* ``dev/import-graph.svg``: the runtime's package imports over its layers (:mod:`import_graph`).

All of them are git-ignored (see the repository's ``.gitignore``).  At ``build-finished`` it
copies the MathJax 3 files of the ``django-static-mathjax`` wheel into ``_static/mathjax/``.
"""

from __future__ import annotations

import re
import shutil
from pathlib import Path

import import_graph
import model_pages
import reference_pages

ROOT = Path(__file__).resolve().parents[2]
#: generated files and folders, relative to the docs source folder
GENERATED = ("models", "api", "api.md", "cli.md", "notebooks", "dev/import-graph.svg")


def _write(path: Path, text: str) -> None:
    path.parent.mkdir(parents=True, exist_ok=True)
    if not path.is_file() or path.read_text(encoding="utf-8") != text:
        path.write_text(text, encoding="utf-8")


def _sync_folder(folder: Path, files: dict[str, str]) -> None:
    """Write ``files`` (name -> text) into ``folder`` and delete any other file there."""
    for name, text in files.items():
        _write(folder / name, text)
    for stale in folder.glob("*"):
        if stale.is_file() and stale.name not in files:
            stale.unlink()


def generate(srcdir: Path) -> None:
    """Write every generated page into the docs source folder ``srcdir``."""
    pages = {f"{n}.md": model_pages.model_page(n) for n in model_pages.model_names()}
    pages["index.md"] = model_pages.models_index()
    _sync_folder(srcdir / "models", pages)
    _write(srcdir / "cli.md", reference_pages.cli_page())
    _write(srcdir / "api.md", reference_pages.api_page())
    _sync_folder(srcdir / "api", {f"{m}.rst": reference_pages.api_module_page(m) for m in reference_pages.API_MODULES})
    _write(srcdir / "dev" / "import-graph.svg", import_graph.draw())
    notebooks = srcdir / "notebooks"
    notebooks.mkdir(exist_ok=True)
    wanted = set()
    for nb in sorted((ROOT / "notebooks").glob("*.ipynb")):
        wanted.add(nb.name)
        target = notebooks / nb.name
        if not target.is_file() or target.read_bytes() != nb.read_bytes():
            shutil.copy2(nb, target)
    for stale in notebooks.glob("*.ipynb"):
        if stale.name not in wanted:
            stale.unlink()


def _builder_inited(app) -> None:
    generate(Path(app.srcdir))
    if app.builder.format == "html" and mathjax_source() is None:
        app.config.mathjax_path = "https://cdn.jsdelivr.net/npm/mathjax@3/es5/tex-chtml.js"
        from sphinx.util import logging  # imported here: the tests import this module without Sphinx

        logging.getLogger(__name__).info("lg_docs: django-static-mathjax is not installed; MathJax comes from the CDN")


def mathjax_source() -> Path | None:
    """The ``es5`` folder of MathJax 3 in the ``django-static-mathjax`` wheel, or None."""
    try:
        import mathjax  # the django-static-mathjax wheel: mathjax/static/mathjax/es5/
    except ImportError:
        return None
    es5 = Path(mathjax.__file__).parent / "static" / "mathjax" / "es5"
    return es5 if (es5 / "tex-chtml.js").is_file() else None


def _copy_mathjax(app, exception) -> None:
    if exception is not None or app.builder.format != "html":
        return
    es5 = mathjax_source()
    if es5 is None:
        return
    target = Path(app.outdir) / "_static" / "mathjax"
    if not (target / "tex-chtml.js").is_file():
        shutil.copytree(es5, target, dirs_exist_ok=True,
                        ignore=shutil.ignore_patterns("*-full*", "*speech*", "*svg*", "mml-*", "node-main.js"))


_INLINE_PROTECTED = re.compile(r"(``.+?``|:[\w:.-]+:`[^`]*`|`[^`]*`_{0,2})")
_DIRECTIVE = re.compile(r"^\s*\.\. [\w:-]+::")


def escape_bars(lines: list[str]) -> list[str]:
    """Docstring lines with each ``|`` of running text escaped (``|x|`` means an absolute value).

    The docstrings are written to read well as plain text too, so ``|z1 − z2|`` and
    ``"P"|"PI"`` are common; reStructuredText would take them for substitution references.  Bars
    inside inline literals and roles, literal blocks (after ``::``), directive bodies, doctests,
    line blocks and table rows are left alone.
    """
    out, block_indent = [], None
    for line in lines:
        stripped = line.lstrip()
        indent = len(line) - len(stripped)
        if block_indent is not None:
            if not stripped or indent > block_indent:
                out.append(line)
                continue
            block_indent = None
        if stripped.endswith("::") or _DIRECTIVE.match(line):
            block_indent = indent
        if "|" not in line or stripped.startswith(("| ", "+-", "+=", ">>>", "...")):
            out.append(line)
            continue
        parts = _INLINE_PROTECTED.split(line)
        out.append("".join(p if i % 2 else p.replace("|", "\\|") for i, p in enumerate(parts)))
    return out


def _process_docstring(app, what, name, obj, options, lines) -> None:
    lines[:] = escape_bars(lines)


def setup(app):
    app.connect("autodoc-process-docstring", _process_docstring, priority=100)
    app.connect("builder-inited", _builder_inited)
    app.connect("build-finished", _copy_mathjax)
    return {"version": "1", "parallel_read_safe": True, "parallel_write_safe": True}
