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
import math

import sympy as sp

from ..description import ModelDescription, Output
from ..drag import SHAPE_RANGE, SPEED_RANGE, DragCompliance, Iw, LongitudinalFriction, Wheel
from ..elements import Ground
from ..kinematics import Body, Point
from ..incline import BearingFriction, GuidedMass, alpha
from ..oleo import (TYRE_TABLE, AirSpring, EndStops, EnergyMeter, OneSidedTyre, OrificeDamper, StrutFriction,
                    gravity, wing_lift)
from ..symbols import param
from ..two_stage import TwoStageAirSpring
from .quarter import c2, k2, m1, m2

k2q = param("k2q", "N/m^2", "tyre curve quadratic coefficient (load k2 d + k2q d^2 + k2c d^3)", 0.0,
            "assumed: 0, the linear tyre", "finite")
k2c = param("k2c", "N/m^3", "tyre curve cubic coefficient", 0.0, "assumed: 0, the linear tyre", "finite")
tyre_table = param("tyre_table", "1", "tyre curve switch: 1 = the table tyre_d/tyre_f instead of the polynomial",
                   0.0, "assumed: the polynomial (linear) tyre", "0 or 1")

#: strut angles the inclined gear is stated for [rad]: drop rigs test 0-5.5 deg; beyond 30 deg the
#: bearing model (a rigid strut, reactions from the tyre's normal component alone) is not stated
ALPHA_RANGE = (0.0, math.radians(30.0), "drop-rig inclinations; the rigid-strut bearing model is stated to 30 deg")

BODY = Body("z1", m1, "sprung mass")
WHEEL = Body("z2", m2, "unsprung mass")


def strut_elements(air: AirSpring | None = None, incline=None) -> tuple:
    """Air spring (``air``, default the single-chamber one), orifice (with metering-pin table), friction and
    end stops between z1 and z2, along a strut inclined by ``incline`` (None: vertical)."""
    top, bottom = Point("z1"), Point("z2")
    air = AirSpring("air_spring", top, bottom, incline=incline) if air is None else air
    return (air, OrificeDamper("orifice", top, bottom, incline=incline),
            StrutFriction("friction", top, bottom, incline=incline, air=air),
            EndStops("stops", top, bottom, incline=incline))


def nonlinear(inclined: bool = True) -> ModelDescription:
    """The nonlinear oleo-pneumatic quarter aircraft of docs/theory/gear-models.md (default integrator CVODES).

    Parameters
    ----------
    inclined : bool
        True (the bundled gear): the strut may stand at the angle ``alpha`` (default 0, vertical) with
        bearing friction (:mod:`derive.incline`); False: the vertical gear without those terms.
    """
    return oleo_gear("quarter_nonlinear", ("nonlinear",),
                     "Nonlinear quarter aircraft: oleo-pneumatic strut, one-sided tyre, gravity and lift",
                     inclined=inclined)


def two_stage() -> ModelDescription:
    """The nonlinear gear with the double-chamber gas spring of :mod:`derive.two_stage`."""
    air = TwoStageAirSpring("air_spring", Point("z1"), Point("z2"), incline=alpha)
    return oleo_gear("quarter_nonlinear_two_stage", ("nonlinear_two_stage",),
                     "Nonlinear quarter aircraft with a two-stage (double-chamber) oleo-pneumatic strut", air=air)


def drag() -> ModelDescription:
    """The vertical nonlinear gear with the wheel's spin-up and the gear's fore-aft compliance (:mod:`derive.drag`)."""
    return oleo_gear("quarter_nonlinear_drag", ("nonlinear_drag",),
                     "Nonlinear quarter aircraft with wheel spin-up and fore-aft gear compliance (drag loads)",
                     inclined=False, drag=True)


