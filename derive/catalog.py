"""The bundled model descriptions, by name: what `landing-gear regenerate` derives and exports."""

from __future__ import annotations

import dataclasses

from . import aircraft
from .models import active, nonlinear, quarter, shimmy


def _bundled_aircraft(name: str, alias: str):
    return lambda: dataclasses.replace(aircraft.aircraft_description(aircraft.bundled(name)), aliases=(alias,))


#: name -> zero-argument builder of a ModelDescription; the order is the manifest order.
MODELS = {
    "quarter_passive": quarter.passive,
    "quarter_active_force": quarter.active_force,
    "quarter_nonlinear": nonlinear.nonlinear,
    "quarter_nonlinear_two_stage": nonlinear.two_stage,
    "quarter_nonlinear_drag": nonlinear.drag,
    "quarter_active_servo_pid": active.servo_pid,
    "quarter_active_force_pid": active.force_pid,
    # multi-gear aircraft from the bundled TOML descriptions (docs/guide/aircraft.md; derive/models/aircraft/)
    "aircraft_pitch": _bundled_aircraft("pitch", "pitch"),
    "aircraft_full": _bundled_aircraft("full", "full"),
    "aircraft_pitch_active": _bundled_aircraft("pitch_active", "pitch_active"),
    # beyond vertical: the castoring nose wheel (docs/theory/shimmy.md)
    "shimmy_somieski": shimmy.somieski,
    "shimmy_somieski_nonlinear": shimmy.somieski_nonlinear,
    "shimmy_nose_gear": shimmy.nose_gear,
}
