"""The one description builder: :func:`aircraft_description` turns any (validated) aircraft into a
:class:`~derive.description.ModelDescription` for the free-body assembler (coordinates, parameter
and input names in :mod:`derive.aircraft`)."""

from __future__ import annotations

import fnmatch
from dataclasses import dataclass, field

from ..actuators import ServoJack, xv_max
from ..controllers import PID
from ..description import ModelDescription, Output
from ..elements import Damper, ForceActuator, Ground, Spring, Tyre as TyreElement
from ..kinematics import Body, Kinematics, Point
from ..oleo import AirSpring, EndStops, OneSidedTyre, OrificeDamper, StrutFriction, gravity, s_max, wing_lift
from ..symbols import Quantity, Table, param
from .definition import ActiveStrut, Aircraft, Gear, OleoStrut, ServoStrut
from .validation import _FEEDBACK, G, _strut_units, reference_gear, static_gear_loads, validate


def _gear_params(gear: Gear) -> dict[str, Quantity]:
    n = gear.name
    out = {"m2": param(f"m2_{n}", "kg", f"unsprung mass of gear {n}"),
           "k2": param(f"k2_{n}", "N/m", f"tyre stiffness of gear {n}"),
           "c2": param(f"c2_{n}", "N*s/m", f"tyre damping of gear {n}")}
    if isinstance(gear.strut, OleoStrut):
        meaning = {"P0": "gas pressure at full extension", "Aa": "air piston area",
                   "V0": "gas volume at full extension", "n": "polytropic exponent", "rho": "oil density",
                   "Ah": "hydraulic piston area", "Cd": "orifice discharge coefficient", "Ao": "orifice area",
                   "mu": "strut friction coefficient", "v_eps": "friction smoothing velocity",
                   "s_max": "stroke at bottoming", "kstop": "end-stop stiffness", "cstop": "end-stop damping",
                   "Ar": "recoil orifice area", "Cdr": "recoil orifice discharge coefficient"}
        for k, unit in _strut_units(gear.strut).items():
            out[k] = param(f"{k}_{n}", unit.replace("-", "1"), f"{meaning[k]} of gear {n}")
        out["recoil"] = param(f"recoil_{n}", "1", f"recoil orifice switch of gear {n} (1 = on)", rule="0 or 1")
        out["kq"] = param(f"k2q_{n}", "N/m^2", f"tyre curve quadratic coefficient of gear {n}", rule="finite")
        out["kc"] = param(f"k2c_{n}", "N/m^3", f"tyre curve cubic coefficient of gear {n}", rule="finite")
    else:
        out["k1"] = param(f"k1_{n}", "N/m", f"strut stiffness of gear {n}")
        out["c1"] = param(f"c1_{n}", "N*s/m", f"strut damping of gear {n}")
        if isinstance(gear.strut, ActiveStrut):
            out["tau"] = param(f"tau_a_{n}", "s", f"force actuator lag of gear {n}")
            out["fmax"] = param(f"Fa_max_{n}", "N", f"force actuator limit of gear {n}")
        if isinstance(gear.strut, ServoStrut):
            out["Aj"] = param(f"Aj_{n}", "m^2", f"jack piston area of gear {n}")
            out["w_v"] = param(f"w_v_{n}", "m", f"servo-valve area gradient of gear {n}")
            out["ms"] = param(f"ms_{n}", "kg", f"body mass carried statically by gear {n} (jack static pressure)")
    return out


#: shared hydraulic supply of servo gears: defaults of the quarter model (docs: theory/gear-models, actuators)
_HYDRAULIC_DEFAULTS = {"Ps": 20.7e6, "Pr": 0.345e6, "rho_oil": 850.0, "Cd_v": 0.61, "xv_max": 2e-3,
                       "tau_v": 5e-3, "g": G, "dp_eps": 1e3}


@dataclass(frozen=True)
class _Geometry:
    """Signal block that only declares parameters no element owns: positions (x_cg, xg_<g>, ...) and the
    static mass share ms_<g> of servo gears."""

    quantities: tuple = field(default_factory=tuple)

    def states(self):
        return []

    def parameters(self):
        return list(self.quantities)

    def inputs(self):
        return []

    def substitutions(self, kin):
        return {}


