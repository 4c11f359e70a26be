"""Metrics of one chunk of samples (:func:`evaluate_chunk`), the same in this process and in Dask
workers: the engine is rebuilt from its plain-data spec (:func:`~sim.montecarlo.engine.engine_from_spec`)."""

from __future__ import annotations

import numpy as np

from . import sampling
from .config import MonteCarloConfig
from .engine import engine_from_spec

#: the former name of :func:`~sim.montecarlo.engine.engine_from_spec`
simulator_from_spec = engine_from_spec


def evaluate_chunk(spec: dict, config: dict, start: int, stop: int, P, n_threads: int = 1) -> np.ndarray:
    """Metrics of samples ``start .. stop-1`` (top-level: runs in Dask workers too).

    Single-tyre runs hand the engine the chunk's runways as one
    :class:`~sim.runway.random_batch.RandomRunwayBatch` (synthesised in the engine's worker
    threads; bit-identical to the per-sample runways unless the engine sets ``exact_runways =
    False``, then by one FFT); aircraft runs one mapping ground input → profile per sample, the
    gear delays from each sample's (possibly uncertain) gear positions, the realisations
    synthesised together all the same (:meth:`RandomRunwayBatch.runways
    <sim.runway.random_batch.RandomRunwayBatch.runways>`).  Every engine starts from its own
    initial state (``x0=None``: rest, or each sample's static equilibrium for the oleo gear).

    Parameters
    ----------
    spec : dict
        The engine's :meth:`~sim.montecarlo.engine.SampleBatchEngine.spec`.
    config : dict
        :meth:`MonteCarloConfig.to_dict`.
    start, stop : int
        Sample range.
    P : array_like, shape (stop-start, np)
        Parameter vectors [SI].
    n_threads : int
        Threads in this process.

    Returns
    -------
    numpy.ndarray, shape (stop-start, m)

    Raises
    ------
    IntegrationError
        A sample with a non-finite metric (named with its runway seed and parameters).
    """
    engine = engine_from_spec(spec)
    cfg = MonteCarloConfig(**{k: v for k, v in config.items() if k != "format"})
    runways = cfg.runway_batch(start, stop, exact=engine.exact_runways or cfg.tracks is not None)
    if cfg.tracks is not None:  # aircraft: the gear delays follow each sample's (possibly uncertain) gear positions
        from .engines.common import runway_list

        names = engine.model.parameter_names
        runways = [cfg.sample_runway(i, engine.model.params(None, **dict(zip(names, map(float, P[i - start])))), rw)
                   for i, rw in zip(range(start, stop), runway_list(runways, n_threads))]
    return _check_finite(engine.evaluate_samples(None, P, runways, n_threads), engine, cfg, start, P)


def _check_finite(out: np.ndarray, engine, cfg, start: int, P) -> np.ndarray:
    """``out``, or :class:`IntegrationError` naming the first sample with a non-finite metric."""
    from ..errors import IntegrationError

    bad = ~np.all(np.isfinite(out), axis=1)
    if bad.any():
        i = start + int(np.argmax(bad))
        raise IntegrationError(f"sample {i} (runway seed {sampling.runway_seed(cfg.seed, i)}) produced non-finite "
                               f"metrics; parameters {dict(zip(engine.model.parameter_names, P[i - start]))}")
    return out
