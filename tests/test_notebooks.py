"""The notebooks execute top to bottom without error, each within 2 minutes (docs/index.md, issue 6)."""

import time
from pathlib import Path

import nbformat
import pytest
from nbclient import NotebookClient

NOTEBOOKS = sorted((Path(__file__).resolve().parent.parent / "notebooks").glob("*.ipynb"))


def test_notebooks_exist():
    assert [p.name for p in NOTEBOOKS] == ["01_derivation.ipynb", "02_seed_reproduction.ipynb",
                                           "03_optimisation.ipynb", "04_active_limit.ipynb", "05_shimmy.ipynb",
                                           "06_shimmy_nonlinear.ipynb", "07_two_stage.ipynb", "08_spin_up.ipynb",
                                           "09_identification.ipynb"]


#: the optimisation notebooks compile and solve NLPs (about 50 s and 40 s from an empty cache): pytest -m slow
SLOW = ("03_optimisation", "04_active_limit")


@pytest.mark.parametrize("path", [pytest.param(p, marks=pytest.mark.slow) if p.stem in SLOW else p
                                  for p in NOTEBOOKS], ids=[p.stem for p in NOTEBOOKS])
def test_notebook_runs(path, tmp_path):
    nb = nbformat.read(path, as_version=4)
    assert all(not c.get("outputs") for c in nb.cells if c.cell_type == "code"), f"{path.name}: outputs not stripped"
    t0 = time.perf_counter()
    NotebookClient(nb, timeout=120, kernel_name="python3", resources={"metadata": {"path": str(tmp_path)}}).execute()
    elapsed = time.perf_counter() - t0
    assert elapsed < 120, f"{path.name} took {elapsed:.0f} s (limit 120 s)"
