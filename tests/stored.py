"""Comparison of numbers computed now with numbers stored from another machine (``tests/data/``).

A stored table is compared with a tolerance, never bit for bit: NumPy dispatches its transcendental
kernels (the cos/sin of the runway synthesis, exp, log) to SIMD code chosen per CPU at import time
(baseline SSE, AVX2, AVX-512), and the last bits of those kernels differ between the paths.  Between
an AVX-512 machine and the AVX2 machine that wrote ``montecarlo_reference.npz`` the Monte Carlo
tables differ by at most 8.9e-16 relative (7.3e-12 absolute; a few units in the last place after
10 s of RK4 at 1 ms).  ``RTOL`` = 1e-10 leaves five orders of magnitude for longer runs and other
CPUs and is still six below a physical change (a 0.1 % stiffer strut moves the class-E table's
metrics by 2.7e-4 to 8.9e-4 relative; ``test_the_tolerance_catches_a_physical_change``).  An entry that is zero
or nearly so (a column of zeros, a mean that cancels) is held to an absolute floor of ``FLOOR``
times its column's largest magnitude.  Bit-identity is required only between results computed in
the same run on the same machine (local vs threads vs chunk sizes vs Dask vs a resumed store).
"""

from __future__ import annotations

import numpy as np

#: relative tolerance of a stored table entry: SIMD libm round-off (above), not physics
RTOL = 1e-10
#: absolute floor of an entry, as a fraction of its column's largest magnitude (zero entries)
FLOOR = 1e-12


def assert_close_to_stored(got, stored, columns, label: str) -> None:
    """Raise AssertionError naming the worst entry when ``got`` leaves the stored table's tolerance.

    Parameters
    ----------
    got, stored : array_like, shape (n_samples, n_columns)
        The table computed now and the stored one.
    columns : sequence of str, length n_columns
        Column names, for the message.
    label : str
        The case, for the message.
    """
    got, stored = np.asarray(got, float), np.asarray(stored, float)
    assert got.shape == stored.shape, f"{label}: shape {got.shape}, stored {stored.shape}"
    scale = np.abs(stored).max(axis=0, initial=0.0)
    bound = RTOL * np.abs(stored) + FLOOR * scale
    excess = np.abs(got - stored) - bound
    if np.any(excess > 0) or not np.array_equal(np.isnan(got), np.isnan(stored)):
        i, j = np.unravel_index(np.nanargmax(excess), excess.shape)
        raise AssertionError(f"{label}: {columns[j]} of sample {i} is {got[i, j]!r}, stored {stored[i, j]!r} "
                             f"(|diff| {abs(got[i, j] - stored[i, j]):.3g} > {bound[i, j]:.3g} allowed)")
