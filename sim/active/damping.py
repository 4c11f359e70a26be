"""Passive damping optimisation: the strut c1 (and k1) of a small-motion model on a runway input.

Same single-shooting NLP as the PID tuning (:mod:`sim.active.optimise`); an oleo gear's
metering pin is :func:`sim.oleo.pin.optimise_pin`, to which :func:`optimise_damping` dispatches.
"""

from __future__ import annotations

import time

import casadi as ca
import numpy as np

from ..errors import InputError, OptimisationError
from ..core.model import Model, as_model
from ..runway import Bump, RunwayInput
from .aircraft_pid import aircraft_setup
from .options import DEFAULT, DesignSpec, SolverOptions, ShootingGrid, call_options
from .result import OptimisationResult, node_bounds, objective_variable, peak_epigraph, shooting_settings, solve_nlp
from .shooting import ShootingProblem

#: the damping's RK4 grid: 0.5 ms steps, constraint nodes every 4 steps (2 ms)
DAMPING_GRID = {"h": 0.5e-3, "block": 4}
#: IPOPT's iteration limit of the strut damping (the pin's is optimise_pin's own)
DAMPING_MAX_ITER = 100


def optimise_damping(model="passive", *, objective=DEFAULT, optimise_k1: bool = False,
                     runway: RunwayInput | None = None, t_end=DEFAULT, stroke_limit: float | None = None,
                     params=None, h=DEFAULT, max_iter: int | None = None, tol=DEFAULT, weight_displacement=DEFAULT,
                     block=DEFAULT, jit=DEFAULT, verbose=DEFAULT, decision=None, station=None,
                     spec: DesignSpec | None = None, grid: ShootingGrid | None = None, solver: SolverOptions | None = None,
                     **overrides):
    """Optimise the passive damping: strut c1 (and optionally k1), or the metering-pin profile.

    Parameters
    ----------
    model : str or Model
        ``"passive"`` (default): the linear quarter gear's c1 (optionally k1) for the objectives
        of :func:`sim.active.optimise.optimise_pid` on the runway.  A small-motion multi-gear
        aircraft (``"pitch"``, ``"full"``, ...): the strut damping of every gear (``c1_<g>``,
        and ``k1_<g>`` with ``optimise_k1``) on the runway reaching each gear with its delay,
        with |stroke_<g>| ≤ ``stroke_limit`` (a float for all gears or gear name → bound [m]).
        ``"nonlinear"`` (an oleo gear): the orifice / metering-pin profile minimising the
        drop-test peak strut force with stroke ≤ limit, by :func:`sim.oleo.pin.optimise_pin`,
        called with ``params``, ``verbose``, ``stroke_limit``, ``max_iter`` and ``**overrides``
        (its own options and parameter overrides); the runway arguments do not apply to it.
    objective : {"ise", "rms", "peak", "weighted"}
        Default ``"ise"``.
    optimise_k1 : bool
        Also optimise k1 (bounded to [0.1, 10] × its default; c1 likewise, else [0.01, 10] ×).
    stroke_limit : float, optional
        Strut: bound on |z1 − z2| [m] (default 0.15).  Pin: allowed max stroke as a fraction of
        s_max (default that of ``optimise_pin``, 0.95).
    max_iter : int, optional
        IPOPT iteration limit (default 100 for the strut, ``optimise_pin``'s own for the pin).
    runway : RunwayInput, optional
        Excitation (default ``Bump(height=0.10)``).
    t_end, h, tol, weight_displacement, block, jit, verbose
        As in :func:`sim.active.optimise.optimise_pid`; the strut's only (given for the pin, all but
        ``verbose`` are an InputError: the pin has its own grid and solver settings).
    params : ParameterGroup, optional
        Base parameters of ``model`` (default its defaults).
    decision : sequence of str, optional
        Aircraft: the parameters optimised (default every gear's ``c1_<g>``).
    station : str or (float, float), optional
        Aircraft: the objective's acceleration at this fuselage station (see
        :func:`station_signal`); default the CG heave acceleration z1''.
    spec, grid, solver : DesignSpec, ShootingGrid, SolverOptions, optional
        Strut: the settings as objects (:mod:`sim.active.options`; of the spec only
        ``objective``, ``stroke_limit`` and ``weight_displacement`` apply), of which ``objective``,
        ``stroke_limit``, ``weight_displacement``, ``t_end``, ``h``, ``block``, ``max_iter``,
        ``tol``, ``jit`` and ``verbose`` are the flat spelling (one or the other).  Pin: a
        :class:`~sim.oleo.pin.options.PinSpec`, :class:`~sim.oleo.pin.options.PinGrid` and
        ``SolverOptions``, passed on to :func:`~sim.oleo.pin.optimise_pin`.
    **overrides : float
        Parameter overrides of ``model``; for an oleo gear also the options of
        :func:`~sim.oleo.pin.optimise_pin` (``sink_speed``, ``horizon``, ``step`` ...).

    Returns
    -------
    OptimisationResult or sim.oleo.pin.PinOptimum
        Strut: ``values`` = {"c1": [N·s/m] (, "k1": [N/m])}, ``objective_reference["initial"]``
        the objective at the defaults.  Pin: the :class:`~sim.oleo.pin.PinOptimum` (baseline and
        optimised drop tests, efficiencies).

    Raises
    ------
    InputError
        A model of another kind, or an argument that does not apply to this model.
    OptimisationError
        If IPOPT does not converge.
    """
    m = as_model(model)
    if m.kind == "oleo":
        strut_only = {"t_end": t_end, "h": h, "tol": tol, "weight_displacement": weight_displacement, "block": block,
                      "jit": jit}
        given = sorted(k for k, v in strut_only.items() if v is not DEFAULT)
        if given:  # the pin optimisation has its own grid and solver settings: refuse, do not ignore
            raise InputError(f"model {m.alias!r}: {', '.join(given)} apply to the strut damping of small-motion models, "
                             "not to the metering pin; give the pin's own (sim.oleo.pin.options.PinGrid, "
                             "sim.numerics.options.SolverOptions, or optimise_pin's keywords)")
        return _pin(m, params, objective, optimise_k1, runway, stroke_limit, max_iter, verbose, spec, grid, solver,
                    overrides)
    spec, grid, solver = call_options(spec, grid, solver, dict(
        objective=objective, t_end=t_end, stroke_limit=DEFAULT if stroke_limit is None else stroke_limit, h=h,
        max_iter=DEFAULT if max_iter is None else max_iter, tol=tol, weight_displacement=weight_displacement,
        block=block, jit=jit, verbose=verbose))
    spec, grid = spec.with_defaults(objective="ise"), grid.with_defaults(**DAMPING_GRID)
    solver = solver.with_defaults(max_iter=DAMPING_MAX_ITER)
    t_call = time.perf_counter()
    m, base, names, runway, signal, limits = _strut_setup(m, params, runway, spec.stroke_limit, optimise_k1, decision,
                                                          station, overrides)
    scale = np.array([getattr(base, n) for n in names])
    objective = spec.objective
    prob = ShootingProblem(m, base, names, scale, runway, t_end=grid.t_end, h=grid.h, block=grid.block,
                           objective=objective, weight_displacement=spec.weight_displacement, signal=signal)
    strokes = {k: prob.output(f"stroke{k}").T for k in limits}
    peak = objective == "peak"
    evalf = prob.function(prob.cost() if not peak else ca.mmax(ca.fabs(prob.acc)),
                          *[ca.mmax(ca.fabs(r)) for r in strokes.values()], name="eval")
    th0 = np.ones(len(names))
    J0 = float(evalf(th0)[0])
    x0 = np.append(th0, J0)  # then the objective's variable: τ of the peak's epigraph, or J itself
    lbx = np.append(np.full(len(th0), 0.01 if not optimise_k1 else 0.1), 0.0 if peak else -np.inf)
    ubx = np.append(np.full(len(th0), 10.0), np.inf)
    rows = [node_bounds(row * prob.parameter(f"inv_stroke_limit{k}", 1.0 / limits[k]), -1.0, 1.0)
            for k, row in strokes.items()]
    g, lbg, ubg = ([r[i] for r in rows] for i in range(3))
    f, g_f, lb_f, ub_f = peak_epigraph(prob.acc) if peak else objective_variable(prob.cost(), J0, prob.parameter)
    xvar, g, lbg, ubg = ca.vertcat(prob.theta, f), g + g_f, lbg + lb_f, ubg + ub_f
    setup_s = time.perf_counter() - t_call
    x, status, ok, iters, timings = solve_nlp(f"damping_{m.name}_{objective}", xvar, f, *prob.parameters(), g, lbg,
                                              ubg, x0, lbx, ubx, max_iter=solver.max_iter, tol=solver.tol,
                                              print_level=5 if solver.verbose else 0, jit=solver.jit)
    t_eval = time.perf_counter()
    th = np.clip(x[:len(names)], lbx[:len(names)], ubx[:len(names)])  # IPOPT may end 1e-10 outside its bounds
    J, *smax = (float(v) for v in evalf(th))
    values = dict(zip(names, (th * scale).tolist()))
    ref = {"initial": float(evalf(th0)[0])}
    timings.update(setup_s=setup_s, evaluate_s=time.perf_counter() - t_eval)
    res = _damping_result(m, prob, grid.block, limits, smax, signal, values, J, ref, status, ok, iters, t_call,
                          objective, names, scale, timings)
    if not ok:
        raise OptimisationError(f"IPOPT did not converge for optimise_damping({m.alias!r}, objective={objective!r}): status "
                                f"{status!r} after {iters} iterations (best point {values}, objective {J:.6g})",
                                status=status, best=res)
    return res


