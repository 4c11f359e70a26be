"""The drop simulation inside the fit: a fixed-step RK4 chain in CasADi, sampled at a record's times.

The drop test (docs/theory/drop-test.md: tyre touching, strut preloaded on its top-out stop, both
masses at −v0) is integrated on the four mechanical states by classical RK4 with a fixed step h
(chosen by the fit from the oleo step rule of :mod:`sim.oleo.fixed_step` and the records' noise,
:func:`sim.identification.solve.run_fit`), as :func:`sim.oleo.pin.nlp.rk4_drop` does for the metering
pin, so that IPOPT gets exact derivatives by CasADi's algorithmic differentiation through the
chain.  Two things differ from that chain:

* **Switching surfaces.**  The oleo gear's forces jump where the strut leaves or meets an end stop
  (the stop damper ``cstop·ṡ`` switches at s = 0 and s = s_max) and where the tyre touches down
  (``c2·δ'`` at δ = 0).  An RK4 step across such a jump is first-order accurate, and the drop's
  top-out exit a few milliseconds after touchdown put a bias of 1e-5 on a fitted μ whatever the
  step.  Each step therefore predicts, from its first stage, whether one of the surfaces
  ``s = 0``, ``s = s_max``, ``δ = 0`` is crossed within it (a quadratic in τ, two Newton steps);
  if so it integrates to the crossing (one Newton correction on the RK4 arc) and from there to the
  end of the step, the stage states of each part kept on its side of the surface (an RK4 stage
  state is only a first-order estimate of the state, and one that strays across would sample the
  other branch) (:func:`switching_step`).  The branch is a short-circuit ``if_else``: a step without a
  crossing costs one RK4 step.  Against an event-located SciPy solution at rtol 1e-12 the stroke
  then agrees to 4e-12 relative at h = 40 µs and 2e-9 at 250 µs (tests/test_identify.py).
* **The touchdown instant.**  At t = 0 the tyre deflection is exactly 0, where the model's
  one-sided tyre is off; the chain starts its first step from δ = :data:`TOUCHDOWN_DEFLECTION`
  (the right limit) and reports the outputs at t = 0 from the exact initial state.

Samples between grid points are reached by one RK4 step of the remaining length from the grid
point before them.
"""

from __future__ import annotations

from functools import lru_cache

import casadi as ca
import numpy as np

#: mechanical states integrated (z1, z2, z1', z2'); the dissipation meters do not feed back
N_MECH = 4
#: tyre deflection [m] the first step starts from: the right limit of the touchdown instant
TOUCHDOWN_DEFLECTION = 1e-12
#: fraction of the sub-step short of a located crossing at which the first part of a split step stops
_SHORT = 1e-7
#: distance [m] from a surface at which a split step's stage states are kept on their side of it (a
#: few units of rounding of positions of 0.1-1 m)
_MARGIN = 1e-14


def _rhs(m, q):
    """``x4 -> x4'`` of the oleo gear on a flat runway, the meters set to 0 (SX)."""
    zeros = ca.SX.zeros(len(m.state_names) - N_MECH)
    u = ca.DM.zeros(len(m.input_names))
    return lambda x: m.dynamics(0.0, ca.vertcat(x, zeros), u, q)[0][:N_MECH]


def _rk4(f, x, h, k1):
    k2 = f(x + h / 2 * k1)
    k3 = f(x + h / 2 * k2)
    k4 = f(x + h * k3)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


def _surfaces(m, q):
    """The switching surfaces g(z) = c·(z1, z2) + d of the gear: stroke 0, stroke s_max, tyre deflection 0."""
    names = m.parameter_names
    cos = ca.cos(q[names.index("alpha")]) if "alpha" in names else 1.0
    stroke = ca.vertcat(-1.0, 1.0) / cos
    return [(stroke, 0.0), (stroke, -q[names.index("s_max")]), (ca.vertcat(0.0, -1.0), 0.0)]


