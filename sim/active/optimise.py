"""Gain and damping optimisation with IPOPT and exact derivatives (SPEC §6).

The simulation is a CasADi graph: the generated closed-loop dynamics ``f(t, x, u, p)``,
augmented with the running cost as a quadrature state, integrated by classical RK4 at a fixed
step ``h`` (default 0.5 ms, i.e. h·|λ|max ≈ 0.25 for the fastest closed-loop pole, the 2 ms
derivative filter) with ``mapaccum`` over the run (single shooting).  CasADi's algorithmic
differentiation of that graph gives the exact gradient of the discrete objective (reverse mode)
and the exact constraint Jacobian (forward mode); IPOPT uses them with a limited-memory Hessian.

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
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..errors import InputError, OptimisationError
from ..compiled import compiler
from ..loader import load_module
from ..runway import Bump
from .params import ACTUATORS, active_params

OBJECTIVES = ("ise", "rms", "peak", "weighted")
ROUTH_OMEGA0 = 100.0


class ShootingProblem:
    """RK4 single-shooting graph of a generated model with some parameters as decision variables.

    Parameters
    ----------
    generated : str
        Generated model name (e.g. ``"quarter_active_servo_pid"``).
    params : ParameterGroup
        Base parameter values (decision parameters are replaced by ``θ·scale``).
    decision : sequence of str
        Parameter names optimised.
    scale : array_like, shape (nθ,)
        Value of each decision parameter at θ = 1.
    runway : RunwayInput
        Input under the tyre.
    t_end : float
        Run length [s].
    h : float
        RK4 step [s].
    block : int
        RK4 steps between output (constraint) nodes.
    objective : str
        One of :data:`OBJECTIVES`.
    weight_displacement : float
        ``w_d`` of the weighted objective.
    """

    def __init__(self, generated, params, decision, scale, runway, *, t_end=10.0, h=0.5e-3, block=4,
                 objective="ise", weight_displacement=1.0):
        if objective not in OBJECTIVES:
            raise InputError(f"unknown objective {objective!r}; expected one of {', '.join(OBJECTIVES)}")
        self.mod = load_module(generated)
        self.params, self.objective = params, objective
        names = [n for n, _, _ in self.mod.PARAMETERS]
        self.names, self.decision = names, tuple(decision)
        self.scale = np.asarray(scale, float)
        outs = [n for n, _, _ in self.mod.OUTPUTS]
        self.outputs = outs
        f = self.mod.build_dynamics()
        nx = len(self.mod.STATES)
        self.nx = nx
        n_steps = round(t_end / h)
        if abs(n_steps * h - t_end) > 1e-9 or n_steps % block:
            raise InputError(f"t_end = {t_end} s must be a whole number of blocks of {block} x h = {h} s")
        self.n_nodes = n_steps // block
        self.t_nodes = h * block * np.arange(self.n_nodes + 1)
        self.t_end, self.h = t_end, h
        # modes for the weighted objective
        x = ca.SX.sym("x", nx + 1)
        t = ca.SX.sym("t")
        p = ca.SX.sym("p", len(names))
        y, yd = runway.expr(t)
        u = ca.vertcat(*[{"y": y, "y_dot": yd}.get(n, 0) for n, _, _ in self.mod.INPUTS])
        res = f(t, x[:nx], u, p)
        acc = res[1 + outs.index("body_acceleration")]
        run = acc ** 2
        if objective == "weighted":
            wb = _body_frequency(self.mod, params)
            run = run + weight_displacement * (wb ** 2 * x[0]) ** 2
        ode = ca.Function("ode", [t, x, p], [ca.vertcat(res[0], run)])
        xk = x
        for i in range(block):
            ti = t + i * h
            k1 = ode(ti, xk, p)
            k2 = ode(ti + h / 2, xk + h / 2 * k1, p)
            k3 = ode(ti + h / 2, xk + h / 2 * k2, p)
            k4 = ode(ti + h, xk + h * k3, p)
            xk = xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        step = ca.Function("rk4_block", [x, t, p], [xk])
        out_fun = ca.Function("outs", [t, x, p], [ca.vertcat(*res[1:])])
        self.theta = ca.MX.sym("theta", len(self.decision))
        base = np.array([getattr(params, n) for n in names], float)
        self.base = base
        idx = {n: i for i, n in enumerate(self.decision)}
        pvec = ca.vertcat(*[self.theta[idx[n]] * float(self.scale[idx[n]]) if n in idx else float(base[i])
                            for i, n in enumerate(names)])
        self.pvec = pvec
        N = self.n_nodes
        X = step.mapaccum("rk4_grid", N)(ca.DM.zeros(nx + 1), ca.DM(self.t_nodes[:-1]).T, ca.repmat(pvec, 1, N))
        X = ca.horzcat(ca.DM.zeros(nx + 1), X)
        Y = out_fun.map(N + 1)(ca.DM(self.t_nodes).T, X, ca.repmat(pvec, 1, N + 1))
        self.X, self.Y = X, Y
        self.ise = X[nx, -1]
        self.acc = Y[outs.index("body_acceleration"), :]

    def output(self, name):
        """MX row (1, n_nodes+1) of a model output at the nodes."""
        return self.Y[self.outputs.index(name), :]

    def cost(self):
        """MX objective (before the epigraph transformation of ``"peak"``)."""
        if self.objective == "rms":
            return ca.sqrt(self.ise / self.t_end)
        return self.ise

    def function(self, *exprs, name="f") -> ca.Function:
        """``ca.Function(theta -> exprs)``."""
        return ca.Function(name, [self.theta], list(exprs))

    def routh(self, margin: float = 0.0):
        """Routh first column (n,) of the characteristic polynomial of (A(θ) + margin·I)/ω0.

        All entries ≥ 0 ⇔ every closed-loop eigenvalue has Re ≤ −margin [1/s].
        """
        J = self.mod.build_jacobians()
        A = J(np.zeros(self.nx), np.zeros(len(self.mod.INPUTS)), self.pvec)[0]
        A = (A + margin * ca.DM.eye(self.nx)) / ROUTH_OMEGA0
        return routh_first_column(charpoly(A))


def _body_frequency(mod, params) -> float:
    names = [n for n, _, _ in mod.PARAMETERS]
    p = np.array([getattr(params, n) for n in names])
    p = np.where(np.isin(names, ["Kp", "Ki", "Kd"]), 0.0, p)
    A = np.array(mod.build_jacobians()(np.zeros(len(mod.STATES)), np.zeros(len(mod.INPUTS)), p)[0])
    lam = np.linalg.eigvals(A)
    osc = lam[np.abs(lam.imag) > 1e-6]
    return float(np.abs(osc).min())


def charpoly(A):
    """Characteristic polynomial coefficients [c0, ..., cn] (cn = 1) by Faddeev–LeVerrier.

    Parameters
    ----------
    A : casadi.MX or SX or DM, shape (n, n)

    Returns
    -------
    list
        Coefficients, lowest degree first, as CasADi expressions.
    """
    n = A.shape[0]
    c = [None] * (n + 1)
    c[n] = 1.0
    Mk = ca.DM.zeros(n, n)
    eye = ca.DM.eye(n)
    for k in range(1, n + 1):
        Mk = ca.mtimes(A, Mk) + c[n - k + 1] * eye
        c[n - k] = -ca.trace(ca.mtimes(A, Mk)) / k
    return c


def routh_first_column(c):
    """First column of the Routh array of Σ c_k s^k (lowest degree first), entries 1..n.

    The polynomial is Hurwitz iff every entry (and c_n) is > 0.

    Parameters
    ----------
    c : list
        Coefficients c0..cn.

    Returns
    -------
    casadi expression, shape (n, 1)
    """
    n = len(c) - 1
    hi = list(reversed(c))   # c_n, c_{n-1}, ..., c_0
    r0 = hi[0::2]
    r1 = hi[1::2]
    width = len(r0)
    r0 = r0 + [0.0] * (width - len(r0))
    r1 = r1 + [0.0] * (width - len(r1))
    col = [r1[0]]
    for _ in range(n - 1):
        r2 = [(r1[0] * r0[j + 1] - r0[0] * r1[j + 1]) / r1[0] for j in range(width - 1)] + [0.0]
        col.append(r2[0])
        r0, r1 = r1, r2
    return ca.vertcat(*col)


@dataclass(frozen=True)
class OptimisationResult:
    """Outcome of :func:`optimise_pid` or :func:`optimise_damping`.

    Attributes
    ----------
    values : dict
        Optimised parameters by name (``Kp``, ``Ki``, ``Kd`` or ``c1`` [, ``k1``]).
    objective : float
        Objective at the optimum (units: (m/s²)²·s for ``"ise"``, m/s² for ``"rms"``/``"peak"``).
    objective_reference : dict
        The same objective at reference points: ``"zn"`` (Ziegler–Nichols gains) and
        ``"passive"`` (zero gains), or ``"initial"`` for damping.
    constraints : dict
        Constraint values at the optimum (peak stroke, its limit, peak raw command, its limit,
        smallest Routh entry).
    status : str
        IPOPT return status.
    success : bool
    iterations : int
    wall_time_s : float
    objective_name : str
    start : dict
        Starting values.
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
                  "wall_time_s": self.wall_time_s, "start": self.start})
        return d