def _defaults(aircraft: Aircraft) -> dict[str, float]:
    a = aircraft
    out = {"m1": a.mass, "I_pitch": a.pitch_inertia, "x_cg": a.cg[0]}
    if a.has_roll:
        out.update(I_roll=a.roll_inertia, y_cg=a.cg[1])
    for gear in a.gears:
        out[f"xg_{gear.name}"] = gear.x
        if a.has_roll:
            out[f"yg_{gear.name}"] = gear.y
        p = _gear_params(gear)
        out[p["m2"].name], out[p["k2"].name], out[p["c2"].name] = gear.unsprung_mass, gear.tyre.k, gear.tyre.c
        if isinstance(gear.strut, OleoStrut):
            for k in (*_strut_units(gear.strut), "recoil"):
                out[p[k].name] = getattr(gear.strut, k)
            out[p["kq"].name], out[p["kc"].name] = gear.tyre.kq, gear.tyre.kc
        else:
            out[p["k1"].name], out[p["c1"].name] = gear.strut.k, gear.strut.c
            if isinstance(gear.strut, ActiveStrut):
                out[p["tau"].name], out[p["fmax"].name] = gear.strut.tau, gear.strut.fmax
            if isinstance(gear.strut, ServoStrut):
                out[p["Aj"].name], out[p["w_v"].name] = gear.strut.Aj, gear.strut.w_v
                out[p["ms"].name] = static_gear_loads(a)[gear.name] / G
                out.update(_HYDRAULIC_DEFAULTS)
        c = gear.controller
        if c is not None:
            n = gear.name
            out.update({f"Kp_{n}": c.Kp, f"Ki_{n}": c.Ki, f"Kd_{n}": c.Kd, f"tau_f_{n}": c.tau_f})
            out.update({f"{w}_{n}": float(f == c.feedback) for f, w in zip(_FEEDBACK, ("w_bd", "w_bv", "w_st", "w_sv"))})
    if a.oleo:
        out.update(g=G, lam=1.0)
    return {k: float(v) for k, v in out.items()}


def _pin_table(aircraft: Aircraft, gear: Gear) -> Table | None:
    """The metering-pin table ``pin_<gear>`` (columns ``pin_s_<gear>``, ``pin_a_<gear>``) of an oleo gear, or None."""
    if gear.strut.pin is None:
        return None
    n = gear.name
    return Table(f"pin_{n}", (f"pin_s_{n}", "m", f"metering-pin table stroke of gear {n}", "finite"),
                 (f"pin_a_{n}", "m^2", f"metering-pin cross-section area of gear {n}", ">= 0"), tuple(gear.strut.pin),
                 _source(aircraft, f"pin_{n}"), "constant")


def _rule(name: str) -> str:
    """Validation rule of an aircraft parameter by its name."""
    if name.startswith(("x_", "y_", "xg_", "yg_", "w_bd_", "w_bv_", "w_st_", "w_sv_", "k2q_", "k2c_")):
        return "finite"
    if name.startswith("recoil_"):
        return "0 or 1"
    if name.startswith(("Kp_", "Ki_", "Kd_")) or name == "lam":  # lam = 0: no wing lift (taxi)
        return ">= 0"
    return "> 0"


def _source(aircraft: Aircraft, name: str) -> str:
    for pattern, source in aircraft.sources:
        if fnmatch.fnmatchcase(name, pattern):
            return source
    return f"assumed: value of the description {aircraft.name}"


def parameter_overrides(aircraft: Aircraft) -> dict[str, dict]:
    """Default, validation rule and source of every parameter of ``aircraft``'s model."""
    return {n: {"default": v, "rule": _rule(n), "source": _source(aircraft, n)} for n, v in _defaults(aircraft).items()}


