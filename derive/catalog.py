"""The bundled model descriptions, by name: what `landing-gear regenerate` derives and exports."""

from __future__ import annotations

from . import aircraft
from .models import active, nonlinear, quarter

#: name -> zero-argument builder of a ModelDescription; the order is the manifest order.
MODELS = {
    "quarter_passive": quarter.passive,
    "quarter_active_force": quarter.active_force,
    "quarter_nonlinear": nonlinear.nonlinear,
    "quarter_active_servo_pid": active.servo_pid,
    "quarter_active_force_pid": active.force_pid,
    # multi-gear aircraft from the bundled TOML descriptions (SPEC §3.6; derive/models/aircraft/)
    "aircraft_pitch": lambda: aircraft.aircraft_description(aircraft.bundled("pitch")),
    "aircraft_full": lambda: aircraft.aircraft_description(aircraft.bundled("full")),
    "aircraft_pitch_active": lambda: aircraft.aircraft_description(aircraft.bundled("pitch_active")),
}