def _solve(prob: ShootingProblem, g_list, lbg, ubg, x0, lbx, ubx, *, peak, max_iter, tol, print_level,
           jit=True):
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
    g = ca.vertcat(*g_list)
    opts = {"ipopt.hessian_approximation": "limited-memory", "ipopt.max_iter": max_iter, "ipopt.tol": tol,
            "ipopt.acceptable_tol": 1e3 * tol, "ipopt.print_level": print_level, "print_time": False,
            "ipopt.sb": "yes", "ipopt.mu_strategy": "adaptive", "ipopt.nlp_scaling_method": "gradient-based"}
    if jit and compiler() is not None:
        opts.update({"jit": True, "compiler": "shell", "jit_cleanup": True,
                     "jit_options": {"flags": ["-O1"], "compiler": compiler()}})
    solver = ca.nlpsol("optimise", "ipopt", {"x": xvar, "f": f, "g": g}, opts)
    t0 = time.perf_counter()
    sol = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=np.concatenate(lbg), ubg=np.concatenate(ubg))
    wall = time.perf_counter() - t0
    st = solver.stats()
    return np.array(sol["x"]).ravel(), float(sol["f"]), st["return_status"], bool(st["success"]), \
        int(st.get("iter_count", -1)), wall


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
        Compile the NLP functions to C when a compiler exists.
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

    base = params if params is not None else active_params(actuator, feedback)
    zn = ziegler_nichols(actuator, feedback, base, confirm=False)
    zn_g = {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd}
    st = dict(zn_g if start is None else start)
    for k, v in st.items():
        if k not in zn_g or not (v >= 0):
            raise InputError(f"start gain {k} must be one of Kp, Ki, Kd and >= 0, got {v!r}")
    generated = base._GENERATED
    limit_name = "xv_max" if actuator == "servo" else "Fa_max"
    ulim = getattr(base, limit_name)
    scale = np.array([zn_g[k] for k in ("Kp", "Ki", "Kd")])
    prob = ShootingProblem(generated, base, ("Kp", "Ki", "Kd"), scale, Bump(bump_height), t_end=t_end, h=h,
                           block=block, objective=objective, weight_displacement=weight_displacement)
    stroke, raw = prob.output("stroke").T, prob.output("control_raw").T
    routh = prob.routh(stability_margin)
    n = prob.n_nodes + 1
    g = [stroke / stroke_limit, raw / ulim, routh]
    lbg = [-np.ones(n), -np.ones(n), np.zeros(routh.shape[0])]
    ubg = [np.ones(n), np.ones(n), np.inf * np.ones(routh.shape[0])]
    th0 = np.array([st[k] for k in ("Kp", "Ki", "Kd")]) / scale
    peak = objective == "peak"
    evalf = prob.function(prob.cost() if not peak else ca.mmax(ca.fabs(prob.acc)),
                          ca.mmax(ca.fabs(stroke)), ca.mmax(ca.fabs(raw)), ca.mmin(routh), name="eval")
    x0 = np.append(th0, float(evalf(th0)[0])) if peak else th0
    lbx = np.zeros(len(x0))
    ubx = np.full(len(x0), np.inf)
    x, fval, status, ok, iters, wall = _solve(prob, g, lbg, ubg, x0, lbx, ubx, peak=peak, max_iter=max_iter,
                                              tol=tol, print_level=5 if verbose else 0, jit=jit)
    th = x[:3]
    J, smax, umax, rmin = (float(v) for v in evalf(th))
    ref = {"zn": float(evalf(np.ones(3))[0]), "passive": float(evalf(np.zeros(3))[0])}
    values = dict(zip(("Kp", "Ki", "Kd"), (th * scale).tolist()))
    res = OptimisationResult(values, J, ref,
                             {"peak_stroke_m": smax, "stroke_limit_m": stroke_limit,
                              "peak_raw_command": umax, "command_limit": ulim, "routh_min": rmin,
                              "stability_margin_1_s": stability_margin},
                             status, ok, iters, wall, objective, start=st)
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_pid({actuator!r}, {feedback!r}, "
                                f"objective={objective!r}): status {status!r} after {iters} iterations "
                                f"(best point Kp = {values['Kp']:.6g}, Ki = {values['Ki']:.6g}, Kd = {values['Kd']:.6g}, "
                                f"objective {J:.6g}; peak stroke {smax:.4g} m vs limit {stroke_limit:g} m)",
                                status=status, best=res)
    return res


