"""Active landing gear: Ziegler–Nichols tuning, IPOPT gain and damping optimisation, the
passive-vs-active study and hydraulic cost metrics.  The closed-loop parameter behaviour (feedback
selection, stability check) is the ``pid`` trait of :mod:`sim.traits`."""
