"""Fixed-step RK4 of the oleo gear: the step rule, and a drop test by it (issue 18, item 4).

The oleo strut is stiff where the linear gear is not: the seal friction ``μ Fair tanh(ṡ/v_ε)``
has the slope ``μ Fair/v_ε`` at ṡ = 0 (1.7e3 1/s on the reduced mass at the static stroke of
the default gear, 3e3 1/s near s_max), the end stops ``kstop`` and ``cstop`` engage, and the
orifice damping grows with the stroke rate and as the metering pin closes the orifice.  A step
chosen at the initial state (:func:`sim.numerics.integrate.rk4_substeps`) misses all of these, so the rule
here scans the linearisation over the states a run can reach:

    h · max(|λ|max, ω_in) ≤ :data:`OLEO_H_LAMBDA`

* ``|λ|max``: the largest eigenvalue magnitude of ∂f/∂x of the mechanical states (z1, z2, z1',
  z2') over the strokes from the top-out stop engaged (−2 P0 Aa/kstop) to the bottoming stop
  engaged (s_max + 2 % of s_max), the metering-pin knots among them, at stroke rates 0 and
  ±``stroke_rate``, tyre airborne and loaded up to three times the static load
  (:func:`fastest_rate`);
* ``ω_in``: the fastest angular frequency of the runway input [rad/s] (2π V n_max for an ISO
  8608 random runway), which the RK4 step samples at h/2.

:data:`OLEO_H_LAMBDA` = 0.25 and its margin are measured against CVODES at rtol 1e-10
(docs/guide/montecarlo.md, ``benchmarks/bench_oleo_batch.py --accuracy``): at the rule the worst
relative error is 4.7e-8 on the metrics of class-C taxi runs (six parameter sets) and 1.6e-5 on the
drop-test figures (eight cases), against the required 1e-4, which still holds at four times the
rule's step.  The drop tests set the factor: their error falls only about linearly with h (the
top-out stop's damper force switches off as the strut leaves it after touchdown, a jump).  A
requested step beyond the rule warns (:class:`StepRuleWarning`); one beyond the RK4 stability bound
(h·|λ| > :data:`RK4_STABLE`) is refused.

:func:`fixed_step_drop` is :func:`sim.oleo.drop.drop_test` (same initial state, parameters and
figures, :class:`~sim.oleo.drop_result.DropResult`) integrated by this fixed step, with its peaks
read on the step grid and refined by the parabola through the three steps around them.
"""

from __future__ import annotations

import math
import warnings
from functools import lru_cache

import casadi as ca
import numpy as np

from ..numerics.compiled import CompiledFunction, jit_available
from ..errors import InputError

#: the oleo fixed-step rule: h · max(|λ|max over the stroke range, ω_in) ≤ OLEO_H_LAMBDA
OLEO_H_LAMBDA = 0.25
#: classical RK4 is stable for h·|λ| below 2.78 on the negative real axis and 2.83 on the imaginary
#: axis; a step beyond this (with a margin for the complex stop modes) is refused
RK4_STABLE = 2.5
#: default stroke-rate range [m/s] the rule covers for taxi runs (a Monte Carlo run checks it)
STROKE_RATE = 2.0
#: fraction of s_max the bottoming stop is scanned beyond s_max
_STOP_OVERRUN = 0.02
#: strokes scanned between the stops (the pin knots are added): the friction and gas terms grow
#: monotonically with the stroke and the orifice term is largest at a pin knot, so the maxima sit at
#: scanned points
_N_STROKES = 21


class StepRuleWarning(UserWarning):
    """A fixed-step oleo run uses a step beyond its rule, or left the range the rule covered."""


def _finite_positive(name, v, unit) -> float:
    if isinstance(v, bool) or not isinstance(v, (int, float, np.floating, np.integer)) or not 0 < v < math.inf:
        raise InputError(f"{name} must be > 0 {unit} and finite, got {v!r}")
    return float(v)


