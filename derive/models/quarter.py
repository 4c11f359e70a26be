"""Linear quarter-aircraft descriptions (docs/theory/gear-models.md): passive, and with a force actuator."""

from __future__ import annotations

from ..description import ModelDescription, Output
from ..elements import Damper, ForceActuator, Ground, Spring, Tyre
from ..kinematics import Body, Point
from ..oleo import s_max
from ..symbols import param

m1 = param("m1", "kg", "sprung mass (aircraft body share)", 8800.0, "seed: Table 3.1")
m2 = param("m2", "kg", "unsprung mass (wheel, axle, lower strut)", 260.0, "seed: Table 3.1")
k1 = param("k1", "N/m", "strut stiffness", 324578.6,
           "reconstructed: k1 = (c1 / (2 zeta1))^2 / m1 with the seed's zeta1 = 0.35")
c1 = param("c1", "N*s/m", "strut damping", 37411.0, "seed: surviving figure (strut damping ratio zeta1 = 0.35)")
k2 = param("k2", "N/m", "tyre stiffness", 1.0e6, "assumed: typical for a 9 t share on one gear")
c2 = param("c2", "N*s/m", "tyre damping", 3711.6,
           "reconstructed: c2 = 2 zeta2 sqrt((k1 + k2) m2) with an assumed tyre damping ratio zeta2 = 0.10")
tau_a = param("tau_a", "s", "force actuator lag time constant", 0.010, "assumed: fast electro-hydraulic force loop")
Fa_max = param("Fa_max", "N", "force actuator saturation limit", 20e3,
               "assumed: about a quarter of the static gear load")

#: validity limits of the small-motion models the runtime checks: the stroke may not exceed the
#: strut travel of the oleo strut (its s_max); the tyre must stay in contact (after a run); the
#: sprung mass is that of one gear of an aircraft (before a run): ``{name: (low, high, source)}`` [SI]
SMALL_MOTION_LIMITS = {
    "stroke_m": s_max.default,
    "parameters": {"m1": (100.0, 2.0e5, "a light aircraft's main-gear share (about a third of 300 kg) up to the "
                          "heaviest transport-aircraft gear (A380 body gear: 575 t x 0.95 x 6/20 wheels = 1.6e5 kg)")},
}

BODY = Body("z1", m1, "sprung mass")
WHEEL = Body("z2", m2, "unsprung mass")


def strut_and_tyre(series: str | None = None) -> tuple:
    """The linear strut (spring + damper, body to wheel) and the tyre (wheel to runway ``y``).

    Parameters
    ----------
    series : str, optional
        State name of a jack in series with the strut (servo-hydraulic actuator).

    Returns
    -------
    tuple of Element
    """
    return (
        Spring("strut_spring", Point("z1"), Point("z2"), k=k1, series=series),
        Damper("strut_damper", Point("z1"), Point("z2"), c=c1, series=series),
        Tyre("tyre", Point("z2"), Ground("y"), k=k2, c=c2),
    )


def quarter_outputs(*extra: Output) -> tuple:
    """The outputs every quarter model exposes (docs/theory/metrics.md), plus ``extra``.

    Parameters
    ----------
    *extra : Output

    Returns
    -------
    tuple of Output
    """
    return (
        Output("body_acceleration", "m/s^2", "sprung-mass acceleration z1''", lambda s: s["z1_ddot"]),
        Output("wheel_acceleration", "m/s^2", "unsprung-mass acceleration z2''", lambda s: s["z2_ddot"]),
        Output("stroke", "m", "gear travel z1 - z2", lambda s: s["z1"] - s["z2"]),
        Output("strut_force", "N", "strut force on the body, compression positive",
               lambda s: s["strut_spring_force"] + s["strut_damper_force"]),
        Output("tyre_force", "N", "dynamic tyre load k2 (y - z2) + c2 (y' - z2')", lambda s: s["tyre_force"]),
        Output("tyre_deflection", "m", "tyre deflection y - z2", lambda s: s["tyre_deflection"]),
        *extra,
    )


def passive() -> ModelDescription:
    """Linear passive quarter aircraft, seed Eq. 3.1–3.3."""
    return ModelDescription(
        name="quarter_passive",
        aliases=("passive",),
        title="Linear passive quarter aircraft (seed Eq. 3.1-3.3)",
        bodies=(BODY, WHEEL),
        elements=strut_and_tyre(),
        outputs=quarter_outputs(),
        extra={"limits": SMALL_MOTION_LIMITS},
    )


def active_force() -> ModelDescription:
    """Passive quarter aircraft plus an ideal parallel force actuator (docs: theory/gear-models, actuators), open loop."""
    return ModelDescription(
        name="quarter_active_force",
        aliases=("active_force_open_loop",),
        title="Linear quarter aircraft with a parallel force actuator, open loop",
        bodies=(BODY, WHEEL),
        elements=(*strut_and_tyre(), ForceActuator("actuator", Point("z1"), Point("z2"),
                                                   tau=tau_a, fmax=Fa_max, command="u", state="Fa")),
        outputs=quarter_outputs(Output("actuator_force", "N", "delivered actuator force Fa",
                                       lambda s: s["Fa"])),
        extra={"limits": SMALL_MOTION_LIMITS},
    )
