"""Multi-gear aircraft as declarative descriptions (SPEC §2 design intent, §3.6).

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

Linear and active gears are small motions about static equilibrium with gravity omitted (as
SPEC §3.1); oleo gears use absolute positions from touchdown with gravity and wing lift (as
SPEC §3.5), so one aircraft's gears are either all small-motion or all oleo.

Static gear loads (:func:`static_gear_loads`) follow from the force and moment balance; with
more gears than balance equations the rigid body on the gears' series spring rates decides
(the result is the moment balance whenever that is determinate).
"""

from __future__ import annotations

import fnmatch
import math
import re
import tomllib
from dataclasses import dataclass, field, fields
from pathlib import Path

import sympy as sp

from .actuators import ServoJack, xv_max
from .controllers import PID
from .description import ModelDescription, Output
from .elements import Damper, ForceActuator, Ground, Spring, Tyre as TyreElement
from .kinematics import Body, Kinematics, Point
from .oleo import AirSpring, EndStops, OneSidedTyre, OrificeDamper, StrutFriction, gravity, wing_lift
from .symbols import SOURCE_CLASSES, Quantity, param
from .toml_units import UnitError, quantity

BUNDLED_DIR = Path(__file__).resolve().parent / "models" / "aircraft"
G = 9.81
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


class AircraftError(ValueError):
    """An aircraft description that cannot be derived; the message names the offending entry."""


# -- description dataclasses ------------------------------------------------------------------
@dataclass(frozen=True)
class LinearStrut:
    """Linear strut: spring k [N/m] and damper c [N·s/m] in parallel (SPEC §3.1)."""

    k: float
    c: float


@dataclass(frozen=True)
class ActiveStrut:
    """Linear strut plus an ideal parallel force actuator (SPEC §3.3 a), open-loop command ``u_<g>`` [N].

    Parameters
    ----------
    k, c : float
        Strut stiffness [N/m] and damping [N·s/m].
    tau : float
        Actuator lag τa [s].
    fmax : float
        Actuator force limit [N].
    """

    k: float
    c: float
    tau: float = 0.010
    fmax: float = 20e3


@dataclass(frozen=True)
class ServoStrut:
    """Linear strut in series with a servo-hydraulic jack (SPEC §3.3 b).

    The spool command is the input ``u_<g>`` [m] unless the gear has a :class:`PIDControl`.
    The jack carries the gear's static load (its static pressure is ``ms_<g> g / Aj_<g>`` with
    ``ms_<g>`` the gear's share of the body mass from the moment balance); the hydraulic supply
    (``Ps``, ``Pr``, ``rho_oil``, ``Cd_v``, ``xv_max``, ``tau_v``, ``dp_eps``) is shared by all gears
    with the quarter model's defaults (SPEC §3.3).

    Parameters
    ----------
    k, c : float
        Strut stiffness [N/m] and damping [N·s/m].
    Aj : float
        Jack piston area [m²].
    w_v : float
        Servo-valve area gradient [m].
    """

    k: float
    c: float
    Aj: float
    w_v: float


@dataclass(frozen=True)
class PIDControl:
    """PID controller of one gear's actuator (SPEC §3.4), parameters ``Kp_<g>``, ``Ki_<g>`` ....

    Parameters
    ----------
    feedback : str
        Measured signal at the gear: ``"body_displacement"`` (vertical motion of the body point
        above the gear, z_cg + x θ − y φ), ``"body_velocity"``, ``"stroke"`` (that point minus the
        wheel) or ``"stroke_velocity"``.
    Kp, Ki, Kd : float
        Gains (≥ 0; command unit per measured unit, per second, times second).
    tau_f : float
        Derivative filter time constant [s].
    """

    feedback: str = "body_displacement"
    Kp: float = 0.0
    Ki: float = 0.0
    Kd: float = 0.0
    tau_f: float = 0.002


