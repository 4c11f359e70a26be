"""The three stationary-RMS methods (Lyapunov, transfer function × filter PSD, transfer function ×
band-limited ISO PSD) and their comparison; see :mod:`sim.covariance`."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from ..runway import psd as _psd
from .checks import _speed, _system
from .frequency import _tf_integral
from .lyapunov import solve_lyapunov
from .results import CovarianceResult, MethodComparison
from .shaping import ShapingFilter


def lyapunov_rms(A, B, C, D, names, *, speed, roughness="C", n0=_psd.N0, n_low=_psd.BAND[0],
                 n_high=_psd.BAND[1]) -> CovarianceResult:
    """RMS outputs from the shaping filter + continuous Lyapunov equation.

    The filter (see :class:`ShapingFilter`) is appended to the model,
    ``Xₐ = [x, η]``, ``Xₐ' = Aₐ Xₐ + Bₐ w``, ``z = Cₐ Xₐ + Fₐ w`` with
    ``Aₐ = [[A, B Cu], [0, Af]]``, ``Bₐ = [B Du; Bf]``, ``Cₐ = [C, D Cu]``, ``Fₐ = D Du``;
    then ``Aₐ P + P Aₐᵀ + Bₐ Bₐᵀ = 0`` and ``var(z_i) = Cₐ,i P Cₐ,iᵀ``.  An output with
    ``Fₐ,i ≠ 0`` (white-noise feedthrough, only with ``n_high=None``) has infinite variance
    and is reported as ``inf``.

    Parameters
    ----------
    A, B, C, D : array_like
        Model, shapes (n, n), (n, 2), (m, n), (m, 2); u = [y, ẏ].
    names : sequence of str, length m
        Output names (e.g. ``"body_acceleration"``); keys of the result.
    speed : float
        Ground speed V [m/s].
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³].
    n0, n_low, n_high : float
        Filter parameters [cycle/m] (``n_high=None``: first-order filter).

    Returns
    -------
    CovarianceResult
        ``method == "lyapunov"``.

    Raises
    ------
    UnstableError
        A has an eigenvalue with Re >= 0.
    """
    A, B, C, D, names = _system(A, B, C, D, names)
    filt = ShapingFilter(speed, roughness, n0, n_low, n_high)
    Af, Bf, Cu, Du = filt.state_space()
    n, k = A.shape[0], Af.shape[0]
    Aa = np.block([[A, B @ Cu], [np.zeros((k, n)), Af]])
    Ba = np.vstack([B @ Du, Bf])
    Ca = np.hstack([C, D @ Cu])
    Fa = (D @ Du).ravel()
    P = solve_lyapunov(Aa, Ba @ Ba.T)
    var = np.einsum("ij,jk,ik->i", Ca, P, Ca)
    inf = tuple(nm for nm, fi in zip(names, Fa) if fi != 0.0)
    var = np.where(Fa != 0.0, np.inf, np.maximum(var, 0.0))
    return CovarianceResult(
        method="lyapunov",
        rms={nm: float(math.sqrt(v)) for nm, v in zip(names, var)},
        variance={nm: float(v) for nm, v in zip(names, var)},
        speed=float(speed),
        gd_n0=filt.gd_n0,
        description=(
            f"shaping filter ({'first' if n_high is None else 'second'}-order, n_low={n_low:g}, "
            f"n_high={n_high} cycle/m) + Lyapunov"
        ),
        infinite=inf,
    )


def transfer_function_rms(A, B, C, D, names, *, speed, roughness="C", waviness=2.0, n0=_psd.N0,
                          band=_psd.BAND, points_per_decade: int = 4000) -> CovarianceResult:
    """RMS outputs under the band-limited ISO 8608 PSD by integrating ``|H|² G`` (method "iso_band").

    ``σ² = ∫ |H(j2πf)|² G(f) df`` over ``V n_min <= f <= V n_max`` with
    ``G(f) = Gd(f / V) / V`` [m²/Hz], by Simpson's rule on a log-uniform grid.  This is the
    physically intended answer for the ISO runway band; it differs from the shaping-filter
    results (:func:`lyapunov_rms`) by the filter's PSD shape near and outside the band, which
    matters most for low-frequency outputs (body displacement) and for outputs dominated by
    the top of the band (tyre load).  Any exponent ``waviness`` is allowed here.

    Parameters
    ----------
    A, B, C, D : array_like
        Model, shapes (n, n), (n, 2), (m, n), (m, 2); u = [y, ẏ].
    names : sequence of str, length m
        Output names.
    speed : float
        Ground speed V [m/s].
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³].
    waviness : float
        PSD exponent w [-].
    n0 : float
        Reference spatial frequency [cycle/m].
    band : tuple of float
        ``(n_min, n_max)`` [cycle/m].
    points_per_decade : int
        Integration points per decade of frequency.

    Returns
    -------
    CovarianceResult
        ``method == "iso_band"``.
    """
    A, B, C, D, names = _system(A, B, C, D, names)
    V = _speed(speed)
    gd0 = _psd.roughness_gd_n0(roughness)
    lo, hi = float(band[0]), float(band[1])
    if not (0 < lo < hi < math.inf):
        raise InputError(f"band must satisfy 0 < n_min < n_max (cycle/m), got {band!r}")

    def G(f):
        return _psd.iso8608_psd(f / V, gd0, waviness, n0) / V

    var = _tf_integral(A, B, C, D, G, V * lo, V * hi, points_per_decade)
    return CovarianceResult(
        method="iso_band",
        rms={nm: float(math.sqrt(max(v, 0.0))) for nm, v in zip(names, var)},
        variance={nm: float(v) for nm, v in zip(names, var)},
        speed=V,
        gd_n0=gd0,
        description=f"transfer functions x band-limited ISO 8608 PSD, w={waviness:g}, {lo:g}..{hi:g} cycle/m",
    )


def filter_transfer_function_rms(A, B, C, D, names, *, speed, roughness="C", n0=_psd.N0,
                                 n_low=_psd.BAND[0], n_high=_psd.BAND[1],
                                 points_per_decade: int = 2000, decades_beyond: float = 6.0) -> CovarianceResult:
    """RMS outputs by integrating ``|H|²`` against the shaping filter's rational PSD ("tf_filter").

    The integral runs from ``f_c / 10^decades_beyond`` to ``10^decades_beyond × max(f_h, f_model)``
    (f_c, f_h the filter corners, f_model the largest |λ(A)| / 2π), which approximates
    ``∫₀^∞`` to about ``10^-decades_beyond`` relative.  Same PSD as :func:`lyapunov_rms`,
    computed independently; with ``n_high=None`` outputs with a ẏ feedthrough are ``inf``.

    Parameters
    ----------
    A, B, C, D : array_like
        Model, shapes (n, n), (n, 2), (m, n), (m, 2); u = [y, ẏ].
    names : sequence of str, length m
        Output names.
    speed : float
        Ground speed V [m/s].
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³].
    n0, n_low, n_high : float
        Filter parameters [cycle/m] (see :class:`ShapingFilter`).
    points_per_decade : int
        Integration points per decade.
    decades_beyond : float
        Decades integrated beyond the corners.

    Returns
    -------
    CovarianceResult
        ``method == "tf_filter"``.
    """
    A, B, C, D, names = _system(A, B, C, D, names)
    filt = ShapingFilter(speed, roughness, n0, n_low, n_high)
    f_top = max(filt.omega_h or filt.omega_c, np.max(np.abs(np.linalg.eigvals(A)))) / (2 * math.pi)
    f_lo = filt.omega_c / (2 * math.pi) * 10.0 ** (-decades_beyond)
    f_hi = f_top * 10.0 ** decades_beyond
    var = _tf_integral(A, B, C, D, filt.psd, f_lo, f_hi, points_per_decade)
    inf = ()
    if n_high is None:
        inf = tuple(nm for nm, d2 in zip(names, D[:, 1]) if d2 != 0.0)
        var = np.where(D[:, 1] != 0.0, np.inf, var)
    return CovarianceResult(
        method="tf_filter",
        rms={nm: float(math.sqrt(max(v, 0.0))) for nm, v in zip(names, var)},
        variance={nm: float(v) for nm, v in zip(names, var)},
        speed=float(speed),
        gd_n0=filt.gd_n0,
        description=f"transfer functions x shaping-filter PSD (n_low={n_low:g}, n_high={n_high} cycle/m)",
        infinite=inf,
    )


def compare_methods(A, B, C, D, names, *, speed, roughness="C", n0=_psd.N0, band=_psd.BAND) -> MethodComparison:
    """Lyapunov vs transfer-function RMS on the same shaping-filter PSD, plus the ISO band result.

    Parameters
    ----------
    A, B, C, D : array_like
        Model, shapes (n, n), (n, 2), (m, n), (m, 2); u = [y, ẏ].
    names : sequence of str, length m
        Output names.
    speed : float
        Ground speed V [m/s].
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³].
    n0 : float
        Reference spatial frequency [cycle/m].
    band : tuple of float
        ``(n_min, n_max)`` [cycle/m]: the ISO band, and the filter's corners n_low, n_high.

    Returns
    -------
    MethodComparison
    """
    lo, hi = band
    ly = lyapunov_rms(A, B, C, D, names, speed=speed, roughness=roughness, n0=n0, n_low=lo, n_high=hi)
    tf = filter_transfer_function_rms(A, B, C, D, names, speed=speed, roughness=roughness, n0=n0,
                                      n_low=lo, n_high=hi)
    iso = transfer_function_rms(A, B, C, D, names, speed=speed, roughness=roughness, n0=n0, band=band)
    rel = {k: abs(tf.rms[k] / ly.rms[k] - 1.0) if ly.rms[k] > 0 else abs(tf.rms[k]) for k in ly.rms}
    iso_vs = {k: iso.rms[k] / ly.rms[k] - 1.0 if ly.rms[k] > 0 else math.nan for k in ly.rms}
    return MethodComparison(ly, tf, iso, rel, iso_vs)
