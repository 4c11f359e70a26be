"""The assembly of the gain-tuning NLP of :func:`sim.active.tuning.tune`, its solve and its evaluation.

The constraint rows, the objective's variables and the solve, on the conditions' problems of
:mod:`sim.active.tuning.problems`.  The pieces enter :class:`NLP` in a fixed order (decision
variables, constraint rows, problem parameters), so the NLP, and the compiled library's content
hash, are the same for the same settings.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..result import node_bounds, objective_variable, peak_epigraph, solve_nlp
from ..stability import lyapunov_margin, sector_margin
from .problems import settling_band


@dataclass
class NLP:
    """An NLP under construction: decision variables with their start and bounds, constraint rows with theirs.

    Attributes
    ----------
    xs : list of casadi.MX
        Decision variables, in order.
    x0, lbx, ubx : list of float
        Their start and bounds, one entry per scalar.
    g, lbg, ubg : list
        Constraint expressions and their bounds (arrays), in order.
    """

    xs: list = field(default_factory=list)
    x0: list = field(default_factory=list)
    lbx: list = field(default_factory=list)
    ubx: list = field(default_factory=list)
    g: list = field(default_factory=list)
    lbg: list = field(default_factory=list)
    ubg: list = field(default_factory=list)

    def variable(self, x, x0, lb, ub) -> None:
        """Append the decision variable ``x`` with start ``x0`` and bounds (sequences for a vector)."""
        self.xs.append(x)
        for dest, v in ((self.x0, x0), (self.lbx, lb), (self.ubx, ub)):
            dest.extend(v) if isinstance(v, (list, tuple, np.ndarray)) else dest.append(v)

    def rows(self, g, lb, ub) -> None:
        """Append constraint rows ``lb <= g <= ub``."""
        self.g.append(g), self.lbg.append(lb), self.ubg.append(ub)

    def extend(self, g: list, lb: list, ub: list) -> None:
        """Append several blocks of constraint rows (lists of expressions and of bound arrays)."""
        self.g, self.lbg, self.ubg = self.g + g, self.lbg + lb, self.ubg + ub


def add_constraints(nlp: NLP, setup, conditions, probs, banded, z_start, A0: dict, zv, zv0, margin: float,
                    settle_window) -> tuple[dict, list]:
    """Append every condition's node-wise limits, settling band, decay-rate and damping-sector rows.

    Parameters
    ----------
    nlp : NLP
    setup : GainSetup
    conditions : sequence of Condition
    probs : list of GainProblem
    banded : list of bool
    z_start : iterator of numpy.ndarray
        As :func:`start_runs` returns.
    A0 : dict
        Condition name → A at the start [1/s].
    zv : casadi.MX or None
        The damping floor's variable.
    zv0 : float or None
        Its start.
    margin : float
        σ [1/s].
    settle_window : float or None

    Returns
    -------
    peaks : dict
        (condition name, output) → max |output| over the run.
    stab : list of casadi.MX
        Every condition's stability (and sector) rows.
    """
    th0 = np.asarray(setup.theta0, float)
    peaks, stab = {}, []
    for c, prob, band in zip(conditions, probs, banded):
        if not c.stationary:
            for out, lim in {**setup.strokes, **setup.commands}.items():
                row = prob.output(out).T
                nlp.rows(*node_bounds(row * prob.parameter(f"inv_limit_{out}", 1.0 / lim), -1.0, 1.0))
                peaks[(c.name, out)] = ca.mmax(ca.fabs(row))
            if band:
                nlp.rows(*node_bounds(settling_band(prob, next(z_start), settle_window), -1.0, 1.0))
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
        nlp.rows(cons, np.zeros(cons.shape[0]), np.full(cons.shape[0], np.inf))
    return peaks, stab


def add_objective(nlp: NLP, conditions, costs: dict, nominal, spec, J_start, J_passive, zv, zv0,
                  objective_as_variable: bool) -> tuple:
    """Append the objective's variables and rows: the peak's epigraph, the damping floor, one condition's or several.

    Parameters
    ----------
    nlp : NLP
    conditions : sequence of Condition
    costs : dict
        Condition name → objective expression.
    nominal : ShootingProblem
        The first time-domain condition's problem (holds the shared parameters).
    spec : DesignSpec
        Objective and robust combination (resolved).
    J_start : numpy.ndarray, shape (n_conditions,)
    J_passive : numpy.ndarray, shape (n_conditions,)
    zv : casadi.MX or None
    zv0 : float or None
    objective_as_variable : bool
        See :func:`sim.active.tuning.tune`.

    Returns
    -------
    f : casadi.MX
        IPOPT's objective.
    f_start : float
        Its value at the start.
    f_report : casadi.MX
        The objective's expression (``f`` itself unless ``f`` is a variable bound to it).
    """
    objective, n = spec.objective, len(conditions)
    if n == 1 and objective == "peak":
        tau, g_pk, lb_pk, ub_pk = peak_epigraph(nominal.acc)
        nlp.extend(g_pk, lb_pk, ub_pk)
        nlp.variable(tau, float(J_start[0]), 0.0, np.inf)
        return tau, nlp.x0[-1], tau
    if objective == "damping":
        f = -zv
        return f, -zv0, f
    if n == 1:
        J, J0 = next(iter(costs.values())), float(J_start[0])
    else:
        ratios = ca.vertcat(*costs.values()) * nominal.parameter("inv_objective_passive", 1.0 / J_passive)
        J, J0 = ca.sum1(ratios) / n, float((J_start / J_passive).mean())
    if n > 1 and spec.robust == "worst":
        tau = ca.MX.sym("tau")
        nlp.rows(ratios - tau, np.full(n, -np.inf), np.zeros(n))
        nlp.variable(tau, float((J_start / J_passive).max()) * (1 + 1e-3), 0.0, np.inf)
        return tau, nlp.x0[-1], tau
    if objective_as_variable:  # a variable bound to J(θ): half the derivative work per iteration
        s, g_s, lb_s, ub_s = objective_variable(J, J0, nominal.parameter)
        nlp.extend(g_s, lb_s, ub_s)
        nlp.variable(s, J0, -np.inf, np.inf)
        return s, J0, J
    return J, J0, J


def solve_and_evaluate(label: str, nlp: NLP, probs, f, f_report, solver, ipopt, bounds, stab, costs, peaks) -> tuple:
    """Solve the NLP with IPOPT and evaluate the objective, the stability rows, the costs and the peaks there.

    Parameters
    ----------
    label : str
        Name of the compiled library.
    nlp : NLP
    probs : list of GainProblem
        Their parameters are the NLP's.
    f, f_report : casadi.MX
        IPOPT's objective and the objective's expression.
    solver : SolverOptions
        Resolved.
    ipopt : dict or None
        Further IPOPT options.
    bounds : (numpy.ndarray, numpy.ndarray)
        The gains' bounds (the first decision variables), each shape (n_th,).
    stab, costs, peaks
        As :func:`add_constraints` and :func:`condition_problems` return.

    Returns
    -------
    th : numpy.ndarray, shape (n_th,)
        The optimum (within the bounds).
    report : (str, bool, int, dict)
        IPOPT's status, success, iterations and timings (:func:`.result.solve_nlp`).
    t_eval : float
        ``time.perf_counter()`` when the evaluation started [s].
    values : (float, float, numpy.ndarray, dict)
        At the optimum: the objective, the smallest stability row, every condition's objective,
        and (condition name, output) → peak.
    """
    p_all = [prob.parameters() for prob in probs]
    p_sym = ca.vertcat(*[p for p, _ in p_all])
    p_val = np.concatenate([v for _, v in p_all])
    xvar = ca.vertcat(*nlp.xs)
    x, status, ok, iters, timings = solve_nlp(label, xvar, f, p_sym, p_val, nlp.g, nlp.lbg, nlp.ubg, np.array(nlp.x0),
                                              np.array(nlp.lbx), np.array(nlp.ubx), max_iter=solver.max_iter,
                                              tol=solver.tol, print_level=5 if solver.verbose else 0, jit=solver.jit,
                                              ipopt=ipopt)
    t_eval = time.perf_counter()
    n_th = len(bounds[0])
    x[:n_th] = th = np.clip(x[:n_th], *bounds)  # IPOPT may end 1e-10 outside its bounds
    # everything at the optimum in one run of the graphs
    f_eval = ca.Function("f_eval", [xvar, p_sym], [f_report, ca.mmin(ca.vertcat(*stab)), ca.vertcat(*costs.values()),
                                                   ca.vertcat(*peaks.values())])
    J_opt, cmin, J_th, pk = (np.array(v).ravel() for v in f_eval(x, p_val))
    return th, (status, ok, iters, timings), t_eval, (float(J_opt[0]), float(cmin[0]), J_th, dict(zip(peaks, pk.tolist())))
