"""The model layer: what a model is at run time, built from a generated module.

Holds the model registry and :class:`~sim.core.model.Model` (:mod:`~sim.core.model`), the verified
loading of generated code (:mod:`~sim.core.loader`), the parameter classes and their validation
(:mod:`~sim.core.params`, :mod:`~sim.core.traits`, :mod:`~sim.core.tables`,
:mod:`~sim.core.static_loads`), the linear state-space view (:mod:`~sim.core.linear`) and the
metrics a run is judged by (:mod:`~sim.core.metrics`, :mod:`~sim.core.comfort`).  It changes when
the interface of the generated modules does.  May import :mod:`sim.io` and :mod:`sim.errors`, never
the numerical engines or anything above them.
"""
