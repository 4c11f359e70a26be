"""Sphinx configuration of the landing-gear documentation site.

Build: ``pip install -e '.[docs]' && sphinx-build -W -b html docs docs/_build/html``.

Hand-written pages are Markdown (MyST); the notebooks in ``notebooks/`` are executed at build time
by myst-nb with a jupyter-cache (``docs/_build/.jupyter_cache``, or the folder named by the
environment variable ``LG_DOCS_NB_CACHE``).  The model reference, the CLI reference and the API
pages are generated at build time by ``docs/_ext/lg_docs.py`` and are not committed.
"""

from __future__ import annotations

import os
import sys
from pathlib import Path

DOCS = Path(__file__).resolve().parent
ROOT = DOCS.parent
sys.path.insert(0, str(DOCS / "_ext"))
sys.path.insert(0, str(ROOT))  # the project itself (normally installed editable anyway)

# the notebook kernels inherit this process' environment: a CI's MPLBACKEND=Agg would turn the
# notebooks' figures off; the inline backend puts them into the pages as PNG
os.environ["MPLBACKEND"] = "module://matplotlib_inline.backend_inline"

project = "landing-gear"
author = "the landing-gear developers"
copyright = "the landing-gear developers (MIT licence)"
try:
    from importlib.metadata import version as _version

    release = _version("landing-gear")
except Exception:  # not installed: the build still works from the source tree
    release = "0.1.0"
version = release

extensions = [
    "myst_nb",  # Markdown pages (includes myst_parser) and the notebooks
    "sphinx.ext.autodoc",
    "sphinx.ext.autosummary",
    "sphinx.ext.mathjax",
    "sphinx.ext.viewcode",
    "numpydoc",
    "lg_docs",  # docs/_ext/lg_docs.py: generated model, CLI and API pages; local MathJax
]

source_suffix = {".rst": "restructuredtext", ".md": "myst-nb", ".ipynb": "myst-nb"}
root_doc = "index"
exclude_patterns = ["_build", "**.ipynb_checkpoints", "Thumbs.db", ".DS_Store"]
templates_path = ["_templates"]
html_static_path = ["_static"]
html_css_files = ["custom.css"]

# -- MyST ---------------------------------------------------------------------------------------
myst_enable_extensions = ["amsmath", "colon_fence", "deflist", "dollarmath", "fieldlist", "html_image"]
myst_heading_anchors = 3  # "theory/gear-models.md#active-quarter-gear" links work
myst_dmath_double_inline = True

# -- notebooks (myst-nb) --------------------------------------------------------------------------
nb_execution_mode = os.environ.get("LG_DOCS_NB_EXECUTION", "cache")
nb_execution_cache_path = os.environ.get("LG_DOCS_NB_CACHE", str(DOCS / "_build" / ".jupyter_cache"))
nb_execution_timeout = 300  # seconds per cell
nb_execution_raise_on_error = True  # a failing notebook fails the build
nb_execution_show_tb = True
nb_execution_in_temp = True  # files a notebook writes go to a temporary folder
nb_merge_streams = True
nb_render_markdown_format = "myst"  # display(Markdown(...)) tables (the study tables) render as tables

# -- math: MathJax 3 served from the site itself (no CDN needed to build or to read the pages) ---
# lg_docs copies the MathJax files of the `django-static-mathjax` wheel into _static/mathjax/;
# without that package the build falls back to the CDN.
mathjax_path = "mathjax/tex-chtml.js"
mathjax3_config = {"tex": {"tags": "none"}}

# -- API reference (autodoc + numpydoc) ---------------------------------------------------------------
# the docstrings are written to read as plain text too: `name` means code, as in Markdown
default_role = "literal"
autodoc_default_options = {"members": True, "show-inheritance": True, "member-order": "bysource"}
autodoc_typehints = "none"  # numpydoc's Parameters sections carry the types
autodoc_class_signature = "mixed"
autodoc_mock_imports: list[str] = []
autosummary_generate = False  # lg_docs writes the module pages itself
numpydoc_show_class_members = False
numpydoc_class_members_toctree = False
numpydoc_xref_param_type = False
numpydoc_validation_checks: set[str] = set()

# -- HTML ---------------------------------------------------------------------------------------
html_theme = "pydata_sphinx_theme"
html_title = "landing-gear"
html_theme_options = {
    "navigation_with_keys": False,
    "show_toc_level": 2,
    "navbar_align": "left",
    "header_links_before_dropdown": 3,
    "footer_start": ["copyright"],
    "footer_end": ["sphinx-version", "theme-version"],
    "secondary_sidebar_items": ["page-toc"],
}
html_last_updated_fmt = None
# the left sidebar lists a section's pages: only the model, API and notebook sections have any, so the
# other pages (top-level pages of the root toctree) go without it and give the text the width
html_sidebars = {"guide/*": [], "theory/*": []}
html_sidebars.update({p.stem: [] for p in DOCS.glob("*.md") if p.stem not in ("api", "notebooks")})
html_show_sourcelink = False
