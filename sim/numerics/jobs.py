"""Independent jobs in worker processes: the report's optimisations and sections run side by side.

IPOPT's linear solver (MUMPS) is not thread-safe, so independent NLP solves cannot share one
process; :class:`JobPool` runs them in worker *processes* (started with ``spawn``: a clean
interpreter that imports :mod:`sim`, never a fork of a process holding CasADi threads).  Each job
is a top-level function with picklable arguments and result.  The compiled libraries they build go
to the shared on-disk cache (:mod:`sim.numerics.compiled`, :mod:`sim.numerics.nlpsol_cache`): a library compiled by
one worker is loaded by the others and by later runs.

The number of workers is ``$LANDING_GEAR_WORKERS`` when set (an integer ≥ 1), else the number of
CPUs this process may use, at most :data:`MAX_WORKERS`.  With one worker the jobs run in this
process, in submission order, with no pool (same results: every job is deterministic).

Example
-------
>>> from sim.numerics.jobs import JobPool
>>> with JobPool(workers=1) as pool:
...     f = pool.submit(pow, 2, 10)
>>> f.result()
1024
"""

from __future__ import annotations

import multiprocessing
import os
from concurrent.futures import Future, ProcessPoolExecutor
from contextlib import contextmanager

from ..errors import InputError

#: most worker processes started by default (the studies have at most a handful of long jobs)
MAX_WORKERS = 4
#: the C compilations made by finished worker jobs, as :data:`sim.numerics.compiled.COMPILATIONS` records
#: this process's own: (library file name, compiler wall seconds)
WORKER_COMPILATIONS: list[tuple[str, float]] = []


def default_workers() -> int:
    """Workers of a :class:`JobPool`: ``$LANDING_GEAR_WORKERS``, else the usable CPUs (≤ :data:`MAX_WORKERS`).

    Returns
    -------
    int

    Raises
    ------
    InputError
        ``$LANDING_GEAR_WORKERS`` set to something other than an integer ≥ 1.
    """
    env = os.environ.get("LANDING_GEAR_WORKERS")
    if env is not None:
        try:
            n = int(env)
        except ValueError:
            n = 0
        if n < 1:
            raise InputError(f"LANDING_GEAR_WORKERS must be an integer >= 1, got {env!r}")
        return n
    usable = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else (os.cpu_count() or 1)
    return max(1, min(MAX_WORKERS, usable))


class JobPool:
    """A pool of worker processes for independent jobs (or this process alone, with one worker).

    Parameters
    ----------
    workers : int, optional
        Worker processes (default :func:`default_workers`); 1 runs every job in this process.

    Notes
    -----
    Use as a context manager; leaving it waits for the submitted jobs and stops the workers.
    A job's exception is raised by its future's ``result()``.
    """

    def __init__(self, workers: int | None = None):
        n = default_workers() if workers is None else workers
        if isinstance(n, bool) or not isinstance(n, int) or n < 1:
            raise InputError(f"workers must be an integer >= 1, got {workers!r}")
        self.workers = n
        self._executor = None if n == 1 else ProcessPoolExecutor(
            max_workers=n, mp_context=multiprocessing.get_context("spawn"))

    def submit(self, fn, *args, **kwargs) -> Future:
        """Run ``fn(*args, **kwargs)`` in a worker (or now, in this process, with one worker).

        Parameters
        ----------
        fn : callable
            A module-level function (picklable), as are its arguments and result.
        *args, **kwargs
            Its arguments.

        Returns
        -------
        concurrent.futures.Future
        """
        if self._executor is not None:
            inner = self._executor.submit(_tallied, fn, *args, **kwargs)
            outer: Future = Future()
            inner.add_done_callback(lambda f: _deliver(f, outer))
            return outer
        fut: Future = Future()
        try:
            fut.set_result(fn(*args, **kwargs))
        except Exception as err:  # noqa: BLE001  (delivered by result(), as a worker's would be)
            fut.set_exception(err)
        return fut

    def close(self) -> None:
        """Wait for the submitted jobs and stop the workers."""
        if self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=False)
            self._executor = None

    def __enter__(self) -> "JobPool":
        return self

    def __exit__(self, *exc) -> None:
        if exc[0] is not None and self._executor is not None:
            self._executor.shutdown(wait=True, cancel_futures=True)
            self._executor = None
        self.close()


@contextmanager
def borrowed(pool: JobPool | None):
    """``pool`` itself (left open for its owner), or a new :class:`JobPool` closed on leaving.

    Parameters
    ----------
    pool : JobPool or None

    Yields
    ------
    JobPool
    """
    if pool is not None:
        yield pool
        return
    with JobPool() as own:
        yield own


def _tallied(fn, *args, **kwargs):
    """Run a job in a worker; return its result and the C compilations it made there."""
    from . import compiled

    before = len(compiled.COMPILATIONS)
    try:
        return fn(*args, **kwargs), compiled.COMPILATIONS[before:], None
    except Exception as err:  # noqa: BLE001  (re-raised in the submitting process)
        return None, compiled.COMPILATIONS[before:], err


def _deliver(inner: Future, outer: Future) -> None:
    """Copy a worker's result (or exception) to ``outer`` and its compilations to :data:`WORKER_COMPILATIONS`."""
    try:
        result, made, err = inner.result()
    except BaseException as crash:  # noqa: BLE001  (the worker died or the result did not unpickle)
        outer.set_exception(crash)
        return
    WORKER_COMPILATIONS.extend(made)
    if err is not None:
        outer.set_exception(err)
    else:
        outer.set_result(result)
