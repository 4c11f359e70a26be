"""Simulators ``(x0, p) -> (X, Y, U)`` on a uniform output grid.

Two schemes, both wrapping the generated ``f(t, x, u, p)``:

- ``"rk4"``: classical Runge–Kutta with a fixed step dt/substeps.  :func:`build_simulator` runs it
  as :class:`SampledRK4`: the inputs (runway elevation and rate, constant commands) are sampled
  at every stage time in NumPy and fed, :data:`RK4_CHUNK` output intervals at a time, to one
  compiled loop (:func:`rk4_chunk_function`, C through :mod:`sim.numerics.compiled` when a compiler
  exists).  That loop depends on the model and the step count only, so one library serves every
  runway, run length and output interval.  The step count per output interval is chosen from
  the fastest eigenvalue of the linearisation at the initial state so that h·|λ|max ≤ 0.05,
  which keeps the global error at the level of an adaptive solver at rtol 1e-8 (shown in the
  tests against matrix-exponential and CVODES references).  :func:`symbolic_simulator` is the
  same rule as one CasADi graph with the runway as an expression of time (to map,
  differentiate or embed).
- ``"cvodes"``: SUNDIALS CVODES (BDF, adaptive) at rtol/atol, for stiff or switching models;
  its step is capped at ``max_step`` so that it cannot step over a short runway feature.
"""

from __future__ import annotations

import math
from functools import lru_cache

import casadi as ca
import numpy as np

from .compiled import CompiledFunction, jit_available
from ..errors import InputError

#: RK4 accuracy rule: steps per output interval so that h·|λ|max ≤ RK4_H_LAMBDA at the initial
#: state; 0.05 keeps the free-response error below 1e-8 against the matrix exponential (tests).
RK4_H_LAMBDA = 0.05
#: largest fixed-step count per simulated second a run may need before it is refused (10 s of a
#: 4-state model at this rate is 1e7 steps, about a minute interpreted): a stiffer parameter set
#: belongs to the adaptive BDF integrator
MAX_RK4_STEPS_PER_S = 1e6


#: output intervals per call of the compiled RK4 loop of :class:`SampledRK4` (a run is a sequence of
#: such calls; the last is padded): long enough that the call overhead (~50 µs with the sampling)
#: is small against a call's steps, short enough that a call's stage samples stay small
RK4_CHUNK = 200
#: stage times sampled per call of the runway's evaluator (a few MB of samples at a time)
SAMPLES_PER_CALL = 2 ** 18
#: a simulator keeps its runs' input samples (the same runway and grid on every call: a parameter sweep
#: samples them once) when they are at most this many values (8 MB)
KEPT_SAMPLES = 2 ** 20


def _check_inputs(model, runways: dict, constants: dict) -> None:
    """Every runway on a ground input (with its rate input) and every constant on an input of ``model``."""
    for name in runways:
        if name not in model.input_names or f"{name}_dot" not in model.input_names:
            raise InputError(f"model {model.alias!r} has no ground input {name!r}; inputs: {model.input_names}")
    unknown = sorted(set(constants) - set(model.input_names))
    if unknown:
        raise InputError(f"model {model.alias!r} has no input(s) {unknown}; inputs: {model.input_names}")


def input_function(model, runways: dict, constants: dict) -> ca.Function:
    """CasADi Function ``t -> u`` for ``model``.

    Parameters
    ----------
    model : sim.core.model.Model
    runways : dict
        Ground-input name (e.g. ``"y"``) → :class:`~sim.runway.RunwayInput`; the rate input
        ``"<name>_dot"`` is filled from the same profile.
    constants : dict
        Other input name → constant value (e.g. an open-loop actuator command).

    Returns
    -------
    casadi.Function
    """
    _check_inputs(model, runways, constants)
    t = ca.SX.sym("t")
    values: dict[str, object] = dict(constants)
    for name, runway in runways.items():
        values[name], values[f"{name}_dot"] = runway.expr(t)
    u = ca.vertcat(*[values.get(n, 0.0) for n in model.input_names])
    return ca.Function("u_of_t", [t], [u], ["t"], ["u"])


