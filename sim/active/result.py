"""The outcome of the IPOPT optimisations (:class:`OptimisationResult`) and the shared solve step."""

from __future__ import annotations

import functools
import time
from dataclasses import dataclass, field

import casadi as ca
import numpy as np

from ..errors import OptimisationError
from ..numerics.nlpsol_cache import compiled_nlpsol
from .conditions import condition_set  # noqa: F401  (re-exported)
from .figures import design_figures
from .options import DesignSpec, SolverOptions, ShootingGrid
from .shooting import LOOP_FUNCTIONS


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
    conditions : dict
        Gain tuning: condition name → its figures (objective at the optimum, the start and zero
        gains; peak stroke and command; least closed-loop damping ratio; largest real part).
    loop : dict
        Gain tuning: loop figures of the optimum (margins, sensitivity peak, closed-loop poles,
        hydraulic cost on the nominal run), when computed.
    units : dict of str to str
        Unit of every name of the model (its parameters, states and outputs): the units of the
        tables of :meth:`to_pandas`.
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
    conditions: dict = field(default_factory=dict)
    loop: dict = field(default_factory=dict)
    units: dict = field(default_factory=dict, repr=False)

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

    def to_pandas(self, kind: str = "gains"):
        """A pandas table of the result (the extra ``landing-gear[pandas]``): ``kind`` one of
        ``"gains"``, ``"figures"``, ``"design"``, ``"loop"``, ``"poles"``, ``"conditions"``, as
        :func:`sim.active.frames.optimisation_frame` makes them (``attrs["units"]`` name → unit)."""
        from .frames import optimisation_frame

        return optimisation_frame(self, kind)

    def to_dict(self) -> dict:
        """JSON-ready dict (keys ``kp``, ``ki``, ``kd``, ``objective``, ``objective_zn``, ...)."""
        d = {k.lower(): v for k, v in self.values.items()}
        d.update({"objective": self.objective, "objective_name": self.objective_name,
                  "objective_zn": self.objective_zn, "objective_passive": self.objective_passive,
                  "objective_reference": self.objective_reference, "constraints": self.constraints,
                  "status": self.status, "success": self.success, "iterations": self.iterations,
                  "wall_time_s": self.wall_time_s, "start": self.start, "timings": self.timings,
                  "settings": self.settings, "conditions": self.conditions, "loop": self.loop})
        return d


def check_options(*, stroke_limit=None, stability_margin=None, max_iter=None, tol=None, t_end=None, h=None,
                  block=None, command_headroom=None) -> None:
    """Refuse optimiser settings that make no sense (before any work starts).

    The option objects (:mod:`sim.active.options`) check the same rules when they are built; this
    checks loose values by building them.

    Parameters
    ----------
    stroke_limit : float or dict of str to float, optional
        Bound(s) on |stroke| [m], each finite and > 0.
    stability_margin : float, optional
        Decay-rate margin σ [1/s], finite and ≥ 0.
    max_iter : int, optional
        IPOPT iteration limit, a whole number ≥ 1.
    tol : float, optional
        IPOPT tolerance, in (0, 1).
    t_end, h : float, optional
        Run length and RK4 step [s], finite and > 0.
    block : int, optional
        RK4 steps per constraint node, a whole number ≥ 1.
    command_headroom : float, optional
        Bound on the unsaturated command relative to its limit, finite and ≥ 1.

    Raises
    ------
    InputError
        Naming the setting, its value and the rule.
    """
    picked = lambda **kw: {k: v for k, v in kw.items() if v is not None}  # noqa: E731
    DesignSpec(**picked(stroke_limit=stroke_limit, stability_margin=stability_margin, command_headroom=command_headroom))
    ShootingGrid(**picked(t_end=t_end, h=h, block=block))
    SolverOptions(**picked(max_iter=max_iter, tol=tol))


#: output nodes per constraint row of a node-wise bound (:func:`node_bounds`): 50 nodes of 2 ms
#: (0.1 s) cut the default PID design's 11 013 rows to 457, IPOPT's own time per iteration from
#: ~240 ms to < 20 ms, and its constraint evaluations (each one a run) from 169 to 52 per solve
NODE_GROUP = 50


