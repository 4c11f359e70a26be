"""Numerical engines: how a model's equations are integrated, discretised, compiled and solved.

Holds fixed-step RK4 and CVODES simulators (:mod:`~sim.numerics.integrate`), exact peak location
(:mod:`~sim.numerics.peaks`), the exact discretisation of linear models (the package
:mod:`~sim.numerics.exact`), the compile cache of CasADi functions and of IPOPT problems
(:mod:`~sim.numerics.compiled`, :mod:`~sim.numerics.nlpsol_cache`), scalar root finding
(:mod:`~sim.numerics.scalar`) and worker processes (:mod:`~sim.numerics.jobs`).  It changes when an
algorithm does, not when a study does.  May import :mod:`sim.core`, :mod:`sim.runway`, :mod:`sim.io`
and :mod:`sim.errors`; no study.
"""