def scan_states(model, p, stroke_rate: float = STROKE_RATE) -> np.ndarray:
    """The states the step rule linearises at, shape (nx, n): strokes × stroke rates × tyre loads.

    Parameters
    ----------
    model : sim.core.model.Model
        An oleo quarter gear (states z1, z2, z1_dot, z2_dot first).
    p : array_like, shape (np,)
        Parameters in the model's order.
    stroke_rate : float
        Largest stroke-rate magnitude [m/s] covered (rates 0, ±stroke_rate).

    Returns
    -------
    numpy.ndarray, shape (nx, n)
        Flat runway (y = 0): z2 = −δ, z1 = z2 − s, z2' = 0, z1' = −ṡ, energy meters 0.
    """
    names = model.parameter_names
    q = {n: float(v) for n, v in zip(names, p)}
    preload = q["P0"] * q["Aa"] / q["kstop"]
    s_hi = q["s_max"] * (1 + _STOP_OVERRUN)
    pin = [q[n] for n in names if n.startswith("pin_s")]
    strokes = np.unique(np.concatenate([[-2 * preload, -0.5 * preload], np.linspace(0.0, s_hi, _N_STROKES),
                                        [v for v in pin if 0 <= v <= s_hi]]))
    # tyre: airborne, and deflections up to the one carrying three times the static load (linear part)
    static = (q["m1"] * (1 - q["lam"]) + q["m2"]) * q["g"] / q["k2"]
    deflections = np.array([-0.01, *np.linspace(0.0, 3 * max(static, 1e-3), 4)[1:]])
    rates = np.array([0.0, stroke_rate, -stroke_rate])
    S, V, D = (a.ravel() for a in np.meshgrid(strokes, rates, deflections, indexing="ij"))
    X = np.zeros((len(model.state_names), S.size))
    X[1] = -D
    X[0] = -D - S
    X[2] = -V
    return X


def fastest_rate(model, p, stroke_rate: float = STROKE_RATE) -> float:
    """|λ|max [1/s]: the largest eigenvalue magnitude of the mechanical Jacobian over :func:`scan_states`.

    Parameters
    ----------
    model : sim.core.model.Model
    p : array_like, shape (np,)
    stroke_rate : float
        Stroke-rate range [m/s].

    Returns
    -------
    float

    Raises
    ------
    InputError
        A non-finite linearisation (e.g. a metering pin closing the orifice).
    """
    X = scan_states(model, p, stroke_rate)
    n = X.shape[1]
    A = np.array(_jacobian_map(model, n)(X, np.tile(np.asarray(p, float)[:, None], (1, n))))
    A = A.reshape(4, n, 4).transpose(1, 0, 2)
    if not np.all(np.isfinite(A)):
        raise InputError(f"the linearisation of {model.alias!r} over the stroke range is not finite; check the "
                         "parameters (does the metering pin close the orifice, Ao - pin area <= 0?)")
    return float(np.abs(np.linalg.eigvals(A)).max())


@lru_cache(maxsize=16)
def _jacobian_map(model, n: int) -> ca.Function:
    """``(x, p) -> A`` at n points on a flat runway: ∂f/∂x of the mechanical states, stacked (4, 4·n)."""
    x, p = ca.SX.sym("x", len(model.state_names)), ca.SX.sym("p", len(model.parameter_names))
    xdot = model.dynamics(0.0, x, ca.DM.zeros(len(model.input_names)), p)[0]
    return ca.Function("oleo_A", [x, p], [ca.jacobian(xdot[:4], x[:4])]).map(n)


