"""Monte Carlo metrics of a linear model on spline runways by the exact per-phase recursion, compiled.

The path of :meth:`sim.montecarlo.engines.exact.DiscreteBatch.evaluate_runways` when every
tyre's profile is a (possibly delayed) :class:`~sim.runway.RandomRunway` whose knot pattern on
the output grid is periodic (:func:`sim.numerics.exact.spline.tyre_pattern`) and the model has no
other inputs: per parameter sample the exact per-phase matrices of :mod:`sim.numerics.exact.spline`
(one matrix exponential per distinct sub-interval length, batched over samples), then the
compiled loop of :mod:`sim.numerics.exact.kernel` reads each realisation's B-spline coefficients
directly (no input sampling), :data:`~sim.numerics.exact.kernel.LANES` samples per call, calls spread
over a thread pool (the C loop releases the GIL).
"""

from __future__ import annotations

import threading

import numpy as np

from ...numerics.exact import kernel as dk
from ...numerics.exact.discretise import _mapped
from ...numerics.exact.expm import expm_stack
from ...numerics.exact.spline import coefficient_stream, delay_kicks, phase_matrices, spline_leaf, stream_layout, tyre_pattern
from ..signals import ground_inputs
from .common import map_items

#: samples per worker task (matrices for the task are built in the worker)
TASK = 256


def spline_plan(batch, mappings):
    """The per-tyre patterns shared by every sample, or None when the compiled spline path does not apply.

    Parameters
    ----------
    batch : DiscreteBatch
    mappings : list of dict
        Per sample, ground-input name → RunwayInput.

    Returns
    -------
    dict or None
        ``tyres`` [(iy, iyd, TyrePattern)], ``leaves`` per sample the RandomRunway of each tyre,
        ``layout`` per tyre (shift, length, off).
    """
    m = batch.model
    ground = ground_inputs(m)
    if len(ground) * 2 != len(m.input_names):        # held (non-runway) inputs: not on this path
        return None
    t_end = batch.n_steps * batch.dt
    keys, leaves = None, []
    for mp in mappings:
        row, key = [], []
        for g in ground:
            leaf = spline_leaf(mp[g])
            if leaf is None:
                return None
            mp[g].check_covers(t_end)
            rw, delay = leaf
            row.append(rw)
            key.append((rw.grid_spacing / rw.speed, rw.start + delay))
        if keys is None:
            keys = key
        elif key != keys:                             # another speed, spacing or delay: not one pattern
            return None
        leaves.append(row)
    tyres = []
    for g, (tau, t0) in zip(ground, keys):
        pat = tyre_pattern(tau, t0, batch.dt)
        if pat is None:
            return None
        tyres.append((m.input_names.index(g), m.input_names.index(f"{g}_dot"), pat))
    if len({t[2].P for t in tyres}) != 1:
        return None
    n1 = batch.n_steps + 1
    return {"tyres": tyres, "leaves": leaves, "layout": [stream_layout(t[2], n1) for t in tyres]}


#: parameter sets whose matrices a simulator keeps (the same set recurs in every task of a run without
#: uncertainty; with uncertainty each task has its own and the cache only holds the last ones)
KEEP = 4
_KEEP_LOCK = threading.Lock()


def _matrices(batch, Pu, tyres):
    """Φ, E, F, C_s and the phase terms of the parameter rows ``Pu`` (ku, np), kept per simulator."""
    key = (Pu.shape, Pu.tobytes(), tuple(tyres))
    kept = batch.kept_matrices
    with _KEEP_LOCK:
        hit = kept.get(key)
    if hit is not None:
        return hit
    m, ku = batch.model, Pu.shape[0]
    nx, nu = len(m.state_names), len(m.input_names)
    A, B = _mapped(m.jacobians, ku, np.zeros((nx, ku)), np.zeros((nu, ku)), Pu.T)
    Cs, Ds = batch._signal_rows(Pu)
    Phi = expm_stack(A * batch.dt)
    E, F, terms = phase_matrices(A, B, Cs, Ds, tyres)
    out = (Phi, E, F, Cs, terms)
    with _KEEP_LOCK:
        kept[key] = out
        while len(kept) > KEEP:
            kept.popitem(last=False)
    return out


