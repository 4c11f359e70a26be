"""Monte Carlo tables equal those stored from an earlier commit, and agree bit for bit within one run.

tests/data/montecarlo_reference.npz was written on main at 0ddeb76, before the batched runway
synthesis and the vectorised parameter sampling, by tests/data/montecarlo_reference.py (its
docstring tells how); every case's keyword arguments are stored in the file.  The RK4 integrator
is unchanged (for the linear models: ``integrator="rk4"``), so the tables agree with the stored
ones to SIMD round-off (tests/stored.py says why that is a tolerance, not bit-identity).  Within
this run, other chunkings, thread counts, a resumed store and Dask give the local table's bits.
"""

import functools
import json
from pathlib import Path

import numpy as np
import pytest

from sim.core.model import get_model
from sim.montecarlo import monte_carlo

from stored import assert_close_to_stored

REF = np.load(Path(__file__).parent / "data" / "montecarlo_reference.npz")
CASES = sorted(k[:-len("_kwargs")] for k in REF.files if k.endswith("_kwargs"))

pytestmark = pytest.mark.stored_reference


def _kwargs(case):
    """The case's arguments; linear models on the RK4 batch, the integrator of the parent commit (their
    default is now the exact discretisation, whose tables are compared statistically in test_montecarlo_exact)."""
    kw = json.loads(str(REF[f"{case}_kwargs"]))
    return {**kw, "integrator": "rk4"} if get_model(kw["model"]).linear else kw


@functools.cache
def _local(case):
    """The case run locally once in this process: the same-run reference of the bit-identity tests."""
    return monte_carlo(**_kwargs(case), progress=False, theory=False)


def _check_stored(case, res):
    assert res.columns == list(REF[f"{case}_columns"]), case
    assert_close_to_stored(res.table, REF[f"{case}_table"], res.columns, case)


def _check_same_run(case, res, how):
    diff = np.abs(res.table - _local(case).table).max()
    assert np.array_equal(res.table, _local(case).table), f"{case}: {how} differs from the local run (max |diff| {diff:.3g})"


@pytest.mark.parametrize("case", CASES)
def test_local_tables_equal_the_stored_tables(case):
    _check_stored(case, _local(case))


def test_the_tolerance_catches_a_physical_change():
    """A 0.1 % stiffer strut is a physical change, far outside the round-off tolerance."""
    kw = _kwargs("passive_e")
    with pytest.raises(AssertionError, match="stored"):
        _check_stored("passive_e", monte_carlo(**kw, k1=324578.6 * 1.001, progress=False, theory=False))


def test_written_table_and_resume_equal_the_local_run(tmp_path):
    """The samples.csv text parses to the same table, and a resumed run (chunks reused) gives it again."""
    kw = _kwargs("passive_e")
    res = monte_carlo(**kw, out=tmp_path, progress=False, theory=False)
    _check_same_run("passive_e", res, "a run written to a store")
    lines = (tmp_path / "samples.csv").read_text().splitlines()
    assert np.array_equal(np.array([[float(v) for v in line.split(",")] for line in lines[1:]]), res.table)
    (tmp_path / "chunks" / "chunk_000001.csv").unlink()
    again = monte_carlo(**kw, out=tmp_path, progress=False, theory=False)
    assert again.info["chunks_reused"] == len(again.config.chunks()) - 1
    _check_same_run("passive_e", again, "a resumed run")


def test_threads_and_chunk_sizes_give_the_local_bits():
    """Other chunkings and thread counts give the same bits (sample i depends on (seed, i) only)."""
    kw = {**_kwargs("passive_c"), "chunk_size": 7}
    _check_same_run("passive_c", monte_carlo(**kw, workers=2, progress=False, theory=False), "2 threads, chunks of 7")
    kw = {**_kwargs("passive_e"), "chunk_size": 12}
    _check_same_run("passive_e", monte_carlo(**kw, workers=1, progress=False, theory=False), "1 thread, one chunk")


def test_dask_tables_give_the_local_bits():
    for case in ("passive_c", "pitch"):
        _check_same_run(case, monte_carlo(**_kwargs(case), backend="dask", workers=2, progress=False, theory=False), "Dask")