def oleo_substeps(model, P, dt: float, *, omega_in: float = 0.0, stroke_rate: float = STROKE_RATE,
                  substeps: int | None = None) -> int:
    """RK4 steps per output interval of the oleo step rule, valid for every parameter vector in ``P``.

    Parameters
    ----------
    model : sim.core.model.Model
        An oleo quarter gear.
    P : array_like, shape (k, np) or (np,)
        Parameter vectors.
    dt : float
        Output interval [s].
    omega_in : float
        Fastest angular frequency of the input [rad/s] (2π V n_max of a random runway).
    stroke_rate : float
        Stroke-rate range [m/s] the rule covers.
    substeps : int, optional
        A requested step count: checked against the rule instead of chosen by it.

    Returns
    -------
    int
        ``ceil(dt · max(|λ|max, ω_in) / OLEO_H_LAMBDA)``, or ``substeps`` when given.

    Raises
    ------
    InputError
        ``substeps`` below 1 or so few that h·|λ|max > :data:`RK4_STABLE` (RK4 unstable); the rule
        needing more than :data:`sim.numerics.integrate.MAX_RK4_STEPS_PER_S` steps per simulated second
        (use the CVODES path).

    Warns
    -----
    StepRuleWarning
        ``substeps`` fewer than the rule's (accuracy not shown).
    """
    from ..numerics.integrate import MAX_RK4_STEPS_PER_S

    dt = _finite_positive("dt", dt, "s")
    stroke_rate = _finite_positive("stroke_rate", stroke_rate, "m/s")
    P = np.atleast_2d(np.asarray(P, float))
    lam = max(fastest_rate(model, p, stroke_rate) for p in P)
    rate = max(lam, float(omega_in))
    if rate / OLEO_H_LAMBDA > MAX_RK4_STEPS_PER_S:
        raise InputError(f"these parameters make {model.alias!r} too stiff for the fixed-step oleo batch: |λ|max = "
                         f"{lam:.4g} 1/s over the stroke range needs {rate / OLEO_H_LAMBDA:.3g} steps per simulated "
                         f"second (h·|λ| ≤ {OLEO_H_LAMBDA:g}), more than {MAX_RK4_STEPS_PER_S:.0e}; use "
                         "integrator='cvodes'")
    need = max(1, math.ceil(dt * rate / OLEO_H_LAMBDA - 1e-9))
    if substeps is None:
        return need
    if isinstance(substeps, bool) or not isinstance(substeps, (int, np.integer)) or substeps < 1:
        raise InputError(f"substeps must be an integer >= 1, got {substeps!r}")
    hl = dt / substeps * rate
    if dt / substeps * lam > RK4_STABLE:
        raise InputError(f"a step of {dt / substeps:.3g} s ({substeps} per dt = {dt:g} s) makes RK4 unstable on "
                         f"{model.alias!r}: h·|λ|max = {dt / substeps * lam:.3g} > {RK4_STABLE:g} (|λ|max = {lam:.4g} 1/s "
                         f"over the stroke range); expected substeps >= {need} (the rule h·|λ| ≤ {OLEO_H_LAMBDA:g})")
    if substeps < need:
        warnings.warn(f"{substeps} RK4 steps per dt = {dt:g} s give h·max(|λ|max, ω_in) = {hl:.3g} > {OLEO_H_LAMBDA:g} "
                      f"on {model.alias!r}: accuracy beyond the step rule is not shown (the rule asks for {need})",
                      StepRuleWarning, stacklevel=2)
    return int(substeps)