def group_extremes(row, group: int = NODE_GROUP):
    """Largest and smallest value of ``row`` over each group of ``group`` consecutive nodes.

    The derivative of a group's extreme is that of its extreme node (piecewise smooth: it
    switches when another node of the group becomes the extreme).

    Parameters
    ----------
    row : casadi.MX, shape (n, 1) or (1, n)
        A quantity at the nodes.
    group : int
        Nodes per group.

    Returns
    -------
    hi, lo : casadi.MX, shape (k, 1)
        k = ⌈n / group⌉ group maxima and minima.
    """
    row = ca.vec(row)
    n = row.shape[0]
    k = -(-n // group)
    # the last group is filled up with the last node (a repeated value changes no maximum or minimum);
    # one mapped function over the groups keeps the generated code (and its derivatives) a loop
    padded = ca.vertcat(row, ca.repmat(row[n - 1], k * group - n, 1))
    hi, lo = _extremes_function(group, k)(ca.reshape(padded, group, k))
    return hi.T, lo.T


@functools.lru_cache(maxsize=None)
def _extremes_function(group: int, k: int) -> ca.Function:
    """(group, k) columns -> their maxima and minima, one Function per shape (the generated C holds it once)."""
    y = ca.MX.sym("y", group)
    return ca.Function("group_extremes", [y], [ca.mmax(y), ca.mmin(y)]).map(k)


def node_bounds(row, lower: float, upper: float, group: int = NODE_GROUP):
    """Constraint rows of ``lower ≤ row_k ≤ upper`` at every node k, grouped (:func:`group_extremes`).

    Each group of ``group`` consecutive nodes gives two rows, its largest value (≤ ``upper``)
    and its smallest (≥ ``lower``): the feasible set is exactly that of the node-wise
    constraints, with ``group`` times fewer rows for IPOPT to carry.

    Parameters
    ----------
    row : casadi.MX, shape (n, 1)
        The constrained quantity at the nodes.
    lower, upper : float
        Bounds.
    group : int
        Nodes per group.

    Returns
    -------
    g : casadi.MX, shape (2k, 1)
        k = ⌈n / group⌉ group maxima, then the k group minima.
    lbg, ubg : numpy.ndarray, shape (2k,)
    """
    hi, lo = group_extremes(row, group)
    k = hi.shape[0]
    return ca.vertcat(hi, lo), np.r_[np.full(k, -np.inf), np.full(k, lower)], np.r_[np.full(k, upper), np.full(k, np.inf)]


def objective_variable(J, J0: float, parameter):
    """The objective J(θ) as a decision variable s bound to it by (J(θ) − s) / J(θ0) = 0.

    IPOPT's objective gradient is then trivial and ∂J/∂θ comes out of the constraint Jacobian's
    forward sweep through the run, instead of a reverse sweep of its own: on the default PID
    design the derivative work per iteration halves, with the same optimum (gains within 1e-9).

    Parameters
    ----------
    J : casadi.MX, shape (1, 1)
        The objective's expression.
    J0 : float
        Its value at the start (scales the constraint; s starts there).
    parameter : callable
        ``parameter(name, value) -> casadi.MX`` registering a problem parameter
        (:meth:`~.shooting.GainProblem.parameter`).

    Returns
    -------
    s : casadi.MX
        The new decision variable (the NLP's objective), unbounded, starting at ``J0``.
    g, lbg, ubg : list
        The equality constraint and its bounds.
    """
    s = ca.MX.sym("objective")
    g = (J - s) * parameter("inv_objective_start", 1.0 / max(abs(J0), 1e-300))
    return s, [g], [np.zeros(1)], [np.zeros(1)]


def peak_epigraph(acc):
    """Epigraph form of max |a(t_k)|: a variable τ and the constraints ±a(t_k) − τ ≤ 0 (grouped).

    Parameters
    ----------
    acc : casadi.MX, shape (1, N)
        The signal at the nodes.

    Returns
    -------
    tau : casadi.MX
        The new decision variable (the objective).
    g, lbg, ubg : list
        Two constraint blocks (group maxima − τ, −group minima − τ; :func:`group_extremes`) and
        their bounds.
    """
    tau = ca.MX.sym("tau")
    hi, lo = group_extremes(acc)
    k = hi.shape[0]
    return tau, [hi - tau, -lo - tau], [np.full(k, -np.inf)] * 2, [np.zeros(k)] * 2


def solve_nlp(name, x, f, p, pval, g_list, lbg, ubg, x0, lbx, ubx, *, max_iter, tol, print_level, jit=True,
              ipopt=None):
    """Build (or load) the IPOPT solver and run it.

    Parameters
    ----------
    name : str
        Name of the compiled NLP library (cached by content hash).
    x : casadi.MX, shape (nx, 1)
        Decision variables.
    f : casadi.MX, shape (1, 1)
        Objective.
    p : casadi.MX, shape (np, 1)
        Problem parameters, with values ``pval`` (shape (np,)).
    g_list, lbg, ubg : list
        Constraint expressions and bounds.
    x0, lbx, ubx : numpy.ndarray
        Start and bounds of the decision variables.
    max_iter, tol, print_level : IPOPT options.
    jit : bool
        Compile to C.
    ipopt : dict, optional
        Further IPOPT options (names without the ``ipopt.`` prefix).

    Returns
    -------
    x, status, success, iterations, timings
    """
    opts = {"ipopt.hessian_approximation": "limited-memory", "ipopt.max_iter": max_iter, "ipopt.tol": tol,
            "ipopt.acceptable_tol": 1e3 * tol, "ipopt.print_level": print_level, "print_time": False,
            "ipopt.sb": "yes", "ipopt.mu_strategy": "adaptive",
            # trial points past a Lyapunov-form constraint evaluate to NaN by design (IPOPT cuts the step)
            "show_eval_warnings": False, "ipopt.nlp_scaling_method": "gradient-based",
            # the parameters' multipliers are not used: no reverse sweep after the solve, and no
            # nlp_grad function to build (half of CasADi's 20 s on the robust design) and compile
            "calc_lam_p": False, "no_nlp_grad": True,
            **{f"ipopt.{k}": v for k, v in (ipopt or {}).items()}}
    solver, info = compiled_nlpsol(name, {"x": x, "p": p, "f": f, "g": ca.vertcat(*g_list)}, opts, compile=jit,
                                   hot=LOOP_FUNCTIONS | {"group_extremes"})
    t0 = time.perf_counter()
    sol = solver(x0=x0, p=pval, lbx=lbx, ubx=ubx, lbg=np.concatenate(lbg), ubg=np.concatenate(ubg))
    solve_s = time.perf_counter() - t0
    st = solver.stats()
    timings = {"compile_s": info["compile_s"], "solve_s": solve_s, "cache": info["cache"]}
    return np.array(sol["x"]).ravel(), st["return_status"], bool(st["success"]), int(st.get("iter_count", -1)), \
        timings


def shooting_settings(prob, block: int) -> dict:
    """The discretisation of a shooting problem, for a result's ``settings``.

    Parameters
    ----------
    prob : ShootingProblem
    block : int
        RK4 steps between constraint nodes.

    Returns
    -------
    dict
    """
    return {"integrator": "classical RK4, fixed step, single shooting", "step_s": prob.h,
            "constraint_node_interval_s": prob.h * block, "nodes": prob.n_nodes + 1, "t_end_s": prob.t_end}


def pid_result(tuned, setup, conds, objective, call: str, t_call: float, *, zn_reference: bool,
               extra_settings=None) -> OptimisationResult:
    """The :class:`OptimisationResult` of a :func:`.tuning.tune` run, with the design figures of the nominal run.

    Parameters
    ----------
    tuned : Tuned
    setup : GainSetup
    conds : tuple of Condition
    objective : str
    call : str
        The call, for the error message.
    t_call : float
        ``time.perf_counter()`` at the call's start [s].
    zn_reference : bool
        Report the start's objective as the ZN objective (the start was the Ziegler–Nichols gains).
    extra_settings : dict, optional
        Added to ``settings``.

    Returns
    -------
    OptimisationResult

    Raises
    ------
    OptimisationError
        IPOPT did not converge (``.best`` carries the result).
    """
    values = dict(zip(setup.names, (tuned.theta * setup.scale).tolist()))
    nominal = tuned.conditions[conds[0].name]
    J = tuned.objective if len(conds) > 1 else nominal["objective"]
    ref = {"start": tuned.objective_start}
    if len(conds) == 1:
        ref["passive"] = nominal["objective_passive"]
        if zn_reference:
            ref["zn"] = tuned.objective_start
    cons = {"stroke_limit_m": dict(setup.strokes), "command_limit": dict(setup.commands),
            "stability_margin_1_s": tuned.prob._p_val["margin"][0].item(),
            "constraint_min_scaled": tuned.constraint_min,
            "min_damping_ratio": min(v["min_damping_ratio"] for v in tuned.conditions.values()),
            "max_real_eigenvalue_1_s": max(v["max_real_eigenvalue_1_s"] for v in tuned.conditions.values())}
    first = next(c for c in conds if not c.stationary).name
    cons["peak_stroke_m"] = {k: tuned.conditions[first][f"peak_{k}"] for k in setup.strokes}
    cons["peak_raw_command"] = {k: tuned.conditions[first][f"peak_{k}"] for k in setup.commands}
    first_c = next(c for c in conds if not c.stationary)
    loop = design_figures(setup.model, first_c.apply(setup.base).replace(**values), first_c.runway,
                          t_end=tuned.prob.t_end) if tuned.success else {}
    res = OptimisationResult(values, J, ref, cons, tuned.status, tuned.success, tuned.iterations,
                             time.perf_counter() - t_call, objective,
                             start=dict(zip(setup.names, (setup.theta0 * setup.scale).tolist())), timings=tuned.timings,
                             settings={**shooting_settings(tuned.prob, tuned.prob.block), "model": setup.model.alias,
                                       **(extra_settings or {})},
                             conditions=tuned.conditions, loop=loop, units=setup.model.units)
    if not tuned.success:
        raise OptimisationError(f"IPOPT did not converge for {call}: status {tuned.status!r} after {tuned.iterations} "
                                f"iterations (best point {values}, objective {J:.6g})", status=tuned.status, best=res)
    return res
