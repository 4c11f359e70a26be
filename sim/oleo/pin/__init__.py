"""Metering-pin optimisation (docs/guide/drop.md, `optimise_damping()`, orifice part): minimise the peak strut
force of the drop test subject to a stroke limit, or the worst load factor of the landing cases, with a
smooth, bounded profile.

Decision variables: the net orifice area ``a_k = Ao − Ap(s_k)`` at the pin-table strokes of the
base gear (or, with ``knots=N``, at N strokes uniform over [0, s_max]; the table has any length
N ≥ 3), scaled by the baseline orifice Ao, plus the epigraph
variable F for the peak force, scaled by the baseline peak force F0.  The drop test (docs/theory/drop-test.md
initial state) is discretised by classical RK4 with a fixed step (default 0.5 ms over 0.4 s,
which covers the compression stroke; the optimum is re-checked by CVODES, and a compression
stroke that outlasts the horizon is an error) on the four mechanical states (the dissipation
meters do not feed back), by single shooting.  IPOPT gets exact first derivatives of every
constraint by CasADi's algorithmic differentiation through the whole shooting chain; the
Hessian is approximated by L-BFGS (the exact Hessian was measured to need more iterations and
4x the time).  The NLP is::

    min  F/F0 + w·Σ_k (Δ²a_k/Ao)²
    s.t. Fs(t_k)/F0 ≤ F,  s(t_k) ≤ stroke_limit·s_max    at every RK4 step k,
         lo ≤ a_k/Ao ≤ hi,  |a_{k+1} − 2 a_k + a_{k−1}| ≤ smoothness·Ao.

The curvature penalty w (default 0.1) regularises the min–max problem: without it the peak
force is flat in several directions (knots beyond the reached stroke, wiggles that trade force
between instants) and the profile wiggles; with it the optimum is a smooth, single-humped
profile whose peak force is within ~3 % of the unregularised one.

Speed: the NLP functions are compiled to C and cached on disk by content hash
(:mod:`sim.numerics.nlpsol_cache`); every number (gear parameters, sink speed, scales, weight, limits) is an
NLP parameter, so one library serves every case of a given horizon and step.  Cold (compile
included) the default case takes ~10–15 s on one core; warm ~5 s.

With ``cases`` (:mod:`sim.oleo.cases`) the NLP holds one RK4 chain per landing case and bounds
the peak tyre force over the case's weight (the load factor) instead, with each case's stroke
bound (the stroke margin at limit cases, no bottoming at reserve cases); ``sim/oleo/pin_nlp.py``.

The optimum is re-simulated with the CVODES :func:`~sim.oleo.drop.drop_test` (the figures
reported are those of that independent check, not of the RK4 discretisation).
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from ...errors import InputError, OptimisationError
from ...numerics.nlpsol_cache import compiled_nlpsol
from ..cases import CS25_CASES, CaseLimits, LandingCase, landing_cases
from ..drop import drop_test, oleo_model
from ..drop_result import DropResult
from .nlp import CHAIN_OUTPUTS, feasible_start, pin_knots, pin_nlp, rk4_drop  # noqa: F401  (re-exported)
from .options import MAX_KNOTS, PinGrid, PinSpec, SolverOptions  # noqa: F401  (re-exported)
from ...numerics.options import DEFAULT, given, option_objects

#: stroke bound of the NLP at a reserve case, fraction of s_max: "no bottoming" with a margin for the
#: RK4 discretisation (the CVODES check then requires max stroke <= s_max)
RESERVE_STROKE_BOUND = 0.995
#: IPOPT's iteration limit of the pin
PIN_MAX_ITER = 300
#: the single drop test's defaults: sink speed [m/s], stroke limit [fraction of s_max]
SINGLE_DROP = {"sink_speed": 3.05, "stroke_limit": 0.95}


@dataclass(frozen=True)
class PinOptimum:
    """Result of :func:`optimise_pin`.

    Attributes
    ----------
    params : ParameterGroup
        Optimised parameter set (Ao and the pin table).
    strokes : numpy.ndarray, shape (knots,)
        Table strokes [m].
    areas : numpy.ndarray, shape (knots,)
        Optimised net orifice areas [m²] at ``strokes``.
    baseline, optimised : DropResult
        CVODES drop tests of the base gear (constant orifice by default) and of the optimised
        profile.
    status : str
        IPOPT return status.
    iterations : int
        IPOPT iterations.
    wall_time_s : float
        Total time of the call [s] (compilation, IPOPT and both CVODES checks).
    nlp_peak_force : float
        Peak strut force of the RK4 discretisation at the optimum [N] (with ``cases``: of the first
        case).
    solve_time_s : float
        IPOPT wall time [s].
    settings : dict
        Horizon [s], step [s], curvature weight, smoothness bound, area bounds, stroke limit,
        and the compiled-library cache state (``"hit"``, ``"miss"`` or ``"off"``) and compile time [s].
    cases_before, cases_after : LandingCases or None
        With ``cases``: every landing case of the base gear and of the optimised pin.
    """

    params: object
    strokes: np.ndarray
    areas: np.ndarray
    baseline: DropResult
    optimised: DropResult
    status: str
    iterations: int
    wall_time_s: float
    nlp_peak_force: float
    solve_time_s: float = 0.0
    settings: dict = field(default_factory=dict)
    cases_before: object = None
    cases_after: object = None

    @property
    def relative_areas(self) -> np.ndarray:
        """Optimised net orifice areas relative to the baseline Ao [-], shape (knots,)."""
        return self.areas / self.baseline.params.Ao

    def summary(self) -> dict:
        """Baseline and optimised figures, the profile and solver data (JSON-ready)."""
        return {
            "baseline": self.baseline.figures(),
            "optimised": self.optimised.figures(),
            "profile_stroke_m": self.strokes.tolist(),
            "profile_orifice_area_m2": self.areas.tolist(),
            "pin_area_m2": list(self.params.pin_a),
            "orifice_area_without_pin_m2": self.params.Ao,
            "nlp_peak_strut_force_n": self.nlp_peak_force,
            "solver_status": self.status,
            "iterations": self.iterations,
            "solve_time_s": self.solve_time_s,
            "wall_time_s": self.wall_time_s,
            "settings": dict(self.settings),
            **({"cases_before": self.cases_before.to_dict(), "cases_after": self.cases_after.to_dict()}
               if self.cases_after is not None else {}),
        }

    def to_pandas(self, kind: str = "profile"):
        """A pandas table (the extra ``landing-gear[pandas]``; docs/guide/interop.md), ``attrs["units"]`` name → unit.

        ``kind``: ``"profile"`` one row per knot (index ``knot``): ``stroke_m``, ``orifice_area_m2``,
        ``relative_area`` (to the baseline Ao) and the pin's ``pin_area_m2``; ``"figures"`` the drop-test
        figures of the ``baseline`` and the ``optimised`` gear side by side, with their ``unit``.
        """
        from ...io import frames

        if frames.check_kind(kind, ("profile", "figures")) == "figures":
            base = frames.quantity_frame(self.baseline.figures())
            opt = frames.quantity_frame(self.optimised.figures())
            df = frames.pandas().DataFrame({"baseline": base["value"], "optimised": opt["value"]})
            df.attrs["units"] = {**opt.attrs["units"], **base.attrs["units"]}
            df["unit"] = [df.attrs["units"][k] for k in df.index]
            return df
        rows = [{"knot": k, "stroke_m": s, "orifice_area_m2": a, "relative_area": r, "pin_area_m2": p} for k, (s, a, r, p)
                in enumerate(zip(self.strokes.tolist(), self.areas.tolist(), self.relative_areas.tolist(), self.params.pin_a))]
        return frames.record_frame(rows, index="knot")


def optimise_pin(model="nonlinear", params=None, *, sink_speed: float | None = None,
                 stroke_limit: float | None = None, cases=None, landing_mass: float | None = None,
                 takeoff_mass: float | None = None, lift_ratio: float = 1.0, limits: CaseLimits | None = None,
                 area_bounds=DEFAULT, smoothness=DEFAULT, curvature_weight=DEFAULT, horizon=DEFAULT, step=DEFAULT,
                 max_iter=DEFAULT, knots: int | None = None, compile=DEFAULT, verbose=DEFAULT,
                 spec: PinSpec | None = None, grid: PinGrid | None = None, solver: SolverOptions | None = None,
                 **overrides) -> PinOptimum:
    """Metering-pin profile minimising the drop-test peak strut force, or the worst load factor of
    the landing cases, within the stroke limits.

    Parameters
    ----------
    model : str or Model
        An oleo-pneumatic quarter gear with a metering-pin table (default ``"nonlinear"``).
    params : ParameterGroup, optional
        Base gear (default the model's); its pin table strokes are the knot positions, its Ao the
        area scale, and its own orifice profile the baseline and the starting point.
    sink_speed : float, optional
        Single drop test: v0 [m/s], default 3.05 (not with ``cases``).
    stroke_limit : float, optional
        Single drop test: allowed max stroke as a fraction of s_max, default 0.95 (not with
        ``cases``, whose limits are ``limits``).
    cases : "cs25" or sequence of LandingCase, optional
        Optimise one pin for every case (:mod:`sim.oleo.cases`; ``"cs25"``: limit landing, limit
        take-off, reserve energy): minimise the worst load factor Ft,max/(m·g) over the cases,
        with the stroke margin ``limits.min_stroke_margin`` at the limit cases and no bottoming
        (max stroke ≤ 0.995 s_max in the NLP, ≤ s_max in the CVODES check) at reserve cases.
    landing_mass, takeoff_mass, lift_ratio, limits
        The case set's masses per gear [kg], lift ratio [-] and limits, as
        :func:`sim.oleo.cases.landing_cases` (only with ``cases``).
    area_bounds : (float, float)
        Bounds on the net orifice area relative to the baseline Ao (default 0.05 … 3).
    smoothness : float
        Bound on |second difference| of the net area between knots, relative to Ao (default 0.25).
    curvature_weight : float
        Weight w ≥ 0 of the curvature penalty Σ(Δ²a/Ao)² added to the normalised peak
        (default 0.1; 0 gives the pure min–max problem).
    horizon, step : float
        RK4 shooting horizon [s] (must cover the compression stroke; checked) and step [s]
        (default 0.4 s and 0.5 ms).
    max_iter : int
        IPOPT iteration limit (default 300).
    knots : int, optional
        Number N ≥ 3 of pin-table knots, uniform over [0, s_max]; the base gear's net orifice
        profile is interpolated onto them (the start).  Default: the base gear's own table.
    compile : bool
        Compile the NLP functions to C (cached on disk); False uses CasADi's virtual machine.
    verbose : bool
        Print IPOPT output.
    spec : PinSpec, optional
        ``sink_speed``, ``stroke_limit``, ``area_bounds``, ``smoothness``, ``curvature_weight``
        and ``knots`` as one object (:class:`~sim.oleo.pin.options.PinSpec`); the flat keywords
        are its other spelling (one or the other, not both).
    grid : PinGrid, optional
        ``horizon`` and ``step`` as one object (:class:`~sim.oleo.pin.options.PinGrid`).
    solver : SolverOptions, optional
        ``max_iter``, ``verbose`` and ``compile`` (its ``jit``) as one object, with IPOPT's
        ``tol`` (default 1e-8).
    **overrides : float
        Parameter overrides for the base gear.

    Returns
    -------
    PinOptimum
        With ``cases``, ``cases_before`` / ``cases_after`` hold every case of the base gear and
        of the optimum; ``baseline`` / ``optimised`` are then the first case.

    Raises
    ------
    InputError
        Bad limits, bounds, weights, horizon or step; single-case and case-set options mixed; an
        option object together with one of its flat keywords.
    OptimisationError
        IPOPT failed (status and best point attached), the CVODES check of the optimum violates
        a stroke limit, or a compression stroke outlasts the shooting horizon.
    """
    t_start = time.perf_counter()
    m = oleo_model(model)
    base = m.params(params, **overrides)
    spec, grid, solver = option_objects(
        ((PinSpec, spec, "spec"), (PinGrid, grid, "grid"), (SolverOptions, solver, "solver")),
        given(dict(sink_speed=sink_speed, stroke_limit=stroke_limit, area_bounds=area_bounds, smoothness=smoothness,
                   curvature_weight=curvature_weight, knots=knots, horizon=horizon, step=step, max_iter=max_iter,
                   compile=compile, verbose=verbose), unset_none=("sink_speed", "stroke_limit", "knots")),
        {"compile": "jit"})
    solver = solver.with_defaults(max_iter=PIN_MAX_ITER)
    if not hasattr(base, "pin_s"):
        raise InputError(f"model {m.alias!r} has no metering-pin table to optimise (pin_s, pin_a)")
    if cases is not None and (spec.sink_speed is not None or spec.stroke_limit is not None):
        raise InputError("give either cases (with limits) or sink_speed/stroke_limit (one drop test), not both")
    if cases is None and (landing_mass, takeoff_mass, limits) != (None, None, None):
        raise InputError("landing_mass, takeoff_mass and limits belong to cases=...; give cases too")
    m, base, a0 = _pin_base(m, base, spec)
    if cases is None:  # one drop test: minimise the peak strut force
        v0, limit = (SINGLE_DROP[k] if getattr(spec, k) is None else getattr(spec, k) for k in SINGLE_DROP)
        baseline = drop_test(m, base, sink_speed=v0)
        runs, quantity, before, case_set = [(base, v0, baseline.peak_strut_force, limit)], "strut_force", None, None
    else:              # the landing cases: minimise the worst load factor
        case_set = CS25_CASES if isinstance(cases, str) and cases == "cs25" else cases
        if isinstance(case_set, str) or not all(isinstance(c, LandingCase) for c in case_set):
            raise InputError(f"cases must be 'cs25' or a sequence of LandingCase, got {cases!r}")
        before = landing_cases(m, base, cases=case_set, landing_mass=landing_mass, takeoff_mass=takeoff_mass,
                               lift_ratio=lift_ratio, limits=limits)
        margin = before.limits.min_stroke_margin
        runs = [(base.replace(m1=r.mass, lam=r.lift_ratio), r.case.sink_speed, r.mass * base.g,
                 (1.0 - margin) if r.case.kind == "limit" else RESERVE_STROKE_BOUND) for r in before.results]
        baseline, quantity = before.results[0].drop, "tyre_force"
    areas, status, iterations, solve_time, info = _solve_pin(m, spec, grid, solver, runs, quantity, a0, base.Ao,
                                                             before, len(runs) if cases is not None else None)
    opt_params = base.with_orifice_profile(base.pin_strokes, areas)
    if cases is None:
        after = None
        checks = [(drop_test(m, opt_params, sink_speed=runs[0][1]), runs[0][3], "the optimised pin")]
    else:
        after = landing_cases(m, opt_params, cases=case_set, landing_mass=landing_mass, takeoff_mass=takeoff_mass,
                              lift_ratio=lift_ratio, limits=before.limits)
        checks = [(r.drop, 1.0 if r.case.kind == "reserve" else lim, f"case {r.case.name}")
                  for r, (*_, lim) in zip(after.results, runs)]
    _check_optimum(checks, base.s_max, grid.horizon, status, areas)
    fs_rk4 = np.array(rk4_drop(m, grid.step, grid.n_steps)(areas, m.parameter_vector(runs[0][0].replace(
        Ao=opt_params.Ao, pin_s=opt_params.pin_s, pin_a=opt_params.pin_a)), runs[0][1])[0]).ravel()
    settings = {"horizon_s": grid.horizon, "step_s": grid.step, "curvature_weight": spec.curvature_weight,
                "smoothness": spec.smoothness, "area_bounds": list(spec.area_bounds), "hessian": "limited-memory (L-BFGS)",
                "knots": pin_knots(m), "objective": "peak strut force" if cases is None else "worst load factor",
                "compiled": info["cache"] != "off", "library_cache": info["cache"],
                "compile_time_s": float(info["compile_s"]) if info["cache"] == "miss" else 0.0}
    if cases is None:
        settings.update(stroke_limit=float(runs[0][3]), sink_speed_m_s=float(runs[0][1]))
    return PinOptimum(opt_params, base.pin_strokes, areas, baseline, checks[0][0], status, iterations,
                      time.perf_counter() - t_start, float(fs_rk4.max()), solve_time, settings, before, after)


def _pin_base(m, base, spec: PinSpec):
    """The model fitted to the base gear (on ``spec.knots`` uniform knots if given) and its start a0 = area/Ao [-]."""
    if spec.knots is not None:
        strokes = np.linspace(0.0, base.s_max, spec.knots)
        base = base.with_orifice_profile(strokes, base.orifice_area(strokes))
    m = m.fit(base)
    knots = pin_knots(m)
    if knots < 3:
        raise InputError(f"the pin table needs >= 3 knots to optimise (its curvature is bounded), got {knots}")
    lo, hi = spec.area_bounds
    a0 = base.orifice_area(base.pin_strokes) / base.Ao
    if np.any(a0 < lo) or np.any(a0 > hi):
        raise InputError(f"the base orifice profile {a0.round(4).tolist()} (relative to Ao) is outside "
                         f"area_bounds {spec.area_bounds!r}")
    return m, base, a0


def _solve_pin(m, spec: PinSpec, grid: PinGrid, solver: SolverOptions, runs, quantity: str, a0, ao_ref: float, before,
               ncases):
    """Build (or load) the pin NLP, start it feasible and solve it: (areas [m²], status, iterations, solve s, cache info)."""
    knots, step, n_steps, (lo, hi) = pin_knots(m), grid.step, grid.n_steps, spec.area_bounds
    opts = {"ipopt.hessian_approximation": "limited-memory", "ipopt.tol": solver.tol, "ipopt.acceptable_tol": 1e-6,
            "ipopt.max_iter": solver.max_iter, "ipopt.print_level": 5 if solver.verbose else 0,
            "print_time": solver.verbose, "ipopt.sb": "yes", "calc_lam_p": False, "no_nlp_grad": True,
            # a trial step that exhausts a small gas volume (V0 − Aa·s ≤ 0) evaluates to NaN; IPOPT
            # cuts such steps back by itself, so its evaluation warnings are noise
            "show_eval_warnings": False}
    name = f"pin_{m.name}_{knots}k_{n_steps}" + ("" if ncases is None else f"_{ncases}cases")
    nlp = pin_nlp(m, step, n_steps, len(runs), quantity)
    solver_f, info = compiled_nlpsol(name, nlp, opts, compile=solver.jit, max_num_dir=1)
    if solver.verbose:
        print(f"optimise_pin: compiled NLP library {info['cache']} ({info['library']})")
    p_nlp = np.concatenate([*(np.r_[m.parameter_vector(prm), v, scale] for prm, v, scale, _ in runs),
                            [ao_ref, spec.curvature_weight]])
    n = n_steps
    lbg = np.concatenate([-np.inf * np.ones(2 * n * len(runs)), -spec.smoothness * np.ones(knots - 2)])
    ubg = np.concatenate([np.zeros(n * len(runs)), *(lim * np.ones(n) for *_, lim in runs),
                          spec.smoothness * np.ones(knots - 2)])
    lbx = np.concatenate([lo * np.ones(knots), [0.0]])
    ubx = np.concatenate([hi * np.ones(knots), [np.inf]])
    start = 1.0 if before is None else max(r.load_factor for r in before.results)  # the base gear's peak
    a_start, worst = feasible_start(m, step, n_steps, a0, ao_ref,
                                    [(m.parameter_vector(prm), v, prm.s_max, lim) for prm, v, _, lim in runs], lo)
    if worst > 1.0:
        raise OptimisationError(
            f"no pin can meet the stroke limit: even the smallest net orifice area allowed (area_bounds "
            f"{lo:g}·Ao) reaches {worst:.4g} times the stroke limit in the RK4 drop test; lower area_bounds[0] "
            f"or raise the stroke limit", status="infeasible", best=a_start * ao_ref)
    if not np.array_equal(a_start, a0):  # the base pin overruns a stroke bound: start from a smaller orifice (feasible_start)
        start = _peak(m, step, n_steps, a_start * ao_ref, runs, quantity)
        # a start inside the bounds: a small monotone barrier keeps IPOPT there (the default
        # barrier's pull on the n_steps epigraph rows otherwise drives the peak variable far up)
        solver_f, info = compiled_nlpsol(name, nlp, {**opts, "ipopt.mu_strategy": "monotone", "ipopt.mu_init": 1e-4},
                                         compile=solver.jit, max_num_dir=1)
    t0 = time.perf_counter()
    sol = solver_f(x0=np.concatenate([a_start, [start]]), p=p_nlp, lbx=lbx, ubx=ubx, lbg=lbg, ubg=ubg)
    solve_time = time.perf_counter() - t0
    stats = solver_f.stats()
    status = stats["return_status"]
    areas = np.array(sol["x"]).ravel()[:knots] * ao_ref
    if not stats["success"] and status not in ("Solved_To_Acceptable_Level",):
        raise OptimisationError(f"IPOPT did not converge: {status} after {stats['iter_count']} iterations",
                                status=status, best=areas)
    return areas, status, int(stats["iter_count"]), solve_time, info


def _check_optimum(checks, s_max: float, horizon: float, status: str, areas) -> None:
    """Refuse an optimum whose CVODES check overruns a stroke limit, or whose compression outlasts the horizon."""
    for r, lim, what in checks:
        if r.max_stroke > lim * s_max * (1 + 1e-3):
            raise OptimisationError(
                f"the CVODES check of {what} reaches a stroke of {r.max_stroke:.4f} m, above the limit "
                f"{lim * s_max:.4f} m", status=status, best=areas)
        t_comp = float(r.t[r.compression_end])
        if t_comp >= horizon:
            raise OptimisationError(
                f"the compression stroke of {what} ends at t = {t_comp:.3f} s, beyond the shooting horizon "
                f"{horizon:g} s; increase horizon", status=status, best=areas)


def _peak(m, step: float, n_steps: int, areas, runs, quantity: str) -> float:
    """The NLP's epigraph start: the largest peak of ``quantity`` over the drop tests divided by its scale [-]."""
    chain = rk4_drop(m, step, n_steps)
    which = CHAIN_OUTPUTS.index(quantity)
    return max(float(np.max(np.asarray(chain(areas, m.parameter_vector(prm), v)[which]))) / scale
               for prm, v, scale, _ in runs)
