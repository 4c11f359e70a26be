"""Structural modes at s = 0 of a controlled gear's linearised loop, and the loop without them.

Two feedback structures put an eigenvalue exactly at 0 that no runway excites or no output sees,
whatever the gains:

- an unused integrator: a PID with Ki = 0 (a static-gain controller) keeps its integral state xi,
  x' = A x with A e_xi = 0 and no output reading xi (a right null vector v of A with C v = 0);
- an invariant: the integral of a rate signal is that signal's displacement, so the PID of the body
  velocity z1' with its integral xi = ∫ −z1' dt has d(xi + z1)/dt = 0 (a left null vector w of A with
  wᵀ B_y = 0: the runway never moves xi + z1, it is the set point the controller holds).

Neither mode is part of the loop's response: its stationary covariance, its damping and its decay
rate are those of the loop restricted to the complement (x = Q ξ, Q an orthonormal basis of the
complement of every such v and w; the restriction Qᵀ A Q is exact since the hyperplane wᵀx = 0 is
invariant under A, and the quotient by v is exact since A v = 0).  :func:`marginal_basis` finds them
for one loop (numerically exact zeros) or for every gain of a tuning at once (the null vectors common
to A(0) and to the gain directions A(e_i) − A(0), A being affine in the gains), and
:func:`reduce` applies the basis.  A zero mode that is both excited and seen (pure rate feedback of a
series jack: the jack position drifts) is not removed: that loop has no stationary state.
"""

from __future__ import annotations

import casadi as ca
import numpy as np

#: relative singular-value threshold of a structural null vector [-] (the bundled loops give exact zeros:
#: the left and right null vectors annihilate the matrices to ~1e-16 of their norm)
NULL_TOLERANCE = 1e-11


def _null(M: np.ndarray) -> np.ndarray:
    """Orthonormal basis (columns) of the right null space of M, shape (M.shape[1], k)."""
    if M.size == 0:
        return np.eye(M.shape[1])
    _, s, vt = np.linalg.svd(M)
    big = s.max() if s.size else 0.0
    rank = int(np.sum(s > NULL_TOLERANCE * big)) if big > 0 else 0
    return vt[rank:].T


def _unit(M: np.ndarray) -> np.ndarray:
    n = np.abs(M).max() if M.size else 0.0
    return M / n if n > 0 else M


def marginal_basis(state_matrices, B, C) -> np.ndarray | None:
    """Orthonormal basis of the loop without its structural zero modes, or None if it has none.

    The invariants (wᵀ A = 0 for every A, wᵀ B = 0) are removed first, by the restriction to
    their complement; then, in the restricted loop, the unseen integrators (A v = 0 for every A,
    C v = 0); and so on until neither remains.  A zero mode with both a left and a right null
    vector is one mode, gone with the restriction.

    Parameters
    ----------
    state_matrices : sequence of array_like, each shape (n, n)
        A of the loop [1/s]; for a tuning, A(0) and the gain directions A(e_i) − A(0).
    B : array_like, shape (n, m)
        Input columns that drive the loop (the runway's y, ẏ).
    C : array_like, shape (p, n)
        Output rows that matter (the objective and every reported output).

    Returns
    -------
    numpy.ndarray, shape (n, r), or None
        Q with orthonormal columns, r < n; None when no mode is removed.
    """
    mats = [_unit(np.asarray(a, float)) for a in state_matrices]
    B, C = _unit(np.atleast_2d(np.asarray(B, float))), _unit(np.atleast_2d(np.asarray(C, float)))
    n = mats[0].shape[0]
    Q = np.eye(n)
    while Q.shape[1]:
        inner = [Q.T @ a @ Q for a in mats]
        N = _null(np.hstack([*inner, Q.T @ B]).T)       # invariants of the restricted loop
        if not N.shape[1]:
            N = _null(np.vstack([*inner, C @ Q]))        # its unseen integrators
        if not N.shape[1]:
            break
        Q = Q @ _null(N.T)                               # the orthogonal complement, within span(Q)
    return Q if Q.shape[1] < n else None


def reduce(basis, A, B=None, C=None):
    """(Qᵀ A Q, Qᵀ B, C Q) for NumPy arrays or CasADi matrices; the inputs unchanged for ``basis`` None.

    Parameters
    ----------
    basis : numpy.ndarray, shape (n, r), or None
    A : shape (n, n)
    B : shape (n, m), optional
    C : shape (p, n), optional

    Returns
    -------
    tuple
        The reduced A, then B and C where given.
    """
    if basis is None:
        out = (A, B, C)
    else:
        Q = basis
        if isinstance(A, (ca.MX, ca.SX, ca.DM)):
            Qd = ca.DM(Q)
            out = (ca.mtimes([Qd.T, A, Qd]), None if B is None else ca.mtimes(Qd.T, B),
                   None if C is None else ca.mtimes(C, Qd))
        else:
            out = (Q.T @ np.asarray(A) @ Q, None if B is None else Q.T @ np.asarray(B),
                   None if C is None else np.asarray(C) @ Q)
    return tuple(x for x, given in zip(out, (True, B is not None, C is not None)) if given)


def runway_inputs(input_names) -> list[int]:
    """Indices of the runway inputs (``y``, ``y_dot``, ``y_<gear>``, ``y_<gear>_dot``) among a model's inputs.

    Parameters
    ----------
    input_names : sequence of str
    """
    return [i for i, n in enumerate(input_names) if n == "y" or n.startswith(("y_", "y_dot"))]


def loop_basis(lin) -> np.ndarray | None:
    """:func:`marginal_basis` of one linearised loop (a :class:`~sim.core.linear.LinearModel`), driven by its runway.

    Parameters
    ----------
    lin : LinearModel
        With its runway inputs and every output it reports.

    Returns
    -------
    numpy.ndarray or None
    """
    return marginal_basis([lin.A], lin.B[:, runway_inputs(lin.input_names)], lin.C)
