"""ISO 2631-1 frequency weighting Wk for vertical whole-body vibration (docs/theory/metrics.md, ride comfort).

The weighting is the product of the standard's band-limiting high-pass (f1 = 0.4 Hz) and
low-pass (f2 = 100 Hz), both second-order Butterworth (Q = 1/√2), the acceleration–velocity
transition (f3 = f4 = 12.5 Hz, Q4 = 0.63) and the upward step (f5 = 2.37 Hz, Q5 = 0.91,
f6 = 3.35 Hz, Q6 = 0.91), ISO 2631-1:1997 Table A.2.  It is applied in the frequency domain
(zero-padded FFT), exact for the rational transfer function up to the periodic wrap-around,
which the padding removes for responses that start and end at rest.  :func:`wk_state_space` is
a state-space realisation of the same transfer function, for covariance (Lyapunov) analysis.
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


def _section(num, den):
    """Real realisation (A 2×2, B 2×1, C 1×2, D 1×1) of ``(b2 s² + b1 s + b0) / (s² + a1 s + a0)``.

    States ``[ω0 x, ẋ]`` with ``ẍ + a1 ẋ + a0 x = u`` and ``ω0 = √a0`` [rad/s], so that every
    entry of A is O(ω0) (a scaled controllable canonical form).
    """
    b2, b1, b0 = num
    a1, a0 = den
    w0 = np.sqrt(a0)
    A = np.array([[0.0, w0], [-w0, -a1]])
    B = np.array([[0.0], [1.0]])
    C = np.array([[(b0 - b2 * a0) / w0, b1 - b2 * a1]])
    return A, B, C, np.array([[b2]])


def wk_state_space():
    """State-space realisation of the Wk weighting: exactly the transfer function of :func:`wk_response`.

    The four second-order factors of ISO 2631-1:1997 Table A.2 (high-pass f1, low-pass f2,
    a–v transition f3/f4/Q4, upward step f5/Q5/f6/Q6), each in a scaled controllable canonical
    form (entries of the order of the factor's corner frequency [rad/s]), connected in series
    (high-pass → low-pass → transition → step).  Eight states (the transfer function's order, no
    pole–zero cancellation: a minimal realisation); relative degree 3 (low-pass 2 + transition 1),
    so ``D = 0``.

    Returns
    -------
    A : numpy.ndarray, shape (8, 8)
        State matrix [1/s]; eigenvalues are the poles of the four factors (0.4 Hz … 100 Hz).
    B : numpy.ndarray, shape (8, 1)
        Input matrix (input: unweighted acceleration [m/s²]).
    C : numpy.ndarray, shape (1, 8)
        Output matrix (output: weighted acceleration [m/s²]).
    D : numpy.ndarray, shape (1, 1)
        Feedthrough, identically 0.

    Examples
    --------
    >>> A, B, C, D = wk_state_space()
    >>> f = np.array([0.5, 5.0, 50.0])
    >>> H = np.array([(C @ np.linalg.solve(2j * np.pi * fi * np.eye(8) - A, B) + D)[0, 0] for fi in f])
    >>> bool(np.allclose(H, wk_response(f), rtol=1e-12, atol=0.0))
    True
    """
    w1, w2, w3, w4, w5, w6 = (2 * np.pi * v for v in (F1, F2, F3, F4, F5, F6))
    sqrt2 = np.sqrt(2.0)  # 1/Q of the second-order Butterworth band limits
    sections = [
        ((1.0, 0.0, 0.0), (sqrt2 * w1, w1**2)),                      # s² / (s² + √2 ω1 s + ω1²)
        ((0.0, 0.0, w2**2), (sqrt2 * w2, w2**2)),                    # ω2² / (s² + √2 ω2 s + ω2²)
        ((0.0, w4**2 / w3, w4**2), (w4 / Q4, w4**2)),                # (ω4²/ω3)(s + ω3) / (s² + ω4/Q4 s + ω4²)
        ((1.0, w5 / Q5, w5**2), (w6 / Q6, w6**2)),                   # (s² + ω5/Q5 s + ω5²) / (s² + ω6/Q6 s + ω6²)
    ]
    A, B, C, D = _section(*sections[0])
    for num, den in sections[1:]:  # series: the next section's input is this output
        A2, B2, C2, D2 = _section(num, den)
        A = np.block([[A, np.zeros((A.shape[0], 2))], [B2 @ C, A2]])
        B = np.vstack([B, B2 @ D])
        C = np.hstack([D2 @ C, C2])
        D = D2 @ D
    return A, B, C, D
