"""Exact discretisation driven by B-spline runways: per-phase matrices on the merged knot/output grid.

A :class:`~sim.runway.RandomRunway` is a uniform cubic B-spline in distance (knot spacing
h_x, coefficients ``_spline._c``), so a tyre's input (y, ẏ) is exactly a cubic in time on every
knot interval of length τ = h_x / V, knots at t0 + j τ (t0 = start + delay).  The knot times and
the output times t_k = k dt cut the run into sub-intervals; on each the input is the cubic of
its knot interval, b(u)·(c_j, …, c_j+3) with b the four cubic B-spline basis functions, ẏ its
exact derivative.  Over a sub-interval of length ℓ starting at spline parameter u_a the state
responds exactly as

    x(end) = e^{Aℓ} x(start) + G_η(ℓ) T(ℓ/τ, u_a) (c_j, …, c_j+3),
    T[m] = (ℓ/τ)^m / m! · b^{(m)}(u_a),   m = 0 … 3

(G_η: Van Loan's response to the Taylor chain η = (y, ℓ y', ℓ² y''/2, ℓ³ y'''/6), as in
:func:`sim.numerics.exact.discretise.discretise`).  Summing the sub-intervals of an output step gives
x_{k+1} = Φ x_k + E_ph · (c_a, …, c_a+Q−1): one matrix per *phase*, because the pattern of
sub-intervals repeats every P output steps when P dt / τ = K is a whole number (class C at
55 m/s, h_x = 1/80 m, 1 ms: P = 5, K = 22; :func:`tyre_pattern` tries P <= :data:`PMAX`).
The signals at t_k are r_k = C_s x_k + F_ph · (c_a, …).  So a parameter sample costs one
matrix exponential per distinct sub-interval length (5 for class C), and a run reads the spline
coefficients directly: no input sampling, and the discretisation is exact (round-off only).

Before t0 (a delayed runway under a rear gear) the elevation is held at y0 = y(0) with ẏ = 0.
The coefficient stream is filled with y0 there, which is exact on every knot interval but the
three before t0 (whose windows mix y0 and the first coefficients); their error is removed by
sparse corrections of the state and signals at the (at most two) output steps concerned
(:func:`delay_kicks`).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from .expm import expm_stack
from ...runway import Delayed, RandomRunway

#: largest period in output steps of the knot/output pattern searched by :func:`tyre_pattern`
PMAX = 64
_TOL = 1e-9


@dataclass(frozen=True)
class TyrePattern:
    """The sub-interval pattern of one tyre's spline input on the output grid.

    Attributes
    ----------
    tau : float
        Knot spacing in time [s].
    t0 : float
        Time of the runway's x = 0 [s] (start plus delay).
    P, K : int
        Output steps per period and knot intervals per period.
    n0 : int
        Knot interval (counted from t0) holding t = 0: floor(−t0/τ).
    pieces : tuple
        Per phase ph = k mod P, the sub-intervals of step k as (i, u_a, length in knots), i the
        knot interval relative to n0 + (k div P)·K.
    Q : int
        Coefficients read per step (window).
    """

    tau: float
    t0: float
    P: int
    K: int
    n0: int
    pieces: tuple
    Q: int

    def first(self, ph: int) -> int:
        """Knot interval (relative) of the output point of phase ``ph``."""
        return self.pieces[ph][0][0]


def tyre_pattern(tau: float, t0: float, dt: float) -> TyrePattern | None:
    """The periodic sub-interval pattern of knots every ``tau`` from ``t0`` on outputs every ``dt``.

    Parameters
    ----------
    tau, t0, dt : float
        Knot spacing, first knot and output interval [s].

    Returns
    -------
    TyrePattern or None
        None when no period P <= :data:`PMAX` output steps holds a whole number of knot intervals.
    """
    ratio = dt / tau
    for P in range(1, PMAX + 1):
        K = round(P * ratio)
        if K >= 1 and abs(P * ratio - K) <= _TOL * K:
            break
    else:
        return None
    f0 = -t0 / tau
    n0 = math.floor(f0 + _TOL)
    phi = max(0.0, f0 - n0) if f0 - n0 > _TOL else 0.0
    pieces = []
    for ph in range(P):
        a, b = ph * K / P + phi, (ph + 1) * K / P + phi
        pts = [a] + [float(j) for j in range(math.floor(a + _TOL) + 1, math.ceil(b - _TOL))] + [b]
        row = []
        for x0, x1 in zip(pts[:-1], pts[1:]):
            i = math.floor(x0 + _TOL)
            u = x0 - i
            row.append((i, u if u > _TOL else 0.0, x1 - x0))
        pieces.append(tuple(row))
    Q = max(row[-1][0] - row[0][0] + 4 for row in pieces)
    return TyrePattern(tau=float(tau), t0=float(t0), P=P, K=K, n0=n0, pieces=tuple(pieces), Q=Q)


def spline_leaf(runway):
    """The random runway under a (possibly delayed) profile and its total delay.

    Parameters
    ----------
    runway : RunwayInput

    Returns
    -------
    tuple of (RandomRunway, float) or None
        The leaf and the sum of the delays [s]; None for any other profile.
    """
    inner, delay = runway, 0.0
    while isinstance(inner, Delayed):
        inner, delay = inner.inner, delay + inner.delay
    return (inner, delay) if isinstance(inner, RandomRunway) else None


def _basis(u: float) -> np.ndarray:
    """b^{(m)}(u), m = 0..3, of the uniform cubic B-spline on one knot interval: shape (4, 4)."""
    return np.array([[(1 - u) ** 3, 3 * u ** 3 - 6 * u ** 2 + 4, -3 * u ** 3 + 3 * u ** 2 + 3 * u + 1, u ** 3],
                     [-3 * (1 - u) ** 2, 9 * u ** 2 - 12 * u, -9 * u ** 2 + 6 * u + 3, 3 * u ** 2],
                     [6 * (1 - u), 18 * u - 12, -18 * u + 6, 6 * u],
                     [-6.0, 18.0, -18.0, 6.0]]) / 6.0


def _chain_response(A, By, Byd, ell: float):
    """e^{A ℓ} and the response G_η (k, nx, 4) to η = (y, ℓ y', ℓ² y''/2, ℓ³ y'''/6) over ℓ [s]."""
    k, nx = A.shape[:2]
    M = np.zeros((k, nx + 4, nx + 4))
    M[:, :nx, :nx] = A * ell
    M[:, :nx, nx] = By * ell
    M[:, :nx, nx + 1] = Byd
    for j in range(3):
        M[:, nx + j, nx + j + 1] = j + 1.0
    F = expm_stack(M)
    return F[:, :nx, :nx], F[:, :nx, nx:]


def phase_matrices(A, B, Cs, Ds, tyres):
    """The per-phase step and signal matrices of every tyre for k parameter samples.

    Parameters
    ----------
    A : numpy.ndarray, shape (k, nx, nx)
    B : numpy.ndarray, shape (k, nx, nu)
    Cs : numpy.ndarray, shape (k, nr, nx)
    Ds : numpy.ndarray, shape (k, nr, nu)
        Monitored signals r = C_s x + D_s u.
    tyres : list of (int, int, TyrePattern)
        Per tyre the input columns of y and ẏ and its pattern (the same P for all).

    Returns
    -------
    E : numpy.ndarray, shape (k, ng, P, nx, Q)
    F : numpy.ndarray, shape (k, ng, P, nr, Q)
        Q the largest window of the tyres (zero-padded).
    pieces : list of list of list of numpy.ndarray
        ``pieces[g][ph][m]`` (k, nx, 4): the response at the step end to the coefficients of
        sub-interval m of phase ph (the terms of E), for :func:`delay_kicks`.
    """
    k, nx = A.shape[:2]
    nr = Cs.shape[1]
    P, Q = tyres[0][2].P, max(t[2].Q for t in tyres)
    E, F = np.zeros((k, len(tyres), P, nx, Q)), np.zeros((k, len(tyres), P, nr, Q))
    cache, terms = {}, []
    for g, (iy, iyd, pat) in enumerate(tyres):
        terms.append([])
        for ph, row in enumerate(pat.pieces):
            ia = row[0][0]
            after = np.broadcast_to(np.eye(nx), (k, nx, nx))
            parts = [None] * len(row)
            for m in range(len(row) - 1, -1, -1):
                i, u, L = row[m]
                key = (g, round(L, 12))
                if key not in cache:
                    cache[key] = _chain_response(A, B[:, :, iy], B[:, :, iyd], L * pat.tau)
                Ph, Ge = cache[key]
                T = (L ** np.arange(4) / np.array([1.0, 1.0, 2.0, 6.0]))[:, None] * _basis(u)
                parts[m] = after @ (Ge @ T)
                E[:, g, ph, :, i - ia:i - ia + 4] += parts[m]
                after = after @ Ph
            b = _basis(row[0][1])
            F[:, g, ph, :, :4] = Ds[:, :, iy, None] * b[0] + Ds[:, :, iyd, None] * (b[1] / pat.tau)
            terms[g].append(parts)
    return E, F, terms


def stream_layout(pat: TyrePattern, n_points: int):
    """Where a tyre's coefficient stream starts and how far the loop reads it.

    Parameters
    ----------
    pat : TyrePattern
    n_points : int
        Output points n + 1.

    Returns
    -------
    shift : int
        Stream index of the spline coefficient ``_c[0]`` (fill y0 before it).
    length : int
        Entries read (the windows of steps 0 … n−1, the first 4 at point n).
    off : numpy.ndarray of int, shape (P,)
        Window start of each phase in period 0.
    """
    shift = max(0, -pat.n0)
    off = np.array([pat.n0 + shift + pat.first(ph) for ph in range(pat.P)], dtype=np.int64)
    n = n_points - 1
    steps = np.arange(max(0, n - pat.P), n)
    last = int((off[steps % pat.P] + (steps // pat.P) * pat.K).max(initial=0)) + pat.Q
    return shift, max(last, int(off[n % pat.P] + (n // pat.P) * pat.K) + 4), off


def coefficient_stream(runway: RandomRunway, shift: int, length: int) -> np.ndarray:
    """The coefficients of one realisation on the stream: y0 before the runway's start, zeros past its end.

    Parameters
    ----------
    runway : RandomRunway
    shift, length : int
        From :func:`stream_layout`.

    Returns
    -------
    numpy.ndarray, shape (>= length,)
        The spline's own coefficient array (no copy) when it needs neither fill nor padding.
    """
    c = runway._spline._c
    if shift == 0 and c.size >= length:
        return c
    s = np.zeros(length)
    s[:shift] = (c[0] + 4.0 * c[1] + c[2]) / 6.0             # y(0): the held elevation before x = 0
    m = min(c.size, length - shift)
    s[shift:shift + m] = c[:m]
    return s


def delay_kicks(pat: TyrePattern, g: int, terms, F, streams, shift: int, n_points: int):
    """Corrections at the start of a delayed runway: the three knot intervals before t0.

    The stream holds y0 before t0, but a knot interval j = −3, −2, −1 reads coefficients
    j .. j+3 that reach past t0; its true input is the constant y0.  The difference is removed
    from the state at the end of each output step that holds such a sub-interval and from the
    signals at an output point that lies in one.

    Parameters
    ----------
    pat : TyrePattern
    g : int
        Tyre index.
    terms : list
        ``pieces`` of :func:`phase_matrices`, for these k samples.
    F : numpy.ndarray, shape (k, ng, P, nr, Q)
    streams : list of numpy.ndarray
        The k samples' coefficient streams of this tyre (:func:`coefficient_stream`).
    shift : int
    n_points : int

    Returns
    -------
    dict
        step index → (state kick (k, nx), signal kick (k, nr)).
    """
    out: dict = {}
    if pat.n0 >= 0:
        return out
    dt = pat.tau * pat.K / pat.P
    y0 = np.array([s[0] for s in streams])[:, None]          # the fill (shift > 0 here)
    k, nx, nr = len(streams), terms[g][0][0].shape[1], F.shape[3]
    for step in range(max(0, math.floor((pat.t0 - 4 * pat.tau) / dt) - 1),
                      min(n_points - 1, math.ceil(pat.t0 / dt) + 1) + 1):
        ph, per = step % pat.P, step // pat.P
        kx, kr, hit = np.zeros((k, nx)), np.zeros((k, nr)), False
        for m, (i, _, _) in enumerate(pat.pieces[ph]):
            J = pat.n0 + per * pat.K + i
            if -3 <= J <= -1:
                d = y0 - np.array([s[J + shift:J + shift + 4] for s in streams])   # true − stream coefficients
                kx += np.einsum("kxc,kc->kx", terms[g][ph][m], d)
                if m == 0:
                    kr += np.einsum("krc,kc->kr", F[:, g, ph, :, :4], d)
                hit = True
        if hit:
            out[step] = (kx, kr)
    return out
