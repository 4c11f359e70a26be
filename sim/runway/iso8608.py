"""Random runway from the ISO 8608 roughness PSD (docs/theory/runway.md).

A realisation is a harmonic superposition with deterministic amplitudes and random phases,

    y(x) = Σ_k A_k cos(2π n_k x + φ_k),   A_k² / 2 = ∫ Gd(n) dn over bin k,   φ_k ~ U(0, 2π),

over the harmonics ``n_k = k / Lp`` of the realisation length ``Lp`` whose bins
``[n_k − Δn/2, n_k + Δn/2]`` (Δn = 1/Lp) meet the band ``n_min .. n_max`` (default
0.01 .. 10 cycle/m); bins are clipped to the band, so A_k² / 2 ≈ Gd(n_k) Δn inside it and the
realised variance equals the band variance of the target exactly.  The sum is evaluated once, exactly, by an
inverse FFT on a fine spatial grid (default spacing ``dx = 1 / (8 n_max)`` = 12.5 mm, i.e. 8
samples per shortest wavelength), and the grid is interpolated by a periodic cubic B-spline.
The integrator therefore sees one spline lookup, not thousands of cosines, and ẏ = V dy/dx is
continuous (the spline is C²).  Distance maps to time by ``x = V (t − start)``.

Because the amplitudes are deterministic, the realised profile reproduces the target PSD on
every harmonic; the random phases make it a sample of a (nearly) Gaussian process.

Time resolution: the band reaches ``V n_max`` in time (550 Hz at 55 m/s), beyond the 500 Hz
Nyquist frequency of a 1 ms output grid.  Batch simulations that sample
:meth:`RandomRunway.elevation_on_grid` at 1 ms alias the top of the band (this matters for
outputs fed through ẏ, e.g. tyre load); use a step ≤ 1 / (4 V n_max) or a lower ``n_max``.
Adaptive integrators resolve the content but need many steps (about 6.6e4 steps per second of
run for the passive quarter model at rtol 1e-8, 3.4 s of CVODES time for a 10 s run).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import casadi as ca
import numpy as np

from ..errors import InputError
from . import psd as _psd
from ._scratch import cached_property
from ._spline import PeriodicCubicSpline
from .base import RunwayInput


def _opt_positive(name, value, unit):
    if value is None:
        return None
    return _psd._finite_positive(name, value, unit)


@dataclass(frozen=True)
class RandomRunway(RunwayInput):
    """A reproducible random runway with the ISO 8608 PSD ``Gd(n) = Gd(n0)(n/n0)^(-w)``.

    Parameters
    ----------
    roughness : str or float
        ISO 8608 class ``"A"`` .. ``"H"`` or ``Gd(n0)`` [m³] directly. Default ``"C"``
        (256e-6 m³).
    speed : float
        Ground speed V [m/s], > 0. Default 55 m/s.
    length : float, optional
        Profile length to cover [m], > 0.  Give ``length`` or ``duration`` (exactly one).
    duration : float, optional
        Run time to cover from ``start`` [s], > 0; the length is ``speed × duration``.
    seed : int
        Seed of :func:`numpy.random.default_rng` for the phases, >= 0. Default 0.
    start : float
        Time [s] at which the tyre is at x = 0, >= 0. Default 0.  Before it the elevation is
        held at y(0) with ẏ = 0.
    waviness : float
        PSD exponent w [-], > 0. Default 2.
    n0 : float
        Reference spatial frequency [cycle/m]. Default 0.1.
    n_min, n_max : float
        Band [cycle/m], 0 < n_min < n_max. Default 0.01 and 10.
    dx : float, optional
        Grid spacing [m]; default ``1 / (8 n_max)``.  Must satisfy ``dx < 1 / (2 n_max)``.
    zero_start : bool
        Subtract y(0) so that the profile starts at 0 m (a constant offset; it does not change
        the PSD in the band). Default True.

    Notes
    -----
    The realisation length ``Lp`` is the covered length rounded up to whole grid steps and
    to at least ``1 / n_min`` (so the lowest band frequency is a harmonic).  The profile is
    periodic with period ``Lp``; beyond it the elevation is held, and :meth:`check_covers`
    refuses runs that would need more than ``Lp``.

    Examples
    --------
    >>> r = RandomRunway("C", speed=55.0, duration=2.0, seed=1)
    >>> y, yd = r.elevation_on_grid([0.0, 0.5, 1.0])
    >>> abs(float(y[0])) < 1e-12
    True
    >>> r2 = RandomRunway("C", speed=55.0, duration=2.0, seed=1)
    >>> bool(np.array_equal(r.elevation_on_grid([0.7])[0], r2.elevation_on_grid([0.7])[0]))
    True
    """

    roughness: str | float = "C"
    speed: float = 55.0
    length: float | None = None
    duration: float | None = None
    seed: int = 0
    start: float = 0.0
    waviness: float = 2.0
    n0: float = _psd.N0
    n_min: float = _psd.BAND[0]
    n_max: float = _psd.BAND[1]
    dx: float | None = None
    zero_start: bool = True

    def __post_init__(self):
        _psd.roughness_gd_n0(self.roughness)
        _psd._finite_positive("random runway speed", self.speed, "m/s")
        length = _opt_positive("random runway length", self.length, "m")
        duration = _opt_positive("random runway duration", self.duration, "s")
        if (length is None) == (duration is None):
            raise InputError(
                "random runway needs exactly one of length [m] or duration [s], got "
                f"length={self.length!r}, duration={self.duration!r}"
            )
        if isinstance(self.seed, bool) or not isinstance(self.seed, (int, np.integer)) or self.seed < 0:
            raise InputError(f"random runway seed must be an integer >= 0, got {self.seed!r}")
        if not (isinstance(self.start, (int, float)) and 0 <= self.start < math.inf):
            raise InputError(f"random runway start must be >= 0 s and finite, got {self.start!r}")
        _psd._finite_positive("waviness w", self.waviness, "(dimensionless)")
        _psd._finite_positive("reference frequency n0", self.n0, "cycle/m")
        lo = _psd._finite_positive("band lower limit n_min", self.n_min, "cycle/m")
        hi = _psd._finite_positive("band upper limit n_max", self.n_max, "cycle/m")
        if not lo < hi:
            raise InputError(f"band upper limit n_max must be > n_min = {lo:g} cycle/m, got {hi:g}")
        dx = self.grid_spacing
        if not dx < 0.5 / hi:
            raise InputError(
                f"random runway grid spacing dx must be < 1/(2 n_max) = {0.5 / hi:g} m, got {dx:g}"
            )

    # ---------------------------------------------------------------- realisation
    @property
    def gd_n0(self) -> float:
        """``Gd(n0)`` [m³] of the roughness."""
        return _psd.roughness_gd_n0(self.roughness)

    @property
    def grid_spacing(self) -> float:
        """Spatial grid spacing dx [m]."""
        if self.dx is None:
            return 1.0 / (8.0 * float(self.n_max))
        return _psd._finite_positive("random runway grid spacing dx", self.dx, "m")

    @property
    def covered_length(self) -> float:
        """Length [m] the user asked to cover (``length`` or ``speed × duration``)."""
        return float(self.length) if self.length is not None else float(self.speed * self.duration)

    @cached_property
    def _layout(self) -> dict:
        """The seed-independent part of a realisation: grid size N, length Lp, the harmonics kk of the band,
        their frequencies and amplitudes, and ``scale = N/2 · A_k`` (the FFT weight of a unit phasor)."""
        dx = self.grid_spacing
        need = max(self.covered_length, 1.0 / self.n_min)
        N = int(math.ceil(need / dx - 1e-9))
        N += N % 2
        Lp = N * dx
        dn = 1.0 / Lp
        k = np.arange(1, N // 2)
        lo = np.maximum(k * dn - 0.5 * dn, self.n_min)
        hi = np.minimum(k * dn + 0.5 * dn, self.n_max)
        sel = hi > lo
        kk, nk = k[sel], k[sel] * dn
        # each harmonic carries the exact target variance of its bin (clipped to the band)
        power = _psd.iso8608_variance(self.roughness, self.waviness, self.n0, (lo[sel], hi[sel]))
        amp = np.sqrt(2.0 * power)
        return {"N": N, "Lp": Lp, "kk": kk, "n": nk, "amplitude": amp, "scale": 0.5 * N * amp}

    @cached_property
    def _grid(self):
        lay = self._layout
        N, kk = lay["N"], lay["kk"]
        rng = np.random.default_rng(int(self.seed))
        phase = rng.uniform(0.0, 2.0 * np.pi, size=kk.size)
        Z = np.zeros(N // 2 + 1, dtype=complex)
        Z[kk] = lay["scale"] * np.exp(1j * phase)
        y = np.fft.irfft(Z, n=N)
        if self.zero_start:
            y = y - y[0]
        return {"x": np.arange(N) * self.grid_spacing, "y": y, "Lp": lay["Lp"], "n": lay["n"],
                "amplitude": lay["amplitude"], "phase": phase}

    @property
    def realisation_length(self) -> float:
        """Length Lp [m] of the realised (periodic) profile, >= :attr:`covered_length`."""
        return self._layout["Lp"]

    def grid(self) -> tuple[np.ndarray, np.ndarray]:
        """The realised profile on its spatial grid.

        Returns
        -------
        x : numpy.ndarray, shape (N,)
            Distance [m], ``0, dx, .., Lp − dx``.
        y : numpy.ndarray, shape (N,)
            Elevation [m].
        """
        g = self._grid
        return g["x"].copy(), g["y"].copy()

    def harmonics(self) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
        """The harmonic superposition actually realised.

        Returns
        -------
        n : numpy.ndarray, shape (K,)
            Spatial frequencies [cycle/m].
        amplitude : numpy.ndarray, shape (K,)
            Amplitudes A_k [m].
        phase : numpy.ndarray, shape (K,)
            Phases φ_k [rad].
        """
        g = self._grid
        return g["n"].copy(), g["amplitude"].copy(), g["phase"].copy()

    @cached_property
    def _spline(self) -> PeriodicCubicSpline:
        return PeriodicCubicSpline(self._grid["y"], self.grid_spacing)

    @cached_property
    def _casadi_spline(self) -> ca.Function:
        return self._spline.casadi_function("random_runway")

    # ---------------------------------------------------------------- evaluation
    def elevation_at_distance(self, x) -> tuple[np.ndarray, np.ndarray]:
        """Elevation and slope at distances ``x`` (held outside ``[0, Lp]``).

        Parameters
        ----------
        x : array_like, shape (m,)
            Distance [m].

        Returns
        -------
        y : numpy.ndarray, shape (m,)
            Elevation [m].
        dydx : numpy.ndarray, shape (m,)
            Slope [m/m] (0 outside the profile).
        """
        x = np.atleast_1d(np.asarray(x, dtype=float))
        s, ds = self._spline.evaluate(x)
        inside = (x >= 0) & (x <= self.realisation_length)
        return s, np.where(inside, ds, 0.0)

    def elevation_on_grid(self, t) -> tuple[np.ndarray, np.ndarray]:
        """Elevation and its rate at times ``t`` as arrays (NumPy; same spline as :meth:`expr`).

        Parameters
        ----------
        t : array_like, shape (m,)
            Times [s].

        Returns
        -------
        y : numpy.ndarray, shape (m,)
            Elevation [m].
        yd : numpy.ndarray, shape (m,)
            Rate dy/dt = V dy/dx [m/s].
        """
        t = np.atleast_1d(np.asarray(t, dtype=float))
        y, s = self.elevation_at_distance(self.speed * (t - self.start))
        return y, self.speed * s

    def expr(self, t):
        L = self.realisation_length
        x = self.speed * (t - self.start)
        s, ds = self._casadi_spline(ca.fmin(ca.fmax(x, 0.0), L))
        inside = ca.logic_and(x >= 0.0, x <= L)
        return s, ca.if_else(inside, self.speed * ds, 0.0)

    def breakpoints(self):
        return (float(self.start), float(self.start + self.realisation_length / self.speed))

    def check_covers(self, t_end: float) -> None:
        """Raise :class:`InputError` if the profile is shorter than a run to ``t_end`` [s]."""
        need = self.speed * (float(t_end) - self.start)
        if need > self.realisation_length * (1 + 1e-12):
            raise InputError(
                f"random runway is {self.realisation_length:.3f} m long but a run to "
                f"t_end = {t_end:g} s at {self.speed:g} m/s from t = {self.start:g} s needs "
                f"{need:.3f} m; increase length or duration"
            )

    # ---------------------------------------------------------------- spectra
    def target_psd(self, n) -> np.ndarray:
        """Target one-sided PSD Gd(n) [m³] at spatial frequencies ``n`` [cycle/m] (band-limited)."""
        return _psd.iso8608_psd(n, self.roughness, self.waviness, self.n0, band=(self.n_min, self.n_max))

    def target_variance(self) -> float:
        """Target elevation variance [m²] of the band-limited PSD."""
        return _psd.iso8608_variance(self.roughness, self.waviness, self.n0, (self.n_min, self.n_max))

    def psd_estimate(self, segment_length: float | None = None, overlap: float = 0.5):
        """Welch estimate (Hann, NumPy) of the realised profile's spatial PSD.

        Parameters
        ----------
        segment_length : float, optional
            Segment length [m]; default ``min(Lp, max(Lp / 8, 10 / n_min))``.
        overlap : float
            Overlap fraction. Default 0.5.

        Returns
        -------
        n : numpy.ndarray, shape (m,)
            Spatial frequency [cycle/m].
        G : numpy.ndarray, shape (m,)
            One-sided PSD [m³].
        """
        Lp = self.realisation_length
        if segment_length is None:
            segment_length = min(Lp, max(Lp / 8.0, 10.0 / self.n_min))
        return _psd.welch_psd(self._grid["y"], self.grid_spacing, segment_length, overlap)

    def psd_check(self, segment_length: float | None = None, band=None) -> _psd.PsdCheck:
        """Compare the realised profile's estimated PSD with the target over octave bands.

        Parameters
        ----------
        segment_length : float, optional
            Welch segment length [m] (see :meth:`psd_estimate`).
        band : tuple of float, optional
            ``(n_lo, n_hi)`` [cycle/m]; default the generation band.  The octave containing
            ``n_min`` needs segments of several ``1/n_min`` to be resolved.

        Returns
        -------
        PsdCheck
            Band-averaged estimate, target and relative error; ``mean_abs_error`` and
            ``max_abs_error`` summarise it.
        """
        n, G = self.psd_estimate(segment_length)
        return _psd.compare_psd(n, G, self.target_psd, band or (self.n_min, self.n_max))

    # ---------------------------------------------------------------- plots
    def plot_distance(self, ax=None, *, max_length: float | None = None):
        """Plot elevation against distance.

        Parameters
        ----------
        ax : matplotlib.axes.Axes, optional
        max_length : float, optional
            Plot only ``0 .. max_length`` [m].

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(7, 3))
        x, y = self.grid()
        if max_length is not None:
            keep = x <= max_length
            x, y = x[keep], y[keep]
        ax.plot(x, y, lw=0.8, label=self.label())
        ax.set_xlabel("distance x [m]")
        ax.set_ylabel("runway elevation y [m]")
        ax.set_title(f"Runway profile: {self.label()}")
        ax.legend()
        return ax

    def plot_psd(self, ax=None, segment_length: float | None = None):
        """Log-log plot of the estimated PSD against the ISO 8608 target.

        Returns
        -------
        matplotlib.axes.Axes
        """
        import matplotlib.pyplot as plt

        if ax is None:
            _, ax = plt.subplots(figsize=(6, 4))
        n, G = self.psd_estimate(segment_length)
        keep = (n > 0) & (n <= 2 * self.n_max)
        ax.loglog(n[keep], np.maximum(G[keep], 1e-30), lw=0.8, label="realised (Welch)")
        nt = np.geomspace(self.n_min, self.n_max, 200)
        ax.loglog(nt, self.target_psd(nt), "k--", label="ISO 8608 target")
        ax.set_xlabel("spatial frequency n [cycle/m]")
        ax.set_ylabel("Gd(n) [m^3]")
        ax.set_title(self.label())
        ax.legend()
        return ax

    def label(self) -> str:
        r = self.roughness
        name = f"class {r.upper()}" if isinstance(r, str) else f"Gd(n0)={float(r):.3g} m^3"
        return f"random runway {name}, w={self.waviness:g}, seed {self.seed} at {self.speed:g} m/s"
