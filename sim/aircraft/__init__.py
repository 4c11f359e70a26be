"""Multi-gear aircraft models at run time (SPEC §3.6): parameters, runway per gear, modes, responses,
static equilibrium and linearisation of aircraft on oleo gears.

The models are derived from declarative descriptions (the ``derive.aircraft`` package); this package only
uses the generated code.
"""

from .equilibrium import AircraftEquilibrium, AircraftLinearisation, aircraft_equilibrium, linearise_aircraft
from .modes import AircraftMode, aircraft_modes
from .params import AircraftParams, FullParams, PitchActiveParams, PitchParams, params_class_for
from .response import gear_loads, station_acceleration, station_accelerations
from .runway import GearRunways, gear_delays, gear_runways
from .static import static_gear_loads

__all__ = ["AircraftEquilibrium", "AircraftLinearisation", "AircraftMode", "AircraftParams", "FullParams",
           "GearRunways", "PitchActiveParams", "PitchParams", "aircraft_equilibrium", "aircraft_modes",
           "gear_delays", "gear_loads", "gear_runways", "linearise_aircraft", "params_class_for",
           "static_gear_loads", "station_acceleration", "station_accelerations"]
