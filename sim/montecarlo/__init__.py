"""Monte Carlo over random runways and parameter uncertainty (docs/guide/montecarlo.md).

It changes when the Monte Carlo studies do.  May import :mod:`sim.oleo`, :mod:`sim.simulation`,
:mod:`sim.aircraft`, :mod:`sim.covariance` and the layers below; not :mod:`sim.active` or
:mod:`sim.study` (independent studies).

:func:`monte_carlo` runs N samples (runway realisation i and parameter draw i seeded from
``(seed, i)``), batched through one CasADi Function (:class:`BatchSimulator`), chunked and
resumable on disk, locally (threads) or on Dask distributed; stiff models (the nonlinear gear) run
per sample through CVODES (:class:`CvodesBatchSimulator`).  Multi-gear aircraft models (``pitch``,
``full``) run through the same batch with every gear on the sample's runway at its own position
(``tracks="same"`` or ``"independent"``; :mod:`sim.montecarlo.runner`).
"""

from .batch import BatchSimulator
from .config import MonteCarloConfig
from .cvodes_batch import CvodesBatchSimulator
from .evaluate import evaluate_chunk
from .result import MonteCarloResult
from .runner import monte_carlo
from .sampling import Distribution, parse_distribution, parse_uncertainty, runway_seed, sample_parameters
from .signals import SIGNALS, check_batchable, monitored_signals
from .stats import summarise, t975
from .theory import aircraft_frequency_domain_rms, frequency_domain_rms

__all__ = ["monte_carlo", "MonteCarloResult", "MonteCarloConfig", "BatchSimulator", "CvodesBatchSimulator",
           "SIGNALS", "check_batchable", "monitored_signals", "evaluate_chunk", "frequency_domain_rms",
           "aircraft_frequency_domain_rms", "Distribution", "parse_distribution", "parse_uncertainty",
           "runway_seed", "sample_parameters", "summarise", "t975"]
