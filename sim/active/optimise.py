"""Gain and damping optimisation with IPOPT and exact derivatives (docs/guide/active.md).

The simulation is the RK4 single-shooting graph of :class:`~.shooting.ShootingProblem`; CasADi's
algorithmic differentiation of it gives the exact constraint Jacobian (forward mode), and the
objective's exact gradient with it (the objective is a variable bound to J(θ),
:func:`.result.objective_variable`); IPOPT uses them with a limited-memory Hessian.  The NLP
functions are compiled to C once and cached on disk (:mod:`sim.numerics.nlpsol_cache`).

Decision variables are the gains divided by their scales (θ = K / scale, ≥ 0 unless signed gains
are asked for; :mod:`.gains`: by default the gain that gives a full command at its signal's RMS in
the passive run on the design runway), starting from given gains, the Ziegler–Nichols gains where
the loop has an ultimate gain, or a stabilising start found on rays of the scales.  Several signals
(``feedback="body_velocity,stroke"``): the PID on the first, a static gain on each further one.
The stability and damping constraints and the stationary objective are those of the loop without
its structural zero modes (:mod:`.structure`: an unused integral state, or the invariant of an
integral of a rate signal).  Constraints, each a real inequality in the NLP (the node-wise ones grouped by
:func:`.result.node_bounds`, the same feasible set):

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

import dataclasses
import time


from ..errors import InputError
from ..core.model import as_model
from ..runway import Bump, RunwayInput
from .aircraft_pid import optimise_aircraft_pid
from .gains import gain_setup, parse_feedback, selection, selection_weights
from .options import DEFAULT, DesignSpec, GainSpec, SolverOptions, ShootingGrid, call_options, check_settle_window
from .options import OBJECTIVE_UNITS, PID_OBJECTIVES  # noqa: F401  (re-exported: the command line lists them)
from .result import OptimisationResult, condition_set, pid_result
from .tuning import check_tuning, tune
from .ziegler_nichols import pid_model

#: the quarter gear's gains
GAINS = ("Kp", "Ki", "Kd")
#: the quarter gear's design defaults (an aircraft's are those of :func:`optimise_aircraft_pid`)
QUARTER_DESIGN = {"objective": "wk", "damping_floor": 0.25, "settle_window": 2.0, "command_headroom": 2.0}
#: the quarter gear's RK4 grid: 1 ms steps, constraint nodes every 2 steps (2 ms).  The spool's
#: saturation makes the run's error in h irregular rather than O(h⁴): at the default optimum the Wk
#: objective at h = 2, 1, 0.5, 0.25 ms differs from its value at 0.125 ms by 5.1e-5, 1.0e-5, 2.1e-5
#: and 0.8e-5 (relative), so 1 ms is as accurate as 0.5 ms at half the cost (h·|λ|max = 0.5 for the
#: 2 ms derivative filter, well inside RK4's stability limit of 2.79)
QUARTER_GRID = {"h": 1e-3, "block": 2}
#: IPOPT's iteration limit of optimise_pid (also for an aircraft model: optimise_aircraft_pid's own is 200)
QUARTER_MAX_ITER = 100
#: IPOPT's "acceptable level" for the quarter tuning: where the Lyapunov-form constraints are active,
#: trial steps past them evaluate to NaN and IPOPT's line search cuts its steps, so the dual
#: infeasibility can stall at 1e-3..1e-2 with the objective stationary (the H2 tuning: 0.7033562
#: ± 3e-7 over 20 iterations); stop when the objective changes < 1e-6 (relative) over 10
#: iterations with the constraints met to 1e-6 of their limits
QUARTER_ACCEPTABLE = {"acceptable_tol": 1e-2, "acceptable_dual_inf_tol": 1e-1, "acceptable_iter": 10,
                      "acceptable_constr_viol_tol": 1e-6, "acceptable_compl_inf_tol": 1e-3,
                      "acceptable_obj_change_tol": 1e-6}


def optimise_pid(model="active", feedback: str = "body_displacement", *, objective: str | None = None,
                 runway: RunwayInput | None = None, t_end=DEFAULT, stroke_limit=DEFAULT, params=None, start=None,
                 h=DEFAULT, max_iter=DEFAULT, tol=DEFAULT, weight_displacement=DEFAULT, stability_margin=DEFAULT,
                 damping_floor=DEFAULT, roughness=DEFAULT, speed: float | None = None, settle_window=DEFAULT,
                 command_headroom: float | None = None, conditions=None, robust=DEFAULT, block=DEFAULT, jit=DEFAULT,
                 verbose=DEFAULT, station=None, spec: DesignSpec | None = None, grid: ShootingGrid | None = None,
                 solver: SolverOptions | None = None, gains: GainSpec | None = None, rms_spool: float | None = None,
                 **overrides) -> OptimisationResult:
    """Optimise the gains of a PID (and static-gain) controller with IPOPT and exact derivatives (docs/guide/active.md).

    With ``model`` a multi-gear aircraft whose gears carry PID controllers (e.g.
    ``"pitch_active"``), the gains of every controlled gear (``Kp_<g>``, ``Ki_<g>``, ``Kd_<g>``)
    are tuned together on the bump reaching each gear with its delay: stroke ≤ limit and
    |raw command| ≤ its limit at every gear, decay margin and damping floor of the whole
    linearised loop (Lyapunov forms); see :func:`optimise_aircraft_pid`.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a PID block (default ``"active"``, the servo-hydraulic jack;
        ``"active_force_pid"``), or an aircraft with PID gears.
    feedback : str or sequence of str
        Measured signal(s), default ``"body_displacement"``: one signal (the PID's), or several,
        ``"body_velocity,stroke"``, the PID on the first and a static gain ``Ks_<key>`` on each
        further one (a model with sensors: body_acceleration, body_velocity, body_displacement,
        stroke, stroke_velocity, jack_displacement).
    objective : {"wk", "ise", "rms", "peak", "weighted", "settling", "h2", "damping"}
        Default ``"wk"`` for the quarter gear: the RMS of the ISO 2631-1 Wk-weighted body
        acceleration over the run [m/s²].  See the module docstring.  For an aircraft model,
        ``objective``, ``damping_floor``, ``settle_window`` and ``command_headroom`` left at
        their defaults take :func:`optimise_aircraft_pid`'s (the seed's tuning).
    runway : RunwayInput, optional
        Excitation (default ``Bump(height=0.10)``: the 1-cosine bump, 44 m at 55 m/s from 0.5 s).
    t_end : float
        Run length [s]. Default 10.
    stroke_limit : float
        Bound on |z1 − z2| [m]. Default 0.15 (the passive peak on this bump is 0.074 m).
    params : ParameterGroup, optional
        Base parameters of ``model``.
    start : dict, optional
        Starting gains (the flat spelling of ``GainSpec(start=...)``; default: the Ziegler–Nichols
        gains where the loop has an ultimate gain, else a stabilising start found on rays of the
        scales; for a robust tuning the nominal optimum, found first).  The result's
        ``settings["start"]`` says which.
    h : float
        RK4 step [s]. Default 1 ms for the quarter gear (:data:`QUARTER_GRID`), 0.5 ms for an
        aircraft.
    max_iter, tol
        IPOPT's iteration limit (default 100, also for an aircraft) and tolerance (default 1e-8).
    weight_displacement : float
        ``w_d`` of the weighted objective (default 1).
    stability_margin : float
        σ [1/s]: the linearised loop's eigenvalues must have Re ≤ −σ (Routh–Hurwitz on A + σI).
        Default 0.1 (time constant ≤ 10 s, the run length: without a margin the optimiser
        drives a slow integrator mode to the stability boundary, where a 10 s run cannot see it).
    damping_floor : float or None
        ζmin [-]: every eigenvalue of the linearised loop must have damping ratio ζ ≥ ζmin
        (a conic sector of the left half-plane, :func:`.stability.sector_margin`).  Default 0.25;
        None: no floor (the decay margin alone, as before version 0.2).
    roughness, speed
        ISO 8608 class (default ``"C"``) and ground speed [m/s] (default the runway's) of the
        ``"h2"`` objective: the stationary RMS of the Wk-weighted body acceleration of the
        linearised loop on that random runway.
    rms_spool : float, optional
        Spool budget [m] of the ``"h2"`` objective: its loop's stationary RMS spool position ≤ it
        (x_v,max / 3: the budget of :func:`sim.active.bound.h2_bound`).  Default: no budget.
    settle_window : float or None
        Terminal band [s] (default 2): over the last ``settle_window`` seconds of the run, |z1|
        within 2 % of its peak (the settling criterion of the metrics), so the response has
        settled before them; None: no band (see :func:`.tuning.tune`).
    command_headroom : float
        Bound on the unsaturated PID command relative to the valve's travel, ≥ 1 (default 2):
        |u_raw| ≤ headroom · xv_max at every node.  The spool itself never leaves ±xv_max (the
        model saturates it; the anti-windup clamps the integral), so above 1 the valve may
        saturate at the bump's peak.  At 1 (never saturate) the servo jack cannot give ζ ≥ 0.25
        and a response settled within the 10 s run together (largest reachable ζ 0.226).
    conditions : sequence of Condition or "default", optional
        Robust tuning: one set of gains for every condition (:class:`~.conditions.Condition`:
        runway, parameter changes, or a stationary random runway); ``"default"`` is
        :func:`~.conditions.robust_conditions` around ``runway``.  Every constraint holds in
        every condition; the objective combines each condition's objective divided by its value
        at the start.
    robust : {"worst", "mean"}
        Combination over ``conditions``: the worst ratio (epigraph, default) or the mean.
    block : int
        RK4 steps between constraint nodes (default nodes every 2 ms: 2 steps for the quarter
        gear, 4 for an aircraft).
    jit : bool
        Compile the NLP functions to C (cached on disk by content hash) when a compiler exists.
    verbose : bool
        Print the IPOPT log.
    station : str or (float, float), optional
        Aircraft only: the objective's acceleration at this fuselage station (name, or (x, y) [m]);
        default the CG heave acceleration z1''.
    spec : DesignSpec, optional
        The design settings as one object (:class:`~.options.DesignSpec`): ``objective``,
        ``stroke_limit``, ``stability_margin``, ``damping_floor``, ``settle_window``,
        ``command_headroom``, ``weight_displacement``, ``robust``, ``roughness``, ``speed`` and
        ``rms_spool`` are its flat spelling, which fills it (one or the other, not both).
    grid : ShootingGrid, optional
        ``t_end``, ``h`` and ``block`` as one object (:class:`~.options.ShootingGrid`).
    solver : SolverOptions, optional
        ``max_iter``, ``tol``, ``verbose`` and ``jit`` as one object (:class:`~sim.numerics.options.SolverOptions`).
    gains : GainSpec, optional
        The tuned gains, their scales, start, bounds and sign (:class:`~.options.GainSpec`; quarter
        gear only).
    **overrides : float
        Parameter overrides of ``model`` (unknown names raise UnknownParameterError).

    Returns
    -------
    OptimisationResult
        With ``conditions`` (each condition's objective at the start, the optimum and zero
        gains; peaks; least damping ratio) and ``constraints`` of the nominal condition.

    Raises
    ------
    InputError
        A setting out of its range (before any work), or an option object together with one of
        its flat keywords (``spec=`` and ``damping_floor=``).
    OptimisationError
        IPOPT did not converge, or ended outside the decay margin or below the damping floor
        (checked with NumPy eigenvalues; ``.best`` carries the last point).
    NoUltimateGainError
        Ziegler–Nichols scales or start asked for a signal without an ultimate gain.

    Examples
    --------
    >>> spec = DesignSpec(objective="ise", damping_floor=None, settle_window=None, command_headroom=1.0)
    >>> r = optimise_pid("active", spec=spec, solver=SolverOptions(max_iter=50))  # doctest: +SKIP
    """
    m = as_model(model)
    spec, grid, solver = call_options(spec, grid, solver, dict(
        objective=objective, t_end=t_end, stroke_limit=stroke_limit, h=h, max_iter=max_iter, tol=tol,
        weight_displacement=weight_displacement, stability_margin=stability_margin, damping_floor=damping_floor,
        roughness=roughness, speed=speed, rms_spool=rms_spool, settle_window=settle_window,
        command_headroom=command_headroom,
        robust=robust, block=block, jit=jit, verbose=verbose))
    solver = solver.with_defaults(max_iter=QUARTER_MAX_ITER)
    runway = Bump(height=0.10) if runway is None else runway
    if m.kind == "aircraft":
        if gains is not None:
            raise InputError("gains=GainSpec(...) applies to the quarter gear; an aircraft's gains are Kp_<g>, Ki_<g>, "
                             "Kd_<g> of every PID gear (see optimise_aircraft_pid)")
        return optimise_aircraft_pid(m, feedback, runway=runway, params=params, start=start, conditions=conditions,
                                     station=station, spec=spec, grid=grid, solver=solver, **overrides)
    spec, grid = spec.with_defaults(**QUARTER_DESIGN), grid.with_defaults(**QUARTER_GRID)
    check_settle_window(spec, grid)
    if station is not None:
        raise InputError("station= applies to aircraft models (model='pitch_active', ...), not the quarter gear")
    if not isinstance(runway, RunwayInput):
        raise InputError(f"runway must be a RunwayInput (e.g. Bump(height=0.10)), got {type(runway).__name__}")
    t_call = time.perf_counter()
    m = pid_model(m)
    gspec = _gain_spec(gains, start)
    primary, _ = parse_feedback(m, feedback)
    base = m.params(params, **overrides)
    if params is None and not any(k in selection_weights(m) for k in overrides):
        base = base.replace(**selection(m, primary))
    base = base.replace(require_stable=0.0)  # intermediate gains are checked by the NLP's constraints
    conds = condition_set(conditions, runway)
    check_tuning(spec.objective, spec.robust, conds, spec.damping_floor)
    if gspec.start == "auto" and len(conds) > 1:  # robust: from the nominal optimum (feasible on the nominal run)
        nominal = optimise_pid(m, feedback, runway=runway, params=base, spec=spec, grid=grid, solver=solver,
                               gains=gspec)
        gspec = dataclasses.replace(gspec, start=nominal.values)
    setup, how, zn = gain_setup(m, base, feedback, gspec, spec, runway, grid.t_end)
    tuned = tune(setup, conds, spec=spec, grid=grid, solver=solver, ipopt=QUARTER_ACCEPTABLE)
    label = feedback if isinstance(feedback, str) else ",".join(feedback)
    return pid_result(tuned, setup, conds, spec.objective,
                      f"optimise_pid({m.alias!r}, {label!r}, objective={spec.objective!r})", t_call,
                      zn_reference=how == "ziegler_nichols",
                      extra_settings={"feedback": label, "runway": runway.label(), "gains": list(setup.names),
                                      "scales": dict(zip(setup.names, setup.scale.tolist())),
                                      "scale_rule": gspec.scales if isinstance(gspec.scales, str) else "given",
                                      "start": how, "signed": gspec.signed,
                                      "structural_modes_removed": 0 if setup.basis is None else
                                      int(setup.basis.shape[0] - setup.basis.shape[1]),
                                      **({"zn_gains": zn} if zn is not None else {})})


def _gain_spec(gains, start) -> GainSpec:
    """The call's :class:`~.options.GainSpec` from ``gains=`` and the flat ``start=`` (one or the other)."""
    if gains is not None and not isinstance(gains, GainSpec):
        raise InputError(f"gains must be a GainSpec, got {type(gains).__name__}")
    if start is not None and gains is not None:
        raise InputError("start= and gains=GainSpec(...) together: give the start as GainSpec(start=...)")
    return gains if gains is not None else GainSpec() if start is None else GainSpec(start=start)
