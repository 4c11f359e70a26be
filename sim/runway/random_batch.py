"""Many seeded realisations of one random runway, synthesised together (Monte Carlo batches).

:class:`RandomRunwayBatch` holds k realisations that share every setting of a template
:class:`~sim.runway.RandomRunway` (class, speed, length, band, grid) and differ only in their
seeds.  Each realisation is, bit for bit, the ``RandomRunway(..., seed=seeds[r])`` it stands for:

* the phases are drawn per seed by the same Generator calls (``default_rng(seed).uniform(0, 2π, K)``,
  the only per-sample Python step, a few tens of µs);
* the phasors, the inverse FFT to the spatial grid, the zero-start offset and the spline prefilter
  (:func:`~sim.runway._spline.periodic_coefficients`) run on (k, ·) arrays, one :mod:`numpy.fft`
  call per step over axis 1 (the library of the one-runway path), in per-thread work arrays;
* the spline is evaluated at any time vector through a :class:`~sim.runway._spline.SplinePlan`
  (knot indices and basis weights, built once per time vector and delay), i.e. one gather and
  a weighted sum for all k rows.

Equality with the one-runway path is checked with ``np.array_equal`` in
tests/test_montecarlo_fast.py.  The arrays are computed on first use (so a batch can be cut into
sub-batches, ``batch[a:b]``, that are synthesised in worker threads: the FFTs and array work
release the GIL).  Memory: about 8 · (3 N + m) bytes per realisation while synthesising, N the
grid size (44 000 for 550 m at 12.5 mm), m the sample times.
"""

from __future__ import annotations

import dataclasses
import hashlib
import threading

import numpy as np

from ..errors import InputError
from ._scratch import cached_property, work
from ._spline import PeriodicCubicSpline, SplinePlan, periodic_coefficients
from .iso8608 import RandomRunway

#: cached plans: (geometry, delay, times digest) -> SplinePlan (a few per simulator)
_PLANS: dict = {}
_PLANS_MAX = 16
_PLANS_LOCK = threading.Lock()


def _check_seeds(seeds) -> tuple[int, ...]:
    out = []
    for s in seeds:
        if isinstance(s, bool) or not isinstance(s, (int, np.integer)) or s < 0:
            raise InputError(f"random runway seeds must be integers >= 0, got {s!r}")
        out.append(int(s))
    return tuple(out)


def spline_plan(geometry: tuple, t, delay: float = 0.0) -> SplinePlan:
    """The :class:`SplinePlan` of a random runway of ``geometry`` at times ``t``, seen ``delay`` later.

    Parameters
    ----------
    geometry : tuple
        ``(speed V [m/s], start [s], dx [m], N, Lp [m])`` (:attr:`RandomRunwayBatch.geometry`).
    t : array_like, shape (m,)
        Times [s].
    delay : float
        Delay [s] >= 0.

    Returns
    -------
    SplinePlan
        Distances ``V·((t − delay) − start)`` (the expression order of ``Delayed(RandomRunway).expr``),
        derivative weights scaled by V.
    """
    speed, start, dx, n, length = geometry
    x = speed * ((np.asarray(t, dtype=float) - float(delay)) - start)
    return SplinePlan(x, dx, n, length, speed)


