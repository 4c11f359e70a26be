"""The documentation site's generated pages say what the generated modules say.

The site itself (``sphinx-build -W``) and the browser check are run by ``.ci/run``, not here: these
tests call the page generators of ``docs/_ext/`` directly and stay fast.
"""

import ast
import re
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

from sim.core.model import get_model, registry

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "docs" / "_ext"))

import model_pages  # noqa: E402  (docs/_ext, no Sphinx import)
import reference_pages  # noqa: E402

MATH_BLOCK = re.compile(r"^(`{3,})\{math\}\n(.*?)\n\1$", re.S | re.M)


def _module_latex(path: Path) -> dict:
    """The LATEX dict of a generated module, read from its source text (not through sim's loader)."""
    tree = ast.parse(path.read_text(encoding="utf-8"))
    for node in tree.body:
        if isinstance(node, ast.Assign) and any(getattr(t, "id", None) == "LATEX" for t in node.targets):
            return ast.literal_eval(node.value)
    raise AssertionError(f"{path} has no LATEX dict")


def _math_blocks(page: str) -> list[str]:
    return [m.group(2) for m in MATH_BLOCK.finditer(page)]


def test_quarter_passive_page_shows_the_modules_matrices_exactly():
    latex = _module_latex(ROOT / "generated" / "quarter_passive.py")
    blocks = _math_blocks(model_pages.model_page("quarter_passive"))
    for key in ("M", "C", "K", "F", "A", "B"):
        assert f"{key} = {latex[key]}" in blocks, f"{key} of generated/quarter_passive.py is not on the page verbatim"
    assert latex["eom"] in blocks
    forces = [k for k in latex if k.startswith("force:")]
    assert forces and all(any(b.endswith(" = " + latex[k]) for b in blocks) for k in forces)
    assert len(blocks) == len(latex), "one display-math block per LATEX entry, no more"


@pytest.mark.parametrize("name", list(registry()))
def test_every_bundled_model_page_lists_every_parameter(name):
    model = get_model(name)
    page = model_pages.model_page(name)
    assert page.splitlines()[1] == f"# {model_pages.md(model.title)}"
    # every scalar and every table column (its entries <column><k> depend on the knot count)
    names = {n for n, _, _ in model.module.PARAMETERS} | {row["name"] for row in model.params_class.info()}
    missing = sorted(p for p in names if f"`{p}`" not in page)
    assert not missing, f"{name}: parameters missing from its page: {missing}"
    for table in (model.module.STATES, model.module.INPUTS, model.module.OUTPUTS):
        for signal, unit, _ in table:
            assert f"| `{signal}` | {model_pages.md(unit)} |" in page
    blocks = _math_blocks(page)
    assert all(any(b == v or b.endswith(" = " + v) for b in blocks) for v in model.module.LATEX.values())


def test_models_index_lists_every_model():
    index = model_pages.models_index()
    toctree = index.split("```{toctree}", 1)[1]
    assert [line for line in toctree.splitlines() if line and not line.startswith((":", "`"))] == list(registry())


def test_cli_page_has_every_command():
    from sim.cli import build_parser

    page = reference_pages.cli_page()
    sub = next(a for a in build_parser()._actions if hasattr(a, "choices") and isinstance(a.choices, dict))
    assert all(f"## `landing-gear {c}`" in page for c in sub.choices)
    assert not re.search(r"^#{3,} ", page, re.M), "heading levels must not jump (MyST warns, -W fails)"


def test_api_pages_cover_the_public_modules():
    wanted = {"sim", "sim.core.model", "sim.core.linear", "sim.core.params", "sim.simulation.simulate", "sim.simulation.result", "sim.runway", "sim.study",
              "sim.active.optimise", "sim.active.aircraft_pid", "sim.active.damping", "sim.active.ziegler_nichols",
              "sim.oleo.drop", "sim.oleo.pin", "sim.oleo.equilibrium", "sim.montecarlo", "sim.covariance",
              "sim.errors", "sim.core.traits", "sim.io.atomic", "derive.symbols", "derive.description", "derive.elements"}
    assert wanted <= set(reference_pages.API_MODULES)
    page = reference_pages.api_page()
    assert all(f"api/{m}" in page for m in reference_pages.API_MODULES)
    import sim

    sim_page = reference_pages.api_module_page("sim")
    assert all(f".{n}" in sim_page for n in sim.__all__)


def test_plain_text_bars_are_escaped_outside_literals():
    from lg_docs import escape_bars

    lines = ["Bound on |z1 − z2| [m], ``{\"P\"|\"PI\"}`` and :math:`|x|`.", "The NLP is::", "", "    |a| ≤ 1",
             "after |b|", ">>> 1 | 2", "| a line block"]
    assert escape_bars(lines) == ["Bound on \\|z1 − z2\\| [m], ``{\"P\"|\"PI\"}`` and :math:`|x|`.", "The NLP is::", "",
                                  "    |a| ≤ 1", "after \\|b\\|", ">>> 1 | 2", "| a line block"]


def test_no_design_file_references_in_tracked_files():
    if shutil.which("git") is None or not (ROOT / ".git").exists():
        pytest.skip("not a git work tree")
    # the patterns are spelt so that this file does not match itself: SPE[C] and ../share[d]; whole words, so
    # that a licence's "SPECIAL" (the FMI headers of sim/export) is no reference
    found = subprocess.run(["git", "grep", "-n", "-w", "-e", "SPE[C]", "-e", r"\.\./share[d]"], cwd=ROOT,
                           capture_output=True, text=True)
    assert found.returncode == 1, f"references to the design file remain:\n{found.stdout[:4000]}"


# -- the browser check of .ci/run, on a tiny site (needs Chromium: slow-marked, skipped without it) ------------

def _tiny_site(folder: Path, *, mathjax: bool, image: str) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    folder.mkdir()
    fig = plt.figure(figsize=(1, 1))
    fig.savefig(folder / "ok.png")
    plt.close(fig)
    script = ""
    if mathjax:
        from lg_docs import mathjax_source

        shutil.copytree(mathjax_source(), folder / "mathjax")
        script = '<script defer src="mathjax/tex-chtml.js"></script>'
    (folder / "index.html").write_text(
        f"<!DOCTYPE html><html><head><title>t</title>{script}</head><body>"
        f'<div class="math">\\[M = \\left[\\begin{{matrix}}m_1 & 0\\\\0 & m_2\\end{{matrix}}\\right]\\]</div>'
        f'<img src="{image}"></body></html>', encoding="utf-8")


@pytest.mark.slow
@pytest.mark.skipif(not Path("/usr/bin/chromium").exists(), reason="needs /usr/bin/chromium")
@pytest.mark.parametrize("mathjax, image, status", [(True, "ok.png", 0), (False, "ok.png", 1), (True, "missing.png", 1)],
                         ids=["good", "math-not-rendered", "broken-image"])
def test_browser_check_fails_on_unrendered_math_or_broken_images(tmp_path, mathjax, image, status):
    pytest.importorskip("websockets")
    pytest.importorskip("mathjax")
    site = tmp_path / "site"
    _tiny_site(site, mathjax=mathjax, image=image)
    run = subprocess.run([sys.executable, str(ROOT / ".ci" / "browser_check.py"), str(site), "index.html",
                          "--expect-math", "index.html", "--out", str(tmp_path / "shots")],
                         capture_output=True, text=True, timeout=300)
    assert run.returncode == status, run.stdout + run.stderr
    assert (tmp_path / "shots" / "index.png").stat().st_size > 1000
