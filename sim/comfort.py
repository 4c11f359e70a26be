"""ISO 2631-1 frequency weighting Wk for vertical whole-body vibration (docs/theory/metrics.md, ride comfort).

The weighting is the product of the standard's band-limiting high-pass (f1 = 0.4 Hz) and
low-pass (f2 = 100 Hz), both second-order Butterworth (Q = 1/√2), the acceleration–velocity
transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and the upward step (f5 = 2.37 Hz, Q5 = 0.91,
f6 = 3.35 Hz, Q6 = 0.91), ISO 2631-1:1997 Table A.2.  It is applied in the frequency domain
(zero-padded FFT), exact for the rational transfer function up to the periodic wrap-around,
which the padding removes for responses that start and end at rest.
"""

from __future__ import annotations

import numpy as np

F1, F2 = 0.4, 100.0
F3, F4, Q4 = 12.5, 12.5, 0.63
F5, Q5, F6, Q6 = 2.37, 0.91, 3.35, 0.91


def wk_response(f) -> np.ndarray:
    """Complex frequency response of the Wk weighting.

    Parameters
    ----------
    f : array_like
        Frequencies [Hz].

    Returns
    -------
    numpy.ndarray of complex
        H(j2πf), dimensionless (≈ 1 between about 4 and 8 Hz... peaks near 1.0 at 5–6 Hz).
    """
    s = 2j * np.pi * np.asarray(f, float)
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * v for v in (F1, F2, F3, F4, F5, F6))
    q1 = q2 = 1 / np.sqrt(2)
    hh = s**2 / (s**2 + w1 / q1 * s + w1**2)
    hl = 1 / (1 + s / (q2 * w2) + (s / w2) ** 2)
    ht = (1 + s / w3) / (1 + s / (Q4 * w4) + (s / w4) ** 2)
    hs = (1 + s / (Q5 * w5) + (s / w5) ** 2) / (1 + s / (Q6 * w6) + (s / w6) ** 2) * (w5 / w6) ** 2
    return hh * hl * ht * hs


def weighted(t, a) -> np.ndarray:
    """Wk-weighted acceleration time history.

    Parameters
    ----------
    t : array_like, shape (n,)
        Uniform times [s].
    a : array_like, shape (n,)
        Vertical acceleration [m/s²].

    Returns
    -------
    numpy.ndarray, shape (n,)
        Weighted acceleration [m/s²].
    """
    t, a = np.asarray(t, float), np.asarray(a, float)
    dt = t[1] - t[0]
    n = 1 << int(np.ceil(np.log2(2 * len(a))))
    spec = np.fft.rfft(a, n)
    f = np.fft.rfftfreq(n, dt)
    h = wk_response(f)
    h[0] = 0.0
    return np.fft.irfft(spec * h, n)[: len(a)]


def weighted_rms(t, a) -> float:
    """ISO 2631-1 Wk frequency-weighted RMS acceleration [m/s²] over the run.

    Parameters
    ----------
    t : array_like, shape (n,)
        Uniform times [s].
    a : array_like, shape (n,)
        Vertical acceleration [m/s²].

    Returns
    -------
    float
    """
    aw = weighted(t, a)
    t = np.asarray(t, float)
    return float(np.sqrt(np.trapezoid(aw * aw, t) / (t[-1] - t[0])))