def oleo_gear(name: str, aliases: tuple, title: str, air: AirSpring | None = None,
              inclined: bool = True, drag: bool = False) -> ModelDescription:
    """An oleo quarter gear: the strut of :func:`strut_elements`, the one-sided tyre, gravity, lift, energy meters.

    Parameters
    ----------
    name, aliases, title : str, tuple, str
        As :class:`~derive.description.ModelDescription`.
    air : AirSpring, optional
        The gas spring (default the single-chamber one).
    inclined : bool
        Include the strut angle ``alpha``, the wheel's guided sideways motion and the bearing friction.
    drag : bool
        Add the wheel's rotation, the axle's fore-aft deflection, their compliance and the tyre's
        longitudinal friction at the forward speed ``V_fwd`` (:mod:`derive.drag`).
    """
    incline = alpha if inclined else None
    air, orifice, friction, stops = strut_elements(air, incline)
    tyre = OneSidedTyre("tyre", Point("z2"), Ground("y"), k=k2, c=dataclasses.replace(c2, rule=">= 0"), kq=k2q,
                        kc=k2c, table_on=tyre_table, table=TYRE_TABLE)

    def rate(kin, e):
        return e.compression_rate(kin)

    meters = [
        ("E_orifice", "energy dissipated by the compression orifice and pin", orifice.compression_power),
        ("E_recoil", "energy dissipated by the recoil orifice", orifice.recoil_power),
        ("E_friction", "energy dissipated by strut friction", lambda kin: friction.force(kin) * rate(kin, friction)),
        ("E_tyre_damping", "energy dissipated in the tyre", tyre.damping_power),
        ("E_stop_damping", "energy dissipated by the end-stop dampers",
         lambda kin: stops.engaged(kin) * stops.cstop.symbol * rate(kin, stops) ** 2),
    ]
    strut = ["air_spring_force", "orifice_force", "friction_force", "stops_force"]
    extra_elements, extra_outputs = [], []
    if inclined:
        bearings = BearingFriction("bearings", Point("z1"), Point("z2"), incline=alpha, tyre=tyre)
        extra_elements = [GuidedMass("wheel_guide", Point("z1"), Point("z2"), incline=alpha, mass=m2), bearings]
        meters.append(("E_bearing", "energy dissipated by the bearing friction", bearings.power))
        strut.append("bearings_force")
        extra_outputs = [
            Output("bearing_friction_force", "N", "bearing friction force mu_b (|N1| + |N2|) tanh(s'/v_eps)",
                   lambda s: s["bearings_force"]),
            Output("bearing_lower", "N", "lower (fixed) bearing reaction N1", lambda s: s["bearing_lower"]),
            Output("bearing_upper", "N", "upper (sliding) bearing reaction N2", lambda s: s["bearing_upper"]),
        ]
    bodies, limits = [BODY, WHEEL], {"alpha": ALPHA_RANGE} if inclined else {}
    if drag:
        spin = drag_parts(tyre)
        bodies.append(spin["wheel"])
        extra_elements += spin["elements"]
        meters += spin["meters"]
        extra_outputs += spin["outputs"]
        limits.update(V_fwd=SPEED_RANGE, C_mu=SHAPE_RANGE)
    if isinstance(air, TwoStageAirSpring):
        extra_outputs += [Output(k, q_unit, d, (lambda k: lambda s: s[k])(k)) for k, q_unit, d in (
            ("gas_pressure", "Pa", "first-chamber gas pressure"),
            ("piston_travel", "m", "floating-piston travel u of the second chamber"),
            ("onset_stroke", "m", "stroke at which the second chamber joins"))]
    axis = (lambda s: 1 / sp.cos(s["alpha"])) if inclined else (lambda s: 1)
    guided = (lambda s: s["m2"] * (sp.tan(s["alpha"]) * (s["z2_dot"] - s["z1_dot"])) ** 2 / 2) if inclined else \
        (lambda s: 0)
    spinning = (lambda s: s["m2"] * s["x2_dot"] ** 2 / 2 + s["Iw"] * s["theta_w_dot"] ** 2 / 2) if drag else \
        (lambda s: 0)
    return ModelDescription(
        name=name,
        aliases=aliases,
        kind="oleo",
        traits=("oleo",),
        title=title,
        bodies=tuple(bodies),
        elements=(air, orifice, friction, stops, *extra_elements, tyre, gravity("z1", m1), wing_lift("z1", m1),
                  gravity("z2", m2)),
        blocks=(EnergyMeter(tuple(meters)),),
        outputs=(
            Output("body_acceleration", "m/s^2", "sprung-mass acceleration z1''", lambda s: s["z1_ddot"]),
            Output("wheel_acceleration", "m/s^2", "unsprung-mass acceleration z2''", lambda s: s["z2_ddot"]),
            Output("stroke", "m", "strut stroke s = (z2 - z1)/cos(alpha) from full extension (compression positive)",
                   lambda s: (s["z2"] - s["z1"]) * axis(s)),
            Output("stroke_rate", "m/s", "stroke rate s' = (z2' - z1')/cos(alpha)",
                   lambda s: (s["z2_dot"] - s["z1_dot"]) * axis(s)),
            Output("strut_force", "N", "axial strut force Fs = Fair + Fh + Ff + Fstop (+ bearing friction), "
                   "compression positive", lambda s: sum(s[k] for k in strut)),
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
            Output("gas_energy", "J", "gas energy stored (every chamber), 0 at full extension",
                   lambda s: s["air_spring_gas_energy"]),
            Output("kinetic_energy", "J", "kinetic energy of body and wheel (the wheel's sideways, fore-aft and "
                   "rotational motion included)",
                   lambda s: s["m1"] * s["z1_dot"] ** 2 / 2 + s["m2"] * s["z2_dot"] ** 2 / 2 + guided(s) + spinning(s)),
            *extra_outputs,
        ),
        integrator="cvodes",
        extra={**({"limits": {"parameters": limits}} if limits else {}),
               **({"drag": DRAG_NAMES} if drag else {})},
    )


