"""Gain and damping optimisation with IPOPT and exact derivatives (docs/guide/active.md).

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

The aircraft tuning is :func:`sim.active.aircraft_pid.optimise_aircraft_pid` (Lyapunov form), the
passive damping :func:`sim.active.damping.optimise_damping`.

Objectives (``objective=``): ``"ise"`` ∫ z1''² dt (default), ``"rms"`` √(∫ z1''² dt / T),
``"peak"`` max |z1''| in epigraph form (extra variable τ ≥ |z1''(t_k)|), ``"weighted"``
∫ (z1''² + w_d (ω_b² z1)²) dt (displacement weighted to acceleration units with the body-mode
frequency ω_b, weight ``w_d``).

"""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from ..errors import InputError, OptimisationError
from ..model import as_model
from ..runway import Bump, RunwayInput
from ..traits import FEEDBACK_WEIGHTS, closed_loop_eigenvalues, feedback_weights
from .aircraft_pid import optimise_aircraft_pid
from .result import OptimisationResult, check_options, shooting_settings, solve_nlp
from .shooting import OBJECTIVES, ROUTH_OMEGA0, ShootingProblem, charpoly, routh_first_column  # noqa: F401
from .ziegler_nichols import pid_model, ziegler_nichols


def optimise_pid(model="active", feedback: str = "body_displacement", *, objective: str = "ise",
                 runway: RunwayInput | None = None, t_end: float = 10.0, stroke_limit: float = 0.15,
                 params=None, start=None, h: float = 0.5e-3, max_iter: int = 100, tol: float = 1e-8,
                 weight_displacement: float = 1.0, stability_margin: float = 0.1, block: int = 4,
                 jit: bool = True, verbose: bool = False, station=None, **overrides) -> OptimisationResult:
    """Optimise the PID gains Kp, Ki, Kd ≥ 0 with IPOPT and exact derivatives (docs/guide/active.md).

    With ``model`` a multi-gear aircraft whose gears carry PID controllers (e.g.
    ``"pitch_active"``), the gains of every controlled gear (``Kp_<g>``, ``Ki_<g>``, ``Kd_<g>``)
    are tuned together on the bump reaching each gear with its delay: stroke ≤ limit and
    |raw command| ≤ its limit at every gear, stability margin of the whole linearised loop
    (Lyapunov form); see :func:`optimise_aircraft_pid`.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a PID block (default ``"active"``, the servo-hydraulic jack;
        ``"active_force_pid"``), or an aircraft with PID gears.
    feedback : str
        Measured signal, default ``"body_displacement"``.
    objective : {"ise", "rms", "peak", "weighted"}
        See the module docstring. Default ∫ z1''² dt [(m/s²)²·s].
    runway : RunwayInput, optional
        Excitation (default ``Bump(height=0.10)``: the 1-cosine bump, 44 m at 55 m/s from 0.5 s).
    t_end : float
        Run length [s]. Default 10.
    stroke_limit : float
        Bound on |z1 − z2| [m]. Default 0.15 (the passive peak on this bump is 0.074 m).
    params : ParameterGroup, optional
        Base parameters of ``model``.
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
    station : str or (float, float), optional
        Aircraft only: the objective's acceleration at this fuselage station (name, or (x, y) [m]);
        default the CG heave acceleration z1''.
    **overrides : float
        Parameter overrides of ``model`` (unknown names raise UnknownParameterError).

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
    m = as_model(model)
    check_options(stroke_limit=stroke_limit, stability_margin=stability_margin, max_iter=max_iter, tol=tol,
                  t_end=t_end, h=h, block=block)
    runway = Bump(height=0.10) if runway is None else runway
    if m.kind == "aircraft":
        return optimise_aircraft_pid(m, feedback, objective=objective, runway=runway, t_end=t_end,
                                     stroke_limit=stroke_limit, params=params, start=start, h=h, max_iter=max_iter,
                                     tol=tol, weight_displacement=weight_displacement,
                                     stability_margin=stability_margin, block=block, jit=jit, verbose=verbose,
                                     station=station, **overrides)
    if station is not None:
        raise InputError("station= applies to aircraft models (model='pitch_active', ...), not the quarter gear")
    if not isinstance(runway, RunwayInput):
        raise InputError(f"runway must be a RunwayInput (e.g. Bump(height=0.10)), got {type(runway).__name__}")
    t_call = time.perf_counter()
    m = pid_model(m)
    base = m.params(params, **overrides)
    if params is None and not any(k in overrides for k in FEEDBACK_WEIGHTS.values()):
        base = base.replace(**feedback_weights(feedback))
    zn = ziegler_nichols(m, feedback, base, confirm=False)
    zn_g = {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd}
    st = dict(zn_g if start is None else start)
    for k, v in st.items():
        if k not in zn_g or not (v >= 0):
            raise InputError(f"start gain {k} must be one of Kp, Ki, Kd and >= 0, got {v!r}")
    ulim = getattr(base, m.module.EXTRA["limit"])
    scale = np.array([zn_g[k] for k in ("Kp", "Ki", "Kd")])
    prob = ShootingProblem(m, base, ("Kp", "Ki", "Kd"), scale, runway, t_end=t_end, h=h,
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
    x, status, ok, iters, timings = solve_nlp(f"pid_{m.name}_{objective}", prob, g, lbg, ubg, x0, lbx, ubx, peak=peak,
                                           max_iter=max_iter, tol=tol, print_level=5 if verbose else 0, jit=jit)
    t_eval = time.perf_counter()
    th = np.maximum(x[:3], 0.0)  # IPOPT may end 1e-10 outside its bounds (gains are >= 0)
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
                             settings=shooting_settings(prob, block))
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_pid({m.alias!r}, {feedback!r}, "
                                f"objective={objective!r}): status {status!r} after {iters} iterations "
                                f"(best point Kp = {values['Kp']:.6g}, Ki = {values['Ki']:.6g}, Kd = {values['Kd']:.6g}, "
                                f"objective {J:.6g}; peak stroke {smax:.4g} m vs limit {stroke_limit:g} m)",
                                status=status, best=res)
    return res
