"""White noise → runway elevation shaping filter approximating the ISO 8608 w = 2 PSD (see
:mod:`sim.covariance` for why the default filter has an upper roll-off)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from ..errors import InputError
from ..runway import psd as _psd
from .checks import _speed


@dataclass(frozen=True)
class ShapingFilter:
    """White noise → runway elevation filter approximating the ISO 8608 w = 2 PSD.

    With unit-intensity white noise w (E[w(t) w(s)] = δ(t − s)):

    * ``n_high`` given (default 10 cycle/m): y = g ω_h / ((s + ω_c)(s + ω_h)) w, states
      ``[y, ẏ]``; one-sided PSD ``G(f) = 2 g² ω_h² / ((ω² + ω_c²)(ω² + ω_h²))`` [m²/Hz].
    * ``n_high=None``: first-order y' = −ω_c y + g w, state ``[y]``; ẏ then has a white-noise
      feedthrough ``g w``; ``G(f) = 2 g² / (ω² + ω_c²)``.

    Here ω = 2πf, ω_c = 2π V n_low, ω_h = 2π V n_high and ``g² = 2π² Gd(n0) n0² V``, so that
    ``G(f) → Gd(n0) n0² V / f²`` (the ISO law in time) for ω_c ≪ ω ≪ ω_h.  Relative to the
    ISO law the filter's PSD is ``ω² ω_h² / ((ω² + ω_c²)(ω² + ω_h²))`` times it: flattened
    below n_low (instead of cut off), rolled off as n⁻⁴ above n_high (instead of cut off).

    Parameters
    ----------
    speed : float
        Ground speed V [m/s], > 0.
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³]. Default ``"C"``.
    n0 : float
        Reference spatial frequency [cycle/m]. Default 0.1.
    n_low : float
        Low cut-off [cycle/m], > 0. Default 0.01.
    n_high : float or None
        Upper roll-off [cycle/m] (> n_low), or None for the first-order filter. Default 10.
    """

    speed: float
    roughness: str | float = "C"
    n0: float = _psd.N0
    n_low: float = _psd.BAND[0]
    n_high: float | None = _psd.BAND[1]

    def __post_init__(self):
        _speed(self.speed)
        _psd.roughness_gd_n0(self.roughness)
        _psd._finite_positive("reference frequency n0", self.n0, "cycle/m")
        lo = _psd._finite_positive("filter low cut-off n_low", self.n_low, "cycle/m")
        if self.n_high is not None:
            hi = _psd._finite_positive("filter upper roll-off n_high", self.n_high, "cycle/m")
            if not hi > lo:
                raise InputError(f"filter upper roll-off n_high must be > n_low = {lo:g} cycle/m, got {hi:g}")

    @property
    def gd_n0(self) -> float:
        """Gd(n0) [m³]."""
        return _psd.roughness_gd_n0(self.roughness)

    @property
    def omega_c(self) -> float:
        """Low corner ω_c = 2π V n_low [rad/s]."""
        return 2 * math.pi * self.speed * self.n_low

    @property
    def omega_h(self) -> float | None:
        """Upper corner ω_h = 2π V n_high [rad/s], or None."""
        return None if self.n_high is None else 2 * math.pi * self.speed * self.n_high

    @property
    def gain(self) -> float:
        """g [m/√s] with ``g² = 2π² Gd(n0) n0² V``."""
        return math.pi * self.n0 * math.sqrt(2.0 * self.gd_n0 * self.speed)

    def state_space(self):
        """Filter matrices.

        Returns
        -------
        Af : numpy.ndarray, shape (k, k)
        Bf : numpy.ndarray, shape (k, 1)
            Noise input matrix (unit-intensity white noise).
        Cu : numpy.ndarray, shape (2, k)
            Maps filter state to u = [y, ẏ].
        Du : numpy.ndarray, shape (2, 1)
            White-noise feedthrough into u (non-zero only for ẏ of the first-order filter).
        """
        wc, g = self.omega_c, self.gain
        if self.n_high is None:
            return (np.array([[-wc]]), np.array([[g]]), np.array([[1.0], [-wc]]), np.array([[0.0], [g]]))
        wh = self.omega_h
        Af = np.array([[0.0, 1.0], [-wc * wh, -(wc + wh)]])
        Bf = np.array([[0.0], [g * wh]])
        return Af, Bf, np.eye(2), np.zeros((2, 1))

    def psd(self, f) -> np.ndarray:
        """One-sided temporal PSD of y [m²/Hz] at frequencies ``f`` [Hz], shape (k,)."""
        w2 = (2 * np.pi * np.asarray(f, dtype=float)) ** 2
        G = 2 * self.gain**2 / (w2 + self.omega_c**2)
        if self.n_high is not None:
            G = G * self.omega_h**2 / (w2 + self.omega_h**2)
        return G

    def spatial_psd(self, n) -> np.ndarray:
        """Equivalent one-sided spatial PSD [m³] at ``n`` [cycle/m]: ``V · G(f = n V)``."""
        return self.speed * self.psd(np.asarray(n, dtype=float) * self.speed)

    def variance(self) -> float:
        """Elevation variance [m²] of the filter output (closed form)."""
        g2, wc = self.gain**2, self.omega_c
        if self.n_high is None:
            return g2 / (2 * wc)
        wh = self.omega_h
        return g2 * wh / (2 * wc * (wc + wh))