def input_samples(model, runways: dict, constants: dict, t) -> np.ndarray:
    """The inputs of ``model`` at the times ``t``, in NumPy (the values :func:`input_function` gives).

    Parameters
    ----------
    model : sim.core.model.Model
    runways, constants : dict
        As for :func:`input_function`.
    t : array_like, shape (m,)
        Times [s].

    Returns
    -------
    numpy.ndarray, shape (nu, m)
        Rows in ``model.input_names`` order; a runway's elevation [m] and rate [m/s] from its
        :meth:`~sim.runway.RunwayInput.elevation_on_grid`.
    """
    _check_inputs(model, runways, constants)
    t = np.atleast_1d(np.asarray(t, dtype=float))
    rows = {n: np.full(t.size, v) for n, v in constants.items()}
    for name, runway in runways.items():
        rows[name], rows[f"{name}_dot"] = runway.elevation_on_grid(t)
    out = np.zeros((len(model.input_names), t.size))
    for i, n in enumerate(model.input_names):
        if n in rows:
            out[i] = rows[n]
    return out


def rk4_substeps(model, p, x0, dt: float) -> int:
    """RK4 steps per output interval so that h·|λ|max ≤ 0.05 at the initial state.

    Parameters
    ----------
    model : sim.core.model.Model
    p : array_like, shape (np,)
    x0 : array_like, shape (nx,)
    dt : float
        Output interval [s].

    Returns
    -------
    int
    """
    A, _ = model.jacobians(x0, np.zeros(len(model.input_names)), p)
    A = np.array(A)
    if not np.all(np.isfinite(A)):
        raise InputError(f"the linearisation of {model.alias!r} at the initial state is not finite; check the "
                         "parameters (a zero mass or area?)")
    lam = np.abs(np.linalg.eigvals(A))
    fastest = float(lam.max(initial=0.0))
    per_second = fastest / RK4_H_LAMBDA
    if per_second > MAX_RK4_STEPS_PER_S:
        raise InputError(f"these parameters make {model.alias!r} too stiff for the fixed-step RK4: its fastest mode "
                         f"|λ| = {fastest:.4g} 1/s needs {per_second:.3g} steps per simulated second (h·|λ| ≤ "
                         f"{RK4_H_LAMBDA:g}), more than the limit {MAX_RK4_STEPS_PER_S:.0e}; use method='cvodes' "
                         "(--method cvodes), or check the parameters")
    return max(1, math.ceil(dt * fastest / RK4_H_LAMBDA))


@lru_cache(maxsize=64)
def build_simulator(model, ufun_key, n_steps: int, dt: float, method: str, substeps: int = 1,
                    rtol: float = 1e-8, atol: float = 1e-10, max_step: float = 1e-2, jit: bool = True):
    """A callable ``(x0, p) -> [X, Y, U]`` on the grid t_k = k·dt, k = 0..n_steps (cached).

    Parameters
    ----------
    model : sim.core.model.Model
    ufun_key : tuple
        ``(runways, constants)`` as hashable tuples of items; see :func:`input_function`.
    n_steps : int
        Number of output intervals.
    dt : float
        Output interval [s].
    method : {"rk4", "cvodes"}
    substeps : int
        RK4 steps per output interval.
    rtol, atol : float
        CVODES tolerances.
    max_step : float
        CVODES maximum step [s].
    jit : bool
        Compile the RK4 simulator to C (cached on disk) when a C compiler exists.

    Returns
    -------
    callable
        ``sim(x0, p) -> [X, Y, U]`` NumPy arrays: ``X`` (nx, n_steps+1), ``Y`` (n_outputs,
        n_steps+1) in ``model.output_names`` order, ``U`` (nu, n_steps+1).
    """
    if method == "rk4":
        return SampledRK4(model, ufun_key, n_steps, dt, substeps, jit)
    fun = symbolic_simulator(model, ufun_key, n_steps, dt, method, substeps, rtol, atol, max_step)
    return lambda x0, p: [np.array(v) for v in fun(x0, p)]


