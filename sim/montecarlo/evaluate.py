"""Metrics of one chunk of samples (:func:`evaluate_chunk`), the same in this process and in Dask
workers: the simulator is rebuilt from its plain-data spec (:func:`simulator_from_spec`)."""

from __future__ import annotations

import json
import threading
from concurrent.futures import ThreadPoolExecutor
from functools import lru_cache

import numpy as np

from . import sampling
from .batch import BatchSimulator
from .config import MonteCarloConfig


def evaluate_chunk(spec: dict, config: dict, start: int, stop: int, P, n_threads: int = 1) -> np.ndarray:
    """Metrics of samples ``start .. stop-1`` (top-level: runs in Dask workers too).

    Single-tyre runs on a simulator with ``evaluate_batch(x0, P, batch, n_threads)`` get the
    chunk's runways as one :class:`~sim.runway.random_batch.RandomRunwayBatch` (synthesised in
    the simulator's worker threads; bit-identical to the per-sample runways unless the simulator
    sets ``exact_runways = False``, then by one FFT); aircraft runs (per-sample gear delays) and
    simulators without it get one runway object per sample through ``evaluate_runways``,
    synthesised together all the same (:meth:`RandomRunwayBatch.runways
    <sim.runway.random_batch.RandomRunwayBatch.runways>`; one FFT where ``exact_runways`` is False, single-tyre).

    Parameters
    ----------
    spec : dict
        :meth:`BatchSimulator.spec` (the serialized CasADi Function and grid).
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
    """
    sim = simulator_from_spec(spec)
    cfg = MonteCarloConfig(**{k: v for k, v in config.items() if k != "format"})
    x0 = None if sim.kind == "cvodes" else np.zeros(len(sim.model.state_names))  # cvodes: static equilibrium
    if cfg.tracks is None and hasattr(sim, "evaluate_batch"):  # the chunk's runways synthesised together
        batch = cfg.runway_batch(start, stop, exact=getattr(sim, "exact_runways", True))
        out = sim.evaluate_batch(x0, P, batch, n_threads)
        return _check_finite(out, sim, cfg, start, P)
    exact = getattr(sim, "exact_runways", True) or cfg.tracks is not None  # the aircraft's: per-sample delays
    runways = _batch_runways(cfg.runway_batch(start, stop, exact=exact), n_threads)  # synthesised together
    if cfg.tracks is not None:  # aircraft: the gear delays follow each sample's (possibly uncertain) gear positions
        names = sim.model.parameter_names
        runways = [cfg.sample_runway(i, sim.model.params(None, **dict(zip(names, map(float, P[i - start])))),
                                     runways[i - start]) for i in range(start, stop)]
    return _check_finite(sim.evaluate_runways(x0, P, runways, n_threads), sim, cfg, start, P)


#: synthesis thread pools of _batch_runways, by size (kept: their threads keep their work arrays)
_POOLS: dict = {}
_POOLS_LOCK = threading.Lock()


def _batch_runways(batch, n_threads: int) -> list:
    """``batch.runways()``, the synthesis split over ``n_threads`` threads (the FFTs release the GIL)."""
    k, n = len(batch), max(1, int(n_threads))
    if n == 1 or k < 2 * n:
        return batch.runways()
    with _POOLS_LOCK:
        pool = _POOLS.get(n)
        if pool is None:
            pool = _POOLS[n] = ThreadPoolExecutor(max_workers=n, thread_name_prefix="lg-mc-synth")
    g = -(-k // n)
    parts = pool.map(lambda a: batch[a:a + g].runways(), range(0, k, g))
    return [rw for part in parts for rw in part]


def _check_finite(out: np.ndarray, sim, cfg, start: int, P) -> np.ndarray:
    """``out``, or :class:`IntegrationError` naming the first sample with a non-finite metric."""
    from ..errors import IntegrationError

    bad = ~np.all(np.isfinite(out), axis=1)
    if bad.any():
        i = start + int(np.argmax(bad))
        raise IntegrationError(f"sample {i} (runway seed {sampling.runway_seed(cfg.seed, i)}) produced non-finite "
                               f"metrics; parameters {dict(zip(sim.model.parameter_names, P[i - start]))}")
    return out


def simulator_from_spec(spec: dict):
    """:class:`BatchSimulator` or :class:`~sim.montecarlo.cvodes_batch.CvodesBatchSimulator` from its spec.

    Parameters
    ----------
    spec : dict
        As returned by the simulator's ``spec()``.

    Returns
    -------
    BatchSimulator or CvodesBatchSimulator
    """
    if spec.get("kind") == "cvodes":
        from .cvodes_batch import CvodesBatchSimulator

        return CvodesBatchSimulator.from_spec(spec)
    if spec.get("kind") == "oleo_rk4":
        from .oleo_batch import OleoBatchSimulator

        return OleoBatchSimulator.from_spec(spec)
    if spec.get("kind") == "exact":
        return _exact_from_spec(json.dumps(spec, sort_keys=True))
    return BatchSimulator.from_spec(spec)


@lru_cache(maxsize=8)
def _exact_from_spec(text: str):
    """One :class:`~sim.montecarlo.discrete_batch.DiscreteBatch` per spec and process (its matrices'
    functions and compiled loop are built once, not per chunk)."""
    from .discrete_batch import DiscreteBatch

    return DiscreteBatch.from_spec(json.loads(text))


def _build_simulator(m, cfg: "MonteCarloConfig", n_steps: int):
    """The simulator of a run: the exact discretisation (linear models, ``cfg.integrator == "exact"``),
    the fixed-step RK4 batch (for a stiff model with ``cfg.integrator == "rk4"`` the oleo gear's, by its
    own step rule), or per-sample CVODES for stiff models."""
    if cfg.integrator == "exact":
        from ..numerics.exact.discretise import input_substeps_for
        from .discrete_batch import DiscreteBatch

        return DiscreteBatch(m, n_steps, cfg.dt, t_skip=cfg.t_skip, constants=cfg.constants,
                             input_substeps=input_substeps_for([cfg.runway(0)], cfg.dt, cfg.t_end))
    if m.default_integrator == "cvodes" and cfg.integrator == "rk4":
        from .oleo_batch import OleoBatchSimulator

        return OleoBatchSimulator(m, n_steps, cfg.dt, cfg.substeps, cfg.t_skip, cfg.constants)
    if m.default_integrator == "cvodes":
        from .cvodes_batch import CvodesBatchSimulator

        rw = cfg.runway(0)
        return CvodesBatchSimulator(m, n_steps, cfg.dt, cfg.t_skip, cfg.speed, rw.grid_spacing,
                                    rw.realisation_length, cfg.constants)
    return BatchSimulator(m, n_steps, cfg.dt, cfg.substeps, cfg.t_skip, cfg.constants)
