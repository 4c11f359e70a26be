"""Active landing gear: Ziegler–Nichols tuning, IPOPT gain and damping optimisation, the
passive-vs-active study and hydraulic cost metrics.  The closed-loop parameter behaviour (feedback
selection, stability check) is the ``pid`` trait of :mod:`sim.core.traits`.

It changes when the active-gear studies do.  May import :mod:`sim.oleo`, :mod:`sim.simulation`,
:mod:`sim.aircraft`, :mod:`sim.covariance` and the layers below; not :mod:`sim.montecarlo` or
:mod:`sim.study` (independent studies).
"""
