"""Periodic uniform cubic B-spline through equally spaced samples (internal helper).

The interpolation coefficients are found exactly by FFT (the cubic B-spline interpolation
filter ``(c[j-1] + 4 c[j] + c[j+1]) / 6 = y[j]`` is a circular convolution), so no linear
system is solved and construction is O(N log N).  The same spline is evaluated

* in CasADi by :meth:`casadi.Function.bspline` (uniform knots, O(1) "exact" lookup), wrapped
  in a ``never_inline`` Function so that it can be called on SX as well as MX, and
* in NumPy by :meth:`PeriodicCubicSpline.evaluate`, for batch use,

so symbolic and array evaluations agree to round-off.

For Monte Carlo batches (:mod:`sim.runway.random_batch`), :func:`periodic_coefficients` finds
the coefficients of many sample rows at once (one FFT pair over axis 1), and :class:`SplinePlan`
holds the knot indices and basis weights of fixed abscissae, so that evaluating any number of
coefficient sets there is a gather and a weighted sum.  Both give the bits of the one-spline
path (:class:`PeriodicCubicSpline`, the cached plan of the batch simulator before it).
"""

from __future__ import annotations

from functools import lru_cache

import casadi as ca
import numpy as np

from ._scratch import work


class PeriodicCubicSpline:
    """Cubic B-spline interpolating ``y[j]`` at ``x = j h``, periodic with period ``N h``.

    Parameters
    ----------
    values : numpy.ndarray, shape (N,)
        Samples over one period.
    h : float
        Sample spacing (> 0), e.g. [m].
    """

    def __init__(self, values: np.ndarray, h: float):
        y = np.asarray(values, dtype=float).ravel()
        self.n = y.size
        self.h = float(h)
        self.period = self.n * self.h
        k = np.arange(self.n // 2 + 1)
        c = np.fft.irfft(np.fft.rfft(y) * 6.0 / (4.0 + 2.0 * np.cos(2 * np.pi * k / self.n)), n=self.n)
        # coefficients c[-1] .. c[N+2] (periodic extension) so that index j+0..j+3 is valid
        self._c = np.concatenate([c[-1:], c, c[:3]])

    def evaluate(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Value and first derivative on ``[0, period]`` (argument clipped to that interval).

        Parameters
        ----------
        x : array_like, shape (m,)
            Abscissae (e.g. distance [m]).

        Returns
        -------
        s, ds : numpy.ndarray, shape (m,)
            Spline value and derivative d s / d x.
        """
        x = np.clip(np.asarray(x, dtype=float), 0.0, self.period)
        j = np.clip(np.floor(x / self.h).astype(np.int64), 0, self.n - 1)
        u = x / self.h - j
        c = self._c
        c0, c1, c2, c3 = c[j], c[j + 1], c[j + 2], c[j + 3]
        u2, u3 = u * u, u * u * u
        s = (c0 * (1 - u) ** 3 + c1 * (3 * u3 - 6 * u2 + 4) + c2 * (-3 * u3 + 3 * u2 + 3 * u + 1) + c3 * u3) / 6
        ds = (-c0 * (1 - u) ** 2 + c1 * (3 * u2 - 4 * u) + c2 * (-3 * u2 + 2 * u + 1) + c3 * u2) / (2 * self.h)
        return s, ds

    def casadi_function(self, name: str = "runway_spline") -> ca.Function:
        """CasADi Function ``x -> (s(x), ds/dx(x))`` valid on ``[0, period]``.

        Returns
        -------
        casadi.Function
            One scalar input, two scalar outputs; callable on SX, MX and DM.
        """
        m = self.n + 3  # coefficients c[-1] .. c[N+1]
        knots = (np.arange(m + 4) - 3.0) * self.h
        bs = ca.Function.bspline(
            name + "_bs", [knots.tolist()], self._c[:m].tolist(), [3], 1, {"lookup_mode": ["exact"]}
        )
        x = ca.MX.sym("x")
        s = bs(x)
        return ca.Function(name, [x], [s, ca.jacobian(s, x)], ["x"], ["s", "ds"], {"never_inline": True})


def periodic_coefficients(values: np.ndarray, out: np.ndarray | None = None) -> np.ndarray:
    """The coefficients ``c[-1] .. c[N+2]`` of :class:`PeriodicCubicSpline` for every row of ``values``.

    The same operations as the constructor, over axis 1 (:mod:`numpy.fft`: one plan per call
    instead of one per row): ``rfft`` of the rows, ``· 6 / (4 + 2 cos(2π k / N))`` and ``irfft``
    back.  The complex division by the real filter denominator is written as the two real
    products NumPy's complex division performs for a divisor of zero imaginary part
    (``(a · 6) · (1/d)`` for both parts), so every row equals its one-spline ``_c`` bit for bit
    (tests/test_montecarlo_fast.py).

    Parameters
    ----------
    values : numpy.ndarray, shape (k, N)
        Samples over one period, one realisation per row (e.g. elevation [m]).
    out : numpy.ndarray, shape (k, N + 4), optional
        Where to write the result.

    Returns
    -------
    numpy.ndarray, shape (k, N + 4)
        Coefficients, periodic extension included (column ``j`` is ``c[j - 1]``).
    """
    y = np.asarray(values, dtype=float)
    k, n = y.shape
    R = np.fft.rfft(y, axis=1, out=work("spline_rfft", k, (n // 2 + 1,), complex))
    Rf = R.view(float)
    Rf *= 6.0
    Rf *= _inverse_filter(n)
    C = np.empty((k, n + 4)) if out is None else out
    np.fft.irfft(R, n=n, axis=1, out=C[:, 1:n + 1])
    C[:, 0] = C[:, n]
    C[:, n + 1:] = C[:, 1:4]
    return C


@lru_cache(maxsize=8)
def _inverse_filter(n: int) -> np.ndarray:
    """``1 / (4 + 2 cos(2π k / n))`` for k = 0 .. n/2, each repeated for the real and imaginary part."""
    k = np.arange(n // 2 + 1)
    return np.repeat(1.0 / (4.0 + 2.0 * np.cos(2 * np.pi * k / n)), 2)


class SplinePlan:
    """Knot intervals and basis weights of a periodic cubic B-spline at fixed abscissae.

    Built once for abscissae ``x`` (e.g. the distances a tyre reaches at a simulator's input
    times), then applied to any number of coefficient sets of the same knot spacing and count:
    each application is four gathers and two weighted sums, evaluated as
    ``(c0 w0 + c2 w2) + (c1 w1 + c3 w3)`` (the order in which ``numpy.einsum("ij,ij->i")``
    summed the four terms in the one-runway sampler this replaces, so values are bit-identical).

    Parameters
    ----------
    x : array_like, shape (m,)
        Abscissae (e.g. distance [m]); clipped to ``[0, n h]`` as in :meth:`PeriodicCubicSpline.evaluate`.
    h : float
        Knot spacing (> 0), e.g. [m].
    n : int
        Knots per period N.
    length : float
        Derivatives are zero outside ``0 <= x <= length`` (the profile is held there).
    rate : float
        Factor of the derivative (e.g. the speed V [m/s], so that ``ds`` is dy/dt = V dy/dx).
    """

    def __init__(self, x, h: float, n: int, length: float, rate: float = 1.0):
        x = np.asarray(x, dtype=float)
        self.h, self.n, self.size = float(h), int(n), x.size
        xc = np.clip(x, 0.0, self.n * self.h)
        j = np.clip(np.floor(xc / self.h).astype(np.int64), 0, self.n - 1)
        u = xc / self.h - j
        u2, u3 = u * u, u * u * u
        ws = np.stack([(1 - u) ** 3, 3 * u3 - 6 * u2 + 4, -3 * u3 + 3 * u2 + 3 * u + 1, u3]) / 6
        wd = np.stack([-(1 - u) ** 2, 3 * u2 - 4 * u, -3 * u2 + 2 * u + 1, u2]) / (2 * self.h)
        inside = (x >= 0) & (x <= length)
        wd *= (rate * inside)[None, :]
        self.index, self.value_weights, self.rate_weights = j, ws, wd
        self._indices = [j + i for i in range(4)]

    def __call__(self, coefficients, out=None) -> tuple[np.ndarray, np.ndarray]:
        """Value and (scaled) derivative for each coefficient set.

        Parameters
        ----------
        coefficients : numpy.ndarray, shape (k, N + 4) or (N + 4,)
            As :func:`periodic_coefficients` (or one spline's ``_c``).
        out : tuple of numpy.ndarray, optional
            ``(s, ds)`` to write into, each of the result's shape.

        Returns
        -------
        s, ds : numpy.ndarray, shape (k, m) or (m,)
            Value and ``rate · ds/dx`` at the plan's abscissae.
        """
        C = np.asarray(coefficients, dtype=float)
        if C.shape[-1] != self.n + 4:
            raise ValueError(f"spline plan of {self.n} knots needs {self.n + 4} coefficients per set, got {C.shape}")
        s, ds = out if out is not None else (np.empty((*C.shape[:-1], self.size)), np.empty((*C.shape[:-1], self.size)))
        if C.ndim == 1:
            self._row(C, s, ds)
        else:
            for r in range(C.shape[0]):
                self._row(C[r], s[r], ds[r])
        return s, ds

    def _row(self, c, s, ds) -> None:
        """One coefficient set into ``s``, ``ds`` (work arrays of this thread, no allocation)."""
        g = work("spline_plan", 6, (self.size,))
        for i in range(4):
            np.take(c, self._indices[i], out=g[i], mode="clip")  # indices valid: clip skips buffering
        t, t2 = g[4], g[5]
        for w, o in ((self.value_weights, s), (self.rate_weights, ds)):
            np.multiply(g[0], w[0], out=o)
            np.multiply(g[2], w[2], out=t)
            o += t  # c0 w0 + c2 w2
            np.multiply(g[1], w[1], out=t)
            np.multiply(g[3], w[3], out=t2)
            t += t2  # c1 w1 + c3 w3
            o += t