@dataclass(frozen=True)
class OleoStrut:
    """Oleo-pneumatic strut of SPEC §3.5 (constant orifice), defaults from the SPEC table.

    Parameters
    ----------
    P0 [Pa], Aa [m²], V0 [m³], n [-]
        Air spring.
    rho [kg/m³], Ah [m²], Cd [-], Ao [m²]
        Orifice.
    mu [-], v_eps [m/s]
        Friction.
    s_max [m], kstop [N/m], cstop [N·s/m]
        Stroke and end stops.
    """

    P0: float = 2.5e6
    Aa: float = 0.011310
    V0: float = 5.655e-3
    n: float = 1.1
    rho: float = 850.0
    Ah: float = 0.011310
    Cd: float = 0.6
    Ao: float = 4.0e-4
    mu: float = 0.05
    v_eps: float = 0.01
    s_max: float = 0.40
    kstop: float = 1e8
    cstop: float = 1e5


@dataclass(frozen=True)
class Tyre:
    """Tyre stiffness k [N/m] and damping c [N·s/m] (one-sided under an oleo strut)."""

    k: float
    c: float


@dataclass(frozen=True)
class Gear:
    """One landing gear.

    Parameters
    ----------
    name : str
        Identifier (letters and digits), used in parameter and input names (``k1_<name>``).
    x, y : float
        Position of the axle [m] in the aircraft frame (x forward, y to the right).
    strut : LinearStrut, OleoStrut, ActiveStrut or ServoStrut
    unsprung_mass : float
        Wheel, axle and lower strut [kg].
    tyre : Tyre
    controller : PIDControl, optional
        Closed-loop control of an ActiveStrut (force command) or ServoStrut (spool command).
    """

    name: str
    x: float
    y: float
    strut: object
    unsprung_mass: float
    tyre: Tyre
    controller: object = None


@dataclass(frozen=True)
class Station:
    """A fuselage station where the passengers' vertical acceleration is reported, at (x, y) [m]."""

    name: str
    x: float
    y: float = 0.0


@dataclass(frozen=True)
class Aircraft:
    """A rigid aircraft on its gears.

    Parameters
    ----------
    name : str
        Model (and generated module) name, a Python identifier.
    mass : float
        Sprung mass [kg].
    pitch_inertia : float
        Pitch inertia about the CG [kg·m²].
    roll_inertia : float or None
        Roll inertia about the CG [kg·m²]; None for a pitch-plane model (no roll coordinate).
    cg : (float, float)
        CG position (x, y) [m] in the aircraft frame.
    gears : tuple of Gear
    stations : tuple of Station
        Fuselage stations for acceleration outputs (analysis only).
    title : str
        One-line description.
    sources : tuple of (str, str)
        (parameter-name pattern, source) pairs: where each default comes from, ``"seed: ..."``,
        ``"reconstructed: ..."`` or ``"assumed: ..."``; patterns are shell-style
        (``"k1_*"``), the first match wins.  A parameter matched by none is
        ``"assumed: value of the description <name>"``.
    """

    name: str
    mass: float
    pitch_inertia: float
    roll_inertia: float | None
    cg: tuple
    gears: tuple = ()
    stations: tuple = ()
    title: str = ""
    sources: tuple = ()

    @property
    def has_roll(self) -> bool:
        """True when the model has a roll coordinate."""
        return self.roll_inertia is not None

    @property
    def oleo(self) -> bool:
        """True when the gears are oleo-pneumatic (absolute coordinates, gravity)."""
        return any(isinstance(g.strut, OleoStrut) for g in self.gears)


# -- validation -----------------------------------------------------------------------------
def _positive(entry: str, value, unit: str) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise AircraftError(f"{entry} must be > 0 {unit} and finite, got {value!r}")


def _finite(entry: str, value, unit: str) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise AircraftError(f"{entry} must be a finite number [{unit}], got {value!r}")


