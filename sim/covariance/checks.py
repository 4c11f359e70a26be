"""Argument checks shared by the RMS methods: the state-space model (u = [y, ẏ], stable A) and the speed."""

from __future__ import annotations

import numpy as np

from ..errors import InputError, UnstableError
from ..runway import psd as _psd


def _system(A, B, C, D, names):
    try:
        A = np.atleast_2d(np.asarray(A, dtype=float))
        B = np.atleast_2d(np.asarray(B, dtype=float))
        C = np.atleast_2d(np.asarray(C, dtype=float))
        D = np.atleast_2d(np.asarray(D, dtype=float))
    except (TypeError, ValueError) as exc:
        raise InputError(f"state-space matrices must be real numeric arrays: {exc}") from None
    n = A.shape[0]
    if A.shape != (n, n):
        raise InputError(f"A must be square (n, n), got shape {A.shape}")
    if B.shape != (n, 2):
        raise InputError(f"B must have shape (n, 2) = ({n}, 2) for u = [y, yd], got {B.shape}")
    m = C.shape[0]
    if C.shape != (m, n):
        raise InputError(f"C must have shape (m, n) = (m, {n}), got {C.shape}")
    if D.shape != (m, 2):
        raise InputError(f"D must have shape (m, 2) = ({m}, 2), got {D.shape}")
    for name, M in (("A", A), ("B", B), ("C", C), ("D", D)):
        if not np.all(np.isfinite(M)):
            raise InputError(f"{name} must be finite, got non-finite entries")
    names = [str(s) for s in names]
    if len(names) != m or len(set(names)) != m:
        raise InputError(f"need {m} distinct output names (one per row of C), got {names!r}")
    lam = np.linalg.eigvals(A)
    if np.any(lam.real >= 0):
        worst = lam[np.argmax(lam.real)]
        raise UnstableError(
            f"stationary response needs a stable A (all Re(λ) < 0 1/s), got eigenvalue {worst:.6g}"
        )
    return A, B, C, D, names


def _speed(speed) -> float:
    return _psd._finite_positive("speed", speed, "m/s")