class RandomRunwayBatch:
    """k realisations of a random runway that differ only in their seeds.

    Parameters
    ----------
    template : RandomRunway
        Every setting but the seed (its own seed is not used).
    seeds : sequence of int
        One seed (>= 0) per realisation, as :class:`RandomRunway` takes it.
    exact : bool
        True (default): the coefficients of the one-runway path bit for bit (three FFTs: to the
        grid, and the spline prefilter there and back).  False: one inverse FFT of the phasors
        already weighted by the prefilter, minus the zero-start offset ``(2/N) Σ A'_k cos φ_k``:
        the same spline to round-off (measured: coefficients and elevation within 4e-15 of
        their range, rate within 6e-14, docs/guide/montecarlo.md), for simulators whose numbers differ from the parent's anyway.

    Attributes
    ----------
    template : RandomRunway
    seeds : tuple of int
    speed : float
        Ground speed V [m/s].
    start : float
        Time [s] at which the tyre is at x = 0.
    grid_spacing : float
        Knot spacing dx [m].
    grid_size : int
        Knots per realisation N.
    realisation_length : float
        Lp = N dx [m].

    Examples
    --------
    >>> rw = RandomRunway("C", 55.0, duration=1.0)
    >>> b = RandomRunwayBatch(rw, [3, 4])
    >>> y, yd = b.sample(np.array([0.0, 0.25, 0.5]))
    >>> y.shape
    (2, 3)
    >>> one = RandomRunway("C", 55.0, duration=1.0, seed=4)
    >>> bool(np.array_equal(b.profiles[1], one.grid()[1]))  # the same realisation, bit for bit
    True
    >>> bool(np.allclose(y[1], one.elevation_on_grid([0.0, 0.25, 0.5])[0], rtol=0, atol=1e-15))  # another formula
    True
    """

    def __init__(self, template: RandomRunway, seeds, exact: bool = True):
        if not isinstance(template, RandomRunway):
            raise InputError(f"a random runway batch needs a RandomRunway template, got {type(template).__name__}")
        self.template = template
        self.seeds = _check_seeds(seeds)
        self.exact = bool(exact)
        self.speed, self.start = float(template.speed), float(template.start)
        self.grid_spacing = template.grid_spacing
        lay = template._layout
        self.grid_size, self.realisation_length = int(lay["N"]), float(lay["Lp"])

    def __len__(self) -> int:
        return len(self.seeds)

    def __getitem__(self, rows: slice) -> "RandomRunwayBatch":
        """Sub-batch ``rows`` (a slice), not yet synthesised (its arrays are computed when first used)."""
        if not isinstance(rows, slice):
            raise InputError(f"index a random runway batch with a slice (use .runway(r) for one), got {rows!r}")
        return RandomRunwayBatch(self.template, self.seeds[rows], self.exact)

    def runway(self, r: int) -> RandomRunway:
        """Realisation ``r`` as a single :class:`RandomRunway` (for simulate(), plots, PSD checks)."""
        return dataclasses.replace(self.template, seed=self.seeds[r])

    def check_covers(self, t_end: float) -> None:
        """Raise :class:`InputError` if the realisations are shorter than a run to ``t_end`` [s]
        (the template's :meth:`RandomRunway.check_covers`: every realisation has its geometry, and the
        check reads the layout only, without synthesising one)."""
        self.template.check_covers(t_end)

    def runways(self) -> list[RandomRunway]:
        """The realisations as :class:`RandomRunway` objects that carry this batch's spline.

        Each is ``runway(r)`` with its spline (``_spline``: coefficients row r of
        :attr:`coefficients`, bit for bit the ones it would compute) already in place, so a
        consumer of per-sample runways (a simulator's ``evaluate_runways``, ``gear_runways``) gets
        the batched synthesis without a second one; its grid and harmonics are computed if asked.

        Returns
        -------
        list of RandomRunway
        """
        C = self.coefficients
        layout = self.template._layout  # seed-independent: computed once, not per realisation
        out = []
        for r, s in enumerate(self.seeds):
            rw = dataclasses.replace(self.template, seed=s)
            rw.__dict__["_layout"] = layout
            sp = PeriodicCubicSpline.__new__(PeriodicCubicSpline)
            sp.n, sp.h, sp.period, sp._c = self.grid_size, float(self.grid_spacing), self.grid_size * float(
                self.grid_spacing), C[r]
            rw.__dict__["_spline"] = sp  # the cached_property's slot (a frozen dataclass's __dict__)
            out.append(rw)
        return out

    @property
    def geometry(self) -> tuple:
        """``(speed, start, dx, N, Lp)``: what a sampling plan depends on besides the times and delay."""
        return (self.speed, self.start, self.grid_spacing, self.grid_size, self.realisation_length)

    # ---------------------------------------------------------------- synthesis
    @cached_property
    def phases(self) -> np.ndarray:
        """Random phases φ_k [rad], shape (k, K): row r is ``default_rng(seeds[r]).uniform(0, 2π, K)``."""
        return self._phases(np.empty((len(self.seeds), self.template._layout["kk"].size)))

    def _phases(self, out: np.ndarray) -> np.ndarray:
        K = out.shape[1]
        for r, s in enumerate(self.seeds):
            out[r] = np.random.default_rng(s).uniform(0.0, 2.0 * np.pi, size=K)
        return out

    def _phasors(self) -> np.ndarray:
        """``exp(1j φ)``, shape (k, K), in a work array (the operations of ``np.exp(1j * phase)``)."""
        k, K = len(self.seeds), self.template._layout["kk"].size
        phases = self.__dict__.get("phases")
        if phases is None:
            phases = self._phases(work("runway_phases", k, (K,)))
        E = work("runway_exp", k, (K,), complex)
        np.multiply(phases, 1j, out=E)
        return np.exp(E, out=E)

    @cached_property
    def profiles(self) -> np.ndarray:
        """Elevations on the spatial grid [m], shape (k, N) (row r: ``RandomRunway(seed=seeds[r]).grid()[1]``)."""
        return self._profiles(np.empty((len(self.seeds), self.grid_size)))

    def _profiles(self, out: np.ndarray) -> np.ndarray:
        lay = self.template._layout
        N = self.grid_size
        Z = work("runway_phasors", len(self.seeds), (N // 2 + 1,), complex)
        Z.fill(0.0)
        E = self._phasors()
        Z[:, lay["kk"]] = np.multiply(lay["scale"], E, out=E)
        y = np.fft.irfft(Z, n=N, axis=1, out=out)
        if self.template.zero_start:
            y -= y[:, :1].copy()
        return y

    @cached_property
    def coefficients(self) -> np.ndarray:
        """Periodic cubic B-spline coefficients, shape (k, N + 4) (row r: that realisation's spline ``_c``)."""
        return self.synthesise()

    def synthesise(self, out: np.ndarray | None = None) -> np.ndarray:
        """The spline coefficients (:attr:`coefficients`), written into ``out`` and not kept.

        Parameters
        ----------
        out : numpy.ndarray, shape (k, N + 4), optional
            Where to write them (a caller's work array); default a new array.

        Returns
        -------
        numpy.ndarray, shape (k, N + 4)
        """
        k, N = len(self.seeds), self.grid_size
        if "coefficients" in self.__dict__:
            c = self.__dict__["coefficients"]
            if out is None:
                return c
            out[...] = c
            return out
        c = np.empty((k, N + 4)) if out is None else out
        if self.exact:
            y = self.__dict__.get("profiles")
            if y is None:
                y = self._profiles(work("runway_profiles", k, (N,)))
            return periodic_coefficients(y, out=c)
        lay = self.template._layout
        kk = lay["kk"]
        E = self._phasors()
        Z = work("runway_phasors", k, (N // 2 + 1,), complex)
        w = lay["scale"] * (6.0 / (4.0 + 2.0 * np.cos(2 * np.pi * kk / N)))
        a, b = int(kk[0]), int(kk[-1]) + 1   # the band's harmonics: a contiguous range (RandomRunway._layout)
        Z[:, :a] = 0.0
        Z[:, b:] = 0.0
        np.multiply(E, w, out=Z[:, a:b])
        np.fft.irfft(Z, n=N, axis=1, out=c[:, 1:N + 1])
        if self.template.zero_start:  # y(0) = (2/N) Σ scale_k cos φ_k; the prefilter passes constants
            # a row-wise sum, not a matrix product: BLAS blocks rows, which would make a row's last
            # bits depend on how many samples share the chunk
            c[:, 1:N + 1] -= (2.0 / N) * (E.real * lay["scale"]).sum(axis=1)[:, None]
        c[:, 0] = c[:, N]
        c[:, N + 1:] = c[:, 1:4]
        return c

    # ---------------------------------------------------------------- sampling
    def plan(self, t, delay: float = 0.0) -> SplinePlan:
        """The sampling plan of times ``t`` for this batch's geometry, seen ``delay`` later (cached).

        Parameters
        ----------
        t : array_like, shape (m,)
            Times [s].
        delay : float
            The profile reaches the tyre ``delay`` seconds later (a rear gear), >= 0 [s].

        Returns
        -------
        SplinePlan
            Apply it to :attr:`coefficients` (or those of any batch of the same :attr:`geometry`).
        """
        t = np.ascontiguousarray(t, dtype=float)
        key = (self.geometry, float(delay), t.shape, hashlib.blake2b(t.tobytes(), digest_size=20).digest())
        with _PLANS_LOCK:
            plan = _PLANS.get(key)
        if plan is None:
            plan = spline_plan(self.geometry, t, delay)
            with _PLANS_LOCK:
                while len(_PLANS) >= _PLANS_MAX:
                    _PLANS.pop(next(iter(_PLANS)))
                _PLANS[key] = plan
        return plan

    def sample(self, t, delay: float = 0.0) -> tuple[np.ndarray, np.ndarray]:
        """Elevation and rate of every realisation at times ``t`` (as :meth:`RandomRunway.elevation_on_grid`).

        Parameters
        ----------
        t : array_like, shape (m,)
            Times [s].
        delay : float
            Seen ``delay`` seconds later (:meth:`RandomRunway.delayed`) [s].

        Returns
        -------
        y : numpy.ndarray, shape (k, m)
            Elevation [m].
        yd : numpy.ndarray, shape (k, m)
            Rate dy/dt [m/s] (0 where the profile is held).
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        need = self.speed * (float(t.max(initial=0.0)) - float(delay) - self.start)
        if need > self.realisation_length * (1 + 1e-12):
            raise InputError(f"random runway batch is {self.realisation_length:.3f} m long but times to "
                             f"{float(t.max()):g} s at {self.speed:g} m/s need {need:.3f} m; increase length or duration")
        return self.plan(t, delay)(self.coefficients)