def aircraft_description(aircraft: Aircraft) -> ModelDescription:
    """The model description of any aircraft (validated first).

    Parameters
    ----------
    aircraft : Aircraft

    Returns
    -------
    ModelDescription
        Bodies ``z1`` (heave, pitch, roll as declared) and ``z2_<g>`` per gear; per gear the
        strut elements (``strut_spring_<g>``/``strut_damper_<g>`` [+ ``actuator_<g>``], or the
        oleo ``air_spring_<g>``, ``orifice_<g>``, ``friction_<g>``, ``stops_<g>``) and the tyre
        ``tyre_<g>`` on the ground input ``y_<g>``; outputs ``body_acceleration``,
        ``pitch_acceleration`` (, ``roll_acceleration``), per gear ``stroke_<g>``,
        ``strut_force_<g>``, ``tyre_force_<g>``, ``tyre_deflection_<g>``,
        ``wheel_acceleration_<g>``, and ``stroke``, ``strut_force``, ``tyre_force``,
        ``tyre_deflection`` of the :func:`reference_gear`.  ``extra["aircraft"]`` records the
        gears, stations, coordinates, inertias and default parameter values for the runtime.

    Raises
    ------
    AircraftError
        If :func:`validate` rejects the aircraft.
    """
    validate(aircraft)
    a = aircraft
    m1 = param("m1", "kg", "sprung mass (aircraft body)")
    I_pitch = param("I_pitch", "kg*m^2", "body pitch inertia about the CG")
    I_roll = param("I_roll", "kg*m^2", "body roll inertia about the CG") if a.has_roll else None
    body = Body("z1", m1, "aircraft body (CG)", pitch_inertia=I_pitch, roll_inertia=I_roll)
    x_cg, y_cg = param("x_cg", "m", "CG position, forward"), param("y_cg", "m", "CG position, to the right")
    geometry = [x_cg] + ([y_cg] if a.has_roll else [])
    bodies, elements, outputs = [body], [], []
    per_gear, jacks, pids = {}, {}, {}
    for gear in a.gears:
        n, p = gear.name, _gear_params(gear)
        xg, yg = param(f"xg_{n}", "m", f"axle position of gear {n}, forward"), \
            param(f"yg_{n}", "m", f"axle position of gear {n}, to the right")
        geometry += [xg] + ([yg] if a.has_roll else [])
        top = Point("z1", xg.symbol - x_cg.symbol, (yg.symbol - y_cg.symbol) if a.has_roll else 0)
        wheel = Point(f"z2_{n}")
        bodies.append(Body(f"z2_{n}", p["m2"], f"unsprung mass of gear {n}"))
        if isinstance(gear.strut, OleoStrut):
            air = AirSpring(f"air_spring_{n}", top, wheel, P0=p["P0"], Aa=p["Aa"], V0=p["V0"], n=p["n"])
            strut = (air, OrificeDamper(f"orifice_{n}", top, wheel, rho=p["rho"], Ah=p["Ah"], Cd=p["Cd"],
                                        Ao=p["Ao"], pin=_pin_table(a, gear), recoil=p["recoil"], Ar=p["Ar"],
                                        Cdr=p["Cdr"], v_eps=p["v_eps"]),
                     StrutFriction(f"friction_{n}", top, wheel, air=air, mu=p["mu"], v_eps=p["v_eps"]),
                     EndStops(f"stops_{n}", top, wheel, kstop=p["kstop"], cstop=p["cstop"], s_max=p["s_max"]))
            tyre = OneSidedTyre(f"tyre_{n}", wheel, Ground(f"y_{n}"), k=p["k2"], c=p["c2"], kq=p["kq"], kc=p["kc"])
            elements += [*strut, tyre, gravity(f"z2_{n}", p["m2"])]
        else:
            servo = isinstance(gear.strut, ServoStrut)
            series = f"d_{n}" if servo else None
            strut = (Spring(f"strut_spring_{n}", top, wheel, k=p["k1"], series=series),
                     Damper(f"strut_damper_{n}", top, wheel, c=p["c1"], series=series))
            if isinstance(gear.strut, ActiveStrut):
                strut += (ForceActuator(f"actuator_{n}", top, wheel, tau=p["tau"], fmax=p["fmax"],
                                        command=f"u_{n}", state=f"Fa_{n}"),)
            if servo:
                jack = ServoJack(f"jack_{n}", top, wheel, k=p["k1"], c=p["c1"], mass=p["ms"], command=f"u_{n}",
                                 state=f"d_{n}", spool=f"xv_{n}", area=p["Aj"], valve_width=p["w_v"],
                                 suffix=f"_{n}")
                jacks[n] = jack
                geometry.append(p["ms"])
            tyre = TyreElement(f"tyre_{n}", wheel, Ground(f"y_{n}"), k=p["k2"], c=p["c2"])
            elements += [*strut, *((jack,) if servo else ()), tyre]
            if gear.controller is not None:
                pids[n] = PID(top, wheel, limit=xv_max if servo else p["fmax"], output=f"u_{n}",
                              integral=f"xi_{n}", filtered=f"ef_{n}", reference=f"r_{n}", suffix=f"_{n}")
        per_gear[n] = (top, wheel, strut, tyre, gear)
    if a.oleo:
        elements += [gravity("z1", m1), wing_lift("z1", m1)]
    kin = Kinematics(bodies)

    outputs += [Output("body_acceleration", "m/s^2", "CG heave acceleration z1''", lambda s: s["z1_ddot"]),
                Output("pitch_acceleration", "rad/s^2", "pitch acceleration theta''", lambda s: s["theta_ddot"])]
    if a.has_roll:
        outputs.append(Output("roll_acceleration", "rad/s^2", "roll acceleration phi''", lambda s: s["phi_ddot"]))

    def gear_outputs(n, suffix, what):
        top, wheel, strut, tyre, gear = per_gear[n]
        oleo = isinstance(gear.strut, OleoStrut)
        stroke = (kin.position(wheel) - kin.position(top)) if oleo else (kin.position(top) - kin.position(wheel))
        return [
            Output(f"stroke{suffix}", "m", (f"stroke s = z2 - z_body of {what} (compression positive)" if oleo
                                            else f"gear travel z_body - z2 of {what}"),
                   lambda s, e=stroke: e),
            Output(f"strut_force{suffix}", "N", f"strut force of {what}, compression positive",
                   lambda s, names=tuple(f"{e.name}_force" for e in strut): sum(s[k] for k in names)),
            Output(f"tyre_force{suffix}", "N", f"tyre force of {what}", lambda s, k=f"tyre_{n}_force": s[k]),
            Output(f"tyre_deflection{suffix}", "m", f"tyre deflection y - z2 of {what}",
                   lambda s, k=f"tyre_{n}_deflection": s[k]),
        ]

    for n in per_gear:
        outputs += gear_outputs(n, f"_{n}", f"gear {n}")
        outputs.append(Output(f"wheel_acceleration_{n}", "m/s^2", f"unsprung-mass acceleration of gear {n}",
                              lambda s, k=f"z2_{n}_ddot": s[k]))
        if isinstance(per_gear[n][4].strut, ActiveStrut):
            outputs.append(Output(f"actuator_force_{n}", "N", f"delivered actuator force of gear {n}",
                                  lambda s, k=f"Fa_{n}": s[k]))
        if n in jacks:
            jack = jacks[n]
            outputs += [
                Output(f"actuator_force_{n}", "N", f"dynamic jack force (Pj - Pj0) Aj of gear {n} = its strut force",
                       lambda s, j=jack, k=f"Aj_{n}": (s[f"jack_pressure_{n}"] - j.static_pressure()) * s[k]),
                Output(f"jack_flow_{n}", "m^3/s", f"valve flow into the jack of gear {n}",
                       lambda s, k=f"jack_flow_{n}": s[k]),
                Output(f"jack_pressure_{n}", "Pa", f"jack pressure of gear {n}", lambda s, k=f"jack_pressure_{n}": s[k]),
                Output(f"spool_{n}", "m", f"spool displacement of gear {n}", lambda s, k=f"xv_{n}": s[k]),
                Output(f"jack_extension_{n}", "m", f"jack extension of gear {n}", lambda s, k=f"d_{n}": s[k])]
        if n in pids:
            pid = pids[n]
            outputs += [
                Output(f"control_{n}", "u", f"PID command of gear {n} after saturation",
                       lambda s, c=pid: c.command(kin)),
                Output(f"control_raw_{n}", "u", f"PID command of gear {n} before saturation",
                       lambda s, c=pid: c.raw_command(kin)),
                Output(f"measured_{n}", "ym", f"measured (fed-back) signal of gear {n}",
                       lambda s, c=pid: c.measured(kin))]
    ref = reference_gear(a)
    outputs += gear_outputs(ref, "", f"the reference gear {ref}")

    coordinates = {"z1": "m1", "theta": "I_pitch", **({"phi": "I_roll"} if a.has_roll else {}),
                   **{f"z2_{g.name}": f"m2_{g.name}" for g in a.gears}}
    extra = {"aircraft": {
        "gears": [{"name": g.name, "strut": type(g.strut).__name__, "x": float(g.x), "y": float(g.y),
                   "controller": None if g.controller is None else "pid"} for g in a.gears],
        "stations": [{"name": s.name, "x": float(s.x), "y": float(s.y)} for s in a.stations],
        "coordinates": coordinates,
        "reference_gear": ref,
        "roll": a.has_roll,
        "oleo": a.oleo,
    }}
    if not a.oleo:  # small-motion gears: the runtime warns past the oleo strut's travel (s_max)
        extra["limits"] = {"stroke_m": s_max.default}
    dof = len(coordinates)
    title = a.title or f"Aircraft {a.name}"
    return ModelDescription(
        name=a.name,
        title=f"{title} ({dof} DOF: heave, pitch{', roll' if a.has_roll else ''}, "
              f"{len(a.gears)} wheel{'s' if len(a.gears) > 1 else ''})",
        bodies=tuple(bodies),
        elements=tuple(elements),
        blocks=(_Geometry(tuple(geometry)), *pids.values()),
        outputs=tuple(outputs),
        integrator="cvodes" if a.oleo else "rk4",
        extra=extra,
        kind="aircraft",
        traits=("aircraft",),
        parameter_overrides=parameter_overrides(a),
    )
