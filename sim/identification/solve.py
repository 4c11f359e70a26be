"""The steps of a fit after its set-up: IPOPT with the noise-level iteration, then uncertainty and advice.

:func:`run_fit` is the second half of :func:`sim.identification.fit.identify`: solve the weighted
least-squares NLP (:mod:`sim.identification.nlp`), re-estimate the noise levels and solve again until
they settle, check the chain's discretisation error against the noise (:func:`step_error`) and
fit again at half the step while it is too large, evaluate every channel and its sensitivity at
the estimate, and derive the covariance and identifiability (:mod:`sim.identification.uncertainty`),
the warnings and the advice.
"""

from __future__ import annotations

import time
import warnings

import numpy as np

from ..errors import OptimisationError
from .setup import (BOUND_TOL, CONVERGED, NOISE_ITERATIONS, NOISE_TOL, BoundActiveWarning, IdentifiabilityWarning,
                    _initial_sigma, estimate_sigma, rule_substeps)
from .nlp import Sensitivity, cached, gauss_newton_solver, nlp_parameters, objective_scale, structure_key
from .uncertainty import COND_LIMIT, analyse, best_addition

#: sink speeds [m/s] a further drop could be made at, for the advice (a record's own speed ± 0.15 is skipped)
CANDIDATE_SPEEDS = (1.5, 2.0, 2.5, 3.05, 3.66)
#: the fit's first RK4 step: h·|λ|max at the start (four times the oleo step rule's 0.25, where the rule's
#: 1e-4 accuracy of the drop figures still holds, sim/oleo/fixed_step.py; the switching surfaces handled)
FIT_H_LAMBDA = 1.0
#: largest discretisation error accepted, relative to the noise level (:func:`step_error`): the
#: estimates' bias from the step is then below a tenth of the noise's effect
STEP_ACCURACY = 0.1
#: most fits at successively halved steps
MAX_ROUNDS = 4


def _scales(m, base, names, theta0) -> np.ndarray:
    """Per parameter |start|, or |default| when the start is 0, or 1."""
    default = type(base)()
    return np.array([abs(v) if v != 0 else (abs(default.scalar(n)) or 1.0) for n, v in zip(names, theta0)])


def _solve(S, z, P, lo, hi):
    t0 = time.perf_counter()
    sol = S(x0=z, p=P, lbx=lo, ubx=hi)
    stats = S.stats()
    z = np.array(sol["x"]).ravel()
    if stats["return_status"] not in CONVERGED or not np.all(np.isfinite(z)):
        raise OptimisationError(f"IPOPT did not converge: {stats['return_status']} after {stats['iter_count']} "
                                "iterations (start closer to the solution, fit fewer parameters, or check the records)",
                                status=stats["return_status"], best=z)
    return z, stats["return_status"], int(stats["iter_count"]), time.perf_counter() - t0


def fit_loop(setups, names, theta0, lo, hi, scale, noise, h, solver, name, sigma0=None, c0=None):
    """IPOPT, then the noise levels re-estimated and the fit repeated until they change less than :data:`NOISE_TOL`.

    Parameters
    ----------
    sigma0 : list of numpy.ndarray, optional
        Starting noise levels per record (a previous round's estimate).
    c0 : float, optional
        The objective scale of a previous round with the same weights (kept: the Hessian at the
        start of a finer step is the same to a few digits; not evaluated again).

    Returns
    -------
    dict
        ``theta``, ``sigma`` (per record, the levels of the last fit's weights), ``estimated`` (any
        level estimated), ``status``, ``iterations`` (per fit), ``solve_s``, ``cache``.
    """
    n = len(names)
    S, info = cached(structure_key(setups, h, n, "solver", solver), lambda: gauss_newton_solver(name, setups, h, n, solver))
    sigma, given = _initial_sigma(setups, noise)
    sigma = sigma if sigma0 is None else sigma0
    z, its, solve_s, status = theta0 / scale, [], 0.0, ""
    for _ in range(NOISE_ITERATIONS):
        P = nlp_parameters(scale, setups, sigma)
        P[0] = c0 if c0 is not None else objective_scale(S, z, P)
        c0 = None  # the weights change in the noise-level iteration: evaluated again
        z, status, k, dt = _solve(S, z, P, lo / scale, hi / scale)
        its.append(k)
        solve_s += dt
        if given:
            break
        values = cached(structure_key(setups, h, n, "values", solver.jit),
                        lambda: Sensitivity(setups, h, n, derivatives=False, compile=solver.jit))
        new = estimate_sigma(setups, [y for y, _ in values(z * scale, scale, setups)], sigma, noise, n)
        change = max(float(np.max(np.abs(a / b - 1))) for a, b in zip(new, sigma))
        if change < NOISE_TOL:
            break
        sigma = new
    return {"theta": z * scale, "sigma": sigma, "estimated": not given, "status": status, "iterations": its,
            "solve_s": solve_s, "cache": info, "c": float(P[0])}


