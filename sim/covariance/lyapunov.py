"""Continuous Lyapunov equation ``A P + P Aᵀ + Q = 0`` with NumPy, after a diagonal balancing of A."""

from __future__ import annotations

import numpy as np
from scipy.linalg import solve_continuous_lyapunov

from ..errors import InputError


def balance_scaling(A) -> np.ndarray:
    """Diagonal similarity t (powers of 2) that balances row and column norms of ``T⁻¹ A T``.

    T = diag(t); the off-diagonal 2-norms of each row and column of ``A / t[:, None] * t[None, :]``
    are equalised by the classical iteration (one state at a time, at most 20 sweeps), which keeps matrices with mixed
    units and time scales well conditioned for Lyapunov solves.

    Parameters
    ----------
    A : array_like, shape (n, n)

    Returns
    -------
    numpy.ndarray, shape (n,)
        Scale of each state (exact powers of 2, so the similarity is exact in floating point).

    Examples
    --------
    >>> balance_scaling([[0.0, 4.0], [1.0, 0.0]]).tolist()
    [2.0, 1.0]
    """
    A = np.abs(np.atleast_2d(np.asarray(A, dtype=float)))
    n = A.shape[0]
    A = A * (1.0 - np.eye(n))
    t = np.ones(n)
    for _ in range(20):
        changed = False
        for i in range(n):  # one index at a time (Parlett–Reinsch); simultaneous updates overshoot
            r = np.linalg.norm(A[i, :] / t[i] * t)
            c = np.linalg.norm(A[:, i] * t[i] / t)
            if r > 0 and c > 0:
                f = 2.0 ** np.round(0.5 * np.log2(r / c))
                if f != 1.0:
                    t[i] *= f
                    changed = True
        if not changed:
            break
    return t


def solve_lyapunov(A, Q) -> np.ndarray:
    """Solve the continuous Lyapunov equation ``A P + P Aᵀ + Q = 0``.

    Bartels–Stewart (``scipy.linalg.solve_continuous_lyapunov``, O(n³)) after a diagonal
    balancing of A (:func:`balance_scaling`; improves conditioning for mixed units and time
    scales).  The stability-margin constraint of the aircraft PID tuning needs derivatives and
    solves its Lyapunov equation inside the CasADi graph instead (:mod:`sim.active.stability`).

    Parameters
    ----------
    A : array_like, shape (n, n)
        Stable state matrix.
    Q : array_like, shape (n, n)
        Symmetric right-hand side (e.g. ``B W Bᵀ``).

    Returns
    -------
    numpy.ndarray, shape (n, n)
        Symmetric solution P.

    Examples
    --------
    >>> P = solve_lyapunov([[-2.0]], [[4.0]])
    >>> float(P[0, 0])
    1.0
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    n = A.shape[0]
    if A.shape != (n, n) or Q.shape != (n, n):
        raise InputError(f"solve_lyapunov needs square A and Q of equal size, got {A.shape} and {Q.shape}")
    # balance: T = diag(t), Ab = T⁻¹ A T, Qb = T⁻¹ Q T⁻ᵀ, P = T Pb Tᵀ
    t = balance_scaling(A)
    Ab = A / t[:, None] * t[None, :]
    Qb = Q / t[:, None] / t[None, :]
    Pb = solve_continuous_lyapunov(Ab, -Qb)
    P = Pb * t[:, None] * t[None, :]
    return 0.5 * (P + P.T)
