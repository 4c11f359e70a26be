"""An independent SciPy solution of the drop test of the nonlinear oleo gear, written from the equations.

The equations of docs/theory/gear-models.md (oleo-pneumatic gear) and the initial state of
docs/theory/drop-test.md, for a vertical strut (α = 0) without bearing friction, the recoil
orifice off and the polynomial tyre, written out by hand here (nothing of ``sim`` is used):

    s = z2 − z1,  ṡ = ż2 − ż1,  δ = −z2 (flat runway)
    F_air = Aa P0 (V0 / (V0 − Aa s))ⁿ
    F_h   = ρ Ah³ ṡ|ṡ| / (2 Cd² (Ao − Ap(s))²)       Ap: the pin table, linear, held beyond its ends
    F_f   = μ F_air tanh(ṡ / v_eps)
    F_stop = kstop s + cstop ṡ (s < 0);  kstop (s − s_max) + cstop ṡ (s > s_max);  0 otherwise
    F_t   = max(0, k2 δ + k2q δ² + k2c δ³ − c2 ż2)  while δ > 0, else 0
    F_s   = F_air + F_h + F_f + F_stop
    m1 z̈1 = F_s + λ m1 g − m1 g,     m2 z̈2 = −F_s + F_t − m2 g
    z1(0) = P0 Aa / kstop,  z2(0) = 0,  ż1(0) = ż2(0) = −v0

Every switch of these forces (the stops, the tyre contact and its one-sided force, the pin's
knots) is an event of ``solve_ivp``: the run is integrated in segments on which the right-hand
side is smooth (each segment knows on which side of every switch it is), by DOP853 at rtol
1e-12, so that the solution is accurate to about 1e-11 relative.  Used by tests/test_identify*.py
and benchmarks/bench_identify.py to write synthetic drop-test records.
"""

from __future__ import annotations

import numpy as np
from scipy.integrate import solve_ivp

#: the nonlinear gear's defaults [SI] (generated/quarter_nonlinear.py PARAMETER_INFO), written out here
DEFAULTS = dict(m1=8800.0, m2=260.0, P0=2.5e6, Aa=0.01131, V0=0.005655, n=1.1, rho=850.0, Ah=0.01131, Cd=0.6,
                Ao=4e-4, v_eps=0.01, mu=0.05, kstop=1e8, cstop=1e5, s_max=0.4, k2=1e6, c2=3711.6, k2q=0.0,
                k2c=0.0, g=9.81, lam=1.0)
CHANNELS = ("stroke", "strut_force", "tyre_force", "body_displacement", "body_acceleration", "wheel_acceleration")


def _pin(pin_s, pin_a, s, k):
    """Pin area on knot interval k (−1: before the first knot, len − 1: after the last), linear inside."""
    if k < 0:
        return pin_a[0]
    if k >= len(pin_s) - 1:
        return pin_a[-1]
    return pin_a[k] + (pin_a[k + 1] - pin_a[k]) * (s - pin_s[k]) / (pin_s[k + 1] - pin_s[k])


def _forces(p, pin_s, pin_a, y, mode):
    """Every channel at state y with the switch sides of ``mode``."""
    z1, z2, v1, v2 = y
    s, sd, d = z2 - z1, v2 - v1, -z2
    fair = p["Aa"] * p["P0"] * (p["V0"] / (p["V0"] - p["Aa"] * s)) ** p["n"]
    area = p["Ao"] - _pin(pin_s, pin_a, s, mode["pin"])
    fh = p["rho"] * p["Ah"] ** 3 * sd * abs(sd) / (2 * p["Cd"] ** 2 * area ** 2)
    ff = p["mu"] * fair * np.tanh(sd / p["v_eps"])
    stop = {"top": p["kstop"] * s + p["cstop"] * sd, "free": 0.0,
            "bottom": p["kstop"] * (s - p["s_max"]) + p["cstop"] * sd}[mode["stop"]]
    fs = fair + fh + ff + stop
    ft = (p["k2"] * d + p["k2q"] * d ** 2 + p["k2c"] * d ** 3 - p["c2"] * v2) if mode["tyre"] == "on" else 0.0
    a1 = (fs + p["lam"] * p["m1"] * p["g"] - p["m1"] * p["g"]) / p["m1"]
    a2 = (-fs + ft - p["m2"] * p["g"]) / p["m2"]
    return {"stroke": s, "strut_force": fs, "tyre_force": ft, "body_displacement": z1, "body_acceleration": a1,
            "wheel_acceleration": a2}


def _event(fun, direction):
    """A terminal event of its own (a new function object: solve_ivp reads the attributes from it)."""
    def event(t, y):
        return fun(t, y)

    event.terminal, event.direction = True, direction
    return event


