"""The sample-batch engines of the Monte Carlo: one module per integration algorithm.

Every engine implements :class:`sim.montecarlo.engine.SampleBatchEngine` (its metric names, a
plain-data spec and ``from_spec`` for Dask workers, and one evaluation method,
``evaluate_samples(x0, P, runways, n_threads) -> (k, m)``); :func:`sim.montecarlo.engine.engine_for`
chooses one from the model and the integrator, :func:`sim.montecarlo.engine.engine_from_spec`
rebuilds one from its spec.

* :mod:`~sim.montecarlo.engines.rk4`: :class:`~sim.montecarlo.engines.rk4.BatchSimulator` (``"rk4"``),
  fixed-step RK4 of the non-stiff models;
* :mod:`~sim.montecarlo.engines.exact`: :class:`~sim.montecarlo.engines.exact.DiscreteBatch` (``"exact"``),
  the exact discretisation of linear models, and :mod:`~sim.montecarlo.engines.exact_spline`, its path
  on B-spline runways (per-phase matrices, compiled loop);
* :mod:`~sim.montecarlo.engines.oleo_rk4`: :class:`~sim.montecarlo.engines.oleo_rk4.OleoBatchSimulator`
  (``"oleo_rk4"``), fixed-step RK4 of the oleo gear at its step rule;
* :mod:`~sim.montecarlo.engines.cvodes`: :class:`~sim.montecarlo.engines.cvodes.CvodesBatchSimulator`
  (``"cvodes"``), per-sample CVODES of stiff models.

Their support: :mod:`~sim.montecarlo.engines.inputs` (the input layout of the RK4 engines),
:mod:`~sim.montecarlo.engines.substeps` (the RK4 step count of non-stiff models),
:mod:`~sim.montecarlo.engines.common` (checks, the per-sample runways of a batch, the model of a
spec).  Part of :mod:`sim.montecarlo`; imports the same layers as it (in practice :mod:`sim.oleo`,
:mod:`sim.numerics`, :mod:`sim.core`, :mod:`sim.runway` and below).
"""
