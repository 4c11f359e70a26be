"""Thread helpers for the Monte Carlo batch kernels (internal): per-thread work arrays, and a
``cached_property`` that does not serialise threads.

Work arrays.

The batch synthesis and sampling of 10 s random runways handle arrays of 0.3-6 MB.  Allocated
afresh on every call, each such array is handed out by glibc as new pages (mmap, or the heap top
after a trim) that the kernel zeroes on first touch: measured, a third of the batch synthesis
time was page faults.  :func:`work` returns the same array to the same thread for the same name
and at least the requested rows, so the kernels reuse their memory.  The contents are undefined
on return, and a work array must never escape the function that asked for it.
"""

from __future__ import annotations

import functools
import sys
import threading

import numpy as np

_local = threading.local()
_MISSING = object()

if sys.version_info >= (3, 12):
    cached_property = functools.cached_property
else:
    class cached_property(functools.cached_property):
        """:func:`functools.cached_property` without the lock Python 3.11 holds while computing.

        Python 3.11's lock is one per decorated function, shared by every instance: threads that
        synthesise different runway batches waited for each other (measured: two threads ran a
        Monte Carlo chunk's synthesis no faster than one).  Python 3.12 removed that lock; this is
        its behaviour: two threads asking one instance at once may both compute the (equal) value.
        """

        def __get__(self, instance, owner=None):
            if instance is None:
                return self
            cache = instance.__dict__
            val = cache.get(self.attrname, _MISSING)
            if val is _MISSING:
                val = cache[self.attrname] = self.func(instance)
            return val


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
