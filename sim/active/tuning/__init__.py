"""The gain-tuning NLP shared by the quarter gear and the aircraft (docs/guide/active.md).

Decision variables: the gains θ = K / K_ref within their bounds (default ≥ 0; :class:`GainSetup`), the damping floor ζv of the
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

from ...errors import InputError, OptimisationError
from ..conditions import Condition
from ..options import DEFAULT, PID_OBJECTIVES, ROBUST, DesignSpec, SolverOptions, ShootingGrid, call_options, check_settle_window
from ..stability import damping_ratios
from .nlp import NLP, add_constraints, add_objective, solve_and_evaluate
from .problems import START_INSIDE  # noqa: F401  (re-exported)
from .problems import condition_problems, passive_objectives, start_checks, start_runs, state_matrix

#: tolerance of the post-check of the damping floor [-] and the decay margin [1/s] (an active constraint
#: ends on its bound within IPOPT's constraint tolerance)
ZETA_TOL, SIGMA_TOL = 1e-6, 1e-6
#: tune's defaults of the settings a model kind decides (the quarter gear's design, the aircraft's grid)
TUNE_DESIGN = {"damping_floor": 0.25, "settle_window": 2.0}
TUNE_GRID = {"h": 0.5e-3, "block": 4}
TUNE_MAX_ITER = 100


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
    lower, upper : numpy.ndarray, shape (nθ,), or None
        Bounds on θ; None: θ ≥ 0 (gains of the sign of their scale).
    basis : numpy.ndarray, shape (nx, r), or None
        The loop without its structural zero modes (:func:`~sim.active.structure.marginal_basis`),
        in which the stability, damping and stationary objectives are taken; None: the whole loop.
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
    lower: np.ndarray | None = None
    upper: np.ndarray | None = None
    basis: np.ndarray | None = None

    def bounds(self) -> tuple[np.ndarray, np.ndarray]:
        """(lower, upper) bounds on θ, shape (nθ,) each."""
        n = len(self.names)
        lo = np.zeros(n) if self.lower is None else np.asarray(self.lower, float)
        hi = np.full(n, np.inf) if self.upper is None else np.asarray(self.upper, float)
        return lo, hi


@dataclass
class Tuned:
    """Outcome of :func:`tune`: the gains, IPOPT's report and every condition's figures.

    Attributes
    ----------
    theta : numpy.ndarray, shape (nθ,)
        Optimum (within the setup's bounds).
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


def tune(setup: GainSetup, conditions, *, spec: DesignSpec | None = None, grid: ShootingGrid | None = None,
         solver: SolverOptions | None = None, objective=DEFAULT, robust=DEFAULT, margin=DEFAULT, damping_floor=DEFAULT,
         roughness=DEFAULT, speed=None, settle_window=DEFAULT, t_end=DEFAULT, h=DEFAULT, block=DEFAULT,
         weight_displacement=DEFAULT, max_iter=DEFAULT, tol=DEFAULT, jit=DEFAULT, verbose=DEFAULT, ipopt=None,
         label=None, objective_as_variable=True) -> Tuned:
    """Build and solve the gain-tuning NLP (see the module docstring).

    Parameters
    ----------
    setup : GainSetup
        What is tuned; its ``strokes`` and ``commands`` are the limits (``spec.stroke_limit`` and
        ``spec.command_headroom`` are not read here).
    conditions : sequence of Condition
        One condition (plain tuning) or several (robust).
    spec : DesignSpec, optional
        ``objective`` (required, here or flat), ``robust``, ``stability_margin`` (flat: ``margin``),
        ``damping_floor`` (default 0.25), ``roughness``, ``speed``, ``settle_window`` (default 2 s),
        ``weight_displacement`` as one object (:class:`~.options.DesignSpec`).
    grid : ShootingGrid, optional
        ``t_end`` (default 10 s), ``h`` (default 0.5 ms), ``block`` (default 4) as one object.
    solver : SolverOptions, optional
        ``max_iter`` (default 100), ``tol``, ``jit``, ``verbose`` as one object.
    objective : str
        A :data:`~.shooting.OBJECTIVES` name, ``"h2"`` or ``"damping"``.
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
        Bad settings (or an option object with one of its flat keywords), a start outside the
        decay margin, an ``"h2"`` objective on a model with more than one ground input.
    OptimisationError
        IPOPT ended outside the decay margin or the damping floor (checked with NumPy eigenvalues).
    """
    spec, grid, solver = call_options(spec, grid, solver, dict(
        objective=objective, robust=robust, margin=margin, damping_floor=damping_floor, roughness=roughness,
        speed=speed, settle_window=settle_window, t_end=t_end, h=h, block=block,
        weight_displacement=weight_displacement, max_iter=max_iter, tol=tol, jit=jit, verbose=verbose),
        fields={"margin": "stability_margin"})
    spec, grid = spec.with_defaults(**TUNE_DESIGN), grid.with_defaults(**TUNE_GRID)
    solver = solver.with_defaults(max_iter=TUNE_MAX_ITER)
    if spec.objective is DEFAULT:
        raise InputError(f"tune needs an objective (objective= or spec=DesignSpec(objective=...)), one of "
                         f"{', '.join(PID_OBJECTIVES)}; got none")
    objective, margin, damping_floor = spec.objective, spec.stability_margin, spec.damping_floor
    check_tuning(objective, spec.robust, conditions, damping_floor)
    check_settle_window(spec, grid)
    if label is None:
        label = f"pid_{setup.model.name}_{objective}" + (f"_{spec.robust}{len(conditions)}" if len(conditions) > 1 else "")
    t_call = time.perf_counter()
    th0, n_th = np.asarray(setup.theta0, float), len(setup.names)
    theta = ca.MX.sym("theta", n_th)
    params = {c.name: c.apply(setup.base) for c in conditions}
    A0, zv0 = start_checks(setup, params, margin, damping_floor)
    zv = ca.MX.sym("zeta_floor") if zv0 is not None else None
    probs, costs, spools = condition_problems(setup, conditions, params, theta, spec, grid)
    # the runs at the start (objectives; body displacements for the settling bands) and with zero
    # gains (the passive objectives), side by side on two threads
    J_start, J_zero, z_start, banded = start_runs(probs, conditions, costs, theta, th0, objective, spec.settle_window)
    nlp = NLP()
    peaks, stab = add_constraints(nlp, setup, conditions, probs, banded, z_start, A0, zv, zv0, margin,
                                  spec.settle_window)
    shared = next(p for p, c in zip(probs, conditions) if not c.stationary).parameter
    for name, s_xv in spools.items():  # the spool budget: stationary σ(xv) ≤ rms_spool
        nlp.rows(s_xv * shared(f"inv_rms_spool_{name}", 1.0 / spec.rms_spool), np.full(1, -np.inf), np.ones(1))
        peaks[(name, "rms_spool")] = s_xv
    nominal = next(p for p, c in zip(probs, conditions) if not c.stationary)
    zmin = nominal.parameter("damping_floor", 0.0 if damping_floor is None else damping_floor)
    lo, hi = setup.bounds()
    nlp.variable(theta, list(th0), list(lo), list(hi))
    if zv is not None:
        nlp.rows(zv - zmin, np.zeros(1), np.full(1, np.inf))
        nlp.variable(zv, zv0, 0.0, 0.99)
    J_passive = passive_objectives(J_zero, conditions, setup, params, spec.roughness, spec.speed)
    f, f_start, f_report = add_objective(nlp, conditions, costs, nominal, spec, J_start, J_passive, zv, zv0,
                                         objective_as_variable)
    setup_s = time.perf_counter() - t_call
    th, (status, ok, iters, timings), t_eval, (J_opt, cmin, J_th, pk) = solve_and_evaluate(
        label, nlp, probs, f, f_report, solver, ipopt, (lo, hi), stab, costs, peaks)
    per = _condition_figures(setup, conditions, params, th, J_th, J_start, J_passive, pk)
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    tuned = Tuned(th, status, ok, iters, timings, per, J_opt, f_start, cmin, nominal)
    if ok:
        _post_check(tuned, margin, damping_floor)
    return tuned


def _condition_figures(setup, conditions, params, th, J_th, J_start, J_passive, pk) -> dict:
    """Condition name → its objective (optimum, start, passive), peaks, least ζ and largest Re λ at the optimum."""
    per = {}
    for i, c in enumerate(conditions):
        A = state_matrix(setup.model, params[c.name], setup, th)
        lam = np.linalg.eigvals(A)
        per[c.name] = {"objective": float(J_th[i]), "objective_start": float(J_start[i]),
                       "objective_passive": float(J_passive[i]),
                       **{("stationary_rms_spool_m" if out == "rms_spool" else f"peak_{out}"): v
                          for (cn, out), v in pk.items() if cn == c.name},
                       "min_damping_ratio": float(damping_ratios(A).min()),
                       "max_real_eigenvalue_1_s": float(lam.real.max())}
    return per


def _post_check(tuned: Tuned, margin: float, damping_floor) -> None:
    """Refuse a converged point outside the decay margin or below the damping floor (NumPy eigenvalues)."""
    for k, v in tuned.conditions.items():
        if v["max_real_eigenvalue_1_s"] > -margin + SIGMA_TOL:
            raise OptimisationError(f"IPOPT ended outside the decay margin in condition {k!r}: max Re(eigenvalue) "
                                    f"{v['max_real_eigenvalue_1_s']:.6g} 1/s > {-margin:g} 1/s", status=tuned.status,
                                    best=tuned)
        if damping_floor is not None and v["min_damping_ratio"] < damping_floor - ZETA_TOL:
            raise OptimisationError(f"IPOPT ended below the damping floor in condition {k!r}: least closed-loop "
                                    f"damping ratio {v['min_damping_ratio']:.6g} < {damping_floor:g}",
                                    status=tuned.status, best=tuned)
