"""Monte Carlo tables equal, bit for bit, those of the parent commit (issue 18, item 3).

tests/data/montecarlo_reference.npz was written on main at 0ddeb76, before the batched runway
synthesis and the vectorised parameter sampling, by tests/data/montecarlo_reference.py (its
docstring tells how); every case's keyword arguments are stored in the file.  The RK4 integrator
is unchanged (for the linear models: ``integrator="rk4"``), so every number must be the same
(``np.array_equal``), locally and through Dask.
"""

import json
from pathlib import Path

import numpy as np
import pytest

from sim.model import get_model
from sim.montecarlo import monte_carlo

REF = np.load(Path(__file__).parent / "data" / "montecarlo_reference.npz")
CASES = sorted(k[:-len("_kwargs")] for k in REF.files if k.endswith("_kwargs"))


def _kwargs(case):
    """The case's arguments; linear models on the RK4 batch, the integrator of the parent commit (their
    default is now the exact discretisation, whose tables are compared statistically in test_montecarlo_exact)."""
    kw = json.loads(str(REF[f"{case}_kwargs"]))
    return {**kw, "integrator": "rk4"} if get_model(kw["model"]).linear else kw


def _check(case, res):
    assert res.columns == list(REF[f"{case}_columns"]), case
    ref = REF[f"{case}_table"]
    diff = np.abs(res.table - ref).max()
    assert np.array_equal(res.table, ref), f"{case}: the table differs from the parent commit's (max |diff| {diff:.3g})"


@pytest.mark.parametrize("case", CASES)
def test_local_tables_equal_the_parent_commit(case):
    kw = _kwargs(case)
    _check(case, monte_carlo(**kw, progress=False, theory=False))


def test_written_table_and_resume_equal_the_parent_commit(tmp_path):
    """The samples.csv text parses to the same table, and a resumed run (chunks reused) gives it again."""
    kw = _kwargs("passive_e")
    res = monte_carlo(**kw, out=tmp_path, progress=False, theory=False)
    _check("passive_e", res)
    lines = (tmp_path / "samples.csv").read_text().splitlines()
    assert np.array_equal(np.array([[float(v) for v in line.split(",")] for line in lines[1:]]), REF["passive_e_table"])
    (tmp_path / "chunks" / "chunk_000001.csv").unlink()
    again = monte_carlo(**kw, out=tmp_path, progress=False, theory=False)
    assert again.info["chunks_reused"] == len(again.config.chunks()) - 1
    _check("passive_e", again)


def test_threads_and_chunk_sizes_keep_the_parent_commit_tables():
    """Other chunkings and thread counts give the same bits (sample i depends on (seed, i) only)."""
    kw = {**_kwargs("passive_c"), "chunk_size": 7}
    _check("passive_c", monte_carlo(**kw, workers=2, progress=False, theory=False))
    kw = {**_kwargs("passive_e"), "chunk_size": 12}
    _check("passive_e", monte_carlo(**kw, workers=1, progress=False, theory=False))


def test_dask_tables_equal_the_parent_commit():
    pytest.importorskip("distributed")
    for case in ("passive_c", "pitch"):
        _check(case, monte_carlo(**_kwargs(case), backend="dask", workers=2, progress=False, theory=False))
