"""Stationary RMS responses of a linear model to a random runway (frequency-domain analysis).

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
SPEC's first-order filter ``y' = −ω_c y + g w`` (ω_c = 2π V n_low) reproduces it above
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

import math
from dataclasses import dataclass, field

import numpy as np

from .errors import InputError, UnstableError
from .runway import psd as _psd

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


# --------------------------------------------------------------------------- helpers
def _system(A, B, C, D, names):
    try:
        A = np.atleast_2d(np.asarray(A, dtype=float))
        B = np.atleast_2d(np.asarray(B, dtype=float))
        C = np.atleast_2d(np.asarray(C, dtype=float))
        D = np.atleast_2d(np.asarray(D, dtype=float))
    except (TypeError, ValueError) as exc:
        raise InputError(f"state-space matrices must be real numeric arrays: {exc}") from None
    n = A.shape[0]
    if A.shape != (n, n):
        raise InputError(f"A must be square (n, n), got shape {A.shape}")
    if B.shape != (n, 2):
        raise InputError(f"B must have shape (n, 2) = ({n}, 2) for u = [y, yd], got {B.shape}")
    m = C.shape[0]
    if C.shape != (m, n):
        raise InputError(f"C must have shape (m, n) = (m, {n}), got {C.shape}")
    if D.shape != (m, 2):
        raise InputError(f"D must have shape (m, 2) = ({m}, 2), got {D.shape}")
    for name, M in (("A", A), ("B", B), ("C", C), ("D", D)):
        if not np.all(np.isfinite(M)):
            raise InputError(f"{name} must be finite, got non-finite entries")
    names = [str(s) for s in names]
    if len(names) != m or len(set(names)) != m:
        raise InputError(f"need {m} distinct output names (one per row of C), got {names!r}")
    lam = np.linalg.eigvals(A)
    if np.any(lam.real >= 0):
        worst = lam[np.argmax(lam.real)]
        raise UnstableError(
            f"stationary response needs a stable A (all Re(λ) < 0 1/s), got eigenvalue {worst:.6g}"
        )
    return A, B, C, D, names


def _speed(speed) -> float:
    return _psd._finite_positive("speed", speed, "m/s")


def frequency_response(A, B, C, D, omega) -> np.ndarray:
    """Effective transfer function from runway elevation Y(jω) to the outputs.

    ``H(jω) = C (jωI − A)⁻¹ (B[:, 0] + jω B[:, 1]) + D[:, 0] + jω D[:, 1]``.

    Parameters
    ----------
    A : array_like, shape (n, n)
    B : array_like, shape (n, 2)
        Columns for y [m] and ẏ [m/s].
    C : array_like, shape (m, n)
    D : array_like, shape (m, 2)
    omega : array_like, shape (k,)
        Angular frequencies [rad/s].

    Returns
    -------
    numpy.ndarray, complex, shape (k, m)
        Output per metre of runway elevation [output unit / m].
    """
    A, B, C, D = (np.atleast_2d(np.asarray(M, dtype=float)) for M in (A, B, C, D))
    w = np.asarray(omega, dtype=float).ravel()
    s = 1j * w
    n = A.shape[0]
    M = s[:, None, None] * np.eye(n)[None] - A[None]
    beff = B[None, :, 0] + s[:, None] * B[None, :, 1]  # (k, n)
    X = np.linalg.solve(M, beff[..., None])[..., 0]  # (k, n)
    return X @ C.T + D[None, :, 0] + s[:, None] * D[None, :, 1]


def log_simpson(f_lo, f_hi, points_per_decade):
    """Log-uniform frequency grid and Simpson weights for ∫ g(f) df = Σ w_i g(f_i).

    Simpson's rule in u = ln f on an odd number of points (at least ``points_per_decade`` per
    decade, at least 3): ∫ g df = ∫ f g(f) du, so the weights include the factor f.

    Parameters
    ----------
    f_lo, f_hi : float
        Band [Hz], 0 < f_lo < f_hi.
    points_per_decade : int or float

    Returns
    -------
    f : numpy.ndarray, shape (k,)
        Frequencies [Hz].
    w : numpy.ndarray, shape (k,)
        Weights [Hz].

    Examples
    --------
    >>> f, w = log_simpson(1.0, 100.0, 200)
    >>> round(float(w @ f), 3)  # ∫ f df from 1 to 100 Hz = (100² − 1) / 2
    4999.5
    """
    k = max(3, int(math.ceil(math.log10(f_hi / f_lo) * points_per_decade)))
    f = np.geomspace(f_lo, f_hi, k + 1 - k % 2)  # odd count
    u = np.log(f)
    w = np.ones(f.size)
    w[1:-1:2] = 4.0
    w[2:-1:2] = 2.0
    return f, w * (u[1] - u[0]) / 3.0 * f


def _tf_integral(A, B, C, D, psd_fn, f_lo, f_hi, points_per_decade, chunk=20000):
    f, w = log_simpson(f_lo, f_hi, points_per_decade)
    wG = w * psd_fn(f)
    out = np.zeros(C.shape[0])
    for i in range(0, f.size, chunk):  # chunks bound the memory of H
        sl = slice(i, i + chunk)
        H = frequency_response(A, B, C, D, 2 * np.pi * f[sl])
        out += np.tensordot(wG[sl], np.abs(H) ** 2, axes=(0, 0))
    return out


# --------------------------------------------------------------------------- results
@dataclass(frozen=True)
class CovarianceResult:
    """Stationary RMS responses of one method.

    Attributes
    ----------
    method : str
        ``"iso_band"``, ``"tf_filter"`` or ``"lyapunov"``.
    rms : dict of str to float
        RMS per output name [output unit]; ``inf`` where the variance is unbounded.
    variance : dict of str to float
        Variance per output [output unit²].
    speed : float
        Ground speed [m/s].
    gd_n0 : float
        Roughness Gd(n0) [m³].
    description : str
        What PSD was used.
    infinite : tuple of str
        Outputs whose variance is infinite (white-noise feedthrough), if any.
    """

    method: str
    rms: dict
    variance: dict
    speed: float
    gd_n0: float
    description: str
    infinite: tuple = field(default=())

    def __getitem__(self, name: str) -> float:
        return self.rms[name]

    def to_dict(self) -> dict:
        """Plain-dict form (JSON-friendly; keys of ``rms`` as given by the caller)."""
        return {
            "method": self.method,
            "speed_m_s": self.speed,
            "gd_n0_m3": self.gd_n0,
            "rms": dict(self.rms),
            "variance": dict(self.variance),
            "infinite": list(self.infinite),
            "description": self.description,
        }


@dataclass(frozen=True)
class MethodComparison:
    """The three RMS results and their differences (see :func:`compare_methods`).

    Attributes
    ----------
    lyapunov, tf_filter, iso_band : CovarianceResult
    relative_difference : dict of str to float
        ``|tf_filter / lyapunov − 1|`` per output [-].
    iso_vs_filter : dict of str to float
        ``iso_band / lyapunov − 1`` per output [-]: the effect of the filter's PSD shape.
    """

    lyapunov: CovarianceResult
    tf_filter: CovarianceResult
    iso_band: CovarianceResult
    relative_difference: dict
    iso_vs_filter: dict

    def max_relative_difference(self) -> float:
        """Largest ``|tf_filter / lyapunov − 1|`` over finite outputs [-]."""
        vals = [v for v in self.relative_difference.values() if math.isfinite(v)]
        return max(vals) if vals else 0.0

    def summary(self) -> str:
        """A small text table of the three methods."""
        lines = [f"{'output':24s} {'lyapunov':>12s} {'tf_filter':>12s} {'diff %':>8s} {'iso_band':>12s}"]
        for k in self.lyapunov.rms:
            lines.append(
                f"{k:24s} {self.lyapunov.rms[k]:12.5g} {self.tf_filter.rms[k]:12.5g} "
                f"{100 * self.relative_difference[k]:8.4f} {self.iso_band.rms[k]:12.5g}"
            )
        return "\n".join(lines)


# --------------------------------------------------------------------------- filter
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


# --------------------------------------------------------------------------- Lyapunov
def balance_scaling(A) -> np.ndarray:
    """Diagonal similarity t (powers of 2) that balances row and column norms of ``T⁻¹ A T``.

    T = diag(t); the off-diagonal 2-norms of each row and column of ``A / t[:, None] * t[None, :]``
    are equalised by the classical iteration (one state at a time, at most 20 sweeps), which keeps matrices with mixed
    units and time scales well conditioned for Lyapunov solves.

    Parameters
    ----------
    A : array_like, shape (n, n)

    Returns
    -------
    numpy.ndarray, shape (n,)
        Scale of each state (exact powers of 2, so the similarity is exact in floating point).

    Examples
    --------
    >>> balance_scaling([[0.0, 4.0], [1.0, 0.0]]).tolist()
    [2.0, 1.0]
    """
    A = np.abs(np.atleast_2d(np.asarray(A, dtype=float)))
    n = A.shape[0]
    A = A * (1.0 - np.eye(n))
    t = np.ones(n)
    for _ in range(20):
        changed = False
        for i in range(n):  # one index at a time (Parlett–Reinsch); simultaneous updates overshoot
            r = np.linalg.norm(A[i, :] / t[i] * t)
            c = np.linalg.norm(A[:, i] * t[i] / t)
            if r > 0 and c > 0:
                f = 2.0 ** np.round(0.5 * np.log2(r / c))
                if f != 1.0:
                    t[i] *= f
                    changed = True
        if not changed:
            break
    return t


def solve_lyapunov(A, Q) -> np.ndarray:
    """Solve the continuous Lyapunov equation ``A P + P Aᵀ + Q = 0`` with NumPy.

    Vectorisation: ``(I ⊗ A + A ⊗ I) vec(P) = −vec(Q)`` (column-major vec), solved by LU
    after a diagonal balancing of A (improves conditioning for mixed units/time scales).
    Cost O(n⁶): intended for n up to a few tens of states.

    Parameters
    ----------
    A : array_like, shape (n, n)
        Stable state matrix.
    Q : array_like, shape (n, n)
        Symmetric right-hand side (e.g. ``B W Bᵀ``).

    Returns
    -------
    numpy.ndarray, shape (n, n)
        Symmetric solution P.

    Examples
    --------
    >>> P = solve_lyapunov([[-2.0]], [[4.0]])
    >>> float(P[0, 0])
    1.0
    """
    A = np.atleast_2d(np.asarray(A, dtype=float))
    Q = np.atleast_2d(np.asarray(Q, dtype=float))
    n = A.shape[0]
    if A.shape != (n, n) or Q.shape != (n, n):
        raise InputError(f"solve_lyapunov needs square A and Q of equal size, got {A.shape} and {Q.shape}")
    # balance: T = diag(t), Ab = T⁻¹ A T, Qb = T⁻¹ Q T⁻ᵀ, P = T Pb Tᵀ
    t = balance_scaling(A)
    Ab = A / t[:, None] * t[None, :]
    Qb = Q / t[:, None] / t[None, :]
    eye = np.eye(n)
    K = np.kron(eye, Ab) + np.kron(Ab, eye)
    vecP = np.linalg.solve(K, -Qb.reshape(-1, order="F"))
    Pb = vecP.reshape(n, n, order="F")
    P = Pb * t[:, None] * t[None, :]
    return 0.5 * (P + P.T)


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


# --------------------------------------------------------------------------- TF methods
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