#: what the runtime (sim.oleo.spin_up) reads of a gear with drag loads: parameter and output names
DRAG_NAMES = {"speed": "V_fwd", "law": "slip_law", "phase": "wheel_phase", "sliding_friction": "mu_c",
              "slip": "slip_velocity", "lock": "lock_force", "ground": "ground_drag_force",
              "strut": "strut_drag_load", "wheel_speed": "wheel_speed"}


def drag_parts(tyre) -> dict:
    """The wheel body, the drag-plane elements, energy meters and outputs of a gear with drag loads.

    Parameters
    ----------
    tyre : OneSidedTyre
        The tyre whose force F_z loads the friction and whose deflection sets the rolling radius.

    Returns
    -------
    dict
        ``wheel`` (:class:`~derive.drag.Wheel`, coordinates x2 and theta_w), ``elements``,
        ``meters`` (E_sliding, E_drag_damping, E_forward) and ``outputs``.
    """
    wheel = Wheel("theta_w", Iw, fore_aft="x2", fore_aft_mass=m2, description="wheel and axle")
    compliance = DragCompliance("drag_compliance", "theta_w")
    friction = LongitudinalFriction("ground_friction", "theta_w", tyre=tyre, compliance=compliance)
    meters = [("E_sliding", "energy dissipated by the tyre sliding on the runway", friction.sliding_power),
              ("E_drag_damping", "energy dissipated by the gear's fore-aft damping", compliance.damping_power),
              ("E_forward", "work of the forward motion (airframe forward kinetic energy spent)",
               friction.forward_power)]

    def out(name, unit, text, key):
        return Output(name, unit, text, lambda s: s[key])

    outputs = [
        out("ground_drag_force", "N", "ground force on the tyre in the drag plane (aft positive)", "ground_drag_force"),
        out("strut_drag_load", "N", "drag load the axle puts on the gear -(kx x2 + cx x2') (aft positive)",
            "drag_compliance_load"),
        out("slip_velocity", "m/s", "slip velocity V + x2' - omega R_e", "slip_velocity"),
        out("slip_ratio", "1", "slip ratio (V + x2' - omega R_e)/(V + x2')", "slip_ratio"),
        out("rolling_radius", "m", "rolling radius R_e = R_w - delta/3", "rolling_radius"),
        out("lock_force", "N", "no-slip (rolling) force of the Coulomb law", "lock_force"),
        Output("wheel_speed", "rad/s", "wheel angular speed omega", lambda s: s["theta_w_dot"]),
        Output("drag_spring_energy", "J", "energy of the fore-aft spring kx x2^2/2",
               lambda s: s["kx"] * s["x2"] ** 2 / 2),
    ]
    return {"wheel": wheel, "elements": [compliance, friction], "meters": meters, "outputs": outputs}
