"""Stability-margin constraints of a linearised closed loop from its Lyapunov equation.

The Routh–Hurwitz conditions (:func:`routh_first_column`) are exact but
numerically unusable beyond ~8 states: the characteristic polynomial of a 16-state aircraft loop
with poles from 0.3 to 500 rad/s has coefficients over tens of decades.  The Lyapunov equation of
the σ-shifted loop is well conditioned instead.  In balanced, time-scaled coordinates

    Ã = T⁻¹ (A + σI) T / ω0,        Ãᵀ P + P Ã + I = 0

(T = diag(t) fixed from :func:`sim.covariance.balance_scaling` at the start, ω0 = :data:`OMEGA0`),
P is positive definite exactly when every eigenvalue of A has Re < −σ (Lyapunov's theorem), and
approaching the margin (a pair or a real pole reaching Re = −σ) trace P → +∞.  The constraints:

- **size**: trace P ≤ :data:`TRACE_RATIO` × its value at the start, written as the smooth
  c0 = (R·tr0/trace P − 1)/(R − 1) ≥ 0 (1 at the start, 0 on the bound).  trace P is the energy
  ∫ ‖exp(Ãs)‖²_F ds of the σ-shifted free response, so the bound keeps the slowest modes a
  little inside the margin (0.0046 1/s for the default pitch_active tuning, R = 10): close
  enough to leave the optimum where it would be, far enough that IPOPT's steps past the active
  constraint (an interior-point method's iterates are not feasible until it converges) do not
  reach the guard below;
- **definiteness guard**: trace P alone is not a certificate: with a pair past the margin,
  P gets a negative direction whose share of trace P shrinks as the pair moves further out,
  so trace P can be positive and small there.  The LDLᵀ pivots d_k of P (all > 0 ⇔ P ≻ 0)
  enter c0 as the term 1e-12·Σ log(d_k / d_k0): negligible (< 1e-9) where P ≻ 0, NaN where P
  is indefinite, so IPOPT rejects such a trial point and cuts its step back.  The term's own
  derivative is left out of the NLP's derivatives (``casadi.no_grad``): it is a guard, not a
  constraint, and its derivative code was a quarter of the default PID design's C.  The pivots are
  computed without pivoting, which is backward stable for a positive definite P, and P is
  well conditioned wherever the size bound holds (λmax ≤ trace P ≤ R·tr0 and, from the
  equation, λmin ≥ 1/(2‖Ã‖)), so their signs are reliable.

P solves the n² × n² Kronecker-sum system inside the CasADi graph (sparse QR; exact derivatives
by implicit differentiation).

**Damping sector.**  Every eigenvalue λ of A has damping ratio ζ(λ) = −Re λ/|λ| > ζmin exactly
when the real 2n × 2n matrix

    S(A) = [[sin θ · A,  cos θ · A], [−cos θ · A,  sin θ · A]],     cos θ = ζmin,

is Hurwitz (its eigenvalues are λ·e^{±i(π/2 − θ)}: λ rotated towards the imaginary axis by the
complement of the sector's half-angle θ; Gutman and Jury's D-stability of a conic sector), so the
same Lyapunov construction on S(A) (:func:`sector_matrix`, with σ = 0) constrains the
closed-loop damping smoothly and with exact derivatives.
"""

from __future__ import annotations

import functools

import casadi as ca
import numpy as np

from ..covariance import balance_scaling, solve_lyapunov
from ..errors import InputError

#: time scale of the Lyapunov equation [rad/s] (Ã has entries O(1) for poles ≲ ω0)
OMEGA0 = 100.0
#: largest trace P relative to the start (bounds cond P, see the module docstring)
TRACE_RATIO = 10.0
#: largest trace P of the sector form relative to the start: the trace is dominated by the slow
#: modes, so the R of the decay form would hold the least damped mode ~0.014 inside the floor
#: (measured on the default quarter tuning at ζmin = 0.25); at 1e4 the gap is below 1e-3
SECTOR_TRACE_RATIO = 1e4
#: weight of the definiteness guard Σ log(d_k / d_k0) in the size constraint
GUARD_WEIGHT = 1e-12


