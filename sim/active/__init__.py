"""Active landing gear: Ziegler–Nichols tuning, IPOPT gain and damping optimisation, the
passive-vs-active study and hydraulic cost metrics; the servo jack's H2 bound (:mod:`sim.active.bound`),
linear controllers run in the nonlinear gear (:mod:`sim.active.controlled`) and every controller
against the bound (:mod:`sim.active.limit`).  The closed-loop parameter behaviour (feedback
selection, stability check) is the ``pid`` trait of :mod:`sim.core.traits`.  The optimisers' settings
are the option objects of :mod:`sim.active.options` (``DesignSpec``, ``GainSpec``, ``ShootingGrid``,
``SolverOptions``).  The entry points (``optimise_pid``, ``optimise_aircraft_pid``, ``optimise_damping``,
``ziegler_nichols``, ``active_study``, ``h2_bound``, ``limit_study``, ``simulate_controlled``) resolve a
model name once; everything below them takes the Model.

It changes when the active-gear studies do.  May import :mod:`sim.oleo`, :mod:`sim.simulation`,
:mod:`sim.aircraft`, :mod:`sim.covariance` and the layers below; not :mod:`sim.montecarlo` or
:mod:`sim.study` (independent studies).
"""

from __future__ import annotations

import importlib

#: public name -> its module, imported on first use (``import sim.active`` loads none of them)
_EXPORTS = {
    "optimise_pid": "optimise", "optimise_aircraft_pid": "aircraft_pid", "optimise_damping": "damping",
    "ziegler_nichols": "ziegler_nichols", "active_study": "study", "loop_figures": "loop", "broken_loop": "loop",
    "DesignSpec": "options", "ShootingGrid": "options", "SolverOptions": "options",
    "h2_bound": "bound", "limit_study": "limit", "GainSpec": "options",
    "simulate_controlled": "controlled", "LinearController": "controlled",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
