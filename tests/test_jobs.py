"""Worker processes for independent jobs (sim.numerics.jobs): results, errors, compile records, pickled models."""

import os
import pickle

import pytest

from sim.numerics import compiled
from sim.errors import InputError, ParameterError
from sim.numerics.jobs import WORKER_COMPILATIONS, JobPool, default_workers
from sim.core.model import get_model


def _fail(value):
    raise ParameterError(f"m1 must be > 0 kg, got {value}")


def _pretend_compile(name):
    compiled.COMPILATIONS.append((name, 1.5))
    return os.getpid()


def test_one_worker_runs_in_this_process_in_order():
    with JobPool(workers=1) as pool:
        futures = [pool.submit(pow, 2, k) for k in range(5)]
        pid = pool.submit(os.getpid)
    assert [f.result() for f in futures] == [1, 2, 4, 8, 16]
    assert pid.result() == os.getpid()


def test_workers_are_other_processes_and_return_errors_and_compilations():
    n0, w0 = len(compiled.COMPILATIONS), len(WORKER_COMPILATIONS)
    with JobPool(workers=2) as pool:
        pid = pool.submit(_pretend_compile, "lg_test.so")
        bad = pool.submit(_fail, -5.0)
    assert pid.result() != os.getpid()
    with pytest.raises(ParameterError, match="m1 must be > 0 kg, got -5.0"):
        bad.result()
    assert WORKER_COMPILATIONS[w0:] == [("lg_test.so", 1.5)]  # the worker's record reached this process
    assert len(compiled.COMPILATIONS) == n0  # ... as a worker's, not this process's own


def test_worker_count_is_validated(monkeypatch):
    monkeypatch.setenv("LANDING_GEAR_WORKERS", "3")
    assert default_workers() == 3
    for bad in ("0", "two", "-1"):
        monkeypatch.setenv("LANDING_GEAR_WORKERS", bad)
        with pytest.raises(InputError, match="LANDING_GEAR_WORKERS must be an integer >= 1"):
            default_workers()
    with pytest.raises(InputError, match="workers must be an integer >= 1, got 0"):
        JobPool(workers=0)


def test_models_pickle_by_name_and_table_sizes():
    m = get_model("nonlinear").with_tables({"pin": 5})
    back = pickle.loads(pickle.dumps(m))
    assert back is m  # the same family object: the same compiled integrators
    assert back.table_sizes == {"pin": 5, "tyre": 2}