def _pin(m: Model, params, objective, optimise_k1, runway, stroke_limit, max_iter, verbose, spec, grid, solver,
         overrides):
    """An oleo gear's damping: :func:`sim.oleo.pin.optimise_pin` with the arguments that apply to it."""
    if objective not in (DEFAULT, "ise") or optimise_k1 or runway is not None:
        shown = "ise" if objective is DEFAULT else objective
        raise InputError(f"model {m.alias!r}: the pin optimisation minimises the drop-test peak strut force; "
                         f"objective={shown!r} / optimise_k1={optimise_k1!r} / runway apply to small-motion "
                         "models only")
    from ..oleo.pin import optimise_pin
    from ..oleo.pin.options import PinGrid, PinSpec

    for name, obj, cls in (("spec", spec, PinSpec), ("grid", grid, PinGrid)):
        if obj is not None and not isinstance(obj, cls):
            raise InputError(f"model {m.alias!r}: {name} must be a sim.oleo.pin.options.{cls.__name__} (the metering "
                             f"pin's), got {type(obj).__name__}")
    given = {k: v for k, v in (("stroke_limit", stroke_limit), ("max_iter", max_iter)) if v is not None}
    given.update({k: v for k, v in (("spec", spec), ("grid", grid), ("solver", solver)) if v is not None})
    if solver is None or verbose is not DEFAULT:
        given["verbose"] = False if verbose is DEFAULT else verbose
    return optimise_pin(m, params, **given, **overrides)