@lru_cache(maxsize=32)
def rk4_chunk_function(model, substeps: int, chunk: int = RK4_CHUNK) -> ca.Function:
    """The compiled loop of :class:`SampledRK4`: ``chunk`` output intervals of ``substeps`` RK4 steps.

    Parameters
    ----------
    model : sim.core.model.Model
    substeps : int
        RK4 steps per output interval.
    chunk : int
        Output intervals per call.

    Returns
    -------
    casadi.Function
        ``(x0, t, h, p, u) -> (X, Y)``: ``x0`` (nx, 1) the state at the first interval's start,
        ``t`` (1, chunk) the intervals' start times [s], ``h`` the RK4 step [s], ``p`` (np, 1),
        ``u`` (nu·(2·substeps + 1), chunk) the inputs at t_k + j·h/2, j = 0 … 2·substeps (column
        k, input-major within each j); ``X`` (nx, chunk) the states at the intervals' ends,
        ``Y`` (ny, chunk) the outputs at their starts.
    """
    f = model.dynamics
    nx, npar, nu = len(model.state_names), len(model.parameter_names), len(model.input_names)
    x, t, h, p = ca.SX.sym("x", nx), ca.SX.sym("t"), ca.SX.sym("h"), ca.SX.sym("p", npar)
    u0, uh, u1 = (ca.SX.sym(n, nu) for n in ("u0", "uh", "u1"))  # at t, t + h/2, t + h
    k1 = f(t, x, u0, p)[0]
    k2 = f(t + h / 2, x + h / 2 * k1, uh, p)[0]
    k3 = f(t + h / 2, x + h / 2 * k2, uh, p)[0]
    k4 = f(t + h, x + h * k3, u1, p)[0]
    step = ca.Function("rk4_step", [x, t, h, p, u0, uh, u1], [x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)])
    outs = f(t, x, u0, p)[1:]
    out_fun = ca.Function("outputs", [x, t, p, u0], [ca.vertcat(*outs) if outs else ca.SX(0, 1)])
    # one output interval: the substeps in a loop (one step's code), the outputs at its start
    xm, tm, hm, pm = ca.MX.sym("x", nx), ca.MX.sym("t"), ca.MX.sym("h"), ca.MX.sym("p", npar)
    qm = ca.MX.sym("u", nu * (2 * substeps + 1))
    Q = ca.reshape(qm, nu, 2 * substeps + 1)
    steps = step.mapaccum("rk4_substeps", substeps)
    Xs = steps(xm, tm + hm * ca.DM(np.arange(substeps)).T, ca.repmat(hm, 1, substeps), ca.repmat(pm, 1, substeps),
               Q[:, 0:2 * substeps:2], Q[:, 1:2 * substeps:2], Q[:, 2:2 * substeps + 1:2])
    interval = ca.Function("rk4_interval", [xm, tm, hm, pm, qm], [Xs[:, -1], out_fun(xm, tm, pm, Q[:, 0])])
    loop = interval.mapaccum("rk4_intervals", chunk)
    X0, T, H, P = ca.MX.sym("x0", nx), ca.MX.sym("t", 1, chunk), ca.MX.sym("h"), ca.MX.sym("p", npar)
    Um = ca.MX.sym("u", nu * (2 * substeps + 1), chunk)
    X, Y = loop(X0, T, ca.repmat(H, 1, chunk), ca.repmat(P, 1, chunk), Um)
    return ca.Function(f"rk4_{model.name}_{substeps}x{chunk}", [X0, T, H, P, Um], [X, Y],
                       ["x0", "t", "h", "p", "u"], ["X", "Y"])


