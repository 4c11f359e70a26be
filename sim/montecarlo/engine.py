"""One interface for the Monte Carlo's sample-batch engines (:class:`SampleBatchEngine`), the choice of a run's
engine (:func:`engine_for`) and its rebuilding from plain data in a worker (:func:`engine_from_spec`).

A *sample batch* is k samples of one run: their parameter vectors ``P`` (k, np) and their runways
(single-tyre runs: one :class:`~sim.runway.random_batch.RandomRunwayBatch` of the chunk's
realisations; aircraft runs: one mapping ground input → profile per sample).  An engine turns it
into the metrics (k, m), in the order of its ``metric_names``, whichever algorithm it runs:

* ``"exact"``: :class:`~sim.montecarlo.engines.exact.DiscreteBatch`, the exact discretisation of linear
  models (their default integrator ``"exact"``);
* ``"rk4"``: :class:`~sim.montecarlo.engines.rk4.BatchSimulator`, fixed-step RK4 of the non-stiff models
  (linear ones with ``integrator="rk4"``);
* ``"oleo_rk4"``: :class:`~sim.montecarlo.engines.oleo_rk4.OleoBatchSimulator`, fixed-step RK4 of the oleo
  gear at its step rule (its default, ``"rk4"``);
* ``"cvodes"``: :class:`~sim.montecarlo.engines.cvodes.CvodesBatchSimulator`, per-sample CVODES of stiff
  models (``integrator="cvodes"``).

The spec of an engine is plain data (the serialized CasADi Function where there is one), so a Dask
worker rebuilds exactly the engine of the client; its ``kind`` entry names the class (a spec
without one is the RK4 batch's, as written before the entry existed).
"""

from __future__ import annotations

import importlib
from typing import TYPE_CHECKING, Protocol, runtime_checkable

import numpy as np

from ..errors import InputError

if TYPE_CHECKING:
    from ..core.model import Model

#: engine kind -> (module under sim.montecarlo.engines, class)
ENGINES = {
    "rk4": ("rk4", "BatchSimulator"),
    "exact": ("exact", "DiscreteBatch"),
    "oleo_rk4": ("oleo_rk4", "OleoBatchSimulator"),
    "cvodes": ("cvodes", "CvodesBatchSimulator"),
}


@runtime_checkable
class SampleBatchEngine(Protocol):
    """What every Monte Carlo engine takes and returns.

    Attributes
    ----------
    kind : str
        The engine's key in :data:`ENGINES` (and its spec's ``kind`` entry).
    model : sim.core.model.Model
        The simulated model.
    metric_names : tuple of str
        ``peak_<signal>_<unit>`` then ``rms_<signal>_<unit>``: the columns of the metrics.
    exact_runways : bool
        True: a chunk's runway batch must be synthesised bit-identically to the per-sample
        :class:`~sim.runway.RandomRunway`; False: by one inverse FFT (round-off apart).
    jit : bool
        True when the engine runs compiled C code.
    digest : str
        sha256 identifying the engine's numerics (written to ``montecarlo.json``).
    """

    kind: str
    model: Model
    metric_names: tuple
    exact_runways: bool
    jit: bool

    @property
    def digest(self) -> str:
        """sha256 identifying the numerics."""

    def spec(self) -> dict:
        """Plain data that :meth:`from_spec` rebuilds the engine from (in this or another process)."""

    @classmethod
    def from_spec(cls, spec: dict) -> "SampleBatchEngine":
        """The engine of :meth:`spec` (cached per process where building it is costly)."""

    @classmethod
    def run_substeps(cls, model, P, dt: float, speed: float) -> int:
        """Integration steps per output interval that the samples ``P`` (k, np) need at ``dt`` [s] and ``speed``
        [m/s] (1 for engines without a fixed step); the run configuration's ``substeps``."""

    @classmethod
    def for_run(cls, model, config, n_steps: int) -> "SampleBatchEngine":
        """The engine of a run: ``model``, a :class:`~sim.montecarlo.config.MonteCarloConfig` and its
        ``n_steps`` output intervals."""

    def evaluate_samples(self, x0, P, runways, n_threads: int = 1) -> np.ndarray:
        """Metrics of a sample batch.

        Parameters
        ----------
        x0 : array_like or None
            Initial state (shape (nx,), or (k, nx) where the engine allows); None: the engine's own start
            (rest for the linear and RK4 engines, each sample's static equilibrium for the oleo gear; the
            oleo fixed-step engine reads an array as a deviation from it).
        P : array_like, shape (k, np)
            Parameter vectors [SI] in the model's order.
        runways : RandomRunwayBatch or sequence
            The k samples' runways: a batch (single-tyre models) or one runway (or mapping ground
            input → runway) per sample.
        n_threads : int
            Threads in this process.

        Returns
        -------
        numpy.ndarray, shape (k, m)
            Metrics in :attr:`metric_names` order.
        """


def engine_class(kind: str) -> type:
    """The engine class of ``kind`` (a key of :data:`ENGINES`).

    Parameters
    ----------
    kind : str

    Returns
    -------
    type
        A class implementing :class:`SampleBatchEngine`.

    Raises
    ------
    InputError
        An unknown kind.
    """
    if kind not in ENGINES:
        raise InputError(f"unknown Monte Carlo engine kind {kind!r}; expected one of {', '.join(ENGINES)}")
    module, name = ENGINES[kind]
    return getattr(importlib.import_module(f"{__package__}.engines.{module}"), name)


def engine_kind(model, integrator: str | None) -> str:
    """The engine kind of a run of ``model`` with a validated ``integrator``.

    Parameters
    ----------
    model : sim.core.model.Model
    integrator : {"exact", "rk4", "cvodes"} or None
        As the run configuration holds it (:func:`sim.montecarlo.monte_carlo` validates it): ``"exact"``
        the exact discretisation (linear models); for stiff models (``default_integrator == "cvodes"``)
        ``"rk4"`` the oleo gear's fixed-step batch, else per-sample CVODES; otherwise the RK4 batch.

    Returns
    -------
    str
        A key of :data:`ENGINES`.
    """
    if integrator == "exact":
        return "exact"
    if model.default_integrator == "cvodes":
        return "oleo_rk4" if integrator == "rk4" else "cvodes"
    return "rk4"


def engine_for(model, config, n_steps: int) -> SampleBatchEngine:
    """The engine of a run.

    Parameters
    ----------
    model : sim.core.model.Model
        The run's model (with its tables fitted to the base parameters).
    config : MonteCarloConfig
        The run configuration (grid, window, substeps, constants, integrator).
    n_steps : int
        Output intervals, ``t_end / dt``.

    Returns
    -------
    SampleBatchEngine
    """
    return engine_class(engine_kind(model, config.integrator)).for_run(model, config, n_steps)


def engine_from_spec(spec: dict) -> SampleBatchEngine:
    """The engine of a spec (:meth:`SampleBatchEngine.spec`), in this process or a Dask worker.

    Parameters
    ----------
    spec : dict
        Its ``kind`` entry names the engine (absent: ``"rk4"``).

    Returns
    -------
    SampleBatchEngine
    """
    return engine_class(spec.get("kind", "rk4")).from_spec(spec)