def _events(p, pin_s, mode):
    """(name, event) of the switches the current segment can meet, each watched in the direction it leaves."""
    def stroke(t, y):
        return y[1] - y[0]

    def poly(t, y):
        d = -y[1]
        return p["k2"] * d + p["k2q"] * d ** 2 + p["k2c"] * d ** 3 - p["c2"] * y[3]

    ev = {"top": [("top_exit", _event(stroke, 1))],
          "free": [("top_enter", _event(stroke, -1)),
                   ("bottom_enter", _event(lambda t, y: stroke(t, y) - p["s_max"], 1))],
          "bottom": [("bottom_exit", _event(lambda t, y: stroke(t, y) - p["s_max"], -1))]}[mode["stop"]]
    ev += {"on": [("unload", _event(poly, -1))],
           "off": [("load", _event(poly, 1)), ("airborne", _event(lambda t, y: -y[1], -1))],
           "air": [("touch", _event(lambda t, y: -y[1], 1))]}[mode["tyre"]]
    k = mode["pin"]
    if k >= 0:
        ev.append(("pin_down", _event(lambda t, y: stroke(t, y) - pin_s[k], -1)))
    if k < len(pin_s) - 1:
        ev.append(("pin_up", _event(lambda t, y: stroke(t, y) - pin_s[k + 1], 1)))
    return ev


_NEXT = {"top_exit": ("stop", "free"), "top_enter": ("stop", "top"), "bottom_enter": ("stop", "bottom"),
         "bottom_exit": ("stop", "free"), "unload": ("tyre", "off"), "load": ("tyre", "on"),
         "airborne": ("tyre", "air"), "touch": ("tyre", "on")}


#: distance [m] from a switch within which the side is decided by the direction of motion
_ON_SWITCH = 1e-10


def _side(g, gd, tol=_ON_SWITCH):
    """+1 / −1: the side of a switch g = 0 the motion is on (or about to be on, when |g| <= tol)."""
    if abs(g) > tol:
        return 1 if g > 0 else -1
    return 1 if gd > 0 else -1


def _modes(p, pin_s, y, mode, fired):
    """The switch sides after an event at state y: from the state, ties (on a switch) by the motion."""
    s, sd, d, dd = y[1] - y[0], y[3] - y[2], -y[1], -y[3]
    top, bottom = _side(s, sd), _side(s - p["s_max"], sd)
    stop = "top" if top < 0 else "bottom" if bottom > 0 else "free"
    k = -1
    for j, knot in enumerate(pin_s):
        if _side(s - knot, sd) > 0:
            k = j
    tyre = mode["tyre"]
    for name in fired:  # the one-sided tyre force's own switch is decided by the event that fired
        if name in _NEXT and _NEXT[name][0] == "tyre":
            tyre = _NEXT[name][1]
    if _side(d, dd) < 0:
        tyre = "air"
    elif tyre == "air":
        tyre = "on"
    return {"stop": stop, "tyre": tyre, "pin": k}


def drop_reference(t_out, sink_speed, params=None, pin_s=None, pin_a=None, rtol=1e-12, atol=1e-14):
    """Every channel of the drop test at the times ``t_out`` (module docstring).

    Parameters
    ----------
    t_out : array_like, shape (K,)
        Output times [s], increasing, from 0.
    sink_speed : float
        v0 [m/s].
    params : dict, optional
        Overrides of :data:`DEFAULTS` [SI].
    pin_s, pin_a : array_like, optional
        Metering-pin table: strokes [m] and areas [m²] (default: no pin).
    rtol, atol : float
        DOP853 tolerances.

    Returns
    -------
    dict of str to numpy.ndarray, shape (K,)
        :data:`CHANNELS` [SI] (the tyre off where δ <= 0, at t = 0 exactly, as the model's one-sided
        tyre), and ``segments``, the number of smooth segments integrated.
    """
    p = {**DEFAULTS, **(params or {})}
    pin_s = np.array([0.0, p["s_max"]] if pin_s is None else pin_s, float)
    pin_a = np.zeros(pin_s.size) if pin_a is None else np.array(pin_a, float)
    t_out = np.asarray(t_out, float)
    y = np.array([p["P0"] * p["Aa"] / p["kstop"], 0.0, -sink_speed, -sink_speed])
    # at touchdown the tyre deflection is 0 and growing: the tyre is on from t = 0+
    mode = _modes(p, pin_s, y, {"tyre": "on"}, [])
    out = {c: np.full(t_out.size, np.nan) for c in CHANNELS}
    t, T, segments = 0.0, float(t_out[-1]), 0
    while t < T:
        seg = dict(mode)
        events = _events(p, pin_s, seg)
        sol = solve_ivp(lambda tt, yy: [yy[2], yy[3], *(lambda o: (o["body_acceleration"], o["wheel_acceleration"]))(
            _forces(p, pin_s, pin_a, yy, seg))], (t, T), y, method="DOP853", rtol=rtol, atol=atol,
            events=[e for _, e in events], dense_output=True)
        if sol.status < 0:
            raise RuntimeError(f"drop_reference: {sol.message}")
        segments += 1
        for i in np.flatnonzero((t_out >= t) & (t_out <= sol.t[-1])):
            yi = sol.sol(t_out[i])
            # the model's one-sided tyre is off where δ <= 0 (at t = 0 exactly)
            o = _forces(p, pin_s, pin_a, yi, seg if -yi[1] > 0 else {**seg, "tyre": "air"})
            for c in CHANNELS:
                out[c][i] = o[c]
        if sol.status == 0:
            break
        t, y = float(sol.t[-1]), sol.y[:, -1]
        mode = _modes(p, pin_s, y, mode, [name for (name, _), te in zip(events, sol.t_events) if len(te)])
    out["segments"] = segments
    return out