class SampledRK4:
    """Classical RK4 on inputs sampled at the stage times: ``sim(x0, p) -> [X, Y, U]``.

    The run is :data:`RK4_CHUNK` output intervals per call of :func:`rk4_chunk_function`, compiled
    to C (cached on disk by content) when ``jit`` and a compiler allow, else interpreted by
    CasADi (the same arithmetic).  Each call's inputs are sampled by :func:`input_samples`; the
    last call is padded with its last interval's inputs, and its padding discarded.  The samples
    depend on the runway and the grid only, so a simulator keeps them (up to :data:`KEPT_SAMPLES`
    values) and the next run with other parameters or another initial state reuses them.

    Parameters
    ----------
    model, ufun_key, n_steps, dt, substeps, jit
        As for :func:`build_simulator`.

    Attributes
    ----------
    compiled : bool
        Whether the loop runs as compiled C.
    """

    def __init__(self, model, ufun_key, n_steps: int, dt: float, substeps: int, jit: bool = True):
        self.model, self.n, self.dt, self.substeps = model, int(n_steps), float(dt), int(substeps)
        self.runways, self.constants = dict(ufun_key[0]), dict(ufun_key[1])
        _check_inputs(model, self.runways, self.constants)
        fun = rk4_chunk_function(model, self.substeps)
        self.compiled = bool(jit) and jit_available()
        self._loop = CompiledFunction(fun) if self.compiled else (lambda *a: [np.array(v) for v in fun(*a)])
        f = model.dynamics
        self._outputs = lambda x, t, u, p: np.array(ca.vertcat(*f(t, x, u, p)[1:])).ravel()

    def _samples(self):
        """The grid's inputs U (nu, n + 1), then per block of loop calls its first interval, its
        interval indices (padded) and its stage inputs q (nu·(2s + 1), padded): a generator."""
        m, n, dt, s = self.model, self.n, self.dt, self.substeps
        nu, h = len(m.input_names), dt / s
        grid = dt * np.arange(n + 1)
        yield input_samples(m, self.runways, self.constants, grid)
        offsets = 0.5 * h * np.arange(2 * s + 1)
        per_sampling = RK4_CHUNK * max(1, SAMPLES_PER_CALL // (RK4_CHUNK * (2 * s + 1)))  # intervals
        for j0 in range(0, n, per_sampling):  # the inputs of several loop calls sampled at once
            padded = min(per_sampling, -(-(n - j0) // RK4_CHUNK) * RK4_CHUNK)  # whole loop calls
            k = np.minimum(np.arange(j0, j0 + padded), n - 1)  # the padding repeats the last interval
            times = grid[k][:, None] + offsets[None, :]
            q = input_samples(m, self.runways, self.constants, times.ravel()).reshape(nu, padded, 2 * s + 1)
            yield j0, k, q.transpose(2, 0, 1).reshape(-1, padded)

    def __call__(self, x0, p) -> list:
        m, n, dt, s = self.model, self.n, self.dt, self.substeps
        h = dt / s
        p = np.asarray(p, dtype=float).ravel()
        nx = len(m.state_names)
        grid = dt * np.arange(n + 1)
        kept = getattr(self, "_kept", None)
        samples = iter(kept) if kept is not None else self._samples()
        if kept is None and len(m.input_names) * (2 * s + 2) * n <= KEPT_SAMPLES:
            self._kept = kept = list(samples)
            samples = iter(kept)
        U = next(samples)
        X = np.empty((nx, n + 1))
        Y = np.empty((len(m.output_names), n + 1))
        X[:, 0] = x = np.asarray(x0, dtype=float).ravel()
        per_sampling = RK4_CHUNK * max(1, SAMPLES_PER_CALL // (RK4_CHUNK * (2 * s + 1)))  # intervals
        for j0, k, q in samples:
            for k0 in range(j0, min(j0 + per_sampling, n), RK4_CHUNK):
                c = slice(k0 - j0, k0 - j0 + RK4_CHUNK)
                Xc, Yc = self._loop(x, grid[k[c]][None, :], h, p, q[:, c])
                used = min(RK4_CHUNK, n - k0)
                X[:, k0 + 1:k0 + 1 + used] = Xc[:, :used]
                Y[:, k0:k0 + used] = Yc[:, :used]
                x = Xc[:, used - 1]
        Y[:, n] = self._outputs(X[:, n], grid[n], U[:, n], p)
        return [X, Y, U.copy()]


def symbolic_simulator(model, ufun_key, n_steps: int, dt: float, method: str, substeps: int = 1,
                       rtol: float = 1e-8, atol: float = 1e-10, max_step: float = 1e-2) -> ca.Function:
    """The simulator as one CasADi Function ``(x0, p) -> (X, Y, U)``, the runway an expression of time.

    For RK4 it is the rule of :class:`SampledRK4` (which :func:`build_simulator` runs) in one
    graph, to map over parameter variants (``.map(n, "thread", k)``), differentiate or embed in
    an NLP; for CVODES it is what :func:`build_simulator` runs.

    Parameters
    ----------
    model, ufun_key, n_steps, dt, method, substeps, rtol, atol, max_step
        As for :func:`build_simulator`.

    Returns
    -------
    casadi.Function
    """
    runways, constants = (dict(ufun_key[0]), dict(ufun_key[1]))
    ufun = input_function(model, runways, constants)
    f = model.dynamics
    nx, npar = len(model.state_names), len(model.parameter_names)
    x = ca.SX.sym("x", nx)
    p = ca.SX.sym("p", npar)
    t = ca.SX.sym("t")

    def ode(tt, xx):
        return f(tt, xx, ufun(tt), p)[0]

    grid = dt * np.arange(n_steps + 1)
    if method == "rk4":
        h = dt / substeps
        xk = x
        for i in range(substeps):
            ti = t + i * h
            k1 = ode(ti, xk)
            k2 = ode(ti + h / 2, xk + h / 2 * k1)
            k3 = ode(ti + h / 2, xk + h / 2 * k2)
            k4 = ode(ti + h, xk + h * k3)
            xk = xk + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        step = ca.Function("rk4_step", [x, t, p], [xk])
        X0 = ca.MX.sym("x0", nx)
        Pm = ca.MX.sym("p", npar)
        acc = step.mapaccum("rk4_grid", n_steps)
        Xs = acc(X0, ca.DM(grid[:-1]).T, ca.repmat(Pm, 1, n_steps))
        X = ca.horzcat(X0, Xs)
    elif method == "cvodes":
        dae = {"x": x, "p": p, "t": t, "ode": ode(t, x)}
        opts = {"reltol": rtol, "abstol": atol, "max_step_size": max_step, "max_num_steps": 200000,
                "disable_internal_warnings": True}  # a failure raises IntegrationError with its reason
        F = ca.integrator("cvodes_grid", "cvodes", dae, 0.0, grid[1:], opts)
        X0 = ca.MX.sym("x0", nx)
        Pm = ca.MX.sym("p", npar)
        X = ca.horzcat(X0, F(x0=X0, p=Pm)["xf"])
    else:
        raise InputError(f"method must be 'rk4' or 'cvodes', got {method!r}")
    T = ca.DM(grid).T
    U = ufun.map(n_steps + 1)(T)
    outs = f.map(n_steps + 1)(T, X, U, ca.repmat(Pm, 1, n_steps + 1))
    Y = ca.vertcat(*outs[1:]) if len(outs) > 1 else ca.MX(0, n_steps + 1)
    return ca.Function(f"simulate_{model.name}_{method}", [X0, Pm], [X, Y, U], ["x0", "p"], ["X", "Y", "U"])


def locate_cvodes_failure(model, ufun_key, n_steps: int, dt: float, x0, p, rtol: float, atol: float,
                          max_step: float, chunk: int = 100):
    """Re-run a failed CVODES simulation chunk by chunk to find where it fails.

    Parameters
    ----------
    model, ufun_key, n_steps, dt, rtol, atol, max_step
        As for :func:`build_simulator`.
    x0, p : array_like
        Initial state and parameters.
    chunk : int
        Output steps per chunk.

    Returns
    -------
    (float, float, numpy.ndarray)
        Start and end time [s] of the failing chunk and the last state reached (at its start).
    """
    runways, constants = (dict(ufun_key[0]), dict(ufun_key[1]))
    ufun = input_function(model, runways, constants)
    x = ca.SX.sym("x", len(model.state_names))
    pp = ca.SX.sym("p", len(model.parameter_names))
    t = ca.SX.sym("t")
    dae = {"x": x, "p": pp, "t": t, "ode": model.dynamics(t, x, ufun(t), pp)[0]}
    opts = {"reltol": rtol, "abstol": atol, "max_step_size": max_step, "max_num_steps": 200000,
            "disable_internal_warnings": True}
    xk = np.asarray(x0, float)
    for k0 in range(0, n_steps, chunk):
        k1 = min(k0 + chunk, n_steps)
        F = ca.integrator("cvodes_chunk", "cvodes", dae, k0 * dt, [k1 * dt], opts)
        try:
            xk_new = np.array(F(x0=xk, p=p)["xf"]).ravel()
        except RuntimeError:
            return k0 * dt, k1 * dt, xk
        if not np.all(np.isfinite(xk_new)):
            return k0 * dt, k1 * dt, xk
        xk = xk_new
    return n_steps * dt, n_steps * dt, xk
