"""Matrix exponentials of a stack of small matrices in a few batched NumPy products.

:func:`scipy.linalg.expm` of a (k, n, n) stack costs about 25 µs per matrix in its per-matrix
Python steps, more than a whole compiled 5-s run of the passive gear.  Here each matrix is
scaled by 2^-j so that its 1-norm is <= 1/4 (matrices with the same j are processed together,
so a matrix's result does not depend on the rest of the stack), a degree-12 Taylor polynomial
(truncation <= 0.25^13/13! ≈ 2 × 10⁻¹⁸ relative) is evaluated by Horner's rule and squared j
times, each step one batched product.
"""

from __future__ import annotations

import numpy as np

#: Taylor degree of :func:`expm_stack`
DEGREE = 12


def expm_stack(M: np.ndarray) -> np.ndarray:
    """e^M of every matrix of a stack.

    Parameters
    ----------
    M : numpy.ndarray, shape (k, n, n)

    Returns
    -------
    numpy.ndarray, shape (k, n, n)

    Examples
    --------
    >>> import numpy as np
    >>> bool(np.allclose(expm_stack(np.array([[[0.0, 1.0], [0.0, 0.0]]])), [[1.0, 1.0], [0.0, 1.0]]))
    True
    """
    M = np.asarray(M, dtype=float)
    norm = np.abs(M).sum(axis=-2).max(axis=-1, initial=0.0)
    js = np.where(norm > 0.25, np.ceil(np.log2(np.maximum(norm, 0.25) / 0.25)), 0).astype(int)
    out = np.empty_like(M)
    for j in np.unique(js):          # each matrix with its own scaling: its result does not depend on the stack
        sel = js == j
        out[sel] = _scaled_taylor(M[sel], int(j))
    return out


def _scaled_taylor(M: np.ndarray, j: int) -> np.ndarray:
    X = M / 2.0 ** j
    eye = np.broadcast_to(np.eye(M.shape[-1]), M.shape)
    E = eye + X / DEGREE
    for d in range(DEGREE - 1, 0, -1):
        E = eye + (X @ E) / d
    for _ in range(j):
        E = E @ E
    return E