def _first_crossing(surfaces, x, k1, h):
    """(surface index or −1, τ) of the earliest surface the quadratic Taylor arc of the step crosses in (0, h]."""
    tau, which = ca.SX(h), ca.SX(-1)
    for i, (c, d) in enumerate(surfaces):
        g, gd, gdd = ca.dot(c, x[:2]) + d, ca.dot(c, x[2:4]), ca.dot(c, k1[2:4])
        g_end = g + gd * h + gdd * h * h / 2
        cross = g * g_end < 0
        t = h * g / ca.if_else(cross, g - g_end, 1.0)
        for _ in range(2):  # Newton on the quadratic from the chord
            slope = gd + gdd * t
            t = t - (g + gd * t + gdd * t * t / 2) / ca.if_else(slope == 0, 1.0, slope)
        t = ca.fmin(ca.fmax(t, 0.0), h)
        first = ca.logic_and(cross, t < tau)
        which, tau = ca.if_else(first, i, which), ca.if_else(first, t, tau)
    return which, tau


def _keep_side(c, d, sign, margin=_MARGIN):
    """``x -> x`` with its positions moved, if needed, to the side ``sign`` of the surface c·z + d = 0 (by ``margin``)."""
    def keep(x):
        short = ca.fmax(0.0, margin - sign * (ca.dot(c, x[:2]) + d))
        return ca.vertcat(x[:2] + sign * short * c / ca.dot(c, c), x[2:4])

    return keep


def _rk4_side(f, x, h, k1, keep):
    """RK4 whose stage states are kept on one side of a surface (``keep``): its stages see one branch."""
    k2 = f(keep(x + h / 2 * k1))
    k3 = f(keep(x + h / 2 * k2))
    k4 = f(keep(x + h * k3))
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)


@lru_cache(maxsize=32)
def switching_step(m, h: float) -> ca.Function:
    """One RK4 step of h that splits at a crossed switching surface (module docstring).

    Parameters
    ----------
    m : sim.core.model.Model
        An oleo quarter gear (states z1, z2, z1', z2' first; parameters ``s_max`` and, optionally,
        ``alpha``).
    h : float
        Step [s].

    Returns
    -------
    casadi.Function
        ``(x (4, 1), p (n_par, 1)) -> x_next (4, 1)``.
    """
    npar = len(m.parameter_names)
    x, q = ca.SX.sym("x", N_MECH), ca.SX.sym("p", npar)
    f, surfaces = _rhs(m, q), _surfaces(m, q)
    k1 = f(x)
    which, tau = _first_crossing(surfaces, x, k1, h)
    predict = ca.Function("id_predict", [x, q], [k1, which, tau])
    K1, W, T = ca.SX.sym("k1", N_MECH), ca.SX.sym("which"), ca.SX.sym("tau")
    plain = ca.Function("id_plain", [x, q, K1, W, T], [_rk4(f, x, h, K1)])

    def pick(values):
        return ca.if_else(W == 0, values[0], ca.if_else(W == 1, values[1], values[2]))

    c = ca.vertcat(pick([s[0][0] for s in surfaces]), pick([s[0][1] for s in surfaces]))
    d = pick([s[1] for s in surfaces])
    g0, gd0 = ca.dot(c, x[:2]) + d, ca.dot(c, x[2:4])
    before = ca.if_else(g0 != 0, ca.sign(g0), -ca.sign(gd0))  # the side the step starts on
    keep_before, keep_after = _keep_side(c, d, before), _keep_side(c, d, -before)
    xa = _rk4_side(f, x, T, K1, keep_before)
    g, gd = ca.dot(c, xa[:2]) + d, ca.dot(c, xa[2:4])
    t_cross = ca.fmin(ca.fmax(T - g / ca.if_else(gd == 0, 1.0, gd), 0.0), h)  # one Newton step on the RK4 arc
    t_a = t_cross * (1 - _SHORT)
    xa = keep_before(_rk4_side(f, x, t_a, K1, keep_before))
    # the rest of the step from the right limit: its first stage just across the surface, every stage beyond it
    split = ca.Function("id_split", [x, q, K1, W, T], [_rk4_side(f, xa, h - t_a, f(keep_after(xa)), keep_after)])
    X, Q = ca.MX.sym("x", N_MECH), ca.MX.sym("p", npar)
    k1m, wm, tm = predict(X, Q)
    nxt = ca.if_else(wm >= 0, split(X, Q, k1m, wm, tm), plain(X, Q, k1m, wm, tm), True)
    return ca.Function("id_step", [X, Q], [nxt])


@lru_cache(maxsize=32)
def _chain(m, h: float, n: int) -> ca.Function:
    """n switching steps of h (:func:`switching_step`) as one ``mapaccum`` (built once per process: 0.3 s)."""
    return switching_step(m, h).mapaccum("id_chain", n)


