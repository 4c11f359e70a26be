"""Peaks located between output points by re-integrating CVODES on a fine grid (issue 16).

A peak read as ``max`` over the output samples under-reads a peak that falls between them (by
up to the whole rise of a spike shorter than the output interval).  :func:`refine_peaks` takes
every candidate extremum of the sampled series — each local maximum at least
:data:`CANDIDATE_FRACTION` of the sampled global maximum, and both ends of the run — restarts the
integrator from the grid state one sample before it, integrates across the two output intervals
around it on a grid :data:`FINE_DIVISIONS` times finer, evaluates the outputs there and refines
the fine maximum by the parabola through the three fine points around it.  The re-integration
uses the tolerances and maximum step of the main run, so the refined peak is the system's, to
the integrator's tolerance, whatever the output interval.

Only runs integrated by CVODES are refined: a fixed-step RK4 run's own discrete solution is not
the CVODES solution, and its small-motion models publish their grid peaks (docs/theory/metrics.md).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np

from ..errors import IntegrationError

#: a local maximum of the sampled series is a candidate when at least this fraction of the sampled max
CANDIDATE_FRACTION = 0.5
#: fine re-integration grid: the output interval divided by this
FINE_DIVISIONS = 200
#: further zooms around the fine maximum, each FINE_DIVISIONS times finer (a peak at a corner of the
#: signal, e.g. a metering-pin knot, is then located to dt/200³ instead of dt/200)
ZOOM_LEVELS = 2


@dataclass(frozen=True)
class Peak:
    """A refined maximum of one series.

    Attributes
    ----------
    value : float
        Refined maximum.
    time : float
        Time of the maximum [s].
    sampled : float
        The maximum over the output samples (what a grid ``max`` reads).
    at : dict of str to float
        Every fine series (outputs, ``quad``) interpolated to ``time`` (the parabola through the
        three fine points around the maximum).
    """

    value: float
    time: float
    sampled: float
    at: dict


def candidates(y, fraction: float = CANDIDATE_FRACTION) -> list[int]:
    """Indices of the candidate extrema of a sampled series: both ends and every local maximum ≥ ``fraction``·max.

    Parameters
    ----------
    y : array_like, shape (n,)
        Sampled series (already ``abs`` if the peak of ``|y|`` is wanted).
    fraction : float
        Threshold relative to the sampled maximum.

    Returns
    -------
    list of int
    """
    y = np.asarray(y, float)
    n = len(y)
    top = float(np.max(y))
    inner = np.flatnonzero((y[1:-1] >= y[:-2]) & (y[1:-1] >= y[2:])) + 1 if n > 2 else np.zeros(0, int)
    keep = inner[y[inner] >= fraction * top] if top > 0 else inner[y[inner] >= top]
    return sorted({0, n - 1, *keep.tolist()})


@lru_cache(maxsize=32)
def fine_integrator(model, ufun_key, n_fine: int, h: float, rtol: float, atol: float, max_step: float,
                    quad: tuple[str, ...] = ()):
    """CasADi Function ``(x0, p, t0) -> (X, Y, Q)`` on the fine grid t0 + j·h, j = 0..n_fine (cached).

    Parameters
    ----------
    model : sim.core.model.Model
    ufun_key : tuple or None
        ``(runways, constants)`` as for :func:`sim.numerics.integrate.build_simulator`; None for zero inputs.
    n_fine : int
        Fine steps.
    h : float
        Fine step [s].
    rtol, atol : float
        CVODES tolerances.
    max_step : float
        CVODES maximum step [s].
    quad : tuple of str
        Output names whose product is integrated as a quadrature (e.g. ``("strut_force",
        "stroke_rate")`` for the absorbed strut energy); empty for none.

    Returns
    -------
    casadi.Function
        ``X`` (nx, n_fine+1), ``Y`` (n_outputs, n_fine+1), ``Q`` (1, n_fine+1) from 0 at t0.
    """
    from .integrate import input_function

    nx, npar, nu = len(model.state_names), len(model.parameter_names), len(model.input_names)
    x, p, t0, tau = ca.SX.sym("x", nx), ca.SX.sym("p", npar), ca.SX.sym("t0"), ca.SX.sym("tau")
    if ufun_key is None:
        ufun = ca.Function("u_zero", [tau], [ca.DM.zeros(nu)])
    else:
        ufun = input_function(model, dict(ufun_key[0]), dict(ufun_key[1]))
    out = model.dynamics(t0 + tau, x, ufun(t0 + tau), p)
    dae = {"x": x, "p": ca.vertcat(p, t0), "t": tau, "ode": out[0]}
    if quad:
        q = 1
        for name in quad:
            q = q * out[1 + model.output_names.index(name)]
        dae["quad"] = q
    opts = {"reltol": rtol, "abstol": atol, "max_step_size": max_step, "max_num_steps": 10 ** 6}
    F = ca.integrator("fine_cvodes", "cvodes", dae, 0.0, h * np.arange(1, n_fine + 1), opts)
    X0, P, T0 = ca.MX.sym("x0", nx), ca.MX.sym("p", npar), ca.MX.sym("t0")
    sol = F(x0=X0, p=ca.vertcat(P, T0))
    X = ca.horzcat(X0, sol["xf"])
    Q = ca.horzcat(ca.MX(1, 1), sol["qf"]) if quad else ca.MX.zeros(1, n_fine + 1)
    T = T0 + ca.DM(h * np.arange(n_fine + 1)).T
    U = ufun.map(n_fine + 1)(T)
    Y = ca.vertcat(*model.dynamics.map(n_fine + 1)(T, X, U, ca.repmat(P, 1, n_fine + 1))[1:])
    return ca.Function("fine_window", [X0, P, T0], [X, Y, Q], ["x0", "p", "t0"], ["X", "Y", "Q"])


class Refiner:
    """Re-integrates windows of a sampled run on a fine grid and refines maxima of its series.

    Parameters
    ----------
    model : sim.core.model.Model
    ufun_key : tuple or None
        Inputs as for :func:`fine_integrator`.
    t : numpy.ndarray, shape (n,)
        Output times [s], uniform.
    X : numpy.ndarray, shape (nx, n)
        States at the output times.
    outputs : dict of str to numpy.ndarray, shape (n,)
        Outputs at the output times (the sampled series whose candidates are refined).
    p : numpy.ndarray, shape (np,)
        Parameters.
    rtol, atol, max_step : float
        The main run's CVODES settings.
    quad : tuple of str
        Quadrature integrand (see :func:`fine_integrator`).
    Q : numpy.ndarray, shape (n,), optional
        The main run's quadrature at the output times (offset of each window's quadrature).
    """

    def __init__(self, model, ufun_key, t, X, outputs, p, rtol, atol, max_step, quad=(), Q=None):
        self.model, self.t, self.X, self.p = model, np.asarray(t, float), np.asarray(X, float), np.asarray(p, float)
        self.outputs = outputs
        self.dt = float(self.t[1] - self.t[0])
        self.Q = np.zeros(len(self.t)) if Q is None else np.asarray(Q, float)
        self.ufun_key = ufun_key
        self._settings = (float(rtol), float(atol), float(max_step), tuple(quad))
        self._fun = fine_integrator(model, ufun_key, 2 * FINE_DIVISIONS, self.dt / FINE_DIVISIONS, *self._settings)
        self._windows: dict[int, tuple] = {}

    def window(self, k: int) -> tuple[np.ndarray, dict]:
        """Fine times and series (outputs by name, ``quad``) over the two intervals around sample ``k``.

        Parameters
        ----------
        k : int
            Sample index; the window starts at sample max(k − 1, 0) and ends at most at the run's end.

        Returns
        -------
        (numpy.ndarray, dict of str to numpy.ndarray)
        """
        a = min(max(k - 1, 0), len(self.t) - 2)
        if a not in self._windows:
            X, Y, Q = self._fun(self.X[:, a], self.p, self.t[a])
            tf = self.t[a] + self.dt / FINE_DIVISIONS * np.arange(2 * FINE_DIVISIONS + 1)
            keep = tf <= self.t[-1] + 1e-9 * self.dt
            self._windows[a] = (tf[keep], _series(self.model, X, Y, self.Q[a] + np.array(Q).ravel(), keep))
        return self._windows[a]

    def peak(self, name: str, *, absolute: bool = False, offset: float = 0.0, last: int | None = None,
             first: int | None = None, negate: bool = False) -> Peak:
        """Refined maximum of series ``name`` (an output or a state), or of ``|name − offset|``.

        Parameters
        ----------
        name : str
            Output or state name.
        absolute : bool
            Refine the maximum of ``|series − offset|``.
        offset : float
            Subtracted before ``abs`` (a deviation from the initial value).
        last : int, optional
            Only samples up to this index are candidates (e.g. the compression stroke).
        first : int, optional
            Only samples from this index on are candidates, and only fine points from its time.
        negate : bool
            Refine the maximum of ``−series`` (a minimum; the Peak's value is then ``−min``).

        Returns
        -------
        Peak
        """
        t0 = self.t[first] if first is not None else -np.inf

        def f(y, tf=None):   # with ``first``: the fine points before t[first] are no candidates either
            y = np.asarray(y, float) - offset
            y = np.abs(y) if absolute else -y if negate else y
            return y if tf is None or first is None else np.where(tf >= t0, y, -np.inf)

        full = self.X[self.model.state_names.index(name)] if name in self.model.state_names else None
        sampled = f(full if full is not None else self.outputs[name])
        if last is not None:
            sampled = sampled[:last + 1]
        if first is not None:
            sampled = np.where(np.arange(len(sampled)) >= first, sampled, -np.inf)
        try:
            return self._peak(name, f, sampled)
        except RuntimeError as exc:
            raise IntegrationError(f"CVODES re-integration around the peak of {name!r} failed: {exc}") from exc

    def _peak(self, name, f, sampled) -> Peak:
        best = None
        for k in candidates(sampled):
            tf, series = self.window(k)
            y = f(series[name], tf)
            j = int(np.argmax(y))
            if best is None or y[j] > best[0]:
                best = (float(y[j]), tf, series, j, y)
        _, tf, series, j, y = best
        for _ in range(ZOOM_LEVELS):  # a peak at a corner (a table knot, a contact) has no parabola: zoom in
            tf, series = self._zoom(tf, series, j)
            y = f(series[name], tf)
            j = int(np.argmax(y))
        value = float(y[j])
        frac = 0.0
        if 0 < j < len(y) - 1 and np.isfinite(y[j - 1]):
            frac, value = (float(v) for v in parabola_vertex(y[j - 1], y[j], y[j + 1]))
        h = tf[1] - tf[0]
        at = {key: _interp3(s, j, frac) for key, s in series.items()}
        return Peak(value=value, time=float(tf[j] + frac * h), sampled=float(np.max(sampled)), at=at)

    def _zoom(self, tf, series, j):
        """Re-integrate the two fine steps around fine index ``j`` on a grid FINE_DIVISIONS times finer."""
        a = min(max(j - 1, 0), len(tf) - 2)
        h = (tf[1] - tf[0]) / FINE_DIVISIONS
        fun = fine_integrator(self.model, self.ufun_key, 2 * FINE_DIVISIONS, h, *self._settings)
        x0 = np.array([series[name][a] for name in self.model.state_names])
        X, Y, Q = fun(x0, self.p, tf[a])
        tz = tf[a] + h * np.arange(2 * FINE_DIVISIONS + 1)
        keep = tz <= tf[-1] + 1e-9 * h
        return tz[keep], _series(self.model, X, Y, series["quad"][a] + np.array(Q).ravel(), keep)


def parabola_vertex(a, b, c):
    """Offset and value of the maximum of the parabola through (−1, a), (0, b), (1, c).

    Parameters
    ----------
    a, b, c : float or numpy.ndarray
        Samples before, at and after a sampled maximum b (arrays: one maximum per entry).

    Returns
    -------
    (frac, value)
        The vertex offset in steps, clipped to [−0.5, 0.5], and its value; (0, b) where the three
        points are not concave (a corner or a plateau).
    """
    a, b, c = (np.asarray(v, dtype=float) for v in (a, b, c))
    d = a - 2 * b + c
    frac = np.where(d < 0, np.clip(0.5 * (a - c) / np.where(d < 0, d, -1.0), -0.5, 0.5), 0.0)
    return frac, b - 0.25 * (a - c) * frac


def _series(model, X, Y, Q, keep) -> dict:
    """Fine outputs and states by name, and ``quad``, at the kept fine points."""
    out = {name: np.array(row).ravel()[keep] for name, row in zip(model.output_names, np.array(Y))}
    out.update({name: np.array(row).ravel()[keep] for name, row in zip(model.state_names, np.array(X))})
    out["quad"] = np.asarray(Q).ravel()[keep]
    return out


def _interp3(s: np.ndarray, j: int, frac: float) -> float:
    """Quadratic interpolation of ``s`` at fine index ``j + frac`` through points j−1, j, j+1."""
    if frac == 0.0 or not 0 < j < len(s) - 1:
        return float(s[j])
    a, b, c = s[j - 1], s[j], s[j + 1]
    return float(b + 0.5 * frac * (c - a) + 0.5 * frac ** 2 * (a - 2 * b + c))
