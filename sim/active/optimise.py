"""Gain and damping optimisation with IPOPT and exact derivatives (SPEC §6).

The simulation is the RK4 single-shooting graph of :class:`~.shooting.ShootingProblem`; CasADi's
algorithmic differentiation of it gives the exact gradient of the discrete objective (reverse
mode) and the exact constraint Jacobian (forward mode); IPOPT uses them with a limited-memory
Hessian.  The NLP functions are compiled to C once and cached on disk (:mod:`.nlpcache`).

Decision variables are the gains scaled by the Ziegler–Nichols gains (θ = K / K_ZN ≥ 0, IPOPT
starts at θ = 1).  Constraints, each a real inequality in the NLP:

- peak stroke: |z1 − z2|(t_k) ≤ ``stroke_limit`` at every output node t_k (every ``block``·h);
- spool saturation respected: |u_raw|(t_k) ≤ xv_max (the unsaturated PID command);
- closed-loop stability of the linearised loop: the first column of the Routh array of the
  characteristic polynomial of A(K) (coefficients by the Faddeev–LeVerrier recursion on the
  symbolic Jacobian of the generated model, time-scaled by ω0 = 100 rad/s) is ≥ 0 — the Routh–
  Hurwitz conditions, as CasADi expressions of the gains.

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
from .nlpcache import cached_nlpsol
from .params import active_params, closed_loop_eigenvalues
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
        smallest Routh entry relative to its value at the start, largest real part of the
        linearised loop's eigenvalues [1/s]).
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
           jit=True):
    """Build (or load) the IPOPT solver and run it; returns x, status, success, iterations, timings."""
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
            "ipopt.sb": "yes", "ipopt.mu_strategy": "adaptive", "ipopt.nlp_scaling_method": "gradient-based"}
    solver, info = cached_nlpsol(name, {"x": xvar, "p": p, "f": f, "g": ca.vertcat(*g_list)}, opts, compile=jit)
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
                 jit: bool = True, verbose: bool = False) -> OptimisationResult:
    """Optimise the PID gains Kp, Ki, Kd ≥ 0 with IPOPT and exact derivatives (SPEC §6).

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


def optimise_damping(target: str = "strut", *, objective: str = "ise", optimise_k1: bool = False,
                     bump_height: float = 0.10, t_end: float = 10.0, stroke_limit: float | None = None,
                     params=None, h: float = 0.5e-3, max_iter: int | None = None, tol: float = 1e-8,
                     weight_displacement: float = 1.0,
                     block: int = 4, jit: bool = True, verbose: bool = False, **pin_options):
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
    base = params if params is not None else QuarterParams()
    names = ("c1", "k1") if optimise_k1 else ("c1",)
    scale = np.array([getattr(base, n) for n in names])
    prob = ShootingProblem("quarter_passive", base, names, scale, Bump(bump_height), t_end=t_end, h=h,
                           block=block, objective=objective, weight_displacement=weight_displacement)
    stroke = prob.output("stroke").T
    n = prob.n_nodes + 1
    peak = objective == "peak"
    evalf = prob.function(prob.cost() if not peak else ca.mmax(ca.fabs(prob.acc)), ca.mmax(ca.fabs(stroke)),
                          name="eval")
    th0 = np.ones(len(names))
    x0 = np.append(th0, float(evalf(th0)[0])) if peak else th0
    lbx = np.full(len(x0), 0.01 if not optimise_k1 else 0.1)
    ubx = np.full(len(x0), 10.0)
    if peak:
        lbx[-1], ubx[-1] = 0.0, np.inf
    g = [stroke * prob.parameter("inv_stroke_limit", 1.0 / stroke_limit)]
    setup_s = time.perf_counter() - t_call
    x, status, ok, iters, timings = _solve(f"damping_{objective}", prob, g, [-np.ones(n)], [np.ones(n)], x0,
                                           lbx, ubx, peak=peak, max_iter=max_iter, tol=tol,
                                           print_level=5 if verbose else 0, jit=jit)
    t_eval = time.perf_counter()
    th = x[:len(names)]
    J, smax = (float(v) for v in evalf(th))
    values = dict(zip(names, (th * scale).tolist()))
    ref = {"initial": float(evalf(th0)[0])}
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    res = OptimisationResult(values, J, ref, {"peak_stroke_m": smax, "stroke_limit_m": stroke_limit}, status, ok,
                             iters, time.perf_counter() - t_call, objective, start=dict(zip(names, scale.tolist())),
                             timings=timings, settings=_settings(prob, block))
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_damping(objective={objective!r}): status "
                                f"{status!r} after {iters} iterations (best point {values}, objective {J:.6g})",
                                status=status, best=res)
    return res
