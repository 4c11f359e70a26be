"""The discrete recursion ξ_{k+1} = Φ ξ_k + Γ w_k, r_k = C_r ξ_k + D_r w_k over a run, in blocks of steps.

A step-by-step loop would cost one tiny matrix product per step.  Here the run is cut into
blocks of L steps; within a block every response row is a linear function of the block's start
state and of its L input vectors, so

    R_b = W_b Hᵀ + ξ_{bL} Oᵀ      (H: L·n_r × L·n_w lower block-Toeplitz of C_r Φ^{m−1} Γ and D_r;
                                   O: rows C_r Φ^m)

is one BLAS matrix product for all blocks at once (and, when the input is shared, for all
parameter samples at once), and only the block start states are chained sequentially:
ξ_{(b+1)L} = Φ^L ξ_{bL} + W_b Qᵀ, one batched small product per block over every sample.  The
flops are about L times those of the plain recursion, but run at BLAS speed; the result is the
same recursion (the same exact discretisation) to round-off.
"""

from __future__ import annotations

import numpy as np


def block_operators(Phi, Gam, Cr, Dr, L: int):
    """The block matrices of :func:`segments` for k samples.

    Parameters
    ----------
    Phi : numpy.ndarray, shape (k, nx, nx)
    Gam : numpy.ndarray, shape (k, nx, nw)
    Cr : numpy.ndarray, shape (k, nr, nx)
    Dr : numpy.ndarray, shape (k, nr, nw)
    L : int
        Steps per block.

    Returns
    -------
    H : numpy.ndarray, shape (k, nr·L, L·nw)
        Input-to-response map of a block (row r·L + m, column j·nw + c).
    O : numpy.ndarray, shape (k, nr·L, nx)
        Start-state-to-response map (row r·L + m).
    Q : numpy.ndarray, shape (k, L·nw, nx)
        Transposed input-to-next-start-state map.
    PhiL : numpy.ndarray, shape (k, nx, nx)
        Φ^L.
    """
    k, nx, nw = Gam.shape
    nr = Cr.shape[1]
    pw = [np.broadcast_to(np.eye(nx), (k, nx, nx))]
    for _ in range(L):
        pw.append(Phi @ pw[-1])
    O = np.stack([Cr @ pw[m] for m in range(L)], axis=2)                 # (k, nr, L, nx)
    imp = np.zeros((k, 2 * L, nr, nw))                                    # imp[d] for lag d, 0 for d < 0
    imp[:, 0] = Dr
    CG = [Cr @ pw[d - 1] @ Gam for d in range(1, L)]
    if CG:
        imp[:, 1:L] = np.stack(CG, axis=1)
    lag = np.arange(L)[:, None] - np.arange(L)[None, :]                  # m − j
    Hb = imp[:, np.where(lag >= 0, lag, 2 * L - 1)]                      # (k, L(m), L(j), nr, nw)
    H = np.ascontiguousarray(Hb.transpose(0, 3, 1, 2, 4).reshape(k, nr * L, L * nw))
    Q = np.concatenate([pw[L - 1 - j] @ Gam for j in range(L)], axis=2)   # (k, nx, L·nw)
    return H, np.ascontiguousarray(O.reshape(k, nr * L, nx)), np.ascontiguousarray(Q.transpose(0, 2, 1)), pw[L]


def blocked_inputs(W, L: int) -> np.ndarray:
    """Input vectors w_0 .. w_n grouped into blocks of L steps (zero-padded at the end).

    Parameters
    ----------
    W : numpy.ndarray, shape (n+1, nw) or (k, n+1, nw)
    L : int

    Returns
    -------
    numpy.ndarray, shape (nb, L·nw) or (k, nb, L·nw), nb = ceil((n+1)/L)
    """
    n1, nw = W.shape[-2:]
    nb = -(-n1 // L)
    pad = np.zeros(W.shape[:-2] + (nb * L, nw))
    pad[..., :n1, :] = W
    return pad.reshape(W.shape[:-2] + (nb, L * nw))


def segments(Phi, Gam, Cr, Dr, xi0, W, L: int = 16, blocks_per_segment: int = 128):
    """Response rows r_k = C_r ξ_k + D_r w_k of ξ_{k+1} = Φ ξ_k + Γ w_k for k samples, segment by segment.

    Parameters
    ----------
    Phi, Gam, Cr, Dr : numpy.ndarray
        Shapes (k, nx, nx), (k, nx, nw), (k, nr, nx), (k, nr, nw).
    xi0 : numpy.ndarray, shape (k, nx)
        Start states.
    W : numpy.ndarray, shape (n+1, nw) or (k, n+1, nw)
        Input vectors w_0 .. w_n, shared by the samples or one sequence per sample.
    L : int
        Steps per block (a speed setting; the result does not depend on it beyond round-off).
    blocks_per_segment : int
        Blocks per yielded segment (bounds the memory: k · nr · L · blocks doubles).

    Yields
    ------
    (int, int, numpy.ndarray)
        First and last-plus-one block b0, b1 and the rows of steps b·L + m for b0 <= b < b1,
        shape (k, nr, L, b1 − b0) (``[:, r, m, b − b0]``).  Steps past n (the padding of the last
        block) are included and must be ignored: there are ``nb·L − (n+1)`` of them at the end.
    """
    k, nx = xi0.shape
    nr = Cr.shape[1]
    H, O, Q, PhiL = block_operators(Phi, Gam, Cr, Dr, L)
    Wb = blocked_inputs(W, L)
    nb = Wb.shape[-2]
    ends = (Wb @ Q).transpose(1, 2, 0).copy()                           # (nb, nx, k)
    PL = PhiL.transpose(1, 2, 0).copy()                                   # (nx, nx, k)
    starts = np.empty((nb, nx, k))                                        # structure of arrays over samples
    starts[0] = xi0.T
    for b in range(nb - 1):
        starts[b + 1] = np.einsum("ijk,jk->ik", PL, starts[b]) + ends[b]
    starts = starts.transpose(2, 1, 0)                                    # (k, nx, nb)
    HO = np.concatenate([H, O], axis=2)                                   # (k, nr·L, L·nw + nx)
    lw = Wb.shape[-1]
    for b0 in range(0, nb, blocks_per_segment):
        b1 = min(nb, b0 + blocks_per_segment)
        rhs = np.empty((k, lw + nx, b1 - b0))                              # [inputs of the blocks; start states]
        rhs[:, :lw] = np.swapaxes(Wb[..., b0:b1, :], -1, -2)
        rhs[:, lw:] = starts[:, :, b0:b1]
        yield b0, b1, (HO @ rhs).reshape(k, nr, L, b1 - b0)


def time_major(seg: np.ndarray) -> np.ndarray:
    """A segment of :func:`segments` as rows in time order.

    Parameters
    ----------
    seg : numpy.ndarray, shape (k, nr, L, b1 − b0)

    Returns
    -------
    numpy.ndarray, shape (k, L·(b1 − b0), nr)
    """
    k, nr, L, nbs = seg.shape
    return seg.transpose(0, 3, 2, 1).reshape(k, nbs * L, nr)


def response(Phi, Gam, Cr, Dr, xi0, W, L: int = 16) -> np.ndarray:
    """Every row of :func:`segments` in time order.

    Parameters
    ----------
    Phi, Gam, Cr, Dr, xi0, W, L
        As for :func:`segments`.

    Returns
    -------
    numpy.ndarray, shape (k, n+1, nr)
    """
    n1 = W.shape[-2]
    return np.concatenate([time_major(r) for _, _, r in segments(Phi, Gam, Cr, Dr, xi0, W, L)], axis=1)[:, :n1]