def _task(batch, x0, P, leaves, plan):
    """Metrics of the samples of one task (P: (k, np), leaves: k rows of RandomRunway per tyre)."""
    m, tyres, layout = batch.model, plan["tyres"], plan["layout"]
    k, n1, L = P.shape[0], batch.n_steps + 1, dk.LANES
    kp = -(-k // L) * L
    P = np.vstack([P, np.repeat(P[-1:], kp - k, axis=0)])
    leaves = list(leaves) + [leaves[-1]] * (kp - k)
    nx = len(m.state_names)
    # samples with equal parameters share their matrices (all of them in a run without uncertainty);
    # each row's matrices are computed on their own, so sharing them changes no bit
    Pu, inv = np.unique(P, axis=0, return_inverse=True)
    inv = inv.reshape(-1)
    Phi, E, F, Cs, terms = _matrices(batch, Pu, tyres)
    off = np.array([lay[2] for lay in layout], dtype=np.int64)       # (ng, P); windows read to the largest Q
    adv = np.array([t[2].K for t in tyres])
    window = batch.n_steps * batch.dt - batch.t_skip
    out = np.empty((kp, 2 * Cs.shape[1]))
    X0 = np.broadcast_to(x0, (L, nx))
    for a in range(0, kp, L):
        sl = inv[a:a + L]                                              # the lanes' rows of the shared matrices
        per_tyre = [[coefficient_stream(leaves[a + j][g], shift, length) for j in range(L)]
                    for g, (shift, length, _) in enumerate(layout)]
        kicks: dict = {}
        for g, ((_, _, pat), (shift, _, _)) in enumerate(zip(tyres, layout)):
            if pat.n0 >= 0:                                            # no delayed start: nothing to correct
                continue
            sub_terms = [[[t[sl] for t in row] for row in tg] for tg in terms]
            for step, (kx, kr) in delay_kicks(pat, g, sub_terms, F[sl], per_tyre[g], shift, n1).items():
                px, pr = kicks.get(step, (0.0, 0.0))
                kicks[step] = (px + kx, pr + kr)
        streams = [s for tg in per_tyre for s in tg]                   # [stream][lane] of this group
        ks = sorted(kicks)
        kx = np.stack([kicks[s][0] for s in ks], axis=1) if ks else np.zeros((L, 0, nx))
        kr = np.stack([kicks[s][1] for s in ks], axis=1) if ks else np.zeros((L, 0, Cs.shape[1]))
        kick = (np.array(ks, dtype=np.int64), kx, kr)
        out[a:a + L] = dk.metrics(X0, Phi[sl], E[sl], F[sl], Cs[sl], streams, off, adv, batch._trapezoid, window,
                                  shared=False, kicks=kick, fq=4)
    return out[:k]


def spline_metrics(batch, x0, P, plan, n_threads: int = 1) -> np.ndarray:
    """Metrics (k, m) of k samples on their spline runways (see :func:`spline_plan`).

    Parameters
    ----------
    batch : DiscreteBatch
    x0 : numpy.ndarray, shape (nx,)
    P : numpy.ndarray, shape (k, np)
    plan : dict
        From :func:`spline_plan`.
    n_threads : int

    Returns
    -------
    numpy.ndarray, shape (k, m)
    """
    k = P.shape[0]
    size = batch.chunk or min(TASK, max(dk.LANES, -(-k // max(1, int(n_threads)) // dk.LANES) * dk.LANES))
    starts = list(range(0, k, size))

    def one(a):
        return _task(batch, x0, P[a:a + size], plan["leaves"][a:a + size], plan)

    return np.vstack(map_items(one, starts, n_threads))