def stroke_envelope(model, P, envelope, stroke_rate: float, top_out: bool = True) -> None:
    """Warn when fixed-step runs left what their step rule covers.

    The rule's accuracy is shown for runs whose stroke rate stays within ``stroke_rate`` and that
    do not engage an end stop at speed: a stop's damper force ``cstop·ṡ`` switches on at contact,
    a jump that a fixed step crosses with an error of the order of the step (a drop test that
    bottoms reads its peak strut force 8.5e-4 off at the rule's step, docs/guide/montecarlo.md).

    Parameters
    ----------
    model : sim.core.model.Model
    P : array_like, shape (k, np)
        Parameters of the runs.
    envelope : array_like, shape (k, 3)
        Per run: largest |ṡ| [m/s], smallest and largest stroke [m].
    stroke_rate : float
        The covered stroke-rate range [m/s].
    top_out : bool
        Also warn when the top-out stop engaged (a drop test's rebound meets it by design; only
        its rebound figures, not the compression stroke's, depend on it).

    Warns
    -----
    StepRuleWarning
    """
    env = np.atleast_2d(np.asarray(envelope, float))
    s_max = np.atleast_2d(np.asarray(P, float))[:, model.parameter_names.index("s_max")]
    # comparisons with NaN are False: a failed run is reported by the caller, not here
    problems = [(env[:, 0] > stroke_rate, "a stroke rate of {:.3g} m/s", 0,
                 f"beyond the {stroke_rate:g} m/s the rule covered (the orifice damping is stiffer there)"),
                (env[:, 2] > s_max, "a stroke of {:.4g} m", 2, "beyond s_max: the bottoming stop engaged"),
                (env[:, 1] < 0 if top_out else np.zeros(len(env), bool), "a stroke of {:.3g} m", 1,
                 "below 0: the top-out stop engaged")]
    for bad, what, col, why in problems:
        if bad.any():
            i = int(np.flatnonzero(bad)[0])
            warnings.warn(f"{model.alias}: {int(bad.sum())} of {len(env)} fixed-step run(s) reached "
                          f"{what.format(env[i, col])} (run {i}), {why}; the step rule's accuracy is not shown "
                          "there, check such runs with integrator='cvodes'", StepRuleWarning, stacklevel=3)


@lru_cache(maxsize=8)
def _drop_chain(model, h: float, n: int):
    """``(x0, p) -> (X, W)``: n RK4 steps of h from x0 on a flat runway, and the strut work ∫Fs·ṡ dt."""
    from .drop import STRUT_POWER

    nx, npar = len(model.state_names), len(model.parameter_names)
    xw, p = ca.SX.sym("xw", nx + 1), ca.SX.sym("p", npar)
    u = ca.DM.zeros(len(model.input_names))

    def rhs(v):
        out = model.dynamics(0.0, v[:nx], u, p)
        power = out[1 + model.output_names.index(STRUT_POWER[0])] * out[1 + model.output_names.index(STRUT_POWER[1])]
        return ca.vertcat(out[0], power)

    k1 = rhs(xw)
    k2 = rhs(xw + h / 2 * k1)
    k3 = rhs(xw + h / 2 * k2)
    k4 = rhs(xw + h * k3)
    step = ca.Function("oleo_drop_rk4", [xw, p], [xw + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])
    X0, P = ca.MX.sym("x0", nx), ca.MX.sym("p", npar)
    XW = step.mapaccum("oleo_drop_rk4_chain", n)(ca.vertcat(X0, 0.0), ca.repmat(P, 1, n))
    XW = ca.horzcat(ca.vertcat(X0, 0.0), XW)
    fun = ca.Function("oleo_drop_rk4_run", [X0, P], [XW[:nx, :], XW[nx, :]], ["x0", "p"], ["X", "W"])
    if jit_available():
        return CompiledFunction(fun)
    return lambda x0, p: [np.array(v) for v in fun(x0, p)]


def _grid_peak(t, series: dict, name: str, absolute: bool = False, last: int | None = None):
    """Peak of ``series[name]`` on the step grid, refined by the parabola through the three steps around it."""
    from ..numerics.peaks import Peak, _interp3

    y = np.abs(series[name]) if absolute else np.asarray(series[name])
    y = y[:last + 1] if last is not None else y
    j = int(np.argmax(y))
    value, frac = float(y[j]), 0.0
    if 0 < j < len(y) - 1:
        c2, c1, _ = np.polyfit([-1.0, 0.0, 1.0], y[j - 1:j + 2], 2)
        if c2 < 0:
            frac = float(np.clip(-c1 / (2 * c2), -0.5, 0.5))
            value = float(np.polyval(np.polyfit([-1.0, 0.0, 1.0], y[j - 1:j + 2], 2), frac))
    at = {key: _interp3(s, j, frac) for key, s in series.items()}
    return Peak(value=value, time=float(t[j] + frac * (t[1] - t[0])), sampled=float(y[j]), at=at)


