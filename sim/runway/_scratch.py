"""Per-thread work arrays for the Monte Carlo batch kernels (internal helper).

The batch synthesis and sampling of 10 s random runways handle arrays of 0.3-6 MB.  Allocated
afresh on every call, each such array is handed out by glibc as new pages (mmap, or the heap top
after a trim) that the kernel zeroes on first touch: measured, a third of the batch synthesis
time was page faults.  :func:`work` returns the same array to the same thread for the same name
and at least the requested rows, so the kernels reuse their memory.  The contents are undefined
on return, and a work array must never escape the function that asked for it.
"""

from __future__ import annotations

import threading

import numpy as np

_local = threading.local()


def work(name: str, rows: int, shape: tuple = (), dtype=float) -> np.ndarray:
    """A per-thread work array of shape ``(rows, *shape)`` (a view of a buffer kept for reuse).

    Parameters
    ----------
    name : str
        The caller's key (one buffer per name and thread).
    rows : int
        Leading dimension wanted; the buffer grows, never shrinks.
    shape : tuple of int
        Trailing dimensions (a different one replaces the buffer).
    dtype : numpy dtype
        Element type.

    Returns
    -------
    numpy.ndarray, shape (rows, *shape)
        C-contiguous; contents undefined.
    """
    arrays = _local.__dict__.setdefault("arrays", {})
    a = arrays.get(name)
    if a is None or a.shape[0] < rows or a.shape[1:] != tuple(shape) or a.dtype != np.dtype(dtype):
        a = arrays[name] = np.empty((max(rows, 1), *shape), dtype)
    return a[:rows]
