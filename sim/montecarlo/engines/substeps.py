"""RK4 substeps of a Monte Carlo run: the largest that any sample's parameters need (:func:`choose_substeps`)."""

from __future__ import annotations

import math

import numpy as np

#: parameter vectors whose Jacobians are evaluated in one CasADi map call (memory bound)
BLOCK = 4096


def choose_substeps(model, P, x0, dt: float) -> int:
    """RK4 substeps valid for every parameter vector in ``P`` (max of :func:`sim.numerics.integrate.rk4_substeps`).

    Vectorised over the samples: the Jacobians at ``x0`` by one mapped CasADi call per block of
    :data:`BLOCK` rows, the eigenvalues by one stacked :func:`numpy.linalg.eigvals` (LAPACK per
    matrix, as the one-sample function); a row that the one-sample function would refuse (a
    non-finite linearisation, too stiff) is passed to it for its error.

    Parameters
    ----------
    model : sim.core.model.Model
    P : array_like, shape (k, np)
        Parameter vectors [SI].
    x0 : array_like, shape (nx,)
        Initial state.
    dt : float
        Output interval [s].

    Returns
    -------
    int
        Substeps per output interval, >= 1.

    Raises
    ------
    InputError
        From :func:`sim.numerics.integrate.rk4_substeps` for the first sample it refuses.
    """
    from ...numerics.integrate import MAX_RK4_STEPS_PER_S, RK4_H_LAMBDA, rk4_substeps

    P = np.atleast_2d(np.asarray(P, dtype=float))
    if not len(P):
        return 1
    if np.array_equal(P, np.broadcast_to(P[0], P.shape)):  # no uncertainty: one linearisation
        P = P[:1]
    x0 = np.asarray(x0, dtype=float).reshape(-1, 1)
    nx, nu = x0.shape[0], len(model.input_names)
    fastest = np.empty(len(P))
    for a in range(0, len(P), BLOCK):
        block = P[a:a + BLOCK]
        k = len(block)
        A = np.array(model.jacobians.map(k)(np.tile(x0, (1, k)), np.zeros((nu, k)), block.T)[0])
        A = A.reshape(nx, k, nx).transpose(1, 0, 2)  # (nx, nx·k) column blocks -> (k, nx, nx)
        ok = np.all(np.isfinite(A), axis=(1, 2))
        fastest[a:a + k] = np.inf
        if ok.any():
            fastest[a:a + k][ok] = np.abs(np.linalg.eigvals(A[ok])).max(axis=1, initial=0.0)
    bad = ~(fastest / RK4_H_LAMBDA <= MAX_RK4_STEPS_PER_S)
    if bad.any():
        rk4_substeps(model, P[int(np.argmax(bad))], x0.ravel(), dt)  # raises its InputError
    return max(1, math.ceil(dt * float(fastest.max()) / RK4_H_LAMBDA))
