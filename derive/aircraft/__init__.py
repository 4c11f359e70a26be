"""Multi-gear aircraft as declarative descriptions (design: docs/index.md; docs/guide/aircraft.md).

An :class:`Aircraft` is a rigid body (mass, pitch inertia, optional roll inertia, centre of
gravity) standing on :class:`Gear` s at (x, y) positions, each with its own strut
(:class:`LinearStrut`, :class:`OleoStrut` or :class:`ActiveStrut`), unsprung mass and tyre.
:func:`aircraft_description` turns *any* aircraft into a
:class:`~derive.description.ModelDescription` for the one free-body assembler: nothing here
derives equations.

Coordinates (small angles, vertical up positive, :mod:`derive.kinematics`):

- body heave ``z1`` of the CG [m], pitch ``theta`` [rad, nose up] and, with a roll inertia,
  roll ``phi`` [rad, right wing down]; the body point above gear g moves by
  ``z1 + (x_g − x_cg)·theta − (y_g − y_cg)·phi``;
- one vertical coordinate ``z2_<g>`` [m] per unsprung mass.

Positions are in an aircraft frame (x forward, y to the right, any origin) and enter the
equations as parameters ``x_cg``, ``xg_<g>`` (and ``y_cg``, ``yg_<g>`` with roll), so a CG or gear
shift is a parameter change, not a regeneration.  Parameters are named per gear: ``k1_<g>``,
``c1_<g>`` (strut), ``m2_<g>`` (unsprung mass), ``k2_<g>``, ``c2_<g>`` (tyre); the body has
``m1``, ``I_pitch`` and ``I_roll``.  Ground inputs are ``y_<g>`` [m] and ``y_<g>_dot`` [m/s].

Linear and active gears are small motions about static equilibrium with gravity omitted (as the
linear quarter gear of docs/theory/gear-models.md); oleo gears use absolute positions from touchdown
with gravity and wing lift (as the oleo-pneumatic quarter gear), so one aircraft's gears are either
all small-motion or all oleo.

Static gear loads (:func:`static_gear_loads`) follow from the force and moment balance; with
more gears than balance equations the rigid body on the gears' series spring rates decides
(the result is the moment balance whenever that is determinate).

Modules: :mod:`~derive.aircraft.definition` (the dataclasses), :mod:`~derive.aircraft.validation`
(checks, static gear loads), :mod:`~derive.aircraft.loading` (TOML, bundled models) and
:mod:`~derive.aircraft.builder` (:func:`aircraft_description`).
"""

from __future__ import annotations

from .builder import aircraft_description
from .definition import (ActiveStrut, Aircraft, AircraftError, Gear, LinearStrut, OleoStrut, PIDControl, ServoStrut,
                         Station, Tyre)
from .loading import BUNDLED_DIR, aircraft_from_dict, bundled, load_aircraft
from .validation import G, reference_gear, static_gear_loads, validate

__all__ = ["ActiveStrut", "Aircraft", "AircraftError", "BUNDLED_DIR", "G", "Gear", "LinearStrut", "OleoStrut",
           "PIDControl", "ServoStrut", "Station", "Tyre", "aircraft_description", "aircraft_from_dict", "bundled",
           "load_aircraft", "reference_gear", "static_gear_loads", "validate"]