def optimise_damping(*, objective: str = "ise", optimise_k1: bool = False, bump_height: float = 0.10,
                     t_end: float = 10.0, stroke_limit: float = 0.15, params=None, h: float = 0.5e-3,
                     max_iter: int = 100, tol: float = 1e-8, weight_displacement: float = 1.0,
                     verbose: bool = False) -> OptimisationResult:
    """Optimise the passive strut damping c1 (and optionally stiffness k1) for the same objectives.

    Parameters
    ----------
    objective : {"ise", "rms", "peak", "weighted"}
    optimise_k1 : bool
        Also optimise k1 (bounded to [0.1, 10] × its default).
    bump_height, t_end, stroke_limit, h, max_iter, tol, weight_displacement, verbose
        As in :func:`optimise_pid`.
    params : QuarterParams, optional
        Base parameters (default SPEC §3.1).

    Returns
    -------
    OptimisationResult
        ``values`` = {"c1": [N·s/m] (, "k1": [N/m])}; ``objective_reference["initial"]``.

    Raises
    ------
    OptimisationError
        If IPOPT does not converge.
    """
    from ..params import QuarterParams

    base = params if params is not None else QuarterParams()
    names = ("c1", "k1") if optimise_k1 else ("c1",)
    scale = np.array([getattr(base, n) for n in names])
    prob = ShootingProblem("quarter_passive", base, names, scale, Bump(bump_height), t_end=t_end, h=h,
                           objective=objective, weight_displacement=weight_displacement)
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
    x, fval, status, ok, iters, wall = _solve(prob, [stroke / stroke_limit], [-np.ones(n)], [np.ones(n)],
                                              x0, lbx, ubx, peak=peak, max_iter=max_iter, tol=tol,
                                              print_level=5 if verbose else 0)
    th = x[:len(names)]
    J, smax = (float(v) for v in evalf(th))
    values = dict(zip(names, (th * scale).tolist()))
    res = OptimisationResult(values, J, {"initial": float(evalf(th0)[0])},
                             {"peak_stroke_m": smax, "stroke_limit_m": stroke_limit}, status, ok, iters, wall,
                             objective, start=dict(zip(names, scale.tolist())))
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_damping(objective={objective!r}): status "
                                f"{status!r} after {iters} iterations (best point {values}, objective {J:.6g})",
                                status=status, best=res)
    return res
