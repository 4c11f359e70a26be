"""Frequency response of the runway-driven state space and the log-frequency Simpson rule of the
transfer-function integrals ``∫ |H(j2πf)|² G(f) df``."""

from __future__ import annotations

import math

import numpy as np


def frequency_response(A, B, C, D, omega) -> np.ndarray:
    """Effective transfer function from runway elevation Y(jω) to the outputs.

    ``H(jω) = C (jωI − A)⁻¹ (B[:, 0] + jω B[:, 1]) + D[:, 0] + jω D[:, 1]``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, 2)
        Columns for y [m] and ẏ [m/s].
    C : array_like, shape (m, n)
    D : array_like, shape (m, 2)
    omega : array_like, shape (k,)
        Angular frequencies [rad/s].

    Returns
    -------
    numpy.ndarray, complex, shape (k, m)
        Output per metre of runway elevation [output unit / m].
    """
    A, B, C, D = (np.atleast_2d(np.asarray(M, dtype=float)) for M in (A, B, C, D))
    w = np.asarray(omega, dtype=float).ravel()
    s = 1j * w
    n = A.shape[0]
    M = s[:, None, None] * np.eye(n)[None] - A[None]
    beff = B[None, :, 0] + s[:, None] * B[None, :, 1]  # (k, n)
    X = np.linalg.solve(M, beff[..., None])[..., 0]  # (k, n)
    return X @ C.T + D[None, :, 0] + s[:, None] * D[None, :, 1]


def log_simpson(f_lo, f_hi, points_per_decade):
    """Log-uniform frequency grid and Simpson weights for ∫ g(f) df = Σ w_i g(f_i).

    Simpson's rule in u = ln f on an odd number of points (at least ``points_per_decade`` per
    decade, at least 3): ∫ g df = ∫ f g(f) du, so the weights include the factor f.

    Parameters
    ----------
    f_lo, f_hi : float
        Band [Hz], 0 < f_lo < f_hi.
    points_per_decade : int or float

    Returns
    -------
    f : numpy.ndarray, shape (k,)
        Frequencies [Hz].
    w : numpy.ndarray, shape (k,)
        Weights [Hz].

    Examples
    --------
    >>> f, w = log_simpson(1.0, 100.0, 200)
    >>> round(float(w @ f), 3)  # ∫ f df from 1 to 100 Hz = (100² − 1) / 2
    4999.5
    """
    k = max(3, int(math.ceil(math.log10(f_hi / f_lo) * points_per_decade)))
    f = np.geomspace(f_lo, f_hi, k + 1 - k % 2)  # odd count
    u = np.log(f)
    w = np.ones(f.size)
    w[1:-1:2] = 4.0
    w[2:-1:2] = 2.0
    return f, w * (u[1] - u[0]) / 3.0 * f


def _tf_integral(A, B, C, D, psd_fn, f_lo, f_hi, points_per_decade, chunk=20000):
    f, w = log_simpson(f_lo, f_hi, points_per_decade)
    wG = w * psd_fn(f)
    out = np.zeros(C.shape[0])
    for i in range(0, f.size, chunk):  # chunks bound the memory of H
        sl = slice(i, i + chunk)
        H = frequency_response(A, B, C, D, 2 * np.pi * f[sl])
        out += np.tensordot(wG[sl], np.abs(H) ** 2, axes=(0, 0))
    return out
