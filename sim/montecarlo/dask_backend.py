"""Dask distributed backend for :func:`sim.montecarlo.monte_carlo` (optional extra ``distributed``).

* ``scheduler=None``: a :class:`distributed.LocalCluster` of ``workers`` processes (one thread
  each) is started and closed with the run;
* ``scheduler="tcp://host:port"``: an existing cluster is used (the workers need this package
  installed; start them with ``MALLOC_MMAP_THRESHOLD_=33554432`` for full speed, see
  :data:`WORKER_ENV`).

The CasADi Function travels as its ``Function.serialize()`` text inside the batch spec
(scattered once to every worker) and is rebuilt with ``Function.deserialize`` and compiled in
each worker (cached per process and on disk), so workers run exactly the numerics of the
local path; chunks are computed by the same :func:`~sim.montecarlo.evaluate.evaluate_chunk`.
Completed chunks are yielded as they arrive (the caller writes them atomically and updates
the progress bar).  A worker that dies has its chunks rescheduled by Dask.
"""

from __future__ import annotations

from ..errors import InputError, SchedulerError
from .evaluate import evaluate_chunk

CONNECT_TIMEOUT_S = 10.0
#: environment of LocalCluster worker processes.  Dask's nanny sets MALLOC_TRIM_THRESHOLD_=65536,
#: which (as any explicit malloc tuning) freezes glibc's mmap threshold at 128 KiB, so every
#: NumPy temporary of a 10 s run (0.3-1.3 MB) is mmapped and unmapped again: chunks ran 1.5-1.8x
#: slower in workers than in the client.  A 32 MiB mmap threshold restores the local speed and
#: keeps Dask's trimming of freed memory.
WORKER_ENV = {"MALLOC_MMAP_THRESHOLD_": 32 * 1024 * 1024}


def _distributed():
    try:
        import distributed
    except ImportError:
        raise InputError("the Dask backend needs the optional extra: pip install 'landing-gear[distributed]'") from None
    return distributed


def connect(scheduler: str | None, workers: int = 2):
    """A Dask client: on ``scheduler``, or on a new LocalCluster of ``workers`` processes.

    Parameters
    ----------
    scheduler : str or None
        ``tcp://host:port`` of a running scheduler, or None for a LocalCluster.
    workers : int
        LocalCluster worker processes (ignored with ``scheduler``).

    Returns
    -------
    distributed.Client

    Raises
    ------
    SchedulerError
        The scheduler cannot be reached within 10 s.
    """
    distributed = _distributed()
    import dask

    if scheduler is None:
        with dask.config.set({f"distributed.nanny.pre-spawn-environ.{k}": v for k, v in WORKER_ENV.items()}):
            cluster = distributed.LocalCluster(n_workers=int(workers), threads_per_worker=1, processes=True,
                                               dashboard_address=None, silence_logs=40)
        client = distributed.Client(cluster)
        client._lg_cluster = cluster
        return client
    if not isinstance(scheduler, str) or "://" not in scheduler:
        raise InputError(f"scheduler must be an address like tcp://host:port, got {scheduler!r}")
    try:
        with dask.config.set({"distributed.comm.timeouts.connect": f"{CONNECT_TIMEOUT_S}s"}):
            client = distributed.Client(scheduler, timeout=f"{CONNECT_TIMEOUT_S}s")
    except (OSError, TimeoutError, ValueError) as exc:
        raise SchedulerError(f"cannot reach the Dask scheduler at {scheduler} within {CONNECT_TIMEOUT_S:g} s "
                             f"({type(exc).__name__}: {exc}); expected a running scheduler "
                             "(start one with `dask scheduler`) or omit --scheduler for a local cluster") from None
    client._lg_cluster = None
    return client


def close(client) -> None:
    """Close the client and the LocalCluster it owns (if any).

    Parameters
    ----------
    client : distributed.Client
    """
    cluster = getattr(client, "_lg_cluster", None)
    try:
        client.close()
    finally:
        if cluster is not None:
            cluster.close()


#: chunks in flight per worker thread (the rest are submitted as chunks complete)
IN_FLIGHT_PER_WORKER = 4


def run_chunks(client, spec: dict, config: dict, chunks, P):
    """Compute chunks on the cluster; yields ``((c, start, stop), metrics)`` as they complete.

    The spec (with the serialized CasADi Function) is scattered once to every worker; chunks are
    submitted a few per worker thread ahead (:data:`IN_FLIGHT_PER_WORKER`) and refilled as they
    complete, so a run of 10^6 samples does not queue 15 625 tasks (and their parameter blocks) at
    once.  A task carries only its sample range, its parameter rows and the small run configuration.

    Parameters
    ----------
    client : distributed.Client
    spec : dict
        :meth:`BatchSimulator.spec` (contains the serialized CasADi Function).
    config : dict
        :meth:`MonteCarloConfig.to_dict`.
    chunks : list of (int, int, int)
        ``(chunk index, start, stop)``.
    P : numpy.ndarray, shape (N, np)
        All parameter vectors.

    Yields
    ------
    tuple
        ``((c, start, stop), metrics (stop-start, m))``.
    """
    distributed = _distributed()

    if not chunks:
        return
    spec_f = client.scatter(spec, broadcast=True)
    threads = sum(client.nthreads().values()) or 1
    todo = iter(chunks)
    futures = {}

    def submit():
        ch = next(todo, None)
        if ch is None:
            return None
        c, s, e = ch
        fut = client.submit(evaluate_chunk, spec_f, config, s, e, P[s:e], 1,
                            key=f"lg-mc-chunk-{c}-{s}-{e}-{config['seed']}-{id(spec)}", pure=False)
        futures[fut] = ch
        return fut

    first = [f for f in (submit() for _ in range(IN_FLIGHT_PER_WORKER * threads)) if f is not None]
    done = distributed.as_completed(first)
    try:
        for fut in done:
            nxt = submit()
            if nxt is not None:
                done.add(nxt)
            yield futures.pop(fut), fut.result()
    finally:
        for fut in futures:
            fut.cancel()