def lyapunov_margin(A, margin, A0, margin_value: float, parameter, *, name: str = "lyapunov",
                    trace_ratio: float = TRACE_RATIO):
    """Stability-margin constraint c0(θ) ≥ 0 (⇒ every eigenvalue of A has Re < −σ).

    Parameters
    ----------
    A : casadi.MX, shape (n, n)
        Linearised closed-loop state matrix as a function of the decision variables [1/s].
    margin : casadi.MX or float
        σ [1/s] in the graph (a symbolic problem parameter keeps one compiled NLP for every σ).
    A0 : array_like, shape (n, n)
        Value of A at the start [1/s]; must satisfy the margin strictly.
    margin_value : float
        Value of σ [1/s].
    parameter : callable
        ``parameter(name, value) -> casadi.MX`` registering a symbolic problem parameter
        (:meth:`~sim.active.shooting.ShootingProblem.parameter`): the balancing and the start's
        values are parameters, so the compiled NLP does not depend on them.
    name : str
        Prefix of the problem parameters registered (two constraints in one problem need two).
    trace_ratio : float
        R, the largest trace P relative to the start (> 1).

    Returns
    -------
    casadi.MX, shape (1, 1)
        c0 (1 at the start); c0 ≥ 0 and finite ⇒ every eigenvalue of A has Re < −σ.

    Raises
    ------
    InputError
        The start is not σ-stable (max Re λ(A0) ≥ −σ).
    """
    A0 = np.asarray(A0, float)
    n = A0.shape[0]
    worst = float(np.linalg.eigvals(A0).real.max())
    if not worst < -margin_value:
        raise InputError(f"the starting gains must be stable with the margin: max Re(eigenvalue) must be "
                         f"< {-margin_value:g} 1/s, got {worst:.6g} 1/s")
    t = balance_scaling(A0 + margin_value * np.eye(n))
    a0 = (A0 + margin_value * np.eye(n)) / t[:, None] * t[None, :] / OMEGA0
    P0 = solve_lyapunov(a0.T, np.eye(n))
    ts = parameter(f"{name}_scaling", t)
    tr0 = parameter(f"{name}_trace_start", np.trace(P0))
    inv_d0 = parameter(f"{name}_pivots_start", 1.0 / np.array(ldl_pivots(n)(P0)).ravel())
    At = ca.mtimes([ca.diag(1.0 / ts), A + margin * ca.DM.eye(n), ca.diag(ts)]) / OMEGA0
    P = lyapunov_solution(At)
    size = (trace_ratio * tr0 / ca.trace(P) - 1.0) / (trace_ratio - 1.0)
    # NaN unless P ≻ 0; no derivative (see the module docstring)
    return size + ca.no_grad(GUARD_WEIGHT * ca.sum1(ca.log(ldl_pivots(n)(P) * inv_d0)))


def sector_matrix(A, zeta_min: float):
    """The real 2n × 2n matrix S(A) that is Hurwitz exactly when every eigenvalue of A has ζ > ζmin.

    Parameters
    ----------
    A : numpy.ndarray or casadi.MX/SX, shape (n, n)
        State matrix [1/s].
    zeta_min : float or casadi.MX
        Damping-ratio floor, 0 ≤ ζmin < 1 (checked when a number; symbolic for a floor that is a
        decision variable or a problem parameter).

    Returns
    -------
    same type as ``A``, shape (2n, 2n)

    Raises
    ------
    InputError
        ζmin outside [0, 1).

    Examples
    --------
    >>> lam = np.linalg.eigvals(sector_matrix(np.array([[0.0, 1.0], [-1.0, -0.2]]), 0.25))
    >>> bool(lam.real.max() > 0)  # ζ = 0.1 < 0.25: outside the sector
    True
    """
    if isinstance(zeta_min, (ca.MX, ca.SX)):
        s, c = ca.sqrt(1.0 - zeta_min ** 2), zeta_min
    else:
        if not 0.0 <= zeta_min < 1.0:
            raise InputError(f"damping-ratio floor zeta_min must satisfy 0 <= zeta_min < 1, got {zeta_min!r}")
        s, c = float(np.sqrt(1.0 - zeta_min ** 2)), float(zeta_min)  # sin θ, cos θ with cos θ = ζmin
    if isinstance(A, np.ndarray):
        return np.block([[s * A, c * A], [-c * A, s * A]])
    return ca.vertcat(ca.horzcat(s * A, c * A), ca.horzcat(-c * A, s * A))


def damping_ratios(A) -> np.ndarray:
    """Damping ratio ζ = −Re λ / |λ| of every eigenvalue λ of A (ζ = 0 for λ = 0: the edge of every sector).

    Parameters
    ----------
    A : array_like, shape (n, n)
        State matrix [1/s].

    Returns
    -------
    numpy.ndarray, shape (n,)
        ζ [-] in the order of ``numpy.linalg.eigvals``.
    """
    lam = np.linalg.eigvals(np.asarray(A, float))
    mag = np.abs(lam)
    return np.where(mag > 0, -lam.real / np.where(mag > 0, mag, 1.0), 0.0)