def _strut_setup(m: Model, params, runway, stroke_limit, optimise_k1, decision, station, overrides) -> tuple:
    """(Model, base parameters, decision names, runway(s), objective signal, stroke output suffix → bound [m])."""
    if m.kind == "quarter":
        if decision is not None or station is not None:
            raise InputError("decision= and station= apply to aircraft models (model='pitch', ...)")
        if not {"c1", "k1"} <= set(m.parameter_names) or "pid" in m.traits:
            raise InputError(f"model {m.alias!r} has no passive strut c1, k1 to optimise; use 'passive'")
        base = m.params(params, **overrides)
        names = ("c1", "k1") if optimise_k1 else ("c1",)
        runway = Bump(height=0.10) if runway is None else runway
        return m, base, names, runway, None, {"": stroke_limit}
    m, base, runway, signal = aircraft_setup(m, params, runway, station, overrides)
    gears = type(base).gear_names()
    names = tuple(decision) if decision is not None else \
        tuple(f"c1_{g}" for g in gears) + (tuple(f"k1_{g}" for g in gears) if optimise_k1 else ())
    unknown = [n for n in names if n not in m.parameter_names]
    if unknown:
        raise InputError(f"decision parameter(s) {unknown} not in model {m.alias!r}")
    limits = {f"_{g}": v for g, v in (stroke_limit.items() if hasattr(stroke_limit, "items")
                                      else ((g, stroke_limit) for g in gears))}
    return m, base, names, runway, signal, limits


def _damping_result(m, prob, block, limits, smax, signal, values, J, ref, status, ok, iters, t_call, objective, names,
                    scale, timings) -> OptimisationResult:
    """The damping's :class:`OptimisationResult`: the peak strokes against their limits and the settings."""
    if m.kind == "quarter":
        cons = {"peak_stroke_m": smax[0], "stroke_limit_m": limits[""]}
        settings = shooting_settings(prob, block)
    else:
        cons = {"peak_stroke_m": {k[1:]: v for k, v in zip(limits, smax)},
                "stroke_limit_m": {k[1:]: v for k, v in limits.items()}}
        settings = {**shooting_settings(prob, block), "model": m.alias, "signal": signal}
    return OptimisationResult(values, J, ref, cons, status, ok, iters, time.perf_counter() - t_call, objective,
                              start=dict(zip(names, scale.tolist())), timings=timings, settings=settings, units=m.units)
