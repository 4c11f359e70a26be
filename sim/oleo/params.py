"""Parameters of the nonlinear oleo-pneumatic quarter aircraft (SPEC §3.5).

Defaults are the SPEC §3.5 table (the seed's strut table lost its numbers; Aa = Ah = π·0.06² for
a 120 mm piston, V0 = Aa × 0.5 m).  The masses and the tyre are those of the linear model
(§3.1).  The metering-pin table has :data:`PIN_KNOTS` knots ``pin_s0..`` [m] (strictly
increasing, default uniform over [0, s_max]) with pin cross-sections ``pin_a0..`` [m²] (default 0:
the constant-orifice baseline); the net orifice area Ao − Ap(s) is interpolated linearly between
knots and must stay > 0 everywhere, which for a piecewise-linear table means at every knot.
"""

from __future__ import annotations

import dataclasses
from dataclasses import dataclass

import numpy as np

from ..errors import ParameterError
from ..params import ParameterGroup, spec

#: number of metering-pin knots compiled into ``generated/quarter_nonlinear.py``
PIN_KNOTS = 10
_S_MAX = 0.40


def _pin_s(k: int):
    return spec(round(_S_MAX * k / (PIN_KNOTS - 1), 12), "m", f"metering-pin table stroke {k}",
                "assumed: uniform knots over [0, s_max]", "finite")


def _pin_a(k: int):
    return spec(0.0, "m^2", f"metering-pin cross-section at pin_s{k}", "assumed: no pin (constant orifice)", ">= 0")