def weighted_jacobian(setups, fit):
    """The weighted residuals e (N,) and their Jacobian J (N, p) by θ over every record and channel.

    Parameters
    ----------
    setups : sequence of RecordSetup
    fit : dict
        Of :func:`fit_loop`, with ``fitted`` and ``dY`` (the channels and their sensitivities).

    Returns
    -------
    (numpy.ndarray, numpy.ndarray)
    """
    e, J = [], []
    for s, Y, dY, sig in zip(setups, fit["fitted"], fit["dY"], fit["sigma"]):
        for k, c in enumerate(s.channels):
            e.append((Y[c] - s.record.channels[c]) / sig[k])
            J.append(dY[c] / sig[k])
    return np.concatenate(e), np.vstack(J)


def _candidates(setups, sens, fit, scale, relative_noise: float):
    """(description, JᵀJ) of measurements not made: a channel not recorded, a drop at another sink speed."""
    theta, out = fit["theta"], []
    for s, Y, dY in zip(setups, fit["fitted"], fit["dY"]):
        for c in Sensitivity.CHANNELS:
            if c in s.channels:
                continue
            sig = relative_noise * max(float(np.sqrt(np.mean(Y[c] ** 2))), 1e-300)
            out.append((f"recording {c} in {s.record.name}", dY[c].T @ dY[c] / sig ** 2))
    first, f0 = setups[0], sens
    speeds = [s.record.sink_speed for s in setups]
    for v in CANDIDATE_SPEEDS:
        if min(abs(v - u) for u in speeds) < 0.15:
            continue
        Y, dY = f0(theta, scale, setups, v)[0]
        info = 0.0
        for k, c in enumerate(first.channels):
            sig = fit["sigma"][0][k] * np.sqrt(np.mean(Y[c] ** 2)) / max(np.sqrt(np.mean(fit["fitted"][0][c] ** 2)), 1e-300)
            info = info + dY[c].T @ dY[c] / sig ** 2
        out.append((f"a drop at {v:g} m/s recording {', '.join(first.channels)} (as {first.record.name})", info))
    return out


def _constant_orifice(setups) -> bool:
    return all(not np.any(np.asarray(s.params.pin_a)) for s in setups if hasattr(s.params, "pin_a"))


