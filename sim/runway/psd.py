"""Runway roughness spectra (ISO 8608) and PSD estimation written with NumPy only.

Conventions (docs/theory/runway.md)
-----------------------------------
* Spatial frequency ``n`` in cycle/m; one-sided displacement PSD ``Gd(n)`` in m³
  (m² per cycle/m), so the elevation variance is ``∫ Gd(n) dn`` over ``n > 0``.
* ISO 8608 law: ``Gd(n) = Gd(n0) (n / n0)^(-w)`` with ``n0 = 0.1`` cycle/m, ``w = 2`` by
  default, evaluated in the band ``0.01 .. 10`` cycle/m (zero outside).
* Classes A–H use the geometric-mean ``Gd(n0)`` of each class:
  16, 64, 256, 1024, 4096, 16384, 65536, 262144 × 1e-6 m³.

Examples
--------
>>> round(roughness_gd_n0("C") * 1e6)
256
>>> float(iso8608_psd(0.1, "C")) == 256e-6
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..errors import InputError, positive_setting

#: ISO 8608 class -> Gd(n0) [m³] at n0 = 0.1 cycle/m (geometric mean of the class).
ISO8608_CLASSES: dict[str, float] = {
    c: g * 1e-6 for c, g in zip("ABCDEFGH", (16, 64, 256, 1024, 4096, 16384, 65536, 262144))
}

#: Reference spatial frequency n0 [cycle/m].
N0 = 0.1
#: Default band [cycle/m] of the random runway (docs/theory/runway.md).
BAND = (0.01, 10.0)


_finite_positive = positive_setting  # a finite real > 0, else InputError


def roughness_gd_n0(roughness) -> float:
    """Resolve a roughness specification to ``Gd(n0)`` [m³].

    Parameters
    ----------
    roughness : str or float
        An ISO 8608 class letter ``"A"`` .. ``"H"`` (case-insensitive), or ``Gd(n0)`` itself
        in m³ (> 0, finite).

    Returns
    -------
    float
        ``Gd(n0)`` [m³].

    Raises
    ------
    InputError
        Unknown class letter or a non-positive / non-finite value.

    Examples
    --------
    >>> roughness_gd_n0("a")
    1.6e-05
    >>> roughness_gd_n0(1e-4)
    0.0001
    """
    if isinstance(roughness, str):
        key = roughness.strip().upper()
        if key not in ISO8608_CLASSES:
            raise InputError(
                f"runway roughness class must be one of A, B, C, D, E, F, G, H (ISO 8608), "
                f"got {roughness!r}"
            )
        return ISO8608_CLASSES[key]
    return _finite_positive("runway roughness Gd(n0)", roughness, "m^3")


def iso8608_psd(n, roughness="C", waviness: float = 2.0, n0: float = N0, band=None) -> np.ndarray:
    """One-sided spatial displacement PSD ``Gd(n) = Gd(n0) (n/n0)^(-w)``.

    Parameters
    ----------
    n : array_like, shape (k,)
        Spatial frequencies [cycle/m], > 0.
    roughness : str or float
        ISO 8608 class letter or ``Gd(n0)`` [m³]; see :func:`roughness_gd_n0`.
    waviness : float
        Exponent ``w`` [-], > 0. Default 2.
    n0 : float
        Reference spatial frequency [cycle/m]. Default 0.1.
    band : tuple of float, optional
        ``(n_min, n_max)`` [cycle/m]; if given the PSD is zero outside the band.

    Returns
    -------
    numpy.ndarray, shape (k,)
        ``Gd(n)`` [m³].
    """
    gd0 = roughness_gd_n0(roughness)
    w = _finite_positive("waviness w", waviness, "(dimensionless)")
    n0 = _finite_positive("reference frequency n0", n0, "cycle/m")
    n = np.asarray(n, dtype=float)
    with np.errstate(divide="ignore"):
        g = gd0 * (np.where(n > 0, n, np.nan) / n0) ** (-w)
    g = np.where(n > 0, g, 0.0)
    if band is not None:
        g = np.where((n >= band[0]) & (n <= band[1]), g, 0.0)
    return g


def iso8608_variance(roughness="C", waviness: float = 2.0, n0: float = N0, band=BAND) -> float:
    """Elevation variance [m²] of the band-limited ISO 8608 PSD, ``∫ Gd(n) dn`` (closed form).

    Parameters
    ----------
    roughness : str or float
        ISO 8608 class letter or ``Gd(n0)`` [m³].
    waviness : float
        Exponent ``w`` [-].
    n0 : float
        Reference spatial frequency [cycle/m].
    band : tuple of float or of arrays
        ``(n_min, n_max)`` [cycle/m]; arrays of equal shape give one variance per band.

    Returns
    -------
    float or numpy.ndarray
        Variance [m²].

    Examples
    --------
    >>> round(iso8608_variance("C") * 1e6, 3)   # 256e-6 * 0.1**2 * (1/0.01 - 1/10) m² * 1e6
    255.744
    """
    gd0 = roughness_gd_n0(roughness)
    a, b = np.asarray(band[0], dtype=float), np.asarray(band[1], dtype=float)
    w = float(waviness)
    if abs(w - 1.0) < 1e-12:
        out = gd0 * n0 * np.log(b / a)
    else:
        out = gd0 * n0**w * (b ** (1 - w) - a ** (1 - w)) / (1 - w)
    return float(out) if out.ndim == 0 else out


def welch_psd(y, dx: float, segment_length: float | None = None, overlap: float = 0.5):
    """One-sided PSD of an evenly sampled signal by Welch's averaged periodogram (Hann window).

    ``scipy.signal.welch(y, fs=1/dx, window="hann", nperseg=m, noverlap=m - step,
    detrend="constant", scaling="density")`` with the segment length m and step chosen here.

    Parameters
    ----------
    y : array_like, shape (N,)
        Samples (e.g. elevation [m]).
    dx : float
        Sample spacing (e.g. [m] or [s]), > 0.
    segment_length : float, optional
        Segment length in units of ``dx`` × samples (e.g. [m]); default: the whole record
        split into 8 segments at 50 % overlap.
    overlap : float
        Segment overlap fraction in [0, 1). Default 0.5.

    Returns
    -------
    f : numpy.ndarray, shape (m//2 + 1,)
        Frequencies [1/unit of dx], e.g. cycle/m.
    G : numpy.ndarray, shape (m//2 + 1,)
        One-sided PSD [unit(y)² · unit(dx)], e.g. m³ for elevation over distance.

    Raises
    ------
    InputError
        Non-positive ``dx``, bad ``overlap`` or a record shorter than one segment.
    """
    y = np.asarray(y, dtype=float).ravel()
    dx = _finite_positive("sample spacing dx", dx, "(units of the abscissa)")
    if not (0.0 <= overlap < 1.0):
        raise InputError(f"Welch overlap must be in [0, 1), got {overlap!r}")
    if segment_length is None:
        m = int(2 * y.size / 9)  # 8 segments at 50 % overlap
    else:
        m = int(round(_finite_positive("segment_length", segment_length, "units of dx") / dx))
    if m < 8 or m > y.size:
        raise InputError(
            f"Welch segment must hold 8 .. {y.size} samples (the record), got {m} samples"
        )
    step = max(1, int(round(m * (1.0 - overlap))))
    from scipy.signal import welch  # here: scipy.signal costs ~1 s to import, and only this estimate needs it

    f, G = welch(y, fs=1.0 / dx, window="hann", nperseg=m, noverlap=m - step, detrend="constant",
                 scaling="density")
    return f, G


def octave_bands(n_min: float, n_max: float) -> np.ndarray:
    """Edges of contiguous octave bands covering ``[n_min, n_max]`` (last band clipped).

    Parameters
    ----------
    n_min, n_max : float
        Band limits [cycle/m], 0 < n_min < n_max.

    Returns
    -------
    numpy.ndarray, shape (k + 1,)
        Band edges [cycle/m]; band i is ``[edges[i], edges[i+1]]``.

    Examples
    --------
    >>> octave_bands(1.0, 5.0).tolist()
    [1.0, 2.0, 4.0, 5.0]
    """
    edges = [float(n_min)]
    while edges[-1] * 2 < n_max * (1 - 1e-9):
        edges.append(edges[-1] * 2)
    edges.append(float(n_max))
    return np.asarray(edges)


@dataclass(frozen=True)
class PsdCheck:
    """Comparison of an estimated PSD with its target, averaged over octave bands.

    Attributes
    ----------
    band_edges : numpy.ndarray, shape (k + 1,)
        Octave-band edges [cycle/m].
    estimated, target : numpy.ndarray, shape (k,)
        Band-averaged estimated and target PSD [m³] (mean over the estimate's bins in the band).
    relative_error : numpy.ndarray, shape (k,)
        ``estimated / target − 1`` per band [-].
    mean_abs_error : float
        Mean of ``|relative_error|`` over the bands [-].
    max_abs_error : float
        Largest ``|relative_error|`` [-].
    variance_error : float
        Relative error of the band variance ``∫ G dn`` (estimate vs target) [-].
    frequency, psd : numpy.ndarray, shape (m,)
        The raw estimate: spatial frequency [cycle/m] and PSD [m³].
    """

    band_edges: np.ndarray
    estimated: np.ndarray
    target: np.ndarray
    relative_error: np.ndarray
    mean_abs_error: float
    max_abs_error: float
    variance_error: float
    frequency: np.ndarray
    psd: np.ndarray

    def passed(self, tolerance: float = 0.15) -> bool:
        """True if every octave band is within ``tolerance`` (relative, e.g. 0.15 = 15 %)."""
        return bool(self.max_abs_error <= tolerance)

    def summary(self) -> str:
        """Human-readable table of the band errors."""
        lines = ["band [cycle/m]        estimate [m^3]   target [m^3]   error"]
        for i, e in enumerate(self.relative_error):
            lines.append(
                f"{self.band_edges[i]:7.3f} - {self.band_edges[i + 1]:7.3f}   "
                f"{self.estimated[i]:12.4e}   {self.target[i]:12.4e}   {100 * e:+6.2f} %"
            )
        lines.append(
            f"mean |error| {100 * self.mean_abs_error:.2f} %, max {100 * self.max_abs_error:.2f} %, "
            f"variance {100 * self.variance_error:+.2f} %"
        )
        return "\n".join(lines)


def compare_psd(n, G, target, band) -> PsdCheck:
    """Compare an estimated PSD with a target function over octave bands.

    Parameters
    ----------
    n : array_like, shape (m,)
        Frequencies of the estimate [cycle/m].
    G : array_like, shape (m,)
        Estimated PSD [m³].
    target : callable
        ``target(n) -> Gd`` [m³], vectorised.
    band : tuple of float
        ``(n_min, n_max)`` [cycle/m] to compare over.

    Returns
    -------
    PsdCheck
    """
    n = np.asarray(n, dtype=float)
    G = np.asarray(G, dtype=float)
    edges = octave_bands(*band)
    est, tgt = [], []
    for lo, hi in zip(edges[:-1], edges[1:]):
        sel = (n >= lo) & (n < hi) if hi < edges[-1] else (n >= lo) & (n <= hi)
        if not np.any(sel):
            raise InputError(
                f"PSD estimate has no bin in the band {lo:g}..{hi:g} cycle/m; "
                "use a longer record or segment"
            )
        est.append(G[sel].mean())
        tgt.append(np.mean(target(n[sel])))
    est, tgt = np.asarray(est), np.asarray(tgt)
    err = est / tgt - 1.0
    inband = (n >= band[0]) & (n <= band[1])
    var_est = float(np.trapezoid(G[inband], n[inband]))
    var_tgt = float(np.trapezoid(target(n[inband]), n[inband]))
    return PsdCheck(
        band_edges=edges,
        estimated=est,
        target=tgt,
        relative_error=err,
        mean_abs_error=float(np.mean(np.abs(err))),
        max_abs_error=float(np.max(np.abs(err))),
        variance_error=float(var_est / var_tgt - 1.0),
        frequency=n,
        psd=G,
    )