@dataclass(frozen=True)
class OleoParams(ParameterGroup):
    """Nonlinear quarter aircraft with oleo-pneumatic strut and one-sided tyre (SPEC §3.5).

    Parameters
    ----------
    m1, m2 : float
        Sprung and unsprung mass [kg]. Defaults 8800, 260 (seed).
    P0 : float
        Gas pressure at full extension [Pa]. Default 2.5e6.
    Aa, Ah : float
        Pneumatic and hydraulic piston areas [m²]. Default 0.011310 (120 mm piston).
    V0 : float
        Gas volume at full extension [m³]. Default 5.655e-3 (Aa × 0.5 m); must exceed Aa·s_max.
    n : float
        Polytropic exponent [-], ≥ 1. Default 1.1.
    rho, Cd : float
        Oil density [kg/m³] and orifice discharge coefficient [-]. Defaults 850, 0.6.
    Ao : float
        Orifice area [m²]. Default 4.0e-4.
    pin_s0 … pin_s9, pin_a0 … pin_a9 : float
        Metering-pin table: strokes [m] (strictly increasing) and pin areas [m²] (≥ 0, < Ao).
    mu, v_eps : float
        Friction coefficient [-] and smoothing velocity [m/s]. Defaults 0.05, 0.01.
    kstop, cstop : float
        End-stop stiffness [N/m] and damping [N·s/m]. Defaults 1e8, 1e5.
    s_max : float
        Stroke at bottoming [m]. Default 0.40.
    k2, c2 : float
        Tyre stiffness [N/m] and damping [N·s/m]. Defaults 1e6, 3711.6 (as §3.1).
    g : float
        Gravitational acceleration [m/s²]. Default 9.81.
    lam : float
        Wing lift ratio λ [-], lift = λ·m1·g. Default 1.0 (drop test, lift = weight).

    Raises
    ------
    ParameterError
        Non-positive masses/areas/stiffnesses, V0 ≤ Aa·s_max, n < 1, a non-increasing pin stroke
        table, or a net orifice area Ao − Ap ≤ 0 at any knot.
    """

    m1: float = spec(8800.0, "kg", "sprung mass", "seed (Table 3.1)")
    m2: float = spec(260.0, "kg", "unsprung mass", "seed (Table 3.1)")
    P0: float = spec(2.5e6, "Pa", "gas pressure at full extension", "SPEC §3.5 (assumed)")
    Aa: float = spec(0.011310, "m^2", "pneumatic piston area", "SPEC §3.5: 120 mm piston")
    V0: float = spec(5.655e-3, "m^3", "gas volume at full extension", "SPEC §3.5: Aa x 0.5 m")
    n: float = spec(1.1, "1", "polytropic exponent", "SPEC §3.5 (dynamic compression)")
    rho: float = spec(850.0, "kg/m^3", "oil density (0 switches orifice damping off)", "SPEC §3.5", ">= 0")
    Ah: float = spec(0.011310, "m^2", "hydraulic piston area", "SPEC §3.5: Ah = Aa")
    Cd: float = spec(0.6, "1", "orifice discharge coefficient", "SPEC §3.5")
    Ao: float = spec(4.0e-4, "m^2", "orifice area (without pin)", "SPEC §3.5: constant orifice baseline")
    pin_s0: float = _pin_s(0)
    pin_s1: float = _pin_s(1)
    pin_s2: float = _pin_s(2)
    pin_s3: float = _pin_s(3)
    pin_s4: float = _pin_s(4)
    pin_s5: float = _pin_s(5)
    pin_s6: float = _pin_s(6)
    pin_s7: float = _pin_s(7)
    pin_s8: float = _pin_s(8)
    pin_s9: float = _pin_s(9)
    pin_a0: float = _pin_a(0)
    pin_a1: float = _pin_a(1)
    pin_a2: float = _pin_a(2)
    pin_a3: float = _pin_a(3)
    pin_a4: float = _pin_a(4)
    pin_a5: float = _pin_a(5)
    pin_a6: float = _pin_a(6)
    pin_a7: float = _pin_a(7)
    pin_a8: float = _pin_a(8)
    pin_a9: float = _pin_a(9)
    mu: float = spec(0.05, "1", "friction coefficient", "SPEC §3.5", ">= 0")
    v_eps: float = spec(0.01, "m/s", "friction smoothing velocity", "SPEC §3.5")
    kstop: float = spec(1e8, "N/m", "end-stop stiffness", "SPEC §3.5")
    cstop: float = spec(1e5, "N*s/m", "end-stop damping", "SPEC §3.5", ">= 0")
    s_max: float = spec(_S_MAX, "m", "stroke at bottoming", "SPEC §3.5")
    k2: float = spec(1.0e6, "N/m", "tyre stiffness", "assumed (as SPEC §3.1)")
    c2: float = spec(3711.6, "N*s/m", "tyre damping", "reconstructed (as SPEC §3.1)", ">= 0")
    g: float = spec(9.81, "m/s^2", "gravitational acceleration", "standard")
    lam: float = spec(1.0, "1", "wing lift ratio lambda (lift = lam m1 g)", "SPEC §3.5 drop test", ">= 0")

    def validate(self) -> None:
        """Cross checks: gas volume, polytropic exponent, pin stroke order and net orifice area."""
        if self.V0 <= self.Aa * self.s_max:
            raise ParameterError(
                f"V0 must be > Aa*s_max = {self.Aa * self.s_max:.6g} m^3 (the stroke would exhaust the gas "
                f"volume), got V0 = {self.V0!r} m^3")
        if self.n < 1:
            raise ParameterError(f"n (polytropic exponent) must be >= 1, got {self.n!r}")
        s, a = self.pin_strokes, self.pin_areas
        bad = np.flatnonzero(np.diff(s) <= 0)
        if bad.size:
            k = int(bad[0])
            raise ParameterError(
                f"metering-pin strokes must be strictly increasing: pin_s{k + 1} = {float(s[k + 1])!r} m is not > "
                f"pin_s{k} = {float(s[k])!r} m")
        net = self.Ao - a
        if np.any(net <= 0):
            k = int(np.argmin(net))
            raise ParameterError(
                f"net orifice area Ao - pin_a{k} must be > 0 m^2 everywhere in the pin table, got "
                f"{self.Ao!r} - {float(a[k])!r} = {float(net[k])!r} m^2 at pin_s{k} = {float(s[k])!r} m")

    # metering pin ----------------------------------------------------------------------------
    @property
    def pin_strokes(self) -> np.ndarray:
        """Pin table strokes [m], shape (PIN_KNOTS,)."""
        return np.array([getattr(self, f"pin_s{k}") for k in range(PIN_KNOTS)])

    @property
    def pin_areas(self) -> np.ndarray:
        """Pin cross-sections [m²] at :attr:`pin_strokes`, shape (PIN_KNOTS,)."""
        return np.array([getattr(self, f"pin_a{k}") for k in range(PIN_KNOTS)])

    def orifice_area(self, s) -> np.ndarray:
        """Net orifice area Ao − Ap(s) [m²] at strokes ``s`` [m] (linear table, constant outside)."""
        return self.Ao - np.interp(np.asarray(s, float), self.pin_strokes, self.pin_areas)

    def with_orifice_profile(self, strokes, areas) -> "OleoParams":
        """A copy whose **net** orifice area follows ``areas`` [m²] at ``strokes`` [m].

        Parameters
        ----------
        strokes : array_like, shape (PIN_KNOTS,)
            Strictly increasing strokes [m].
        areas : array_like, shape (PIN_KNOTS,)
            Net orifice areas Ao − Ap > 0 [m²]; the pin areas become ``Ao − areas`` with Ao
            raised to ``max(areas)`` if needed (so the pin area stays ≥ 0).

        Returns
        -------
        OleoParams

        Raises
        ------
        ParameterError
            Wrong table length, non-positive areas, non-increasing strokes.
        """
        s, a = np.asarray(strokes, float).ravel(), np.asarray(areas, float).ravel()
        if s.shape != (PIN_KNOTS,) or a.shape != (PIN_KNOTS,):
            raise ParameterError(f"an orifice profile needs {PIN_KNOTS} strokes and {PIN_KNOTS} areas, got "
                                 f"{s.size} strokes and {a.size} areas")
        if np.any(~np.isfinite(a)) or np.any(a <= 0):
            k = int(np.argmin(np.where(np.isfinite(a), a, -np.inf)))
            raise ParameterError(f"orifice area must be > 0 m^2 at every knot, got {float(a[k])!r} m^2 at stroke "
                                 f"{float(s[k])!r} m (knot {k})")
        ao = max(self.Ao, float(a.max()))
        changes = {"Ao": ao, **{f"pin_s{k}": float(s[k]) for k in range(PIN_KNOTS)},
                   **{f"pin_a{k}": float(ao - a[k]) for k in range(PIN_KNOTS)}}
        return dataclasses.replace(self, **changes)
