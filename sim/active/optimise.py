"""Gain and damping optimisation with IPOPT and exact derivatives (SPEC §6).

The simulation is the RK4 single-shooting graph of :class:`~.shooting.ShootingProblem`; CasADi's
algorithmic differentiation of it gives the exact gradient of the discrete objective (reverse
mode) and the exact constraint Jacobian (forward mode); IPOPT uses them with a limited-memory
Hessian.  The NLP functions are compiled to C once and cached on disk (:mod:`sim.nlpsol_cache`).

Decision variables are the gains scaled by the Ziegler–Nichols gains (θ = K / K_ZN ≥ 0, IPOPT
starts at θ = 1).  Constraints, each a real inequality in the NLP:

- peak stroke: |z1 − z2|(t_k) ≤ ``stroke_limit`` at every output node t_k (every ``block``·h);
- spool saturation respected: |u_raw|(t_k) ≤ xv_max (the unsaturated PID command);
- closed-loop stability of the linearised loop: the first column of the Routh array of the
  characteristic polynomial of A(K) (coefficients by the Faddeev–LeVerrier recursion on the
  symbolic Jacobian of the generated model, time-scaled by ω0 = 100 rad/s) is ≥ 0 — the Routh–
  Hurwitz conditions, as CasADi expressions of the gains.  The 16-state loops of the aircraft
  (:func:`optimise_aircraft_pid`) use the Lyapunov form instead (:mod:`.stability`): the Routh
  array of a degree-16 polynomial with poles from 0.3 to 500 rad/s is numerically unusable.

Objectives (``objective=``): ``"ise"`` ∫ z1''² dt (default), ``"rms"`` √(∫ z1''² dt / T),
``"peak"`` max |z1''| in epigraph form (extra variable τ ≥ |z1''(t_k)|), ``"weighted"``
∫ (z1''² + w_d (ω_b² z1)²) dt (displacement weighted to acceleration units with the body-mode
frequency ω_b, weight ``w_d``).

:func:`optimise_damping` optimises the passive strut (c1, optionally k1) for the same objectives,
or, with ``target="pin"``, dispatches to :func:`sim.oleo.pin.optimise_pin` (metering-pin profile
minimising the drop-test peak strut force).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..errors import InputError, OptimisationError
from ..runway import Bump
from ..nlpsol_cache import compiled_nlpsol
from .params import active_params, closed_loop_eigenvalues
from .stability import lyapunov_margin
from .shooting import OBJECTIVES, ROUTH_OMEGA0, ShootingProblem, charpoly, routh_first_column  # noqa: F401

#: targets of optimise_damping
DAMPING_TARGETS = ("strut", "pin")


@dataclass(frozen=True)
class OptimisationResult:
    """Outcome of :func:`optimise_pid` or :func:`optimise_damping`.

    Attributes
    ----------
    values : dict
        Optimised parameters by name (``Kp``, ``Ki``, ``Kd`` or ``c1`` [, ``k1``]).
    objective : float
        Objective at the optimum (units: (m/s²)²·s for ``"ise"`` and ``"weighted"``, m/s² for
        ``"rms"``/``"peak"``).
    objective_reference : dict
        The same objective at reference points: ``"zn"`` (Ziegler–Nichols gains) and
        ``"passive"`` (zero gains), or ``"initial"`` for damping.
    constraints : dict
        Constraint values at the optimum (peak stroke, its limit, peak raw command, its limit,
        smallest Routh entry relative to its value at the start — for aircraft the smallest
        Lyapunov margin constraint, :func:`.stability.lyapunov_margin` —, largest real part of
        the linearised loop's eigenvalues [1/s]).
    status : str
        IPOPT return status.
    success : bool
    iterations : int
    wall_time_s : float
        Wall time of the whole call [s]: tuning, graph construction, compilation (or loading
        the cached library) and the IPOPT solve.
    objective_name : str
    start : dict
        Starting values.
    timings : dict
        Breakdown [s]: ``setup_s`` (ZN + graph), ``compile_s``, ``solve_s``, ``evaluate_s``, and
        ``cache`` ("hit", "miss" = compiled by this call, "off" = interpreted).
    settings : dict
        Discretisation: ``integrator``, ``step_s``, ``nodes``, ``t_end_s``.
    """

    values: dict
    objective: float
    objective_reference: dict
    constraints: dict
    status: str
    success: bool
    iterations: int
    wall_time_s: float
    objective_name: str
    start: dict = field(default_factory=dict)
    timings: dict = field(default_factory=dict)
    settings: dict = field(default_factory=dict)

    @property
    def kp(self):
        return self.values.get("Kp")

    @property
    def ki(self):
        return self.values.get("Ki")

    @property
    def kd(self):
        return self.values.get("Kd")

    @property
    def objective_zn(self):
        return self.objective_reference.get("zn")

    @property
    def objective_passive(self):
        return self.objective_reference.get("passive")

    def to_dict(self) -> dict:
        """JSON-ready dict (keys ``kp``, ``ki``, ``kd``, ``objective``, ``objective_zn``, ...)."""
        d = {k.lower(): v for k, v in self.values.items()}
        d.update({"objective": self.objective, "objective_name": self.objective_name,
                  "objective_zn": self.objective_zn, "objective_passive": self.objective_passive,
                  "objective_reference": self.objective_reference, "constraints": self.constraints,
                  "status": self.status, "success": self.success, "iterations": self.iterations,
                  "wall_time_s": self.wall_time_s, "start": self.start, "timings": self.timings,
                  "settings": self.settings})
        return d


def _solve(name, prob: ShootingProblem, g_list, lbg, ubg, x0, lbx, ubx, *, peak, max_iter, tol, print_level,
           jit=True, ipopt=None):
    """Build (or load) the IPOPT solver and run it; returns x, status, success, iterations, timings.

    ``ipopt``: further IPOPT options (names without the ``ipopt.`` prefix).
    """
    theta = prob.theta
    if peak:
        tau = ca.MX.sym("tau")
        xvar = ca.vertcat(theta, tau)
        f = tau
        g_list = g_list + [prob.acc.T - tau, -prob.acc.T - tau]
        lbg = lbg + [-np.inf * np.ones(prob.n_nodes + 1)] * 2
        ubg = ubg + [np.zeros(prob.n_nodes + 1)] * 2
    else:
        xvar, f = theta, prob.cost()
    p, pval = prob.parameters()
    opts = {"ipopt.hessian_approximation": "limited-memory", "ipopt.max_iter": max_iter, "ipopt.tol": tol,
            "ipopt.acceptable_tol": 1e3 * tol, "ipopt.print_level": print_level, "print_time": False,
            "ipopt.sb": "yes", "ipopt.mu_strategy": "adaptive", "ipopt.nlp_scaling_method": "gradient-based",
            **{f"ipopt.{k}": v for k, v in (ipopt or {}).items()}}
    solver, info = compiled_nlpsol(name, {"x": xvar, "p": p, "f": f, "g": ca.vertcat(*g_list)}, opts, compile=jit)
    t0 = time.perf_counter()
    sol = solver(x0=x0, p=pval, lbx=lbx, ubx=ubx, lbg=np.concatenate(lbg), ubg=np.concatenate(ubg))
    solve_s = time.perf_counter() - t0
    st = solver.stats()
    timings = {"compile_s": info["compile_s"], "solve_s": solve_s, "cache": info["cache"]}
    return np.array(sol["x"]).ravel(), st["return_status"], bool(st["success"]), int(st.get("iter_count", -1)), \
        timings


def _settings(prob: ShootingProblem, block: int) -> dict:
    return {"integrator": "classical RK4, fixed step, single shooting", "step_s": prob.h,
            "constraint_node_interval_s": prob.h * block, "nodes": prob.n_nodes + 1, "t_end_s": prob.t_end}


def optimise_pid(actuator: str = "servo", feedback: str = "body_displacement", *, objective: str = "ise",
                 bump_height: float = 0.10, t_end: float = 10.0, stroke_limit: float = 0.15,
                 params=None, start=None, h: float = 0.5e-3, max_iter: int = 100, tol: float = 1e-8,
                 weight_displacement: float = 1.0, stability_margin: float = 0.1, block: int = 4,
                 jit: bool = True, verbose: bool = False, model=None, station=None) -> OptimisationResult:
    """Optimise the PID gains Kp, Ki, Kd ≥ 0 with IPOPT and exact derivatives (SPEC §6).

    With ``model`` a multi-gear aircraft whose gears carry PID controllers (e.g.
    ``"pitch_active"``), the gains of every controlled gear (``Kp_<g>``, ``Ki_<g>``, ``Kd_<g>``)
    are tuned together on the bump reaching each gear with its delay: stroke ≤ limit and
    |raw command| ≤ its limit at every gear, stability margin of the whole linearised loop
    (Lyapunov form); see :func:`optimise_aircraft_pid`.

    Parameters
    ----------
    actuator : {"servo", "force"}
        Default the servo-hydraulic jack.
    feedback : str
        Measured signal, default ``"body_displacement"``.
    objective : {"ise", "rms", "peak", "weighted"}
        See the module docstring. Default ∫ z1''² dt [(m/s²)²·s].
    bump_height : float
        Height of the 1-cosine bump (44 m at 55 m/s from 0.5 s) [m]. Default 0.10.
    t_end : float
        Run length [s]. Default 10.
    stroke_limit : float
        Bound on |z1 − z2| [m]. Default 0.15 (the passive peak on this bump is 0.074 m).
    params : ServoPIDParams or ForcePIDParams, optional
        Base parameters.
    start : dict, optional
        Starting gains ``{"Kp", "Ki", "Kd"}`` (default: Ziegler–Nichols PID gains).
    h : float
        RK4 step [s].
    max_iter, tol : IPOPT options.
    weight_displacement : float
        ``w_d`` of the weighted objective.
    stability_margin : float
        σ [1/s]: the linearised loop's eigenvalues must have Re ≤ −σ (Routh–Hurwitz on A + σI).
        Default 0.1 (time constant ≤ 10 s, the run length: without a margin the optimiser
        drives a slow integrator mode to the stability boundary, where a 10 s run cannot see it).
    block : int
        RK4 steps between constraint nodes (default 4: nodes every 2 ms).
    jit : bool
        Compile the NLP functions to C (cached on disk by content hash) when a compiler exists.
    verbose : bool
        Print the IPOPT log.
    model : str or Model, optional
        A multi-gear aircraft model with PID gears (default None: the quarter gear of ``actuator``).
    station : str or (float, float), optional
        Aircraft only: the objective's acceleration at this fuselage station (name, or (x, y) [m]);
        default the CG heave acceleration z1''.

    Returns
    -------
    OptimisationResult

    Raises
    ------
    OptimisationError
        IPOPT did not converge (message carries the status; ``.best`` the last point's result).
    NoUltimateGainError
        If no start is given and the loop has no ZN tuning.
    """
    from .ziegler_nichols import ziegler_nichols

    if model is not None:
        return optimise_aircraft_pid(model, feedback, objective=objective, bump_height=bump_height, t_end=t_end,
                                     stroke_limit=stroke_limit, params=params, start=start, h=h, max_iter=max_iter,
                                     tol=tol, weight_displacement=weight_displacement,
                                     stability_margin=stability_margin, block=block, jit=jit, verbose=verbose,
                                     station=station)
    if station is not None:
        raise InputError("station= applies to aircraft models (model='pitch_active', ...), not the quarter gear")
    t_call = time.perf_counter()
    base = params if params is not None else active_params(actuator, feedback)
    zn = ziegler_nichols(actuator, feedback, base, confirm=False)
    zn_g = {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd}
    st = dict(zn_g if start is None else start)
    for k, v in st.items():
        if k not in zn_g or not (v >= 0):
            raise InputError(f"start gain {k} must be one of Kp, Ki, Kd and >= 0, got {v!r}")
    limit_name = "xv_max" if actuator == "servo" else "Fa_max"
    ulim = getattr(base, limit_name)
    scale = np.array([zn_g[k] for k in ("Kp", "Ki", "Kd")])
    prob = ShootingProblem(base._GENERATED, base, ("Kp", "Ki", "Kd"), scale, Bump(bump_height), t_end=t_end, h=h,
                           block=block, objective=objective, weight_displacement=weight_displacement,
                           margin=stability_margin)
    stroke, raw = prob.output("stroke").T, prob.output("control_raw").T
    th0 = np.array([st[k] for k in ("Kp", "Ki", "Kd")]) / scale
    # Routh entries scaled by their magnitude at the start: the entry carrying a slow real pole is
    # O(1e-8) in absolute terms, so an unscaled 1e-8 "violation" would hide an unstable 0.07 1/s mode
    r0 = np.abs(np.array(prob.function(prob.routh())(th0)).ravel())
    routh = prob.routh() * prob.parameter("routh_scale", 1.0 / np.where(r0 > 1e-300, r0, 1.0))
    n = prob.n_nodes + 1
    g = [stroke * prob.parameter("inv_stroke_limit", 1.0 / stroke_limit),
         raw * prob.parameter("inv_command_limit", 1.0 / ulim), routh]
    lbg = [-np.ones(n), -np.ones(n), np.zeros(routh.shape[0])]
    ubg = [np.ones(n), np.ones(n), np.inf * np.ones(routh.shape[0])]
    peak = objective == "peak"
    evalf = prob.function(prob.cost() if not peak else ca.mmax(ca.fabs(prob.acc)),
                          ca.mmax(ca.fabs(stroke)), ca.mmax(ca.fabs(raw)), ca.mmin(routh), name="eval")
    x0 = np.append(th0, float(evalf(th0)[0])) if peak else th0
    lbx = np.zeros(len(x0))
    ubx = np.full(len(x0), np.inf)
    setup_s = time.perf_counter() - t_call
    x, status, ok, iters, timings = _solve(f"pid_{objective}", prob, g, lbg, ubg, x0, lbx, ubx, peak=peak,
                                           max_iter=max_iter, tol=tol, print_level=5 if verbose else 0, jit=jit)
    t_eval = time.perf_counter()
    th = x[:3]
    J, smax, umax, rmin = (float(v) for v in evalf(th))
    ref = {"zn": float(evalf(np.ones(3))[0]), "passive": float(evalf(np.zeros(3))[0])}
    values = dict(zip(("Kp", "Ki", "Kd"), (th * scale).tolist()))
    lam = closed_loop_eigenvalues(base.replace(**values, require_stable=0.0))
    wall = time.perf_counter() - t_call
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    res = OptimisationResult(values, J, ref,
                             {"peak_stroke_m": smax, "stroke_limit_m": stroke_limit,
                              "peak_raw_command": umax, "command_limit": ulim, "routh_min_scaled": rmin,
                              "max_real_eigenvalue_1_s": float(lam.real.max()),
                              "stability_margin_1_s": stability_margin},
                             status, ok, iters, wall, objective, start=st, timings=timings,
                             settings=_settings(prob, block))
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_pid({actuator!r}, {feedback!r}, "
                                f"objective={objective!r}): status {status!r} after {iters} iterations "
                                f"(best point Kp = {values['Kp']:.6g}, Ki = {values['Ki']:.6g}, Kd = {values['Kd']:.6g}, "
                                f"objective {J:.6g}; peak stroke {smax:.4g} m vs limit {stroke_limit:g} m)",
                                status=status, best=res)
    return res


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


def _aircraft_setup(model, params, bump_height, station):
    """(Model, parameters, per-gear bump runway, objective signal) of an aircraft model."""
    from ..aircraft import AircraftParams, gear_runways
    from ..model import Model
    from ..simulate import get_model

    m = model if isinstance(model, Model) else get_model(model)
    if not issubclass(m.params_class, AircraftParams):
        raise InputError(f"model {m.alias!r} is not a multi-gear aircraft model")
    if m.module.EXTRA["aircraft"]["oleo"]:
        raise InputError(f"model {m.alias!r} has oleo gears; the RK4 shooting problem needs a small-motion model")
    base = m.params(params)
    return m, base, gear_runways(base, Bump(bump_height)), station_signal(base, station)


#: IPOPT's "acceptable level" for the aircraft PID problem: with the limited-memory Hessian its
#: dual infeasibility stalls at 1e-2..1e-1 (the active command constraints move between output
#: nodes) while the objective is already stationary (default case: 2.5907..2.5912 over 130
#: iterations); stop when the objective changes < 1e-4 (relative) over 10 consecutive
#: iterations with constraint violations < 1e-4 of their limits (0.2 µm of a 2 mm spool stroke)
AIRCRAFT_ACCEPTABLE = {"acceptable_tol": 1.0, "acceptable_dual_inf_tol": 1.0, "acceptable_iter": 10,
                       "acceptable_constr_viol_tol": 1e-4, "acceptable_compl_inf_tol": 1e-3,
                       "acceptable_obj_change_tol": 1e-4}


def optimise_aircraft_pid(model="pitch_active", feedback: str = "body_displacement", *, objective: str = "ise",
                          bump_height: float = 0.10, t_end: float = 10.0, stroke_limit=0.15, params=None,
                          start=None, h: float = 0.5e-3, max_iter: int = 200, tol: float = 1e-8,
                          weight_displacement: float = 1.0, stability_margin: float = 0.1, block: int = 4,
                          jit: bool = True, verbose: bool = False, station=None) -> OptimisationResult:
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
    is the 1-cosine bump under the foremost gear, delayed by
    distance / speed for the others.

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
    objective, bump_height, t_end, params, h, max_iter, tol, weight_displacement, stability_margin, block, jit, verbose
        As in :func:`optimise_pid`.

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
    from .params import feedback_weights
    from .ziegler_nichols import ziegler_nichols

    t_call = time.perf_counter()
    m, base, runway, signal = _aircraft_setup(model, params, bump_height, station)
    info = m.module.EXTRA["aircraft"]
    gears = [g["name"] for g in info["gears"] if g.get("controller") == "pid"]
    if not gears:
        raise InputError(f"model {m.alias!r} has no gear with a PID controller")
    kinds = {g["name"]: g["strut"] for g in info["gears"]}
    base = base.replace(**{f"{w}_{g}": v for g in gears for w, v in feedback_weights(feedback).items()})
    actuators = {g: "servo" if kinds[g] == "ServoStrut" else "force" for g in gears}
    zn = {a: ziegler_nichols(a, feedback, active_params(a, feedback), confirm=False) for a in set(actuators.values())}
    names = [f"{k}_{g}" for g in gears for k in ("Kp", "Ki", "Kd")]
    scale = np.array([getattr(zn[actuators[g]], k.lower()) for g in gears for k in ("Kp", "Ki", "Kd")])
    st = dict(zip(names, (0.5 * scale).tolist())) if start is None else dict(start)
    for k, v in st.items():
        if k not in names or not (v >= 0):
            raise InputError(f"start gain {k} must be one of {', '.join(names)} and >= 0, got {v!r}")
    th0 = np.array([st.get(n, 0.5 * sc) for n, sc in zip(names, scale)]) / scale
    limits = dict(stroke_limit) if isinstance(stroke_limit, dict) else \
        {g["name"]: float(stroke_limit) for g in info["gears"]}
    prob = ShootingProblem(m.name, base, names, scale, runway, t_end=t_end, h=h, block=block, objective=objective,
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
    x, status, ok, iters, timings = _solve(f"pid_{m.name}_{objective}", prob, g_list, lbg, ubg, x0, lbx, ubx,
                                           peak=peak, max_iter=max_iter, tol=tol,
                                           print_level=5 if verbose else 0, jit=jit, ipopt=AIRCRAFT_ACCEPTABLE)
    t_eval = time.perf_counter()
    th = np.maximum(x[:len(names)], 0.0)  # IPOPT may end 1e-10 outside its bounds
    out = [float(v) for v in evalf(th)]
    J, gmin = out[0], out[-1]
    strokes = dict(zip(limits, out[1:1 + len(limits)]))
    commands = dict(zip(gears, out[1 + len(limits):-1]))
    values = dict(zip(names, (th * scale).tolist()))
    A, _ = m.linearise(base.replace(**values))
    ref = {"start": float(evalf(th0)[0]), "passive": float(evalf(np.zeros(len(names)))[0])}
    cons = {"peak_stroke_m": strokes, "stroke_limit_m": dict(limits), "peak_raw_command": commands,
            "command_limit": ulims,
            "lyapunov_margin_scaled": gmin,
            "max_real_eigenvalue_1_s": float(np.linalg.eigvals(A).real.max()),
            "stability_margin_1_s": stability_margin}
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    res = OptimisationResult(values, J, ref, cons, status, ok, iters, time.perf_counter() - t_call, objective,
                             start=dict(zip(names, (th0 * scale).tolist())), timings=timings,
                             settings={**_settings(prob, block), "model": m.alias, "signal": signal,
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


def optimise_damping(target: str = "strut", *, objective: str = "ise", optimise_k1: bool = False,
                     bump_height: float = 0.10, t_end: float = 10.0, stroke_limit: float | None = None,
                     params=None, h: float = 0.5e-3, max_iter: int | None = None, tol: float = 1e-8,
                     weight_displacement: float = 1.0,
                     block: int = 4, jit: bool = True, verbose: bool = False, model: str = "passive",
                     decision=None, station=None, **pin_options):
    """Optimise the passive damping: strut c1 (and optionally k1), or the metering-pin profile.

    Parameters
    ----------
    target : {"strut", "pin"}
        ``"strut"`` (default): the linear passive quarter model's c1 (optionally k1) for the
        objectives of :func:`optimise_pid` on the bump.  ``"pin"``: the orifice / metering-pin
        profile minimising the drop-test peak strut force with stroke ≤ limit, by
        :func:`sim.oleo.pin.optimise_pin` (SPEC §6), called with ``params``, ``verbose`` and
        ``**pin_options``; the bump arguments do not apply to it.
    objective : {"ise", "rms", "peak", "weighted"}
    optimise_k1 : bool
        Also optimise k1 (bounded to [0.1, 10] × its default; c1 likewise, else [0.01, 10] ×).
    stroke_limit : float, optional
        Strut: bound on |z1 − z2| [m] (default 0.15).  Pin: allowed max stroke as a fraction of
        s_max (default that of ``optimise_pin``, 0.95).
    max_iter : int, optional
        IPOPT iteration limit (default 100 for the strut, ``optimise_pin``'s own for the pin).
    bump_height, t_end, h, tol, weight_displacement, block, jit, verbose
        As in :func:`optimise_pid` (``verbose`` also for the pin).
    params : QuarterParams or OleoParams, optional
        Base parameters (default SPEC §3.1, or §3.5 for the pin).
    model : str or Model
        ``"passive"`` (default, the quarter gear) or a small-motion multi-gear aircraft model
        (``"pitch"``, ``"full"``, ...): then the strut damping of every gear (``c1_<g>``, and
        ``k1_<g>`` with ``optimise_k1``) on the bump reaching each gear with its delay, with
        |stroke_<g>| ≤ ``stroke_limit`` (a float for all gears or gear name → bound [m]).
    decision : sequence of str, optional
        Aircraft: the parameters optimised (default every gear's ``c1_<g>``).
    station : str or (float, float), optional
        Aircraft: the objective's acceleration at this fuselage station (see
        :func:`station_signal`); default the CG heave acceleration z1''.
    **pin_options
        Keyword arguments of :func:`~sim.oleo.pin.optimise_pin` (``target="pin"`` only), e.g.
        ``sink_speed``, ``stroke_limit`` (there: fraction of s_max), ``horizon``, ``step``.

    Returns
    -------
    OptimisationResult or sim.oleo.pin.PinOptimum
        Strut: ``values`` = {"c1": [N·s/m] (, "k1": [N/m])}, ``objective_reference["initial"]``
        the objective at the defaults.  Pin: the :class:`~sim.oleo.pin.PinOptimum` (baseline and
        optimised drop tests, efficiencies).

    Raises
    ------
    InputError
        Unknown target, or an argument that does not apply to the target.
    OptimisationError
        If IPOPT does not converge.
    """
    if target not in DAMPING_TARGETS:
        raise InputError(f"unknown optimise_damping target {target!r}; expected one of {', '.join(DAMPING_TARGETS)}")
    if target == "pin":
        if objective != "ise" or optimise_k1:
            raise InputError("target='pin' minimises the drop-test peak strut force (SPEC §6); objective="
                             f"{objective!r} / optimise_k1={optimise_k1!r} apply to target='strut' only")
        from ..oleo import pin

        given = {k: v for k, v in (("stroke_limit", stroke_limit), ("max_iter", max_iter)) if v is not None}
        return pin.optimise_pin(params, verbose=verbose, **given, **pin_options)
    if pin_options:
        raise InputError(f"unknown optimise_damping argument(s) {sorted(pin_options)} for target='strut'")
    stroke_limit = 0.15 if stroke_limit is None else stroke_limit
    max_iter = 100 if max_iter is None else max_iter
    from ..params import QuarterParams

    t_call = time.perf_counter()
    if model == "passive":
        if decision is not None or station is not None:
            raise InputError("decision= and station= apply to aircraft models (model='pitch', ...)")
        base = params if params is not None else QuarterParams()
        names = ("c1", "k1") if optimise_k1 else ("c1",)
        generated, runway, signal, limits = "quarter_passive", Bump(bump_height), None, {"": stroke_limit}
    else:
        m, base, runway, signal = _aircraft_setup(model, params, bump_height, station)
        gears = type(base).gear_names()
        names = tuple(decision) if decision is not None else \
            tuple(f"c1_{g}" for g in gears) + (tuple(f"k1_{g}" for g in gears) if optimise_k1 else ())
        unknown = [n for n in names if n not in m.parameter_names]
        if unknown:
            raise InputError(f"decision parameter(s) {unknown} not in model {m.alias!r}")
        generated = m.name
        limits = {f"_{g}": v for g, v in (stroke_limit.items() if isinstance(stroke_limit, dict)
                                          else ((g, stroke_limit) for g in gears))}
    scale = np.array([getattr(base, n) for n in names])
    prob = ShootingProblem(generated, base, names, scale, runway, t_end=t_end, h=h,
                           block=block, objective=objective, weight_displacement=weight_displacement, signal=signal)
    strokes = {k: prob.output(f"stroke{k}").T for k in limits}
    n = prob.n_nodes + 1
    peak = objective == "peak"
    evalf = prob.function(prob.cost() if not peak else ca.mmax(ca.fabs(prob.acc)),
                          *[ca.mmax(ca.fabs(r)) for r in strokes.values()], name="eval")
    th0 = np.ones(len(names))
    x0 = np.append(th0, float(evalf(th0)[0])) if peak else th0
    lbx = np.full(len(x0), 0.01 if not optimise_k1 else 0.1)
    ubx = np.full(len(x0), 10.0)
    if peak:
        lbx[-1], ubx[-1] = 0.0, np.inf
    g = [row * prob.parameter(f"inv_stroke_limit{k}", 1.0 / limits[k]) for k, row in strokes.items()]
    setup_s = time.perf_counter() - t_call
    x, status, ok, iters, timings = _solve(f"damping_{objective}" if model == "passive" else
                                           f"damping_{generated}_{objective}", prob, g, [-np.ones(n)] * len(g),
                                           [np.ones(n)] * len(g), x0, lbx, ubx, peak=peak, max_iter=max_iter,
                                           tol=tol, print_level=5 if verbose else 0, jit=jit)
    t_eval = time.perf_counter()
    th = x[:len(names)]
    J, *smax = (float(v) for v in evalf(th))
    values = dict(zip(names, (th * scale).tolist()))
    ref = {"initial": float(evalf(th0)[0])}
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    if model == "passive":
        cons = {"peak_stroke_m": smax[0], "stroke_limit_m": stroke_limit}
        settings = _settings(prob, block)
    else:
        cons = {"peak_stroke_m": {k[1:]: v for k, v in zip(limits, smax)},
                "stroke_limit_m": {k[1:]: v for k, v in limits.items()}}
        settings = {**_settings(prob, block), "model": m.alias, "signal": signal}
    res = OptimisationResult(values, J, ref, cons, status, ok,
                             iters, time.perf_counter() - t_call, objective, start=dict(zip(names, scale.tolist())),
                             timings=timings, settings=settings)
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_damping(objective={objective!r}): status "
                                f"{status!r} after {iters} iterations (best point {values}, objective {J:.6g})",
                                status=status, best=res)
    return res