def _strut_units(strut) -> dict[str, str]:
    if isinstance(strut, OleoStrut):
        return {"P0": "Pa", "Aa": "m^2", "V0": "m^3", "n": "-", "rho": "kg/m^3", "Ah": "m^2", "Cd": "-",
                "Ao": "m^2", "mu": "-", "v_eps": "m/s", "s_max": "m", "kstop": "N/m", "cstop": "N*s/m"}
    units = {"k": "N/m", "c": "N*s/m"}
    if isinstance(strut, ActiveStrut):
        units.update(tau="s", fmax="N")
    if isinstance(strut, ServoStrut):
        units.update(Aj="m^2", w_v="m")
    return units


#: PID feedback signal -> selection-weight parameter (as derive.controllers.FEEDBACK_WEIGHTS)
_FEEDBACK = ("body_displacement", "body_velocity", "stroke", "stroke_velocity")


def _check_controller(entry: str, gear: Gear) -> None:
    c = gear.controller
    if c is None:
        return
    if not isinstance(c, PIDControl):
        raise AircraftError(f"{entry}: controller must be a PIDControl, got {type(c).__name__}")
    if not isinstance(gear.strut, (ActiveStrut, ServoStrut)):
        raise AircraftError(f"{entry}: a controller needs an actuator (strut type 'active' or 'servo'), got a "
                            f"{type(gear.strut).__name__}")
    if c.feedback not in _FEEDBACK:
        raise AircraftError(f"{entry}: controller.feedback must be one of {', '.join(_FEEDBACK)}, got {c.feedback!r}")
    for k in ("Kp", "Ki", "Kd"):
        v = getattr(c, k)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0:
            raise AircraftError(f"{entry}: controller.{k} must be >= 0 and finite, got {v!r}")
    _positive(f"{entry}: controller.tau_f", c.tau_f, "s")


