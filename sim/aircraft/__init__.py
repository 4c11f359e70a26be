"""Multi-gear aircraft models at run time: runway per gear, modes, responses, static equilibrium
and linearisation of aircraft on oleo gears.

It changes when the aircraft models' runtime does.  May import :mod:`sim.core`, :mod:`sim.runway`,
:mod:`sim.io` and :mod:`sim.errors`; not the simulator (:mod:`sim.simulation` uses this package) or
:mod:`sim.covariance`.

The models are derived from declarative descriptions (the ``derive.aircraft`` package); this package only
uses the generated code; the static gear loads the parameter checks need are in the model layer
(:mod:`sim.core.static_loads`).  Names are imported lazily: ``import sim.aircraft`` loads none of
its modules.
"""

from __future__ import annotations

import importlib

_EXPORTS = {
    "AircraftEquilibrium": "equilibrium", "AircraftLinearisation": "equilibrium",
    "aircraft_equilibrium": "equilibrium", "linearise_aircraft": "equilibrium",
    "AircraftMode": "modes", "aircraft_modes": "modes",
    "gear_loads": "response", "station_acceleration": "response", "station_accelerations": "response",
    "aircraft_figures": "response",
    "GearRunways": "runway", "gear_delays": "runway", "gear_runways": "runway",
    "static_gear_loads": "..core.static_loads",   # the model layer's (the parameter checks use it)
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        where = _EXPORTS[name]
        return getattr(importlib.import_module(where if where.startswith(".") else f".{where}", __name__), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