@lru_cache(maxsize=32)
def _partial_step(m) -> ca.Function:
    """``(x, p, τ) -> x(τ)``: one plain RK4 step of length τ (to a sample between grid points)."""
    x, q, tau = ca.SX.sym("x", N_MECH), ca.SX.sym("p", len(m.parameter_names)), ca.SX.sym("tau")
    f = _rhs(m, q)
    return ca.Function("id_partial", [x, q, tau], [_rk4(f, x, tau, f(x))])


@lru_cache(maxsize=32)
def _outputs(m, channels: tuple) -> ca.Function:
    """``(x, p) -> y (len(channels), 1)``: the channels at a mechanical state (``body_displacement`` is z1)."""
    x, q = ca.SX.sym("x", N_MECH), ca.SX.sym("p", len(m.parameter_names))
    out = m.dynamics(0.0, ca.vertcat(x, ca.SX.zeros(len(m.state_names) - N_MECH)), ca.DM.zeros(len(m.input_names)), q)
    rows = [x[0] if c == "body_displacement" else out[1 + m.output_names.index(c)] for c in channels]
    return ca.Function("id_outputs", [x, q], [ca.vertcat(*rows)])


def initial_state(m, q, v0):
    """The drop-test initial state as a CasADi expression of the parameters (:func:`sim.oleo.drop.drop_initial_state`).

    Parameters
    ----------
    m : sim.core.model.Model
    q : casadi.MX, shape (n_par, 1)
        Parameter vector.
    v0 : casadi.MX
        Sink speed [m/s].

    Returns
    -------
    casadi.MX, shape (4, 1)
        z1 = P0·Aa·cos α / kstop (the top-out preload), z2 = 0, z1' = z2' = −v0.
    """
    names = m.parameter_names
    cos = ca.cos(q[names.index("alpha")]) if "alpha" in names else 1.0
    z1 = q[names.index("P0")] * q[names.index("Aa")] * cos / q[names.index("kstop")]
    return ca.vertcat(z1, 0.0, -v0, -v0)


def steps_for(times: np.ndarray, h: float) -> tuple[np.ndarray, np.ndarray, int]:
    """Grid point before each sample, the remaining time to it, and the steps the chain needs.

    Parameters
    ----------
    times : numpy.ndarray, shape (K,)
        Sample times [s], increasing, >= 0.
    h : float
        Step [s].

    Returns
    -------
    index : numpy.ndarray of int, shape (K,)
    rest : numpy.ndarray, shape (K,)
        In [0, h) [s]; 0 for a sample on the grid (to 1e-9 h).
    n_steps : int
    """
    index = np.floor(times / h + 1e-9).astype(int)
    rest = times - index * h
    rest[np.abs(rest) < 1e-9 * h] = 0.0
    n_steps = max(1, int(index.max()))
    return index, rest, n_steps


def record_outputs(m, h: float, times: np.ndarray, channels: tuple, q, v0):
    """The channels of a drop test at the sample times, as a CasADi expression of (q, v0).

    Parameters
    ----------
    m : sim.core.model.Model
        An oleo quarter gear, built for the parameter set's table sizes.
    h : float
        RK4 step [s].
    times : numpy.ndarray, shape (K,)
        Sample times [s] from touchdown.
    channels : tuple of str
        Channel names (:data:`sim.identification.records.CHANNELS`).
    q : casadi.MX, shape (n_par, 1)
        Parameter vector (may depend on the fitted parameters).
    v0 : casadi.MX or float
        Sink speed [m/s].

    Returns
    -------
    casadi.MX, shape (len(channels), K)
    """
    index, rest, n = steps_for(np.asarray(times, float), h)
    x0 = initial_state(m, q, v0)
    start = x0 + ca.vertcat(0.0, -TOUCHDOWN_DEFLECTION, 0.0, 0.0)
    chain = _chain(m, h, n)
    X = ca.horzcat(start, chain(start, ca.repmat(q, 1, n)), x0)  # column n + 1: the exact initial state
    cols = np.where((index == 0) & (rest == 0.0), n + 1, index)
    Xs = X[:, cols.tolist()]
    k = len(cols)
    if np.any(rest > 0):
        Xs = _partial_step(m).map(k)(Xs, ca.repmat(q, 1, k), ca.DM(rest).T)
    return _outputs(m, tuple(channels)).map(k)(Xs, ca.repmat(q, 1, k))
