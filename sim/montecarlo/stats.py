"""Summary statistics of Monte Carlo samples: mean, standard deviation, 95 % confidence interval."""

from __future__ import annotations

import math

import numpy as np

# two-sided 97.5 % Student-t quantiles for 1..4 degrees of freedom (exact to 4 digits)
_T975_SMALL = {1: 12.7062, 2: 4.3027, 3: 3.1824, 4: 2.7764}
_Z975 = 1.959963984540054


def t975(df: int) -> float:
    """97.5 % quantile of Student's t with ``df`` degrees of freedom.

    Table for df <= 4, Cornish–Fisher expansion (4 terms, absolute error < 3e-4 for df >= 5) beyond.

    Parameters
    ----------
    df : int
        Degrees of freedom, >= 1.

    Returns
    -------
    float
    """
    if df < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {df}")
    if df in _T975_SMALL:
        return _T975_SMALL[df]
    z = _Z975
    g1 = (z**3 + z) / 4
    g2 = (5 * z**5 + 16 * z**3 + 3 * z) / 96
    g3 = (3 * z**7 + 19 * z**5 + 17 * z**3 - 15 * z) / 384
    g4 = (79 * z**9 + 776 * z**7 + 1482 * z**5 - 1920 * z**3 - 945 * z) / 92160
    return z + g1 / df + g2 / df**2 + g3 / df**3 + g4 / df**4


def summarise(values) -> dict:
    """Statistics of one metric over the samples.

    Parameters
    ----------
    values : array_like, shape (N,)

    Returns
    -------
    dict
        ``mean``, ``std`` (ddof 1), ``ci95`` ``[lo, hi]`` of the mean (Student t; NaN for
        N = 1), ``min``, ``p05``, ``median``, ``p95``, ``max``.
    """
    v = np.asarray(values, float)
    n = v.size
    mean = float(v.mean())
    std = float(v.std(ddof=1)) if n > 1 else math.nan
    half = t975(n - 1) * std / math.sqrt(n) if n > 1 else math.nan
    p05, med, p95 = (float(q) for q in np.percentile(v, [5, 50, 95]))
    return {"mean": mean, "std": std, "ci95": [mean - half, mean + half], "min": float(v.min()),
            "p05": p05, "median": med, "p95": p95, "max": float(v.max())}
