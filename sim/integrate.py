"""Simulators: CasADi Functions ``(x0, p) -> (X, Y)`` on a uniform output grid.

Two schemes, both wrapping the generated ``f(t, x, u, p)`` with the runway inputs as CasADi
expressions of time:

- ``"rk4"``: classical Runge–Kutta with a fixed step dt/substeps (``mapaccum`` over the grid),
  compiled to C through :mod:`sim.compiled` when a compiler exists.  The step count per output interval is chosen from the fastest
  eigenvalue of the linearisation at the initial state so that h·|λ|max ≤ 0.05, which keeps the
  global error at the level of an adaptive solver at rtol 1e-8 (shown in the tests against
  matrix-exponential and CVODES references).
- ``"cvodes"``: SUNDIALS CVODES (BDF, adaptive) at rtol/atol, for stiff or switching models;
  its step is capped at ``max_step`` so that it cannot step over a short runway feature.
"""

from __future__ import annotations

import math
from functools import lru_cache

import casadi as ca
import numpy as np

from .compiled import CompiledFunction, jit_available
from .errors import InputError

#: RK4 accuracy rule: steps per output interval so that h·|λ|max ≤ RK4_H_LAMBDA at the initial
#: state; 0.05 keeps the free-response error below 1e-8 against the matrix exponential (tests).
RK4_H_LAMBDA = 0.05
#: largest fixed-step count per simulated second a run may need before it is refused (10 s of a
#: 4-state model at this rate is 1e7 steps, about a minute interpreted): a stiffer parameter set
#: belongs to the adaptive BDF integrator
MAX_RK4_STEPS_PER_S = 1e6


def input_function(model, runways: dict, constants: dict) -> ca.Function:
    """CasADi Function ``t -> u`` for ``model``.

    Parameters
    ----------
    model : sim.model.Model
    runways : dict
        Ground-input name (e.g. ``"y"``) → :class:`~sim.runway.RunwayInput`; the rate input
        ``"<name>_dot"`` is filled from the same profile.
    constants : dict
        Other input name → constant value (e.g. an open-loop actuator command).

    Returns
    -------
    casadi.Function
    """
    t = ca.SX.sym("t")
    values: dict[str, object] = dict(constants)
    for name, runway in runways.items():
        if name not in model.input_names or f"{name}_dot" not in model.input_names:
            raise InputError(f"model {model.alias!r} has no ground input {name!r}; inputs: {model.input_names}")
        y, yd = runway.expr(t)
        values[name], values[f"{name}_dot"] = y, yd
    unknown = sorted(set(values) - set(model.input_names))
    if unknown:
        raise InputError(f"model {model.alias!r} has no input(s) {unknown}; inputs: {model.input_names}")
    u = ca.vertcat(*[values.get(n, 0.0) for n in model.input_names])
    return ca.Function("u_of_t", [t], [u], ["t"], ["u"])


def rk4_substeps(model, p, x0, dt: float) -> int:
    """RK4 steps per output interval so that h·|λ|max ≤ 0.05 at the initial state.

    Parameters
    ----------
    model : sim.model.Model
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
    model : sim.model.Model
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
    fun = symbolic_simulator(model, ufun_key, n_steps, dt, method, substeps, rtol, atol, max_step)
    if jit and method == "rk4" and jit_available():
        return CompiledFunction(fun)
    return lambda x0, p: [np.array(v) for v in fun(x0, p)]


def symbolic_simulator(model, ufun_key, n_steps: int, dt: float, method: str, substeps: int = 1,
                       rtol: float = 1e-8, atol: float = 1e-10, max_step: float = 1e-2) -> ca.Function:
    """The CasADi Function behind :func:`build_simulator`: ``(x0, p) -> (X, Y, U)``.

    It can be mapped over parameter variants (``.map(n, "thread", k)``), differentiated, or
    embedded in an NLP.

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
