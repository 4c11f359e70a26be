"""Periodic uniform cubic B-spline through equally spaced samples (internal helper).

The interpolation coefficients are found exactly by FFT (the cubic B-spline interpolation
filter ``(c[j-1] + 4 c[j] + c[j+1]) / 6 = y[j]`` is a circular convolution), so no linear
system is solved and construction is O(N log N).  The same spline is evaluated

* in CasADi by :meth:`casadi.Function.bspline` (uniform knots, O(1) "exact" lookup), wrapped
  in a ``never_inline`` Function so that it can be called on SX as well as MX, and
* in NumPy by :meth:`PeriodicCubicSpline.evaluate`, for batch use,

so symbolic and array evaluations agree to round-off.
"""

from __future__ import annotations

import casadi as ca
import numpy as np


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