def _hull(points):
    pts = sorted(set(points))
    if len(pts) < 3:
        return pts

    def cross(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])

    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and cross(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and cross(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def validate(aircraft: Aircraft) -> None:
    """Check an aircraft; raise :class:`AircraftError` naming the offending entry.

    Checks: identifiers, duplicate gear/station names, positive masses, inertias and element
    constants, all-oleo or no-oleo gears, enough gears, and the CG strictly inside the gear
    polygon (pitch-plane model: strictly between the foremost and the aftmost gear) with every
    static gear load positive.

    Parameters
    ----------
    aircraft : Aircraft

    Raises
    ------
    AircraftError
    """
    a = aircraft
    if not isinstance(a.name, str) or not a.name.isidentifier():
        raise AircraftError(f"aircraft name must be a Python identifier, got {a.name!r}")
    _positive(f"{a.name}: mass", a.mass, "kg")
    _positive(f"{a.name}: pitch_inertia", a.pitch_inertia, "kg*m^2")
    if a.roll_inertia is not None:
        _positive(f"{a.name}: roll_inertia", a.roll_inertia, "kg*m^2")
    if not isinstance(a.cg, (tuple, list)) or len(a.cg) != 2:
        raise AircraftError(f"{a.name}: cg must be (x, y) [m], got {a.cg!r}")
    for axis, v in zip("xy", a.cg):
        _finite(f"{a.name}: cg.{axis}", v, "m")
    need = 3 if a.has_roll else 2
    if len(a.gears) < need:
        raise AircraftError(f"{a.name}: a {'full' if a.has_roll else 'pitch-plane'} model needs at least "
                            f"{need} gears, found {len(a.gears)} ({', '.join(g.name for g in a.gears) or 'none'})")
    seen: set[str] = set()
    for g in a.gears:
        if not isinstance(g, Gear):
            raise AircraftError(f"{a.name}: gears must be Gear objects, got {type(g).__name__}")
        if not isinstance(g.name, str) or not _NAME.match(g.name):
            raise AircraftError(f"{a.name}: gear name must be letters, digits and _ (used in parameter names), "
                                f"got {g.name!r}")
        if g.name == "cg":
            raise AircraftError(f"{a.name}: gear name 'cg' is reserved (its ground input y_cg would clash with the "
                                "CG position parameter)")
        if g.name in seen:
            raise AircraftError(f"{a.name}: duplicate gear name {g.name!r}")
        seen.add(g.name)
        entry = f"gear {g.name!r}"
        _finite(f"{entry}: x", g.x, "m")
        _finite(f"{entry}: y", g.y, "m")
        _positive(f"{entry}: unsprung_mass", g.unsprung_mass, "kg")
        if not isinstance(g.strut, (LinearStrut, OleoStrut, ActiveStrut, ServoStrut)):
            raise AircraftError(f"{entry}: missing strut (LinearStrut, OleoStrut, ActiveStrut or ServoStrut), "
                                f"got {type(g.strut).__name__}")
        for name, unit in _strut_units(g.strut).items():
            _positive(f"{entry}: strut.{name}", getattr(g.strut, name), unit)
        _check_controller(entry, g)
        if not isinstance(g.tyre, Tyre):
            raise AircraftError(f"{entry}: missing tyre, got {type(g.tyre).__name__}")
        _positive(f"{entry}: tyre.k", g.tyre.k, "N/m")
        _positive(f"{entry}: tyre.c", g.tyre.c, "N*s/m")
    kinds = {isinstance(g.strut, OleoStrut) for g in a.gears}
    if len(kinds) > 1:
        oleo = [g.name for g in a.gears if isinstance(g.strut, OleoStrut)]
        lin = [g.name for g in a.gears if not isinstance(g.strut, OleoStrut)]
        raise AircraftError(f"{a.name}: gear(s) {', '.join(map(repr, oleo))} are oleo (absolute coordinates, "
                            f"gravity) but {', '.join(map(repr, lin))} are small-motion linear/active; "
                            "use one kind for every gear")
    stations: set[str] = set()
    for s in a.stations:
        if not isinstance(s.name, str) or not _NAME.match(s.name):
            raise AircraftError(f"{a.name}: station name must be letters, digits and _, got {s.name!r}")
        if s.name in stations:
            raise AircraftError(f"{a.name}: duplicate station name {s.name!r}")
        stations.add(s.name)
        _finite(f"station {s.name!r}: x", s.x, "m")
        _finite(f"station {s.name!r}: y", s.y, "m")
    _check_support(a)
    for name, load in static_gear_loads(a).items():
        if not load > 0:
            raise AircraftError(f"{a.name}: gear {name!r} would carry a static load of {load:.6g} N (must be "
                                "> 0): the gears cannot carry the aircraft statically")


def _check_support(a: Aircraft) -> None:
    xc, yc = a.cg
    if not a.has_roll:
        xs = [g.x for g in a.gears]
        fore = max(a.gears, key=lambda g: g.x)
        aft = min(a.gears, key=lambda g: g.x)
        if not (aft.x < xc < fore.x):
            raise AircraftError(f"{a.name}: CG x = {xc:g} m is outside the gear polygon: a pitch-plane model "
                                f"needs it strictly between gear {aft.name!r} (x = {min(xs):g} m) and gear "
                                f"{fore.name!r} (x = {max(xs):g} m)")
        return
    hull = _hull([(g.x, g.y) for g in a.gears])
    if len(hull) < 3:
        raise AircraftError(f"{a.name}: the gears {', '.join(g.name for g in a.gears)} are on one line; a model "
                            "with roll needs a gear polygon with area")
    for i, p in enumerate(hull):
        q = hull[(i + 1) % len(hull)]
        if (q[0] - p[0]) * (yc - p[1]) - (q[1] - p[1]) * (xc - p[0]) <= 0:
            names = [g.name for g in a.gears if (g.x, g.y) in (p, q)]
            raise AircraftError(f"{a.name}: CG (x = {xc:g} m, y = {yc:g} m) is outside the gear polygon "
                                f"(beyond the edge between gear(s) {', '.join(map(repr, names))}): the gears "
                                "cannot carry the aircraft statically")


def static_gear_loads(aircraft: Aircraft, g: float = G) -> dict[str, float]:
    """Static vertical load on every gear [N] from the force and moment balance.

    Solves Σ F_i = m g, Σ F_i (x_i − x_cg) = 0 (and Σ F_i (y_i − y_cg) = 0 with roll) with
    F_i = k_i (w0 + w1 (x_i − x_cg) − w2 (y_i − y_cg)), k_i the series strut–tyre rate (1 for
    oleo gears): for 2 gears in pitch (3 in roll) this is the statically determinate moment
    balance, independent of k_i.

    Parameters
    ----------
    aircraft : Aircraft
    g : float
        Gravitational acceleration [m/s²].

    Returns
    -------
    dict of str to float
        Gear name → load [N].

    Raises
    ------
    AircraftError
        If the balance is singular (gears at one x in pitch, on one line in roll).
    """
    xc, yc = aircraft.cg
    rows = []
    for gear in aircraft.gears:
        k = 1.0 if isinstance(gear.strut, OleoStrut) else \
            gear.strut.k * gear.tyre.k / (gear.strut.k + gear.tyre.k)
        rows.append((k, [1.0, gear.x - xc] + ([-(gear.y - yc)] if aircraft.has_roll else [])))
    n = len(rows[0][1])
    Gm = sp.zeros(n, n)
    for k, r in rows:
        Gm += k * sp.Matrix(r) * sp.Matrix(r).T
    if abs(float(Gm.det())) <= 1e-12 * float(max(abs(v) for v in Gm)) ** n:
        raise AircraftError(f"{aircraft.name}: the static balance is singular: gears "
                            f"{', '.join(x.name for x in aircraft.gears)} cannot resist "
                            f"{'pitch and roll' if aircraft.has_roll else 'pitch'}")
    rhs = sp.Matrix([aircraft.mass * g] + [0.0] * (n - 1))
    w = Gm.LUsolve(rhs)
    return {gear.name: float(k * (sp.Matrix(r).T * w)[0]) for gear, (k, r) in zip(aircraft.gears, rows)}


def reference_gear(aircraft: Aircraft) -> str:
    """The gear whose stroke, strut and tyre forces are the model's unsuffixed outputs.

    The gear with the largest static load (the first on ties).
    """
    loads = static_gear_loads(aircraft)
    best = max(loads.values())
    return next(n for n, v in loads.items() if v >= best * (1 - 1e-12))


# -- the one description builder -----------------------------------------------------------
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
                   "s_max": "stroke at bottoming", "kstop": "end-stop stiffness", "cstop": "end-stop damping"}
        for k, unit in _strut_units(gear.strut).items():
            out[k] = param(f"{k}_{n}", unit.replace("-", "1"), f"{meaning[k]} of gear {n}")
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


#: shared hydraulic supply of servo gears: defaults of the quarter model (SPEC §3.3)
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
            for k in _strut_units(gear.strut):
                out[p[k].name] = getattr(gear.strut, k)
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


def _rule(name: str) -> str:
    """Validation rule of an aircraft parameter by its name."""
    if name.startswith(("x_", "y_", "xg_", "yg_", "w_bd_", "w_bv_", "w_st_", "w_sv_")):
        return "finite"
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
                                        Ao=p["Ao"], knots=0),
                     StrutFriction(f"friction_{n}", top, wheel, air=air, mu=p["mu"], v_eps=p["v_eps"]),
                     EndStops(f"stops_{n}", top, wheel, kstop=p["kstop"], cstop=p["cstop"], s_max=p["s_max"]))
            tyre = OneSidedTyre(f"tyre_{n}", wheel, Ground(f"y_{n}"), k=p["k2"], c=p["c2"])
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
    dof = len(coordinates)
    title = a.title or f"Aircraft {a.name}"
    return ModelDescription(
        name=a.name,
        title=f"{title} ({dof} DOF: heave, pitch{', roll' if a.has_roll else ''}, "
              f"{len(a.gears)} wheel{'s' if len(a.gears) > 1 else ''}; SPEC §3.6)",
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


# -- TOML -----------------------------------------------------------------------------------
_STRUTS = {"linear": LinearStrut, "oleo": OleoStrut, "active": ActiveStrut, "servo": ServoStrut}
_STRUT_DIMS = {"k": "stiffness", "c": "damping", "tau": "time", "fmax": "force", "Aj": "area", "w_v": "length", "P0": "pressure", "Aa": "area",
               "V0": "volume", "n": "dimensionless", "rho": "density", "Ah": "area", "Cd": "dimensionless",
               "Ao": "area", "mu": "dimensionless", "v_eps": "velocity", "s_max": "length",
               "kstop": "stiffness", "cstop": "damping"}


def _table(data, entry: str, required: tuple, optional: tuple = ()) -> dict:
    if not isinstance(data, dict):
        raise AircraftError(f"{entry}: expected a table, got {type(data).__name__}")
    unknown = sorted(set(data) - set(required) - set(optional))
    if unknown:
        raise AircraftError(f"{entry}: unknown key(s) {', '.join(map(repr, unknown))}; expected "
                            f"{', '.join([*required, *optional])}")
    missing = [k for k in required if k not in data]
    if missing:
        raise AircraftError(f"{entry}: missing {', '.join(map(repr, missing))}")
    return data


def _q(data: dict, key: str, dimension: str, entry: str) -> float:
    try:
        return quantity(data[key], dimension, f"{entry}.{key}")
    except UnitError as exc:
        raise AircraftError(str(exc)) from None


def _controller(data, entry: str):
    """A :class:`PIDControl` from ``{type = "pid", feedback = ..., Kp, Ki, Kd (numbers), tau_f}``."""
    if data is None:
        return None
    c = _table(data, entry, ("type",), ("feedback", "Kp", "Ki", "Kd", "tau_f"))
    if c["type"] != "pid":
        raise AircraftError(f"{entry}.type: expected 'pid', got {c['type']!r}")
    values = {}
    for k in ("Kp", "Ki", "Kd"):
        if k in c:
            v = c[k]
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise AircraftError(f"{entry}.{k}: expected a number (command unit per measured unit, SI), got {v!r}")
            values[k] = float(v)
    if "tau_f" in c:
        values["tau_f"] = _q(c, "tau_f", "time", entry)
    if "feedback" in c:
        values["feedback"] = c["feedback"]
    return PIDControl(**values)


def aircraft_from_dict(data: dict, source: str = "<dict>") -> Aircraft:
    """Build an :class:`Aircraft` from parsed TOML (see :func:`load_aircraft` for the layout).

    Parameters
    ----------
    data : dict
    source : str
        File name for messages.

    Returns
    -------
    Aircraft
        Not yet validated (:func:`validate`).

    Raises
    ------
    AircraftError
        Unknown or missing keys, non-numeric values, inconsistent units (naming the entry).
    """
    top = _table(data, source, ("name", "body", "gears"), ("title", "stations", "sources"))
    sources = top.get("sources") or {}
    if not isinstance(sources, dict) or not all(isinstance(v, str) for v in sources.values()):
        raise AircraftError(f"{source}: [sources] must map parameter-name patterns to strings "
                            "('k1_* = \"assumed: reason\"')")
    for pattern, text in sources.items():
        if text.split(":", 1)[0].strip() not in SOURCE_CLASSES:
            raise AircraftError(f"sources.{pattern}: must start with one of {', '.join(SOURCE_CLASSES)} "
                                f"('assumed: reason'), got {text!r}")
    body = _table(top["body"], "body", ("mass", "pitch_inertia", "cg"), ("roll_inertia",))
    cg = _table(body["cg"], "body.cg", ("x",), ("y",))
    gears = []
    if not isinstance(top["gears"], dict) or not top["gears"]:
        raise AircraftError(f"{source}: 'gears' must be a table of [gears.<name>] tables, one per gear")
    for name, g in top["gears"].items():
        e = f"gears.{name}"
        g = _table(g, e, ("x", "strut", "unsprung_mass", "tyre"), ("y", "controller"))
        s = _table(g["strut"], f"{e}.strut", ("type",), tuple(_STRUT_DIMS))
        cls = _STRUTS.get(s["type"])
        if cls is None:
            raise AircraftError(f"{e}.strut.type: expected one of {', '.join(_STRUTS)}, got {s['type']!r}")
        names = [f.name for f in fields(cls)]
        required = {OleoStrut: ("type",), ServoStrut: ("type", "k", "c", "Aj", "w_v")}.get(cls, ("type", "k", "c"))
        _table(s, f"{e}.strut", required, tuple(names))
        strut = cls(**{k: _q(s, k, _STRUT_DIMS[k], f"{e}.strut") for k in names if k in s})
        tyre = _table(g["tyre"], f"{e}.tyre", ("k", "c"))
        gears.append(Gear(name, _q(g, "x", "length", e), _q(g, "y", "length", e) if "y" in g else 0.0, strut,
                          _q(g, "unsprung_mass", "mass", e),
                          Tyre(_q(tyre, "k", "stiffness", f"{e}.tyre"), _q(tyre, "c", "damping", f"{e}.tyre")),
                          _controller(g.get("controller"), f"{e}.controller")))
    stations = []
    for name, s in (top.get("stations") or {}).items():
        s = _table(s, f"stations.{name}", ("x",), ("y",))
        stations.append(Station(name, _q(s, "x", "length", f"stations.{name}"),
                                _q(s, "y", "length", f"stations.{name}") if "y" in s else 0.0))
    return Aircraft(
        name=top["name"],
        mass=_q(body, "mass", "mass", "body"),
        pitch_inertia=_q(body, "pitch_inertia", "inertia", "body"),
        roll_inertia=_q(body, "roll_inertia", "inertia", "body") if "roll_inertia" in body else None,
        cg=(_q(cg, "x", "length", "body.cg"), _q(cg, "y", "length", "body.cg") if "y" in cg else 0.0),
        gears=tuple(gears), stations=tuple(stations), title=str(top.get("title", "")),
        sources=tuple(sources.items()))


def load_aircraft(path) -> Aircraft:
    """Read and validate an aircraft TOML file.

    Layout::

        name = "my_aircraft"            # module name (identifier)
        title = "..."                   # optional
        [body]
        mass = "19800 kg"               # bare numbers are SI
        pitch_inertia = "4.1e5 kg*m^2"
        roll_inertia = "2.4e5 kg*m^2"   # omit for a pitch-plane model
        cg = { x = "1.08 m", y = "0 m" }
        [gears.nose]                    # one table per gear, in order
        x = "9.72 m"
        y = "0 m"
        unsprung_mass = "90 kg"
        strut = { type = "linear", k = "81.1 kN/m", c = "9352.75 N*s/m" }   # or "oleo", "active", "servo"
        tyre = { k = "5e5 N/m", c = "1446 N*s/m" }
        # servo jack + PID:  strut = { type = "servo", k = ..., c = ..., Aj = "2.05e-3 m^2", w_v = "2.5e-3 m" }
        #                    controller = { type = "pid", feedback = "body_displacement", Kp = 0, Ki = 0, Kd = 0 }
        [stations.cockpit]              # optional fuselage stations
        x = "11.5 m"

    Parameters
    ----------
    path : path-like

    Returns
    -------
    Aircraft

    Raises
    ------
    AircraftError
        Unreadable TOML, missing/unknown entries, inconsistent units, or a failed
        :func:`validate` (each message names the entry).
    """
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text())
    except FileNotFoundError:
        raise AircraftError(f"{path}: no such file") from None
    except tomllib.TOMLDecodeError as exc:
        raise AircraftError(f"{path}: not valid TOML ({exc})") from None
    aircraft = aircraft_from_dict(data, str(path))
    validate(aircraft)
    return aircraft


def bundled(name: str) -> Aircraft:
    """A bundled aircraft description, ``"pitch"``, ``"full"`` or ``"pitch_active"`` (``derive/models/aircraft/<name>.toml``)."""
    return load_aircraft(BUNDLED_DIR / f"{name}.toml")
