"""One simulation of one model: :func:`~sim.simulation.simulate.simulate` and what it returns.

Holds the entry point (:mod:`~sim.simulation.simulate`: grid, initial state, integrator choice),
the result with its metrics, series, CSV and plot (:mod:`~sim.simulation.result`) and the checks of a
run against the model's stated limits (:mod:`~sim.simulation.validity`).  It changes when what a run
takes or returns does.  May import the numerical engines, :mod:`sim.aircraft` (the equilibrium and
modes of aircraft models), :mod:`sim.core`, :mod:`sim.runway` and :mod:`sim.io`; the studies
(oleo, active, Monte Carlo, report, CLI) build on it, never the reverse.
"""
