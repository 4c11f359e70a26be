"""Response metrics, exactly as defined in docs/theory/metrics.md."""

from __future__ import annotations

from dataclasses import asdict, dataclass

import numpy as np

SETTLING_BAND = 0.02  # settling band: 2 % of the peak body displacement (docs/theory/metrics.md)


def peak(x) -> float:
    """max |x| over the run.

    Parameters
    ----------
    x : array_like, shape (n,)

    Returns
    -------
    float
    """
    return float(np.max(np.abs(np.asarray(x, float))))


def rms(t, x) -> float:
    """Root mean square over the run, sqrt((1/T) ∫ x² dt) by the trapezoidal rule.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s], increasing.
    x : array_like, shape (n,)
        Signal.

    Returns
    -------
    float
    """
    t, x = np.asarray(t, float), np.asarray(x, float)
    return float(np.sqrt(np.trapezoid(x * x, t) / (t[-1] - t[0])))


def settling_time(t, z, t0: float) -> float | None:
    """Last time |z| exceeds 2 % of max|z|, minus ``t0``; None if it has not settled.

    A response whose final sample is still outside the band has not settled by the end of the
    run, and gets None ("did not settle"), never a number.

    Parameters
    ----------
    t : array_like, shape (n,)
        Times [s].
    z : array_like, shape (n,)
        Body displacement [m].
    t0 : float
        Start of the excitation [s] (the bump start).

    Returns
    -------
    float or None
        Settling time [s].
    """
    z = np.abs(np.asarray(z, float))
    zmax = z.max()
    if zmax == 0.0:
        return 0.0
    outside = np.nonzero(z > SETTLING_BAND * zmax)[0]
    last = int(outside[-1])
    if last == len(z) - 1:
        return None
    return float(t[last] - t0)


@dataclass(frozen=True)
class Metrics:
    """The metrics (docs/theory/metrics.md) of one run (units in the field names, as in ``--json``).

    Attributes
    ----------
    body_mode_natural_frequency_rad_s : float
    body_mode_damping_ratio : float
    settling_time_s : float or None
        None when the response did not settle within the run.
    peak_body_displacement_m : float
    peak_body_acceleration_m_s2 : float
    peak_stroke_m : float
    rms_body_acceleration_m_s2 : float
    """

    body_mode_natural_frequency_rad_s: float | None
    body_mode_damping_ratio: float | None
    settling_time_s: float | None
    peak_body_displacement_m: float
    peak_body_acceleration_m_s2: float
    peak_stroke_m: float
    rms_body_acceleration_m_s2: float

    def to_dict(self) -> dict:
        """Field name → value (JSON-ready)."""
        return asdict(self)


@dataclass(frozen=True)
class ExtraMetrics:
    """Further quantities of docs/theory/metrics.md reported beside :class:`Metrics`.

    Attributes
    ----------
    body_mode_damped_frequency_rad_s : float or None
    wheel_mode_natural_frequency_rad_s : float or None
        None when the wheel mode is overdamped (no oscillatory pair above the body mode).
    wheel_mode_damping_ratio : float or None
    peak_tyre_deflection_m : float
    rms_weighted_body_acceleration_m_s2 : float
        ISO 2631-1 Wk frequency-weighted RMS.
    """

    body_mode_damped_frequency_rad_s: float | None
    wheel_mode_natural_frequency_rad_s: float | None
    wheel_mode_damping_ratio: float | None
    peak_tyre_deflection_m: float
    rms_weighted_body_acceleration_m_s2: float

    def to_dict(self) -> dict:
        """Field name → value (JSON-ready)."""
        return asdict(self)