def sector_margin(A, zeta, A0, zeta_value: float, parameter, *, name: str = "sector",
                  trace_ratio: float = SECTOR_TRACE_RATIO):
    """Damping constraint c(θ) ≥ 0 (⇒ every eigenvalue of A has ζ > ζmin): :func:`lyapunov_margin`
    of the sector matrix S(A) (:func:`sector_matrix`) with σ = 0.

    Parameters
    ----------
    A : casadi.MX, shape (n, n)
        Linearised closed-loop state matrix as a function of the decision variables [1/s].
    zeta : casadi.MX or float
        The floor ζmin in the graph (a decision variable or a problem parameter).
    A0 : array_like, shape (n, n)
        Value of A at the start [1/s]; its eigenvalues must all have ζ > ``zeta_value``.
    zeta_value : float
        Value of the floor at the start, 0 ≤ ζ < 1.
    parameter : callable
        As in :func:`lyapunov_margin`.
    name : str
        Prefix of the problem parameters registered.
    trace_ratio : float
        As in :func:`lyapunov_margin`.

    Returns
    -------
    casadi.MX, shape (1, 1)
        1 at the start; ≥ 0 and finite ⇒ every eigenvalue of A has ζ > ζmin.

    Raises
    ------
    InputError
        The start is not inside the sector.
    """
    A0 = np.asarray(A0, float)
    worst = float(damping_ratios(A0).min())
    if not worst > zeta_value:
        raise InputError(f"the start must be inside the damping sector: every closed-loop damping ratio must be "
                         f"> {zeta_value:g}, got {worst:.6g}")
    return lyapunov_margin(sector_matrix(A, zeta), 0.0, sector_matrix(A0, zeta_value), 0.0, parameter, name=name,
                           trace_ratio=trace_ratio)


def lyapunov_solution(At, Q=None):
    """P of Ãᵀ P + P Ã + Q = 0 (MX, exact derivatives through the sparse QR solve).

    The n² × n² Kronecker-sum system ``(I ⊗ Ãᵀ + Ãᵀ ⊗ I) vec P = −vec Q`` is solved by sparse QR.
    A covariance ``A P + P Aᵀ + B Bᵀ = 0`` is ``lyapunov_solution(A.T, B @ B.T)``.

    Parameters
    ----------
    At : casadi.MX or casadi.DM, shape (n, n)
    Q : casadi.MX or casadi.DM or array_like, shape (n, n), optional
        Symmetric right-hand side (default the identity).

    Returns
    -------
    casadi.MX, shape (n, n)
    """
    n = At.shape[0]
    eye = ca.DM.eye(n)
    Q = eye if Q is None else Q
    K = ca.kron(eye, At.T) + ca.kron(At.T, eye)
    return ca.reshape(ca.solve(K, -ca.vec(Q), "qr"), n, n)


@functools.lru_cache(maxsize=None)
def ldl_pivots(n: int) -> ca.Function:
    """SX Function P (n × n, symmetric) -> the n pivots d of P = L D Lᵀ (no pivoting).

    All d_k > 0 ⇔ P ≻ 0 (Sylvester: d_k = det P_k / det P_(k-1)).

    Parameters
    ----------
    n : int

    Returns
    -------
    casadi.Function
    """
    P = ca.SX.sym("P", n, n)
    L = [[None] * n for _ in range(n)]
    d = []
    for j in range(n):
        dj = P[j, j] - sum(L[j][k] ** 2 * d[k] for k in range(j))
        d.append(dj)
        for i in range(j + 1, n):
            L[i][j] = (P[i, j] - sum(L[i][k] * L[j][k] * d[k] for k in range(j))) / dj
    return ca.Function("ldl_pivots", [P], [ca.vertcat(*d)])


def charpoly(A):
    """Characteristic polynomial coefficients [c0, ..., cn] (cn = 1) by Faddeev–LeVerrier.

    Parameters
    ----------
    A : casadi.MX or SX or DM, shape (n, n)

    Returns
    -------
    list
        Coefficients, lowest degree first, as CasADi expressions.
    """
    n = A.shape[0]
    c = [None] * (n + 1)
    c[n] = 1.0
    Mk = ca.DM.zeros(n, n)
    eye = ca.DM.eye(n)
    for k in range(1, n + 1):
        Mk = ca.mtimes(A, Mk) + c[n - k + 1] * eye
        c[n - k] = -ca.trace(ca.mtimes(A, Mk)) / k
    return c


def routh_first_column(c):
    """First column of the Routh array of Σ c_k s^k (lowest degree first), entries 1..n.

    The polynomial is Hurwitz iff every entry (and c_n) is > 0.

    Parameters
    ----------
    c : list
        Coefficients c0..cn.

    Returns
    -------
    casadi expression, shape (n, 1)
    """
    n = len(c) - 1
    hi = list(reversed(c))   # c_n, c_{n-1}, ..., c_0
    r0 = hi[0::2]
    r1 = hi[1::2]
    width = len(r0)
    r0 = r0 + [0.0] * (width - len(r0))
    r1 = r1 + [0.0] * (width - len(r1))
    col = [r1[0]]
    for _ in range(n - 1):
        r2 = [(r1[0] * r0[j + 1] - r0[0] * r1[j + 1]) / r1[0] for j in range(width - 1)] + [0.0]
        col.append(r2[0])
        r0, r1 = r1, r2
    return ca.vertcat(*col)
