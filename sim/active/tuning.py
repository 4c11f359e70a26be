"""The gain-tuning NLP shared by the quarter gear and the aircraft (docs/guide/active.md).

Decision variables: the gains θ = K / K_ref ≥ 0 (:class:`GainSetup`), the damping floor ζv of the
damping-sector constraint, and τ of an epigraph objective.  Over every :class:`~.conditions.Condition`
(one, or a robust set), at every output node of its run:

- |stroke| ≤ its limit, |unsaturated command| ≤ its limit;
- decay rate: every eigenvalue of the linearised loop has Re ≤ −σ (the quarter gear's Routh array
  on A + σI; the aircraft's Lyapunov form, :func:`.stability.lyapunov_margin`);
- damping: every eigenvalue has ζ > ζv (the Lyapunov form of the sector matrix,
  :func:`.stability.sector_margin`) and ζv ≥ ζmin.  ζv starts just inside the start's own least
  damping, so the Lyapunov form holds at the start even when the start has less damping than
  ζmin; IPOPT then raises ζv to ζmin while it moves the gains.

Objectives: a time-domain objective of :class:`~.shooting.ShootingProblem` per run, or ``"h2"``:
the stationary RMS of the Wk-weighted body acceleration of the linearised loop on an ISO 8608
runway (:func:`.h2.wk_rms_expression`).  Over several conditions, each condition's objective is
divided by its value for the passive gear (zero gains) in that condition, and ``robust="worst"``
minimises the largest ratio (epigraph τ ≥ J_c/J_c,passive), ``robust="mean"`` their mean.  After
IPOPT the result is checked with NumPy eigenvalues: a point outside the decay margin or the damping
floor raises.  ``objective="damping"`` maximises ζv itself: the largest reachable damping floor.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..covariance import ShapingFilter
from ..errors import InputError, OptimisationError
from ..core.metrics import SETTLING_BAND
from .conditions import Condition
from .h2 import closed_loop_matrices, wk_rms_by_frequency, wk_rms_expression
from .result import node_bounds, objective_variable, peak_epigraph, solve_nlp
from .shooting import GainProblem, ShootingProblem
from .stability import damping_ratios, lyapunov_margin, sector_margin

#: how far inside the start's least damping ratio ζv starts [-] (the sector form needs a strict start)
START_INSIDE = 0.005
#: tolerance of the post-check of the damping floor [-] and the decay margin [1/s] (an active constraint
#: ends on its bound within IPOPT's constraint tolerance)
ZETA_TOL, SIGMA_TOL = 1e-6, 1e-6
ROBUST = ("worst", "mean")


@dataclass(frozen=True)
class GainSetup:
    """What is tuned: the model, its base parameters, the gains and their limits.

    Attributes
    ----------
    model : Model
    base : ParameterGroup
    names : tuple of str
        Gain parameter names (decision variables).
    scale : numpy.ndarray, shape (nθ,)
        Gain values at θ = 1 (e.g. the Ziegler–Nichols gains).
    theta0 : numpy.ndarray, shape (nθ,)
        Start.
    strokes : dict of str to float
        Stroke output name → bound on its magnitude [m].
    commands : dict of str to float
        Unsaturated-command output name → bound on its magnitude (model units).
    stability : {"routh", "lyapunov"}
        Form of the decay-rate constraint.
    signal : dict or None
        Objective acceleration (output name → weight); None: z1''.
    """

    model: object
    base: object
    names: tuple
    scale: np.ndarray
    theta0: np.ndarray
    strokes: dict
    commands: dict
    stability: str
    signal: dict | None = None


@dataclass
class Tuned:
    """Outcome of :func:`tune`: the gains, IPOPT's report and every condition's figures.

    Attributes
    ----------
    theta : numpy.ndarray, shape (nθ,)
        Optimum (≥ 0).
    status, success, iterations, timings
        IPOPT's report (:func:`.result.solve_nlp`).
    conditions : dict
        Condition name → {"objective", "objective_start", "objective_passive" (the stationary
        value of the zero-gain loop, whose jack and integrator are
        marginal, by the frequency-domain integral), peak strokes and commands, "min_damping_ratio",
        "max_real_eigenvalue_1_s"}.
    objective : float
        The NLP objective at the optimum (the single condition's objective, or the worst / mean ratio).
    objective_start : float
        The same at the start.
    constraint_min : float
        Smallest scaled stability / sector constraint value at the optimum (≥ 0).
    prob : ShootingProblem
        The nominal (first time-domain) condition's problem, for settings and further outputs.
    """

    theta: np.ndarray
    status: str
    success: bool
    iterations: int
    timings: dict
    conditions: dict
    objective: float
    objective_start: float
    constraint_min: float
    prob: object


def check_tuning(objective, robust, conditions, damping_floor) -> None:
    """Refuse tuning settings that make no sense (before any work starts).

    Parameters
    ----------
    objective : str
    robust : str
    conditions : sequence of Condition
    damping_floor : float or None

    Raises
    ------
    InputError
        Naming the setting, its value and the rule.
    """
    if robust not in ROBUST:
        raise InputError(f"robust must be one of {', '.join(ROBUST)}, got {robust!r}")
    if damping_floor is not None and not (isinstance(damping_floor, (int, float)) and 0.0 <= damping_floor < 1.0):
        raise InputError(f"damping_floor must satisfy 0 <= damping_floor < 1 (or None: no floor), got {damping_floor!r}")
    if not conditions or not all(isinstance(c, Condition) for c in conditions):
        raise InputError("conditions must be a non-empty sequence of sim.active.conditions.Condition")
    names = [c.name for c in conditions]
    if len(set(names)) != len(names):
        raise InputError(f"condition names must be unique, got {names}")
    if all(c.stationary for c in conditions):
        raise InputError("at least one condition needs a runway (the stroke and command limits are checked on it)")
    if objective == "damping" and damping_floor is None:
        raise InputError("objective='damping' (the largest reachable damping floor) needs a damping_floor (e.g. 0)")
    if objective == "peak" and len(conditions) > 1:
        raise InputError("objective='peak' is for one condition; use 'wk', 'ise', ... over several")


def tune(setup: GainSetup, conditions, *, objective, robust="worst", margin=0.1, damping_floor=0.25,
         roughness="C", speed=None, settle_window=2.0, t_end=10.0, h=0.5e-3, block=4, weight_displacement=1.0,
         max_iter=100, tol=1e-8, jit=True, verbose=False, ipopt=None, label=None, objective_as_variable=True) -> Tuned:
    """Build and solve the gain-tuning NLP (see the module docstring).

    Parameters
    ----------
    setup : GainSetup
    conditions : sequence of Condition
        One condition (plain tuning) or several (robust).
    objective : str
        A :data:`~.shooting.OBJECTIVES` name or ``"h2"``.
    robust : {"worst", "mean"}
        Combination over several conditions.
    margin : float
        Decay-rate margin σ [1/s].
    damping_floor : float or None
        ζmin [-]; None: no damping constraint.
    roughness, speed
        ISO 8608 class and speed [m/s] of the ``"h2"`` objective (speed default: the runway's).
    settle_window : float or None
        Terminal band [s]: over the last ``settle_window`` seconds of each run, |z1(t_k)| ≤
        β·|z1(t_p)|, β = 2 % (:data:`sim.core.metrics.SETTLING_BAND`) and t_p the node of the start's
        peak |z1| (|z1(t_p)| ≤ max |z1|, so the band is never looser than the settling
        criterion's: the run settles before its last ``settle_window`` seconds).  None: no band.
    t_end, h, block, weight_displacement
        As in :class:`~.shooting.ShootingProblem`.
    max_iter, tol, jit, verbose, ipopt
        IPOPT settings (:func:`.result.solve_nlp`).
    label : str, optional
        Name of the compiled NLP library; default ``pid_<model>_<objective>`` (with
        ``_<robust><n>`` over n > 1 conditions).
    objective_as_variable : bool
        A time-domain or mean objective J enters as a variable bound to J(θ) by an equality
        constraint (:func:`.result.objective_variable`; no reverse sweep through the run), rather
        than as IPOPT's objective.  False where IPOPT stops at an acceptable level judged on the
        objective's change (the aircraft): the variable follows J only to the constraint tolerance.

    Returns
    -------
    Tuned

    Raises
    ------
    InputError
        Bad settings, a start outside the decay margin, an ``"h2"`` objective on a model with
        more than one ground input.
    OptimisationError
        IPOPT ended outside the decay margin or the damping floor (checked with NumPy eigenvalues).
    """
    check_tuning(objective, robust, conditions, damping_floor)
    if settle_window is not None and not 0 < settle_window < t_end:
        raise InputError(f"settle_window must be > 0 s and < t_end = {t_end:g} s, got {settle_window!r}")
    if label is None:
        label = f"pid_{setup.model.name}_{objective}" + (f"_{robust}{len(conditions)}" if len(conditions) > 1 else "")
    t_call = time.perf_counter()
    m, th0, n_th = setup.model, np.asarray(setup.theta0, float), len(setup.names)
    theta = ca.MX.sym("theta", n_th)
    params = {c.name: c.apply(setup.base) for c in conditions}
    A0 = {k: _state_matrix(m, p, setup, th0) for k, p in params.items()}
    for k, A in A0.items():
        worst = float(np.linalg.eigvals(A).real.max())
        if not worst < -margin:
            raise InputError(f"the starting gains must be stable with the margin in condition {k!r}: max "
                             f"Re(eigenvalue) must be < {-margin:g} 1/s, got {worst:.6g} 1/s")
    zeta0 = min(float(damping_ratios(A).min()) for A in A0.values())
    zv0 = None if damping_floor is None else min(damping_floor, zeta0 - START_INSIDE)
    if zv0 is not None and zv0 < 0:
        raise InputError(f"the start's least damped closed-loop mode has zeta = {zeta0:.4g}; the damping-sector "
                         f"form needs a start with zeta > {START_INSIDE:g}")
    zv = ca.MX.sym("zeta_floor") if zv0 is not None else None
    probs, costs, g, lbg, ubg, peaks, stab = [], {}, [], [], [], {}, []
    for c in conditions:
        prob = _problem(setup, c, params[c.name], objective, theta, margin, t_end, h, block, weight_displacement)
        probs.append(prob)
        if c.stationary or objective == "h2":
            spd = c.speed if c.stationary else (speed if speed is not None else getattr(c.runway, "speed", None))
            costs[c.name] = _h2(prob, setup, th0, c.roughness if c.stationary else roughness, spd)
        else:
            costs[c.name] = ca.mmax(ca.fabs(prob.acc)) if objective == "peak" else prob.cost()
    # the runs at the start (objectives; body displacements for the settling bands) and with zero
    # gains (the passive objectives), side by side on two threads
    banded = [settle_window is not None and c.settle and not c.stationary for c in conditions]
    z_rows = [prob.X[[n for n, _, _ in prob.mod.STATES].index("z1"), :].T for prob, b in zip(probs, banded) if b]
    td = [not (c.stationary or objective == "h2") for c in conditions]
    runs = [costs[c.name] for c, t in zip(conditions, td) if t]
    both = np.array(_functions(probs, theta, [*runs, *z_rows] or [ca.DM(0)]).map(2, "thread", 2)(
        np.column_stack([th0, np.zeros(n_th)])))
    others = np.array(_functions(probs, theta, [costs[c.name] for c, t in zip(conditions, td) if not t] or [ca.DM(0)])(
        th0)).ravel()
    it_run, it_other = iter(both[:len(runs), 0]), iter(others)
    J_start = np.array([float(next(it_run) if t else next(it_other)) for t in td])
    J_zero = dict(zip([c.name for c, t in zip(conditions, td) if t], both[:len(runs), 1].tolist()))
    z_start = iter(np.split(both[len(runs):, 0], len(z_rows)) if z_rows else ())
    for c, prob, band in zip(conditions, probs, banded):
        if not c.stationary:
            for out, lim in {**setup.strokes, **setup.commands}.items():
                row = prob.output(out).T
                gb, lb, ub = node_bounds(row * prob.parameter(f"inv_limit_{out}", 1.0 / lim), -1.0, 1.0)
                g.append(gb), lbg.append(lb), ubg.append(ub)
                peaks[(c.name, out)] = ca.mmax(ca.fabs(row))
            if band:
                g_band = _settling_band(prob, next(z_start), settle_window)
                gb, lb, ub = node_bounds(g_band, -1.0, 1.0)
                g.append(gb), lbg.append(lb), ubg.append(ub)
        A = prob.state_matrix()
        if setup.stability == "routh":
            r0 = np.abs(np.array(prob.function(prob.routh())(th0)).ravel())
            # entries scaled by their magnitude at the start: the one carrying a slow real pole is
            # O(1e-8) in absolute terms, so an unscaled 1e-8 "violation" would hide a 0.07 1/s mode
            cons = prob.routh() * prob.parameter("routh_scale", 1.0 / np.where(r0 > 1e-300, r0, 1.0))
        else:
            cons = lyapunov_margin(A, prob.margin, A0[c.name], margin, prob.parameter, name="decay")
        if zv is not None:
            cons = ca.vertcat(cons, sector_margin(A, zv, A0[c.name], zv0, prob.parameter))
        stab.append(cons)
        g.append(cons), lbg.append(np.zeros(cons.shape[0])), ubg.append(np.full(cons.shape[0], np.inf))
    nominal = next(p for p, c in zip(probs, conditions) if not c.stationary)
    zmin = nominal.parameter("damping_floor", 0.0 if damping_floor is None else damping_floor)
    xs, x0, lbx, ubx = [theta], list(th0), [0.0] * n_th, [np.inf] * n_th
    if zv is not None:
        g.append(zv - zmin), lbg.append(np.zeros(1)), ubg.append(np.full(1, np.inf))
        xs.append(zv), x0.append(zv0), lbx.append(0.0), ubx.append(0.99)
    J_passive = _passive_objectives(J_zero, conditions, setup, params, roughness, speed)
    f_report = None  # the objective's expression, where f is a variable bound to it
    if len(conditions) == 1 and objective == "peak":
        tau, g_pk, lb_pk, ub_pk = peak_epigraph(nominal.acc)
        f, g, lbg, ubg = tau, g + g_pk, lbg + lb_pk, ubg + ub_pk
        xs.append(tau), x0.append(float(J_start[0])), lbx.append(0.0), ubx.append(np.inf)
        f_start = x0[-1]
    elif objective == "damping":
        f, f_start = -zv, -zv0
    else:
        if len(conditions) == 1:
            J, J0 = next(iter(costs.values())), float(J_start[0])
        else:
            ratios = ca.vertcat(*costs.values()) * nominal.parameter("inv_objective_passive", 1.0 / J_passive)
            J, J0 = ca.sum1(ratios) / len(conditions), float((J_start / J_passive).mean())
        f_start = J0
        if len(conditions) > 1 and robust == "worst":
            tau = ca.MX.sym("tau")
            f = tau
            g.append(ratios - tau), lbg.append(np.full(len(conditions), -np.inf)), ubg.append(np.zeros(len(conditions)))
            xs.append(tau), x0.append(float((J_start / J_passive).max()) * (1 + 1e-3)), lbx.append(0.0), ubx.append(np.inf)
            f_start = x0[-1]
        elif objective_as_variable:  # a variable bound to J(θ): half the derivative work per iteration
            s, g_s, lb_s, ub_s = objective_variable(J, J0, nominal.parameter)
            g, lbg, ubg = g + g_s, lbg + lb_s, ubg + ub_s
            xs.append(s), x0.append(J0), lbx.append(-np.inf), ubx.append(np.inf)
            f, f_report = s, J
        else:
            f = J
    p_all = [prob.parameters() for prob in probs]
    p_sym = ca.vertcat(*[p for p, _ in p_all])
    p_val = np.concatenate([v for _, v in p_all])
    xvar = ca.vertcat(*xs)
    f_report = f if f_report is None else f_report
    setup_s = time.perf_counter() - t_call
    x, status, ok, iters, timings = solve_nlp(label, xvar, f, p_sym, p_val, g, lbg, ubg, np.array(x0), np.array(lbx),
                                              np.array(ubx), max_iter=max_iter, tol=tol,
                                              print_level=5 if verbose else 0, jit=jit, ipopt=ipopt)
    t_eval = time.perf_counter()
    x[:n_th] = th = np.maximum(x[:n_th], 0.0)  # IPOPT may end 1e-10 outside its bounds (gains are >= 0)
    # everything at the optimum in one run of the graphs
    f_eval = ca.Function("f_eval", [xvar, p_sym], [f_report, ca.mmin(ca.vertcat(*stab)), ca.vertcat(*costs.values()),
                                                   ca.vertcat(*peaks.values())])
    J_opt, cmin, J_th, pk = (np.array(v).ravel() for v in f_eval(x, p_val))
    J_opt, cmin, pk = float(J_opt[0]), float(cmin[0]), dict(zip(peaks, pk.tolist()))
    per = {}
    for i, c in enumerate(conditions):
        A = _state_matrix(m, params[c.name], setup, th)
        lam = np.linalg.eigvals(A)
        per[c.name] = {"objective": float(J_th[i]), "objective_start": float(J_start[i]),
                       "objective_passive": float(J_passive[i]),
                       **{f"peak_{out}": v for (cn, out), v in pk.items() if cn == c.name},
                       "min_damping_ratio": float(damping_ratios(A).min()),
                       "max_real_eigenvalue_1_s": float(lam.real.max())}
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    tuned = Tuned(th, status, ok, iters, timings, per, J_opt, f_start, cmin, nominal)
    for k, v in per.items():
        if ok and v["max_real_eigenvalue_1_s"] > -margin + SIGMA_TOL:
            raise OptimisationError(f"IPOPT ended outside the decay margin in condition {k!r}: max Re(eigenvalue) "
                                    f"{v['max_real_eigenvalue_1_s']:.6g} 1/s > {-margin:g} 1/s", status=status,
                                    best=tuned)
        if ok and damping_floor is not None and v["min_damping_ratio"] < damping_floor - ZETA_TOL:
            raise OptimisationError(f"IPOPT ended below the damping floor in condition {k!r}: least closed-loop "
                                    f"damping ratio {v['min_damping_ratio']:.6g} < {damping_floor:g}", status=status,
                                    best=tuned)
    return tuned


def _problem(setup, c, params, objective, theta, margin, t_end, h, block, weight_displacement):
    """The condition's problem: a shooting problem on its runway, or the linearised loop alone."""
    if c.stationary:
        return GainProblem(setup.model, params, setup.names, setup.scale, theta=theta, margin=margin)
    obj = "ise" if objective in ("h2", "damping") else objective
    carried = [*setup.strokes, *setup.commands, *(["body_acceleration"] if objective == "peak" else [])]
    return ShootingProblem(setup.model, params, setup.names, setup.scale, c.runway, t_end=t_end, h=h, block=block,
                           objective=obj, weight_displacement=weight_displacement, margin=margin,
                           signal=setup.signal, theta=theta, outputs=carried)


def _passive_objectives(runs, conditions, setup, params, roughness, speed) -> np.ndarray:
    """Each condition's objective with zero gains (the passive gear), shape (n_conditions,).

    Time-domain objectives are ``runs`` (condition name → the graph's value at θ = 0);
    stationary ones by the frequency-domain integral (:func:`.h2.wk_rms_by_frequency`: the
    zero-gain loop's jack and integral modes sit at s = 0, where the Lyapunov form is singular).
    """
    out = []
    for c in conditions:
        if c.name in runs:
            out.append(float(runs[c.name]))
            continue
        A, B, cr, _ = (np.array(v) for v in closed_loop_matrices(setup.model, params[c.name], np.zeros(3)))
        spd = c.speed if c.stationary else (speed if speed is not None else getattr(c.runway, "speed", None))
        out.append(wk_rms_by_frequency(A, B, cr, shaping=ShapingFilter(spd, c.roughness if c.stationary else roughness)))
    return np.array(out)


def _settling_band(prob, z_start, window):
    """z1(t_k) / (β |z1(t_p)|) at the nodes of the last ``window`` seconds (must lie in [−1, 1]).

    ``z_start`` (shape (n_nodes + 1,)) is z1 at the nodes of the start's run [m].  The peak
    node t_p is the start's; it enters as a problem parameter (its sign at that node, zeros
    elsewhere), so that the graph, and the compiled NLP, are the same for every start.
    """
    z = prob.X[[n for n, _, _ in prob.mod.STATES].index("z1"), :]
    k = int(np.argmax(np.abs(z_start)))
    pick = np.zeros(z.shape[1])
    pick[k] = np.sign(z_start[k])
    tail = [int(i) for i in np.nonzero(prob.t_nodes >= prob.t_end - window - 1e-12)[0]]
    return z[tail].T / (SETTLING_BAND * ca.mtimes(z, prob.parameter("settle_peak", pick)))


def _h2(prob, setup, th0, roughness, speed):
    """Stationary Wk-weighted RMS of z1'' [m/s²] of the condition's linearised loop on an ISO 8608 runway."""
    inputs = [n for n, _, _ in prob.mod.INPUTS]
    if not {"y", "y_dot"} <= set(inputs):
        raise InputError(f"the stationary (h2) objective needs a model with one ground input y, y_dot; "
                         f"{prob.model.alias!r} has inputs {', '.join(inputs)}")
    if speed is None:
        raise InputError("the h2 objective needs a speed [m/s] (speed= or a runway with a speed)")
    iy = [inputs.index("y"), inputs.index("y_dot")]
    A, B = prob.state_matrix(), prob.input_matrix()[:, iy]
    c, d = prob.output_rows("body_acceleration")
    ref = prob.function(A, B, c, d[:, iy], name="h2_reference")(th0)
    return wk_rms_expression(A, B, c, ShapingFilter(speed, roughness), tuple(np.array(v) for v in ref),
                             parameter=prob.parameter)


def _functions(probs, theta, exprs) -> ca.Function:
    """θ → exprs with every problem's parameters at their values."""
    p_all = [prob.parameters() for prob in probs]
    p = ca.vertcat(*[s for s, _ in p_all])
    pval = ca.DM(np.concatenate([v for _, v in p_all]))
    full = ca.Function("f_p", [theta, p], [ca.vertcat(*exprs)])
    th = ca.MX.sym("theta", theta.shape[0])
    return ca.Function("f", [th], [full(th, pval)])


def _state_matrix(m, params, setup, th) -> np.ndarray:
    """Numeric closed-loop A at gains θ·scale [1/s]."""
    values = dict(zip(setup.names, (np.asarray(th) * setup.scale).tolist()))
    return m.linearise(params.replace(**values), outputs=()).A
