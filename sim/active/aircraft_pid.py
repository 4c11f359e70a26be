"""Joint PID tuning of every controlled gear of a multi-gear aircraft (IPOPT, exact derivatives).

The 16-state loops use the Lyapunov form of the stability-margin constraint
(:mod:`sim.active.stability`): the Routh array of a degree-16 polynomial with poles from 0.3 to
500 rad/s is numerically unusable.
"""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from ..aircraft.runway import gear_runways
from ..errors import InputError, OptimisationError
from ..model import Model, as_model, registry
from ..runway import Bump, RunwayInput
from ..traits import feedback_weights
from .result import OptimisationResult, check_options, shooting_settings, solve_nlp
from .shooting import ShootingProblem
from .stability import lyapunov_margin
from .ziegler_nichols import ziegler_nichols


def quarter_pid_model(actuator: str) -> Model:
    """The bundled quarter PID model whose actuator (``EXTRA["actuator"]``) is ``actuator``.

    Parameters
    ----------
    actuator : {"servo", "force"}

    Returns
    -------
    Model

    Raises
    ------
    InputError
        No bundled quarter PID model with that actuator.
    """
    for name, entry in registry().items():
        if entry["kind"] == "quarter" and "pid" in entry.get("traits", ()):
            m = as_model(name)
            if m.module.EXTRA.get("actuator") == actuator:
                return m
    raise InputError(f"no bundled quarter PID model with a {actuator!r} actuator to scale the gains by")


def station_signal(params, station=None) -> dict:
    """Objective signal (output name → weight) of the vertical acceleration at a fuselage station.

    a_z = z1'' + (x − x_cg) θ'' − (y − y_cg) φ'' (small angles), the quantity passengers feel.

    Parameters
    ----------
    params : AircraftParams
    station : str or (float, float), optional
        A station of ``type(params).STATIONS`` by name, or its (x, y) [m] in the aircraft
        frame; None: the CG heave acceleration.

    Returns
    -------
    dict of str to float
        Weights of ``body_acceleration``, ``pitch_acceleration`` [m/rad] (, ``roll_acceleration``).

    Raises
    ------
    InputError
        Unknown station name.
    """
    if station is None:
        return {"body_acceleration": 1.0}
    cls = type(params)
    if isinstance(station, str):
        known = {n: (x, y) for n, x, y in cls.STATIONS}
        if station not in known:
            raise InputError(f"unknown station {station!r}; expected one of {', '.join(known) or '(none declared)'}")
        x, y = known[station]
    else:
        x, y = (float(v) for v in station)
    sig = {"body_acceleration": 1.0, "pitch_acceleration": x - params.x_cg}
    if cls.ROLL:
        sig["roll_acceleration"] = -(y - params.y_cg)
    return sig


def aircraft_setup(model, params, runway, station, overrides=None):
    """(Model, parameters, per-gear runways, objective signal) of a small-motion aircraft model.

    Parameters
    ----------
    model : str or Model
    params : ParameterGroup or None
    runway : RunwayInput or None
        Default ``Bump(height=0.10)`` under the foremost gear.
    station : str or (float, float) or None
        See :func:`station_signal`.
    overrides : dict, optional
        Parameter overrides.

    Returns
    -------
    (Model, ParameterGroup, dict, dict)

    Raises
    ------
    InputError
        Not an aircraft, an aircraft on oleo gears, or a runway that is not a RunwayInput.
    """
    m = as_model(model)
    if m.kind != "aircraft":
        raise InputError(f"model {m.alias!r} is not a multi-gear aircraft model")
    if m.oleo_aircraft:
        raise InputError(f"model {m.alias!r} has oleo gears; the RK4 shooting problem needs a small-motion model")
    runway = Bump(height=0.10) if runway is None else runway
    if not isinstance(runway, RunwayInput):
        raise InputError(f"runway must be a RunwayInput (e.g. Bump(height=0.10)), got {type(runway).__name__}")
    base = m.params(params, **(overrides or {}))
    return m, base, gear_runways(base, runway), station_signal(base, station)


#: IPOPT's "acceptable level" for the aircraft PID problem: with the limited-memory Hessian its
#: dual infeasibility stalls at 1e-2..1e-1 (the active command constraints move between output
#: nodes) while the objective is already stationary (default case: 2.5907..2.5912 over 130
#: iterations); stop when the objective changes < 1e-4 (relative) over 10 consecutive
#: iterations with constraint violations < 1e-4 of their limits (0.2 µm of a 2 mm spool stroke)
AIRCRAFT_ACCEPTABLE = {"acceptable_tol": 1.0, "acceptable_dual_inf_tol": 1.0, "acceptable_iter": 10,
                       "acceptable_constr_viol_tol": 1e-4, "acceptable_compl_inf_tol": 1e-3,
                       "acceptable_obj_change_tol": 1e-4}