def identifiability_notes(names, u, setups, sens, fit, scale, J):
    """Warning and advice texts for a rank-deficient, strongly correlated or ill-conditioned fit.

    Parameters
    ----------
    names : sequence of str
    u : Uncertainty
    setups : sequence of RecordSetup
    sens : Sensitivity
        Every channel and its sensitivity (for the channels not recorded and other sink speeds).
    fit : dict
        Of :func:`fit_loop`, with ``fitted`` and ``dY``.
    scale : numpy.ndarray, shape (p,)
    J : numpy.ndarray, shape (N, p)
        The weighted Jacobian of the records.

    Returns
    -------
    (list of str, list of str)
        Warnings and advice (empty when the records determine every parameter).
    """
    if u.identifiable:
        return [], []
    theta = fit["theta"]
    ref = np.where(np.abs(theta) > 1e-12 * scale, np.abs(theta), scale)
    rel = np.median([sig[k] / max(float(np.sqrt(np.mean(s.record.channels[c] ** 2))), 1e-300)
                     for s, sig in zip(setups, fit["sigma"]) for k, c in enumerate(s.channels)])
    cands = _candidates(setups, sens, fit, scale, float(rel))
    info = J.T @ J
    notes, advice = [], []
    groups = [(d["parameters"], None, d["description"]) for d in u.null_directions]
    groups += [([a, b], (names.index(a), names.index(b)), f"{a} and {b} are correlated (ρ = {r:.4f})")
               for a, b, r in u.weak_pairs]
    if not groups and u.condition_number > COND_LIMIT:
        groups = [(list(names), None, f"the condition number {u.condition_number:.3g} exceeds {COND_LIMIT:g}")]
    for who, pair, text in groups:
        notes.append(f"not separately identifiable from these records: {text}")
        best = best_addition(info, ref, cands, pair)
        if best is not None:
            what = "|ρ|" if pair is not None else "the weakest relative singular value"
            advice.append(f"{' and '.join(who)}: {best[0]} would separate them ({what} {best[1]:.3g} -> {best[2]:.3g} "
                          "at the records' relative noise level)")
        else:
            extra = ""
            if {"Cd", "Ao"} <= set(who) and _constant_orifice(setups):
                extra = ("; with a constant orifice (no metering pin) Cd and Ao act only as Cd·Ao: fix one (Ao from the "
                         "drawing) or test with a metering pin of non-zero area, whose area Cd multiplies too")
            advice.append(f"{' and '.join(who)}: no further channel or sink speed separates them{extra}")
    return notes, advice


def step_error(setups, theta, h: float, sigma) -> float:
    """The chain's discretisation error at θ relative to the noise: max over records and channels of
    RMS(ŷ_h − ŷ_h/2) / σ (CasADi's virtual machine, no derivatives).

    Parameters
    ----------
    setups : sequence of RecordSetup
    theta : numpy.ndarray, shape (n,)
    h : float
        The fit's RK4 step [s].
    sigma : sequence of numpy.ndarray
        Per record the noise level of each channel [SI].

    Returns
    -------
    float
    """
    import casadi as ca

    from .chain import record_outputs

    worst = 0.0
    for s, sig in zip(setups, sigma):
        def build(step, s=s):
            q = ca.MX.sym("q", len(s.p))
            return ca.Function("id_check", [q], [record_outputs(s.model, step, s.record.t, s.channels, q,
                                                                s.record.sink_speed)])

        p = s.p.copy()
        p[list(s.fit_index)] = theta
        ys = [np.array(cached(structure_key([s], step, 0, "check", s.record.sink_speed), lambda st=step: build(st))(p))
              for step in (h, h / 2)]
        rms = np.sqrt(np.mean((ys[0] - ys[1]) ** 2, axis=1))
        worst = max(worst, float(np.max(rms / np.asarray(sig))))
    return worst


