"""Multi-gear aircraft models at run time: runway per gear, modes, responses, static equilibrium
and linearisation of aircraft on oleo gears.

The models are derived from declarative descriptions (the ``derive.aircraft`` package); this package only
uses the generated code.  Names are imported lazily, so that low-level modules (the parameter
traits) can use :mod:`sim.aircraft.static` without importing the simulator.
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
    "static_gear_loads": "static",
}
__all__ = sorted(_EXPORTS)


def __getattr__(name):
    if name in _EXPORTS:
        return getattr(importlib.import_module(f"{__name__}.{_EXPORTS[name]}"), name)
    raise AttributeError(f"module {__name__!r} has no attribute {name!r}")
