"""Checks of an aircraft description (:func:`validate`) and its static gear loads
(:func:`static_gear_loads`, :func:`reference_gear`) from the force and moment balance."""

from __future__ import annotations

import math
import re

import sympy as sp

from .definition import ActiveStrut, Aircraft, AircraftError, Gear, LinearStrut, OleoStrut, PIDControl, ServoStrut, Tyre

G = 9.81
_NAME = re.compile(r"^[A-Za-z][A-Za-z0-9_]*$")


def _positive(entry: str, value, unit: str) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value) or value <= 0:
        raise AircraftError(f"{entry} must be > 0 {unit} and finite, got {value!r}")


def _finite(entry: str, value, unit: str) -> None:
    if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
        raise AircraftError(f"{entry} must be a finite number [{unit}], got {value!r}")


def _strut_units(strut) -> dict[str, str]:
    if isinstance(strut, OleoStrut):
        return {"P0": "Pa", "Aa": "m^2", "V0": "m^3", "n": "-", "rho": "kg/m^3", "Ah": "m^2", "Cd": "-",
                "Ao": "m^2", "mu": "-", "v_eps": "m/s", "s_max": "m", "kstop": "N/m", "cstop": "N*s/m",
                "Ar": "m^2", "Cdr": "-"}
    units = {"k": "N/m", "c": "N*s/m"}
    if isinstance(strut, ActiveStrut):
        units.update(tau="s", fmax="N")
    if isinstance(strut, ServoStrut):
        units.update(Aj="m^2", w_v="m")
    return units


#: PID feedback signal -> selection-weight parameter (as derive.controllers.FEEDBACK_WEIGHTS)
_FEEDBACK = ("body_displacement", "body_velocity", "stroke", "stroke_velocity")


def _check_pin(entry: str, strut) -> None:
    """Metering-pin knots: N >= 2 pairs (stroke m, area m^2), strokes strictly increasing, 0 <= area < Ao."""
    pin = strut.pin
    if len(pin) < 2 or any(len(k) != 2 for k in pin):
        raise AircraftError(f"{entry}: strut.pin must be >= 2 pairs [stroke m, pin area m^2], got {pin!r}")
    for i, (s, a) in enumerate(pin):
        _finite(f"{entry}: strut.pin[{i}] stroke", s, "m")
        _finite(f"{entry}: strut.pin[{i}] area", a, "m^2")
        if not 0 <= a < strut.Ao:
            raise AircraftError(f"{entry}: strut.pin[{i}] area must satisfy 0 <= area < Ao = {strut.Ao!r} m^2 (the "
                                f"net orifice stays open), got {a!r} m^2")
        if i and not s > pin[i - 1][0]:
            raise AircraftError(f"{entry}: strut.pin strokes must be strictly increasing, pin[{i}] stroke {s!r} m "
                                f"is not > {pin[i - 1][0]!r} m")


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
        oleo = isinstance(g.strut, OleoStrut)
        if oleo and g.strut.recoil not in (0.0, 1.0):
            raise AircraftError(f"{entry}: strut.recoil must be 0 or 1, got {g.strut.recoil!r}")
        if oleo and g.strut.pin is not None:
            _check_pin(entry, g.strut)
        for k in ("kq", "kc"):
            v = getattr(g.tyre, k)
            if not math.isfinite(v) or (v != 0.0 and not oleo):
                raise AircraftError(f"{entry}: tyre.{k} must be finite, and 0 unless the strut is oleo (a linear "
                                    f"small-motion tyre has no curve), got {v!r}")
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
        if fore.x == aft.x:
            raise AircraftError(f"{a.name}: every gear ({', '.join(repr(g.name) for g in a.gears)}) is at x = "
                                f"{fore.x:g} m; a pitch-plane model needs gears at two x positions with the CG "
                                f"(x = {xc:g} m) strictly between them")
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