def run_fit(m, names, setups, base, start, noise, step, solver, t0):
    """Solve, analyse and report a fit set up by :func:`sim.identification.fit.identify`.

    With ``step`` None the chain starts at :data:`FIT_H_LAMBDA`, four times the oleo step rule's
    step at the start (h·|λ|max = 1, well within RK4's stability bound 2.5), and after each fit
    checks its discretisation error (:func:`step_error`): above :data:`STEP_ACCURACY` of the noise
    level the step is halved, down to the rule's own (h·|λ|max = 0.25 at the estimate), and the fit
    repeated from its estimate.  A given ``step`` is used as it is (its error is reported).

    Parameters
    ----------
    m : sim.core.model.Model
    names : sequence of str
    setups : sequence of RecordSetup
    base : ParameterGroup
    start : (numpy.ndarray, numpy.ndarray, numpy.ndarray)
        Start, lower and upper bounds [SI].
    noise : dict or None
    step : float or None
        The caller's step [s] (None: chosen as below).
    solver : SolverOptions
    t0 : float
        ``time.perf_counter()`` at the call.

    Returns
    -------
    sim.identification.result.FitResult
    """
    import math

    from ..oleo.fixed_step import OLEO_H_LAMBDA, StepRuleWarning

    theta0, lo, hi = start
    scale = _scales(m, base, names, theta0)
    name = f"identify_{m.name}_{len(names)}p{len(setups)}r"
    sub = max(1, math.ceil(rule_substeps(setups, theta0) * OLEO_H_LAMBDA / FIT_H_LAMBDA - 1e-9))
    theta, rounds, fit = theta0, [], None
    while True:
        h = 1e-3 / sub if step is None else step
        fit = fit_loop(setups, names, theta, lo, hi, scale, noise, h, solver, name,
                       sigma0=None if fit is None else fit["sigma"], c0=None if fit is None else fit["c"])
        theta = fit["theta"]
        error = step_error(setups, theta, h, fit["sigma"])
        rounds.append({"step_s": h, "iterations": fit["iterations"], "cache": fit["cache"]["cache"],
                       "step_error_over_noise": error})
        rule = rule_substeps(setups, theta)
        if step is not None or error <= STEP_ACCURACY or sub >= rule or len(rounds) >= MAX_ROUNDS:
            break
        sub = min(2 * sub, rule)
    if error > STEP_ACCURACY:
        warnings.warn(f"the fitted drop's discretisation error at the RK4 step {h:.3g} s is {error:.3g} of the "
                      f"records' noise level (more than {STEP_ACCURACY:g}; nearly noise-free records?): the "
                      f"estimates carry it; refit with step={h / 2:.3g} to halve it", StepRuleWarning, stacklevel=3)
    sens = cached(structure_key(setups, h, len(names), "sensitivity", solver.jit),
                  lambda: Sensitivity(setups, h, len(names), compile=solver.jit))
    fit["fitted"], fit["dY"] = (list(v) for v in zip(*sens(fit["theta"], scale, setups)))
    return _report(m, names, setups, base, theta0, lo, hi, scale, sens, fit, solver, h, rule, rounds, t0)


def _report(m, names, setups, base, theta0, lo, hi, scale, sens, fit, solver, h, need, rounds, t0):
    """The FitResult of a converged fit: uncertainty, identifiability notes and advice, bound warnings."""
    from .result import FitResult

    theta = fit["theta"]
    e, J = weighted_jacobian(setups, fit)
    s2 = float(e @ e) / (e.size - len(names)) if fit["estimated"] else None
    u = analyse(names, theta, J, scale, s2)
    notes, advice = identifiability_notes(names, u, setups, sens, fit, scale, J)
    active = [n for i, n in enumerate(names)
              if min(abs(theta[i] - lo[i]), abs(hi[i] - theta[i])) <= BOUND_TOL * max(abs(theta[i]), scale[i])]
    for text in notes:
        warnings.warn(text + ("; " + "; ".join(advice) if advice else ""), IdentifiabilityWarning, stacklevel=4)
    for n in active:
        notes.append(f"{n} = {theta[names.index(n)]:.6g} is at a bound: its interval is not valid (the least-squares "
                     "minimum lies at or beyond the bound)")
        warnings.warn(notes[-1], BoundActiveWarning, stacklevel=4)
    settings = {"step_s": h, "substeps_per_ms": 1e-3 / h, "rule_substeps_at_estimate": need,
                "step_error_over_noise": rounds[-1]["step_error_over_noise"],
                "switching_surfaces": ["stroke 0", "stroke s_max", "tyre deflection 0"],
                "solver": {"max_iter": solver.max_iter, "tol": solver.tol, "hessian": "Gauss-Newton J^T W J"},
                "library_cache": fit["cache"]["cache"], "compile_time_s": fit["cache"]["compile_s"],
                "noise_fits": len(fit["iterations"]), "solve_time_s": fit["solve_s"], "rounds": rounds,
                "wall_time_s": time.perf_counter() - t0}
    return FitResult(m, tuple(names), theta, dict(zip(names, theta0)), dict(zip(names, zip(lo, hi))), u,
                     m.params(base, **dict(zip(names, theta.tolist()))), tuple(s.record for s in setups),
                     tuple(fit["fitted"]), tuple(dict(zip(s.channels, sig.tolist())) for s, sig in zip(setups, fit["sigma"])),
                     fit["estimated"], fit["status"], tuple(fit["iterations"]), settings, tuple(notes), tuple(advice),
                     tuple(active))
