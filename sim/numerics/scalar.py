"""Scalar root and maximum on a bracket, without importing ``scipy.optimize`` (docs/dev/numerics.md).

``import scipy.optimize`` loads its linear programming, ``scipy.linalg`` and ``scipy.fft``: about
0.5 s, a tenth of the default PID design's warm call, for two scalar routines on the critical
path (the Ziegler–Nichols ultimate gain, the loop figures).  :func:`brent_root` is Brent's method
in the form of SciPy's ``brentq`` (the same iteration, stopping rule and arithmetic, so the
same root to the last bit; the tests compare them); :func:`golden_max` is a golden-section search.

Examples
--------
>>> from sim.numerics.scalar import brent_root, golden_max
>>> round(brent_root(lambda x: x * x - 2.0, 1.0, 2.0), 12)
1.414213562373
>>> round(golden_max(lambda x: -(x - 0.3) ** 2, 0.0, 1.0), 9)
0.3
"""

from __future__ import annotations

import math

from ..errors import InputError, LandingGearError

#: the golden-section ratio (3 − √5) / 2
_GOLDEN = (3.0 - math.sqrt(5.0)) / 2.0


def brent_root(f, a: float, b: float, *, xtol: float = 2e-12, rtol: float = 8.881784197001252e-16,
               maxiter: int = 100) -> float:
    """A root of ``f`` in [a, b], where f(a) and f(b) differ in sign (Brent's method).

    Parameters
    ----------
    f : callable
        float -> float.
    a, b : float
        The bracket.
    xtol, rtol : float
        The root is returned when the bracket is below ``xtol + rtol·|x|`` (SciPy's defaults).
    maxiter : int
        Most iterations.

    Returns
    -------
    float

    Raises
    ------
    InputError
        f(a) and f(b) of the same sign, or non-positive tolerances.
    LandingGearError
        No convergence within ``maxiter`` iterations.
    """
    if not (xtol > 0 and rtol > 0):
        raise InputError(f"xtol and rtol must be > 0, got {xtol!r}, {rtol!r}")
    xpre, xcur = float(a), float(b)
    fpre, fcur = float(f(xpre)), float(f(xcur))
    if fpre == 0:
        return xpre
    if fcur == 0:
        return xcur
    if math.copysign(1.0, fpre) == math.copysign(1.0, fcur):
        raise InputError(f"f(a) and f(b) must differ in sign, got f({xpre:g}) = {fpre:g}, f({xcur:g}) = {fcur:g}")
    xblk = fblk = spre = scur = 0.0
    for _ in range(maxiter):
        if fpre != 0 and fcur != 0 and math.copysign(1.0, fpre) != math.copysign(1.0, fcur):
            xblk, fblk = xpre, fpre
            spre = scur = xcur - xpre
        if abs(fblk) < abs(fcur):  # the best point is kept in xcur
            xpre, xcur, xblk = xcur, xblk, xcur
            fpre, fcur, fblk = fcur, fblk, fcur
        delta = (xtol + rtol * abs(xcur)) / 2
        sbis = (xblk - xcur) / 2
        if fcur == 0 or abs(sbis) < delta:
            return xcur
        if abs(spre) > delta and abs(fcur) < abs(fpre):
            if xpre == xblk:  # secant
                stry = -fcur * (xcur - xpre) / (fcur - fpre)
            else:             # inverse quadratic
                dpre = (fpre - fcur) / (xpre - xcur)
                dblk = (fblk - fcur) / (xblk - xcur)
                stry = -fcur * (fblk * dblk - fpre * dpre) / (dblk * dpre * (fblk - fpre))
            if 2 * abs(stry) < min(abs(spre), 3 * abs(sbis) - delta):
                spre, scur = scur, stry
            else:
                spre = scur = sbis
        else:
            spre = scur = sbis
        xpre, fpre = xcur, fcur
        xcur += scur if abs(scur) > delta else (delta if sbis > 0 else -delta)
        fcur = float(f(xcur))
    raise LandingGearError(f"Brent's method did not converge in {maxiter} iterations on [{a:g}, {b:g}]")


def golden_max(f, lo: float, hi: float, *, xatol: float = 1e-12) -> float:
    """The maximiser of a unimodal ``f`` on [lo, hi] (golden-section search).

    Parameters
    ----------
    f : callable
        float -> float.
    lo, hi : float
        The interval.
    xatol : float
        Width of the final interval.

    Returns
    -------
    float
        The better interior point of the final interval.

    Raises
    ------
    InputError
        ``lo > hi`` or ``xatol <= 0``.
    """
    if not lo <= hi or not xatol > 0:
        raise InputError(f"need lo <= hi and xatol > 0, got [{lo!r}, {hi!r}], xatol {xatol!r}")
    a, b = float(lo), float(hi)
    c, d = a + _GOLDEN * (b - a), b - _GOLDEN * (b - a)
    fc, fd = f(c), f(d)
    while b - a > xatol:
        if fc >= fd:  # the maximum is in [a, d]
            b, d, fd = d, c, fc
            c = a + _GOLDEN * (b - a)
            fc = f(c)
        else:         # in [c, b]
            a, c, fc = c, d, fd
            d = b - _GOLDEN * (b - a)
            fd = f(d)
    return c if fc >= fd else d