def optimise_aircraft_pid(model="pitch_active", feedback: str = "body_displacement", *, objective: str = "ise",
                          runway: RunwayInput | None = None, t_end: float = 10.0, stroke_limit=0.15, params=None,
                          start=None, h: float = 0.5e-3, max_iter: int = 200, tol: float = 1e-8,
                          weight_displacement: float = 1.0, stability_margin: float = 0.1, block: int = 4,
                          jit: bool = True, verbose: bool = False, station=None, **overrides) -> OptimisationResult:
    """Tune the PID gains of every controlled gear of an aircraft together (IPOPT, exact derivatives).

    Decision variables ``Kp_<g>``, ``Ki_<g>``, ``Kd_<g>`` ≥ 0 of each gear with a controller,
    scaled by the quarter gear's Ziegler–Nichols gains for the same actuator and feedback (each
    bundled gear's jack and valve are scaled to its load, so the quarter tuning is the natural
    unit).  Constraints at every output node, per gear: |stroke_<g>| ≤ limit and
    |control_raw_<g>| ≤ the command limit (``xv_max`` or ``Fa_max_<g>``); every eigenvalue of
    the whole linearised closed loop with Re < −``stability_margin``, through the Lyapunov
    equation of the shifted loop (:func:`.stability.lyapunov_margin`: a smooth bound on its
    solution's size, which holds the slowest poles slightly inside the margin, and a
    definiteness guard; the Routh conditions of :func:`optimise_pid` are numerically unusable at
    16 states).  IPOPT stops at the acceptable level :data:`AIRCRAFT_ACCEPTABLE`.  The runway
    (default the 0.10 m 1-cosine bump) is under the foremost gear, delayed by distance / speed for
    the others.

    Parameters
    ----------
    model : str or Model
        Aircraft model with PID gears (default ``"pitch_active"``).
    feedback : str
        Measured signal of every gear's PID (at its attachment point), default body displacement.
    stroke_limit : float or dict
        Bound on |stroke| [m], one for all gears or gear name → bound.  Default 0.15.
    start : dict, optional
        Starting gains by parameter name; default half the quarter's ZN gains on every gear
        (the full ZN gains on both gears of the pitch aircraft are slightly unstable: the loops
        couple through pitch).
    station : str or (float, float), optional
        Objective acceleration at this fuselage station (:func:`station_signal`); default z1''.
    objective, runway, t_end, params, h, max_iter, tol, weight_displacement, stability_margin, block, jit, verbose
        As in :func:`sim.active.optimise.optimise_pid`.
    **overrides : float
        Parameter overrides of ``model``.

    Returns
    -------
    OptimisationResult
        ``values`` by parameter name; ``objective_reference`` at ``"start"`` and ``"passive"``
        (zero gains); ``constraints`` with the peak stroke and raw command of every gear.

    Raises
    ------
    InputError
        A model without PID gears, an unknown start gain or station.
    OptimisationError
        IPOPT did not converge.
    """
    check_options(stroke_limit=stroke_limit, stability_margin=stability_margin, max_iter=max_iter, tol=tol,
                  t_end=t_end, h=h, block=block)
    t_call = time.perf_counter()
    m, base, runway, signal = aircraft_setup(model, params, runway, station, overrides)
    info = m.module.EXTRA["aircraft"]
    gears = [g["name"] for g in info["gears"] if g.get("controller") == "pid"]
    if not gears:
        raise InputError(f"model {m.alias!r} has no gear with a PID controller")
    kinds = {g["name"]: g["strut"] for g in info["gears"]}
    base = base.replace(**{f"{w}_{g}": v for g in gears for w, v in feedback_weights(feedback).items()})
    actuators = {g: "servo" if kinds[g] == "ServoStrut" else "force" for g in gears}
    zn = {a: ziegler_nichols(quarter_pid_model(a), feedback, confirm=False) for a in set(actuators.values())}
    names = [f"{k}_{g}" for g in gears for k in ("Kp", "Ki", "Kd")]
    scale = np.array([getattr(zn[actuators[g]], k.lower()) for g in gears for k in ("Kp", "Ki", "Kd")])
    st = dict(zip(names, (0.5 * scale).tolist())) if start is None else dict(start)
    for k, v in st.items():
        if k not in names or not (v >= 0):
            raise InputError(f"start gain {k} must be one of {', '.join(names)} and >= 0, got {v!r}")
    th0 = np.array([st.get(n, 0.5 * sc) for n, sc in zip(names, scale)]) / scale
    limits = dict(stroke_limit) if isinstance(stroke_limit, dict) else \
        {g["name"]: float(stroke_limit) for g in info["gears"]}
    prob = ShootingProblem(m, base, names, scale, runway, t_end=t_end, h=h, block=block, objective=objective,
                           weight_displacement=weight_displacement, margin=stability_margin, signal=signal)
    n = prob.n_nodes + 1
    A_theta = prob.state_matrix()
    stab = lyapunov_margin(A_theta, prob.margin, np.array(prob.function(A_theta)(th0)), stability_margin,
                           prob.parameter)
    g_list, lbg, ubg, peaks = [], [], [], []
    for gname, lim in limits.items():
        row = prob.output(f"stroke_{gname}").T
        g_list.append(row * prob.parameter(f"inv_stroke_limit_{gname}", 1.0 / lim))
        peaks.append(ca.mmax(ca.fabs(row)))
    ulims = {g: base.xv_max if actuators[g] == "servo" else getattr(base, f"Fa_max_{g}") for g in gears}
    for gname in gears:
        row = prob.output(f"control_raw_{gname}").T
        g_list.append(row * prob.parameter(f"inv_command_limit_{gname}", 1.0 / ulims[gname]))
        peaks.append(ca.mmax(ca.fabs(row)))
    lbg = [-np.ones(n)] * len(g_list) + [np.zeros(stab.shape[0])]
    ubg = [np.ones(n)] * len(g_list) + [np.full(stab.shape[0], np.inf)]
    g_list.append(stab)
    peak = objective == "peak"
    evalf = prob.function(prob.cost() if not peak else ca.mmax(ca.fabs(prob.acc)), *peaks, ca.mmin(stab),
                          name="eval")
    x0 = np.append(th0, float(evalf(th0)[0])) if peak else th0
    lbx, ubx = np.zeros(len(x0)), np.full(len(x0), np.inf)
    setup_s = time.perf_counter() - t_call
    x, status, ok, iters, timings = solve_nlp(f"pid_{m.name}_{objective}", prob, g_list, lbg, ubg, x0, lbx, ubx,
                                           peak=peak, max_iter=max_iter, tol=tol,
                                           print_level=5 if verbose else 0, jit=jit, ipopt=AIRCRAFT_ACCEPTABLE)
    t_eval = time.perf_counter()
    th = np.maximum(x[:len(names)], 0.0)  # IPOPT may end 1e-10 outside its bounds
    out = [float(v) for v in evalf(th)]
    J, gmin = out[0], out[-1]
    strokes = dict(zip(limits, out[1:1 + len(limits)]))
    commands = dict(zip(gears, out[1 + len(limits):-1]))
    values = dict(zip(names, (th * scale).tolist()))
    A = m.linearise(base.replace(**values), outputs=()).A
    ref = {"start": float(evalf(th0)[0]), "passive": float(evalf(np.zeros(len(names)))[0])}
    cons = {"peak_stroke_m": strokes, "stroke_limit_m": dict(limits), "peak_raw_command": commands,
            "command_limit": ulims,
            "lyapunov_margin_scaled": gmin,
            "max_real_eigenvalue_1_s": float(np.linalg.eigvals(A).real.max()),
            "stability_margin_1_s": stability_margin}
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    res = OptimisationResult(values, J, ref, cons, status, ok, iters, time.perf_counter() - t_call, objective,
                             start=dict(zip(names, (th0 * scale).tolist())), timings=timings,
                             settings={**shooting_settings(prob, block), "model": m.alias, "signal": signal,
                                       "feedback": feedback})
    worst = cons["max_real_eigenvalue_1_s"]
    if ok and worst > -stability_margin + 1e-9:  # the guard rules this out; checked, not assumed
        raise OptimisationError(f"optimise_aircraft_pid({m.alias!r}) ended outside the stability margin: max "
                                f"Re(eigenvalue) {worst:.6g} 1/s > {-stability_margin:g} 1/s (best point {values})",
                                status=status, best=res)
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_aircraft_pid({m.alias!r}, {feedback!r}, "
                                f"objective={objective!r}): status {status!r} after {iters} iterations (best point "
                                f"{values}, objective {J:.6g})", status=status, best=res)
    return res
