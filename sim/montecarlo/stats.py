"""Summary statistics of Monte Carlo samples: mean, standard deviation, 95 % confidence interval."""

from __future__ import annotations

import math

import numpy as np


def t975(df: int) -> float:
    """97.5 % quantile of Student's t with ``df`` degrees of freedom (``scipy.stats.t.ppf``, exact).

    Parameters
    ----------
    df : int
        Degrees of freedom, >= 1.

    Returns
    -------
    float

    Examples
    --------
    >>> round(t975(9), 4)
    2.2622
    """
    if df < 1:
        raise ValueError(f"degrees of freedom must be >= 1, got {df}")
    from scipy.stats import t as student_t  # here: scipy.stats costs ~0.7 s to import

    return float(student_t.ppf(0.975, df))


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