def fixed_step_drop(model="nonlinear", params=None, *, sink_speed: float = 3.05, lift_ratio: float | None = None,
                    t_end: float = 1.5, substeps_per_ms: int | None = None, **overrides):
    """Drop test of the oleo gear by fixed-step RK4 under the step rule (compare :func:`~sim.oleo.drop.drop_test`).

    Parameters
    ----------
    model : str or Model
        An oleo quarter gear (default ``"nonlinear"``).
    params : ParameterGroup, optional
    sink_speed : float
        Sink speed v0 > 0 [m/s] (default 3.05); the rule covers stroke rates up to 1.5·v0.
    lift_ratio : float, optional
        Wing lift λ [-] (default ``params.lam``).
    t_end : float
        Run length [s], a whole number of milliseconds.
    substeps_per_ms : int, optional
        A requested step count per millisecond (checked by :func:`oleo_substeps`); default the rule's.
    **overrides : float
        Parameter overrides.

    Returns
    -------
    DropResult
        On the step grid (h = 1 ms / substeps); peaks refined by the parabola through the steps
        around them; ``info`` holds ``method`` ``"rk4"``, ``h`` and ``h_lambda`` (h·|λ|max).
    """
    from .drop import _sink_speed, drop_initial_state, evaluate_outputs, oleo_model, oleo_setup, PEAK_OUTPUTS
    from .drop_result import DropResult
    from .energy import energy_balance

    v0 = _sink_speed(sink_speed)
    m, prm = oleo_setup(oleo_model(model), params, lift_ratio, overrides)
    t_end = _finite_positive("t_end", t_end, "s")
    n_ms = round(t_end / 1e-3)
    if n_ms < 1 or abs(n_ms * 1e-3 - t_end) > 1e-9 * t_end:
        raise InputError(f"t_end must be a whole number of milliseconds, got {t_end!r}")
    p = m.parameter_vector(prm)
    s = oleo_substeps(m, p, 1e-3, stroke_rate=1.5 * v0, substeps=substeps_per_ms)
    h = 1e-3 / s
    x0 = drop_initial_state(prm, v0)
    X, W = (np.array(v) for v in _drop_chain(m, h, n_ms * s)(x0, p))
    W = W.ravel()
    if not np.all(np.isfinite(X)):
        from ..errors import IntegrationError

        k = int(np.argmax(~np.all(np.isfinite(X), axis=0)))
        raise IntegrationError(f"fixed-step drop test produced non-finite states at t = {k * h:.6g} s (h = {h:.3g} s)")
    t = h * np.arange(X.shape[1])
    outputs = evaluate_outputs(m, X, p)
    stroke = outputs["stroke"]
    stroke_envelope(m, p, [[np.max(np.abs(outputs["stroke_rate"])), float(np.min(stroke)), float(np.max(stroke))]],
                    1.5 * v0, top_out=False)
    series = {**outputs, **dict(zip(m.state_names, X)), "quad": W}
    peaks = {name: _grid_peak(t, series, name, a) for name, a in PEAK_OUTPUTS.items()}
    peaks["strut_force_compression"] = _grid_peak(t, series, "strut_force", last=int(np.argmax(outputs["stroke"])) + 1)
    energy = energy_balance(prm, v0, X, outputs, m.state_names)
    lam = fastest_rate(m, p, 1.5 * v0)
    return DropResult(prm, v0, t, dict(zip(m.state_names, X)), outputs, energy,
                      {"method": "rk4", "h": h, "h_lambda": h * lam}, peaks=peaks, strut_work=W)
