"""The metering-pin NLP: the drop test as an RK4 shooting chain in CasADi, over one or several cases.

:func:`rk4_drop` is the drop test (docs/theory/drop-test.md initial state) of the four mechanical
states by classical RK4 with a fixed step, as a CasADi Function of the net orifice areas at the
pin-table knots; :func:`pin_nlp` is the parametric NLP of :func:`sim.oleo.pin.optimise_pin` over
``ncases`` such drop tests (one per landing case) with exact first derivatives by CasADi's
algorithmic differentiation through every chain.
"""

from __future__ import annotations

from functools import lru_cache

import casadi as ca

from ...core.model import Model

#: mechanical states integrated by the shooting chain (z1, z2, z1', z2')
_N_MECH = 4
#: outputs of the shooting chain, in order, and the drop-test quantity each NLP epigraph bounds
CHAIN_OUTPUTS = ("strut_force", "stroke", "tyre_force")


@lru_cache(maxsize=4)
def rk4_drop(m: Model, step: float, n_steps: int) -> ca.Function:
    """RK4 drop test as a CasADi Function ``(net_area, p, v0) -> (Fs, s, Ft)``.

    Parameters
    ----------
    m : Model
        An oleo gear with a metering-pin table (``pin_a0 …``).
    step : float
        RK4 step h [s].
    n_steps : int
        Number of steps N (horizon N·h).

    Returns
    -------
    casadi.Function
        Inputs ``net_area`` (knots, 1) [m²] (net orifice area at the pin-table strokes of
        ``p``), ``p`` (n_par, 1) the model parameter vector (its ``Ao`` and ``pin_a*`` entries are
        ignored), ``v0`` [m/s] the sink speed; outputs ``Fs``, ``s`` and ``Ft`` (1, N): strut force
        [N], stroke [m] and tyre force [N] at t = 0, h, …, (N−1)·h from the drop-test initial state
        (docs/theory/drop-test.md).

    Notes
    -----
    The net area ``Ao − Ap(s)`` is set by choosing ``pin_a_k = Ao − net_area_k``; linear
    interpolation of the pin table then gives exactly the interpolated net area, whatever Ao.
    """
    names = m.parameter_names
    knots = pin_knots(m)
    x = ca.SX.sym("x", _N_MECH)
    area = ca.SX.sym("net_area", knots)
    q = ca.SX.sym("p", len(names))
    entries = [q[i] for i in range(len(names))]
    for k in range(knots):
        entries[names.index(f"pin_a{k}")] = q[names.index("Ao")] - area[k]
    p = ca.vertcat(*entries)
    u = ca.DM.zeros(len(m.input_names))
    zeros = ca.SX.zeros(len(m.state_names) - _N_MECH)
    rows = [m.output_names.index(n) for n in CHAIN_OUTPUTS]

    def model(xx):
        return m.dynamics(0.0, ca.vertcat(xx, zeros), u, p)

    out = model(x)
    k1 = out[0][:_N_MECH]
    k2 = model(x + step / 2 * k1)[0][:_N_MECH]
    k3 = model(x + step / 2 * k2)[0][:_N_MECH]
    k4 = model(x + step * k3)[0][:_N_MECH]
    xn = x + step / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
    one = ca.Function("rk4_drop_step", [x, area, q], [xn, ca.vertcat(*[out[1 + i] for i in rows])],
                      {"max_num_dir": 1})
    chain = one.mapaccum("rk4_drop_chain", n_steps, {"max_num_dir": 1})
    A, Q, v0 = ca.MX.sym("net_area", knots), ca.MX.sym("p", len(names)), ca.MX.sym("v0")
    s0 = -Q[names.index("P0")] * Q[names.index("Aa")] / Q[names.index("kstop")]
    x0 = ca.vertcat(-s0, 0.0, -v0, -v0)
    _, Y = chain(x0, ca.repmat(A, 1, n_steps), ca.repmat(Q, 1, n_steps))
    return ca.Function("rk4_drop", [A, Q, v0], [Y[0, :], Y[1, :], Y[2, :]], ["net_area", "p", "v0"],
                       ["Fs", "s", "Ft"], {"max_num_dir": 1})


def pin_knots(m: Model) -> int:
    """Number of metering-pin table knots of model ``m`` (0 if it has no table).

    Parameters
    ----------
    m : Model

    Returns
    -------
    int
    """
    return sum(1 for n in m.parameter_names if n.startswith("pin_a"))


