"""Export of a generated model to other simulation tools: FMI 2.0 FMUs (:func:`sim.export.fmu.export_fmu`).

A model becomes a Model Exchange or Co-Simulation FMU: its CasADi dynamics and Jacobian as C code
(:mod:`~sim.export.csource`), a thin FMI 2.0 wrapper (``fmi2_wrapper.c``, with the standard's
headers, shipped as package data), the model description (:mod:`~sim.export.model_description`,
:mod:`~sim.export.variables`) and a binary compiled with the C compiler found
(:mod:`~sim.export.build`).  A layer beside the studies: it may import :mod:`sim.simulation`,
:mod:`sim.numerics`, :mod:`sim.core`, :mod:`sim.io`, :mod:`sim.errors` and ``gearunits``; only the
command line imports it.
"""
