"""Stationary RMS responses of a linear model to a random runway (frequency-domain analysis).

It changes when the frequency-domain analysis does.  May import :mod:`sim.runway`, :mod:`sim.io` and
:mod:`sim.errors`; not :mod:`sim.aircraft` (independent).

The model is a generic linear state space (NumPy arrays) driven by one tyre's runway input

    x' = A x + B u,     z = C x + D u,     u = [y, ẏ]

(``A`` (n, n), ``B`` (n, 2), ``C`` (m, n), ``D`` (m, 2); y runway elevation [m], ẏ its rate
[m/s]).  Because ẏ is the derivative of y, the effective transfer function from Y(jω) to the
outputs is

    H(jω) = C (jωI − A)⁻¹ (B₁ + jω B₂) + D₁ + jω D₂,

with B₁, B₂ (D₁, D₂) the y and ẏ columns.  Three results are offered:

``transfer_function_rms`` (method "iso_band")
    The engineering answer: ``σ² = ∫ |H(j2πf)|² G(f) df`` with the band-limited ISO 8608 PSD
    converted to time, ``G(f) = Gd(f/V) / V`` on ``V n_min <= f <= V n_max`` and zero outside.
``filter_transfer_function_rms`` (method "tf_filter")
    The same integral over the *rational* PSD of a :class:`ShapingFilter`, integrated over a
    band wide enough (many decades either side) to be the full integral 0 .. ∞.
``lyapunov_rms`` (method "lyapunov")
    White noise through the shaping filter, the filter's states appended to the model, and
    the stationary covariance P from the continuous Lyapunov equation
    ``Aₐ P + P Aₐᵀ + Bₐ Bₐᵀ = 0`` (solved with NumPy by vectorisation).

"tf_filter" and "lyapunov" use exactly the same PSD and must agree to integration accuracy
(test: 0.5 %); "iso_band" differs from them by the filter's departure from the ISO law near
and beyond the band edges (see :class:`ShapingFilter`).

The shaping filter
------------------
For w = 2 the temporal PSD of the ISO law is ``G(f) = Gd(n0) n0² V / f²`` (ẏ is white).  The
first-order filter of docs/theory/runway.md ``y' = −ω_c y + g w`` (ω_c = 2π V n_low) reproduces it above
ω_c but makes ẏ = −ω_c y + g w contain white noise: any output with a ẏ feedthrough (e.g. the
tyre load, which has a ``c2 ẏ`` term) then has *infinite* variance; the tyre load's RMS under
this runway model is finite only band-limited.  The default filter therefore adds an upper
roll-off pole at ω_h = 2π V n_high (n_high = 10 cycle/m, the band's top):

    y = g ω_h / ((s + ω_c)(s + ω_h)) · w,   states [y, ẏ],

which is strictly proper, so u = [y, ẏ] is a state output with no white-noise feedthrough
and every output has finite variance.  ``n_high=None`` selects the pure first-order filter;
outputs with direct white-noise feedthrough are then reported as ``inf`` (and listed in
``CovarianceResult.infinite``), never silently as a number.

Examples
--------
A single mass on a tyre spring/damper (m = 100 kg, k = 1e5 N/m, c = 1e3 N·s/m):

>>> import numpy as np
>>> A = np.array([[0.0, 1.0], [-1e3, -10.0]]); B = np.array([[0.0, 0.0], [1e3, 10.0]])
>>> C = np.array([[1.0, 0.0]]); D = np.zeros((1, 2))
>>> r = compare_methods(A, B, C, D, ["displacement"], speed=30.0, roughness="C")
>>> r.max_relative_difference() < 5e-3
True
"""

from __future__ import annotations

from .frequency import frequency_response, log_simpson
from .lyapunov import balance_scaling, solve_lyapunov
from .methods import compare_methods, filter_transfer_function_rms, lyapunov_rms, transfer_function_rms
from .results import CovarianceResult, MethodComparison
from .shaping import ShapingFilter

__all__ = [
    "ShapingFilter",
    "CovarianceResult",
    "MethodComparison",
    "balance_scaling",
    "log_simpson",
    "solve_lyapunov",
    "transfer_function_rms",
    "filter_transfer_function_rms",
    "lyapunov_rms",
    "compare_methods",
    "frequency_response",
]