@lru_cache(maxsize=8)
def pin_nlp(m: Model, step: float, n_steps: int, ncases: int = 1, quantity: str = "strut_force") -> dict:
    """The parametric metering-pin NLP over ``ncases`` drop tests.

    Parameters
    ----------
    m : Model
        An oleo gear sized for the pin table (``pin_a0 …``).
    step : float
        RK4 step [s].
    n_steps : int
        RK4 steps per drop test.
    ncases : int
        Number of drop tests (landing cases).
    quantity : {"strut_force", "tyre_force"}
        What the epigraph variable bounds: the peak strut force, or the peak tyre force (the
        load factor when its scale is the case's weight m·g).

    Returns
    -------
    dict
        ``{"x", "p", "f", "g"}``: ``x = [a/Ao_ref (knots), F]``, ``p = [per case (model p, v0,
        scale), Ao_ref, w]``, ``f = F + w·Σ(Δ²a)²``, ``g = [Y_c(t_k)/scale_c − F for every case and
        step, s_c(t_k)/s_max for every case and step, Δ²a]``.
    """
    if quantity not in ("strut_force", "tyre_force"):
        raise ValueError(f"quantity must be 'strut_force' or 'tyre_force', got {quantity!r}")
    names = m.parameter_names
    npar, per = len(names), len(names) + 2
    a = ca.MX.sym("a", pin_knots(m))                  # net area / Ao_ref
    F = ca.MX.sym("F")                                # peak / scale
    P = ca.MX.sym("P", ncases * per + 2)
    ao_ref, w = P[ncases * per], P[ncases * per + 1]
    chain = rk4_drop(m, step, n_steps)
    which = CHAIN_OUTPUTS.index(quantity)
    bounds, strokes = [], []
    for c in range(ncases):
        q, v0, scale = P[c * per:c * per + npar], P[c * per + npar], P[c * per + npar + 1]
        out = chain(a * ao_ref, q, v0)
        bounds.append(out[which].T / scale - F)
        strokes.append(out[1].T / q[names.index("s_max")])
    d2 = a[2:] - 2 * a[1:-1] + a[:-2]
    g = ca.vertcat(*bounds, *strokes, d2)
    return {"x": ca.vertcat(a, F), "p": P, "f": F + w * ca.sumsqr(d2), "g": g}


def feasible_start(m: Model, step: float, n_steps: int, a0, ao_ref: float, runs, lo: float,
                   margin: float = 0.01, iterations: int = 40):
    """A starting pin that meets every stroke bound of the NLP: ``a0`` itself, or ``a0`` scaled down.

    IPOPT started from a pin whose drop tests overrun their stroke bound (the base gear at a sink
    speed above its design, e.g. 3.66 m/s) spends its iterations restoring feasibility and can
    run out of them; a smaller orifice (more damping) shortens the stroke.  When ``a0`` breaks a
    bound, the largest factor ``t`` in ``[lo / min(a0), 1]`` for which the pin ``t·a0`` keeps every
    RK4 drop test (:func:`rk4_drop`) within ``(1 − margin)`` of its bound is found by stepping
    down 10 % at a time to the first feasible factor and bisecting (the stroke grows with the
    orifice area); ``t·a0`` keeps the shape of ``a0``, so it meets the smoothness bound whenever
    ``a0`` does.

    Parameters
    ----------
    m : Model
        The oleo gear of the NLP.
    step : float
        RK4 step [s].
    n_steps : int
        RK4 steps per drop test.
    a0 : array_like
        Starting net orifice areas at the knots relative to ``ao_ref`` [-].
    ao_ref : float
        Area scale [m²].
    runs : sequence of (numpy.ndarray, float, float, float)
        Per drop test: model parameter vector, sink speed v0 [m/s], s_max [m] and the stroke bound
        as a fraction of s_max [-].
    lo : float
        Lower bound of the relative net area [-].
    margin : float
        Relative distance kept from the stroke bounds (default 1 %).
    iterations : int
        Bisection steps after the first feasible factor.

    Returns
    -------
    a : numpy.ndarray
        The start (``a0`` unchanged when it is feasible) [-].
    worst : float
        The largest ratio of max stroke to its bound over the drop tests at ``a`` [-]; above 1
        when no factor in the bounds meets every stroke bound (the smallest orifice allowed still
        overruns: the problem has no feasible pin of this shape).
    """
    import numpy as np

    chain = rk4_drop(m, step, n_steps)
    a0 = np.asarray(a0, dtype=float)

    def worst(t: float) -> float:
        return max(float(np.max(np.asarray(chain(t * a0 * ao_ref, q, v0)[1]))) / (s_max * limit)
                   for q, v0, s_max, limit in runs)

    w = worst(1.0)
    if w <= 1.0:
        return a0, w
    t_min, t_hi, t_lo, best = lo / float(np.min(a0)), 1.0, None, w
    t = 1.0
    while t_lo is None and t > t_min:  # down in 10 % steps to the first feasible factor
        t = max(0.9 * t, t_min)
        w = worst(t)
        if w <= 1.0 - margin:
            t_lo = t
        else:  # NaN (a gas volume exhausted) counts as infeasible
            t_hi = t
            best = min(best, w) if w == w else best
    if t_lo is None:
        return t_min * a0, best
    for _ in range(iterations):  # worst(t_lo) <= 1 - margin < worst(t_hi)
        mid = 0.5 * (t_lo + t_hi)
        if worst(mid) <= 1.0 - margin:
            t_lo = mid
        else:
            t_hi = mid
    return t_lo * a0, worst(t_lo)
