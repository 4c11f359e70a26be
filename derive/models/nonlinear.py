"""Nonlinear quarter aircraft with an oleo-pneumatic strut and a one-sided tyre (docs/theory/gear-models.md, oleo-pneumatic gear).

Coordinates: z1 (body) and z2 (wheel) are **absolute** vertical positions [m], up positive,
measured from the touchdown configuration (strut fully extended, s = 0; tyre just touching
the runway, z2 = y = 0).  They are *not* small motions about the static equilibrium as in the
linear quarter models: gravity and lift act explicitly, and the static equilibrium is solved
by the runtime (:mod:`sim.oleo.equilibrium`).  The stroke is s = z2 − z1 (compression
positive, the opposite sign of the linear models' "gear travel" z1 − z2).

Equations (assembled by free-body balance from the elements of :mod:`derive.oleo`):

    m1 z1'' = Fs − m1 g + λ m1 g
    m2 z2'' = −Fs + Ft − m2 g,      Fs = Fair + Fh + Ff + Fstop

Five extra states integrate the dissipated energies [J] (compression orifice, recoil orifice,
friction, tyre damping, stop damping) for the drop-test energy balance.
"""

from __future__ import annotations

import dataclasses

from ..description import ModelDescription, Output
from ..elements import Ground
from ..kinematics import Body, Point
from ..oleo import (TYRE_TABLE, AirSpring, EndStops, EnergyMeter, OneSidedTyre, OrificeDamper, StrutFriction,
                    gravity, wing_lift)
from ..symbols import param
from .quarter import c2, k2, m1, m2

k2q = param("k2q", "N/m^2", "tyre curve quadratic coefficient (load k2 d + k2q d^2 + k2c d^3)", 0.0,
            "assumed: 0, the linear tyre", "finite")
k2c = param("k2c", "N/m^3", "tyre curve cubic coefficient", 0.0, "assumed: 0, the linear tyre", "finite")
tyre_table = param("tyre_table", "1", "tyre curve switch: 1 = the table tyre_d/tyre_f instead of the polynomial",
                   0.0, "assumed: the polynomial (linear) tyre", "0 or 1")

BODY = Body("z1", m1, "sprung mass")
WHEEL = Body("z2", m2, "unsprung mass")


def strut_elements() -> tuple:
    """Air spring, orifice (with metering-pin table), friction and end stops between z1 and z2."""
    top, bottom = Point("z1"), Point("z2")
    air = AirSpring("air_spring", top, bottom)
    return (air, OrificeDamper("orifice", top, bottom), StrutFriction("friction", top, bottom, air=air),
            EndStops("stops", top, bottom))


def nonlinear() -> ModelDescription:
    """The nonlinear oleo-pneumatic quarter aircraft of docs/theory/gear-models.md (default integrator CVODES)."""
    air, orifice, friction, stops = strut_elements()
    tyre = OneSidedTyre("tyre", Point("z2"), Ground("y"), k=k2, c=dataclasses.replace(c2, rule=">= 0"), kq=k2q,
                        kc=k2c, table_on=tyre_table, table=TYRE_TABLE)

    def rate(kin, e):
        return e.compression_rate(kin)

    meter = EnergyMeter((
        ("E_orifice", "energy dissipated by the compression orifice and pin", orifice.compression_power),
        ("E_recoil", "energy dissipated by the recoil orifice", orifice.recoil_power),
        ("E_friction", "energy dissipated by strut friction", lambda kin: friction.force(kin) * rate(kin, friction)),
        ("E_tyre_damping", "energy dissipated in the tyre", tyre.damping_power),
        ("E_stop_damping", "energy dissipated by the end-stop dampers",
         lambda kin: stops.engaged(kin) * stops.cstop.symbol * rate(kin, stops) ** 2),
    ))
    strut = ("air_spring_force", "orifice_force", "friction_force", "stops_force")
    return ModelDescription(
        name="quarter_nonlinear",
        aliases=("nonlinear",),
        kind="oleo",
        traits=("oleo",),
        title="Nonlinear quarter aircraft: oleo-pneumatic strut, one-sided tyre, gravity and lift",
        bodies=(BODY, WHEEL),
        elements=(air, orifice, friction, stops, tyre, gravity("z1", m1), wing_lift("z1", m1), gravity("z2", m2)),
        blocks=(meter,),
        outputs=(
            Output("body_acceleration", "m/s^2", "sprung-mass acceleration z1''", lambda s: s["z1_ddot"]),
            Output("wheel_acceleration", "m/s^2", "unsprung-mass acceleration z2''", lambda s: s["z2_ddot"]),
            Output("stroke", "m", "strut stroke s = z2 - z1 from full extension (compression positive)",
                   lambda s: s["z2"] - s["z1"]),
            Output("stroke_rate", "m/s", "stroke rate s' = z2' - z1'", lambda s: s["z2_dot"] - s["z1_dot"]),
            Output("strut_force", "N", "strut force Fs = Fair + Fh + Ff + Fstop, compression positive",
                   lambda s: sum(s[k] for k in strut)),
            Output("air_spring_force", "N", "polytropic air-spring force Fair", lambda s: s["air_spring_force"]),
            Output("orifice_force", "N", "orifice damping force Fh", lambda s: s["orifice_force"]),
            Output("friction_force", "N", "seal friction force Ff", lambda s: s["friction_force"]),
            Output("stop_force", "N", "end-stop force (top-out < 0, bottoming > 0)", lambda s: s["stops_force"]),
            Output("orifice_area", "m^2", "net orifice area Ao - Ap(s)", lambda s: s["orifice_area"]),
            Output("tyre_force", "N", "one-sided tyre force Ft >= 0", lambda s: s["tyre_force"]),
            Output("tyre_deflection", "m", "tyre deflection y - z2 (negative: airborne)",
                   lambda s: s["tyre_deflection"]),
            Output("tyre_energy", "J", "energy stored by the tyre's static curve (0 airborne)",
                   lambda s: s["tyre_energy"]),
        ),
        integrator="cvodes",
    )
