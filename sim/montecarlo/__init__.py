"""Monte Carlo over random runways and parameter uncertainty (docs/guide/montecarlo.md).

It changes when the Monte Carlo studies do.  May import :mod:`sim.oleo`, :mod:`sim.simulation`,
:mod:`sim.aircraft`, :mod:`sim.covariance` and the layers below; not :mod:`sim.active` or
:mod:`sim.study` (independent studies).

:func:`monte_carlo` runs N samples (runway realisation i and parameter draw i seeded from
``(seed, i)``), chunked and resumable on disk, locally (threads) or on Dask distributed; its time
grid and execution are option objects (:class:`TimeGrid`, :class:`Execution`) or flat keywords.
A chunk of samples is computed by one engine (:class:`SampleBatchEngine`, chosen by
:func:`engine_for`; :mod:`sim.montecarlo.engines`): the exact discretisation of linear models,
one batched RK4 CasADi Function (:class:`BatchSimulator`), the oleo gear's fixed-step batch, or
per-sample CVODES for stiff models (:class:`CvodesBatchSimulator`).  Multi-gear aircraft models
(``pitch``, ``full``) run with every gear on the sample's runway at its own position
(``tracks="same"`` or ``"independent"``; :mod:`sim.montecarlo.runner`).
"""

from .config import MonteCarloConfig
from .engine import SampleBatchEngine, engine_for, engine_from_spec
from .engines.cvodes import CvodesBatchSimulator
from .engines.rk4 import BatchSimulator
from .evaluate import evaluate_chunk
from .options import Execution, TimeGrid
from .result import MonteCarloResult
from .runner import monte_carlo
from .sampling import Distribution, parse_distribution, parse_uncertainty, runway_seed, sample_parameters
from .signals import SIGNALS, check_batchable, monitored_signals
from .stats import summarise, t975
from .theory import aircraft_frequency_domain_rms, frequency_domain_rms

__all__ = ["monte_carlo", "MonteCarloResult", "MonteCarloConfig", "TimeGrid", "Execution", "SampleBatchEngine",
           "engine_for", "engine_from_spec", "BatchSimulator", "CvodesBatchSimulator",
           "SIGNALS", "check_batchable", "monitored_signals", "evaluate_chunk", "frequency_domain_rms",
           "aircraft_frequency_domain_rms", "Distribution", "parse_distribution", "parse_uncertainty",
           "runway_seed", "sample_parameters", "summarise", "t975"]
