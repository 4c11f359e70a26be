"""Closed-loop active quarter aircraft (docs/theory/gear-models.md): plant + actuator + PID block.

Two generated modules, one per actuator; the measured signal is selected at run time by the
PID's selection-weight parameters (``w_bd``, ``w_bv``, ``w_st``, ``w_sv``; see
:mod:`derive.controllers`), so every feedback choice of the PID controller is served without one module
per signal:

- ``quarter_active_servo_pid``: servo-hydraulic jack in series with the strut (docs: theory/gear-models, actuators),
  PID command = spool displacement [m];
- ``quarter_active_force_pid``: ideal parallel force actuator (docs: theory/gear-models, actuators), PID command = force [N].

With zero gains the command is 0 and each reproduces the passive model exactly.
"""

from __future__ import annotations

from ..actuators import ServoJack, xv_max
from ..controllers import PID, Sensors, sensor
from ..description import ModelDescription, Output
from ..elements import ForceActuator
from ..kinematics import Kinematics, Point
from .quarter import SMALL_MOTION_LIMITS, BODY, WHEEL, Fa_max, c1, k1, m1, quarter_outputs, strut_and_tyre, tau_a

_KIN = Kinematics((BODY, WHEEL))


#: the signals every active quarter gear measures (the jack's displacement where there is a series jack)
_SIGNALS = ("body_acceleration", "body_velocity", "body_displacement", "stroke", "stroke_velocity")


def _sensors(*extra) -> Sensors:
    return Sensors(tuple(sensor(n) for n in _SIGNALS) + tuple(extra))


def _pid_outputs(pid: PID) -> tuple:
    return (
        Output("control", "u", "PID command after saturation", lambda s: pid.command(_KIN)),
        Output("control_raw", "u", "PID command before saturation", lambda s: pid.raw_command(_KIN)),
        Output("measured", "ym", "measured (fed-back) signal ym", lambda s: pid.measured(_KIN)),
        Output("body_velocity", "m/s", "sprung-mass velocity z1' (a sensor signal)", lambda s: s["z1_dot"]),
        Output("body_displacement", "m", "sprung-mass displacement z1 (a sensor signal)", lambda s: s["z1"]),
        Output("stroke_velocity", "m/s", "gear travel rate z1' - z2' (a sensor signal)",
               lambda s: s["z1_dot"] - s["z2_dot"]),
    )


def servo_pid() -> ModelDescription:
    """Quarter aircraft with the servo-hydraulic series jack and a PID on the spool command."""
    sensors = _sensors(sensor("jack_displacement", "jack_extension"))
    pid = PID(Point("z1"), Point("z2"), limit=xv_max, output="u", sensors=sensors, jack="d")
    jack = ServoJack("jack", Point("z1"), Point("z2"), k=k1, c=c1, mass=m1, command="u", state="d", spool="xv")
    return ModelDescription(
        name="quarter_active_servo_pid",
        aliases=("active_servo_pid", "active"),
        traits=("pid", "servo"),
        title="Linear quarter aircraft with a servo-hydraulic series jack and PID control",
        bodies=(BODY, WHEEL),
        elements=(*strut_and_tyre(series="d"), jack),
        blocks=(pid, sensors),
        outputs=quarter_outputs(
            Output("actuator_force", "N", "dynamic jack force (Pj - Pj0) Aj = strut force",
                   lambda s: (s["jack_pressure"] - jack.static_pressure()) * s["Aj"]),
            Output("jack_flow", "m^3/s", "valve flow into the jack Q", lambda s: s["jack_flow"]),
            Output("jack_pressure", "Pa", "jack pressure Pj", lambda s: s["jack_pressure"]),
            Output("spool", "m", "spool displacement xv", lambda s: s["xv"]),
            Output("jack_extension", "m", "jack extension d", lambda s: s["d"]),
            *_pid_outputs(pid)),
        extra={"actuator": "servo", "command_unit": "m", "limit": "xv_max", "limits": SMALL_MOTION_LIMITS,
               "sensors": sensors.metadata()},
    )


def force_pid() -> ModelDescription:
    """Quarter aircraft with the ideal parallel force actuator and a PID on the force command."""
    sensors = _sensors()
    pid = PID(Point("z1"), Point("z2"), limit=Fa_max, output="u", sensors=sensors)
    return ModelDescription(
        name="quarter_active_force_pid",
        aliases=("active_force_pid",),
        traits=("pid",),
        title="Linear quarter aircraft with a parallel force actuator and PID control",
        bodies=(BODY, WHEEL),
        elements=(*strut_and_tyre(), ForceActuator("actuator", Point("z1"), Point("z2"),
                                                   tau=tau_a, fmax=Fa_max, command="u", state="Fa")),
        blocks=(pid, sensors),
        outputs=quarter_outputs(
            Output("actuator_force", "N", "delivered actuator force Fa", lambda s: s["Fa"]),
            *_pid_outputs(pid)),
        extra={"actuator": "force", "command_unit": "N", "limit": "Fa_max", "limits": SMALL_MOTION_LIMITS,
               "sensors": sensors.metadata()},
    )
