"""Nonlinear oleo-pneumatic strut, one-sided tyre and body loads (docs/theory/gear-models.md, seed Eq. 3.9–3.11).

Every force law is an :class:`~derive.elements.Element` between a top point (the body) and a
bottom point (the wheel, or the runway for the tyre), so the one free-body assembler derives the
nonlinear quarter model like any other.  With the stroke ``s = z_bottom − z_top`` (quarter model: s = z2 − z1,
measured from full extension, s ≥ 0 compresses) the compressive force laws are

=====================  =========================================================================
air spring             Fair = P0·Aa·(V0 / (V0 − Aa·s))ⁿ                      (polytropic gas)
orifice damping        Fh = ρ·Ah³·s'·|s'| / (2·Cd²·Ao(s)²),  Ao(s) = Ao − Ap(s)
friction               Ff = μ·Fair·tanh(s'/vε)
end stops              kstop·s + cstop·s' for s < 0;  kstop·(s − s_max) + cstop·s' for s > s_max
tyre (one-sided)       δ = y − z2;  Ft = max(k2·δ + c2·δ', 0) for δ > 0, else 0 (lift-off)
body loads             −m·g on every body, +λ·m1·g (wing lift) on the body
=====================  =========================================================================

``Ap(s)`` is the metering-pin cross-section at stroke ``s``: a table of areas ``pin_a0 … pin_a{N−1}``
at strokes ``pin_s0 < … < pin_s{N−1}`` (all model parameters), interpolated piecewise-linearly
and held constant outside the table.  It is written symbolically as a sum of ramps,

    Ap(s) = a0 + Σ_k (m_k − m_{k−1})·max(s − s_k, 0),   m_k = (a_{k+1} − a_k)/(s_{k+1} − s_k),

(m_{−1} = 0, m_{N−1} = 0), which is exactly linear in the knot areas, so a drop-test NLP over the
areas has exact, cheap derivatives.  A pin of zero area everywhere is the constant orifice.

:class:`EnergyMeter` is a signal block whose states integrate dissipated powers (orifice,
friction, tyre damping, stop damping) so the energy balance of a drop test is computed by the
integrator itself, at its tolerance, rather than by quadrature on the output grid.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import sympy as sp

from .elements import Element
from .kinematics import Kinematics, Point
from .symbols import Quantity, param, sym, table

#: number of metering-pin table knots in the generated nonlinear model (≥ 8, issue 4)
PIN_KNOTS = 10


def ramp(x: sp.Expr) -> sp.Expr:
    """max(x, 0): the unit ramp used to build piecewise-linear tables symbolically."""
    return sp.Max(x, 0)


def table_interpolation(s: sp.Expr, strokes, values) -> sp.Expr:
    """Piecewise-linear interpolation of ``values`` over ``strokes`` at ``s``, constant outside.

    Parameters
    ----------
    s : sympy.Expr
        Abscissa (the stroke) [m].
    strokes : sequence of sympy.Expr, length N ≥ 2
        Knot abscissae, increasing (checked at runtime by the parameter set).
    values : sequence of sympy.Expr, length N
        Knot values.

    Returns
    -------
    sympy.Expr
        ``values[0] + Σ_k (m_k − m_{k−1})·max(s − strokes[k], 0)`` with the segment slopes m_k,
        m_{−1} = m_{N−1} = 0; equal to ``values[k]`` at ``strokes[k]``.
    """
    n = len(strokes)
    if n < 2 or len(values) != n:
        raise ValueError(f"a table needs N >= 2 strokes and N values, got {n} strokes, {len(values)} values")
    slopes = [(values[k + 1] - values[k]) / (strokes[k + 1] - strokes[k]) for k in range(n - 1)]
    expr = values[0]
    prev = sp.Integer(0)
    for k in range(n):
        m = slopes[k] if k < n - 1 else sp.Integer(0)
        expr += (m - prev) * ramp(s - strokes[k])
        prev = m
    return expr


# -- parameters -----------------------------------------------------------------------------
P0 = param("P0", "Pa", "gas pressure at full extension", 2.5e6, "assumed: typical oleo charge pressure")
Aa = param("Aa", "m^2", "air (pneumatic) piston area", 0.011310, "assumed: 120 mm piston")
V0 = param("V0", "m^3", "gas volume at full extension", 5.655e-3, "assumed: Aa x 0.5 m")
n_poly = param("n", "1", "polytropic exponent", 1.1, "assumed: dynamic (fast) compression")
rho = param("rho", "kg/m^3", "oil density (0 switches orifice damping off)", 850.0, "assumed: hydraulic oil",
            ">= 0")
Ah = param("Ah", "m^2", "hydraulic piston area", 0.011310, "assumed: Ah = Aa")
Cd = param("Cd", "1", "orifice discharge coefficient", 0.6, "assumed: sharp-edged orifice")
Ao = param("Ao", "m^2", "orifice area without metering pin", 4.0e-4, "assumed: constant-orifice baseline")
mu = param("mu", "1", "strut friction coefficient (times air-spring force)", 0.05, "assumed: seal friction",
           ">= 0")
v_eps = param("v_eps", "m/s", "friction smoothing velocity", 0.01, "assumed: numerical smoothing")
kstop = param("kstop", "N/m", "end-stop stiffness", 1e8, "assumed: near-rigid penalty stop")
cstop = param("cstop", "N*s/m", "end-stop damping", 1e5, "assumed: penalty stop damping", ">= 0")
s_max = param("s_max", "m", "stroke at bottoming", 0.40, "assumed: 0.40 m stroke")
g = param("g", "m/s^2", "gravitational acceleration", 9.81, "assumed: standard gravity, rounded")
lam = param("lam", "1", "wing lift ratio lambda (lift = lam * m1 * g)", 1.0,
            "assumed: lift = weight, the certification drop-test condition", ">= 0")


def pin_parameters(n: int = PIN_KNOTS) -> tuple[list[Quantity], list[Quantity]]:
    """The metering-pin table parameters: knot strokes ``pin_s<k>`` [m] and areas ``pin_a<k>`` [m²].

    Parameters
    ----------
    n : int
        Number of knots.

    Returns
    -------
    (list of Quantity, list of Quantity)
    """
    return (table("pin_s", "m", "metering-pin table stroke", [round(0.40 * k / (n - 1), 12) for k in range(n)],
                  "assumed: uniform knots over [0, s_max]", "finite"),
            table("pin_a", "m^2", "metering-pin cross-section area", [0.0] * n,
                  "assumed: no pin (constant orifice)", ">= 0"))


# -- elements -------------------------------------------------------------------------------
@dataclass(frozen=True)
class AirSpring(Element):
    """Polytropic air spring: Fair = P0·Aa·(V0/(V0 − Aa·s))ⁿ (compression positive).

    Parameters
    ----------
    P0, Aa, V0, n : Quantity
        Gas pressure at full extension [Pa], piston area [m²], gas volume at full extension [m³],
        polytropic exponent [-].
    """

    LINEAR_FORCE = False

    P0: Quantity = P0
    Aa: Quantity = Aa
    V0: Quantity = V0
    n: Quantity = n_poly

    def force_of(self, s: sp.Expr) -> sp.Expr:
        """Fair [N] at stroke ``s`` [m]."""
        return self.P0.symbol * self.Aa.symbol * (self.V0.symbol / (self.V0.symbol - self.Aa.symbol * s)) ** self.n.symbol

    def force(self, kin):
        return self.force_of(self.compression(kin))

    def parameters(self):
        return [self.P0, self.Aa, self.V0, self.n]


@dataclass(frozen=True)
class OrificeDamper(Element):
    """Orifice damping with a metering pin: Fh = ρ·Ah³·s'·|s'| / (2·Cd²·(Ao − Ap(s))²).

    Parameters
    ----------
    rho, Ah, Cd, Ao : Quantity
        Oil density [kg/m³], hydraulic area [m²], discharge coefficient [-], orifice area [m²].
    knots : int
        Metering-pin table size; 0 for a constant orifice without pin parameters.
    """

    LINEAR_FORCE = False

    rho: Quantity = rho
    Ah: Quantity = Ah
    Cd: Quantity = Cd
    Ao: Quantity = Ao
    knots: int = PIN_KNOTS

    def area_of(self, s: sp.Expr) -> sp.Expr:
        """Net orifice area Ao(s) = Ao − Ap(s) [m²] at stroke ``s``."""
        if not self.knots:
            return self.Ao.symbol
        ss, aa = pin_parameters(self.knots)
        return self.Ao.symbol - table_interpolation(s, [q.symbol for q in ss], [q.symbol for q in aa])

    def force(self, kin):
        v = self.compression_rate(kin)
        area = self.area_of(self.compression(kin))
        return self.rho.symbol * self.Ah.symbol ** 3 * v * sp.Abs(v) / (2 * self.Cd.symbol ** 2 * area ** 2)

    def parameters(self):
        ss, aa = pin_parameters(self.knots) if self.knots else ([], [])
        return [self.rho, self.Ah, self.Cd, self.Ao, *ss, *aa]

    def outputs(self, kin):
        out = super().outputs(kin)
        out["orifice_area"] = (Quantity("orifice_area", "m^2", "net orifice area Ao - Ap(s)"),
                               self.area_of(self.compression(kin)))
        return out


@dataclass(frozen=True)
class StrutFriction(Element):
    """Seal friction proportional to the gas force: Ff = μ·Fair·tanh(s'/vε).

    Parameters
    ----------
    air : AirSpring
        The air spring whose force loads the seals.
    mu, v_eps : Quantity
        Friction coefficient [-], smoothing velocity [m/s].
    """

    LINEAR_FORCE = False

    air: AirSpring = None
    mu: Quantity = mu
    v_eps: Quantity = v_eps

    def force(self, kin):
        return self.mu.symbol * self.air.force(kin) * sp.tanh(self.compression_rate(kin) / self.v_eps.symbol)

    def parameters(self):
        return [self.mu, self.v_eps]


@dataclass(frozen=True)
class EndStops(Element):
    """Top-out (s < 0) and bottoming (s > s_max) stops: kstop·overrun + cstop·s' while engaged.

    Parameters
    ----------
    kstop, cstop, s_max : Quantity
        Stop stiffness [N/m], damping [N·s/m], stroke at bottoming [m].
    """

    LINEAR_FORCE = False

    kstop: Quantity = kstop
    cstop: Quantity = cstop
    s_max: Quantity = s_max

    def overrun(self, kin) -> sp.Expr:
        """Signed penetration into a stop [m]: s (< 0) at top-out, s − s_max (> 0) bottoming, else 0."""
        s = self.compression(kin)
        return sp.Piecewise((s, s < 0), (s - self.s_max.symbol, s > self.s_max.symbol), (0, True))

    def engaged(self, kin) -> sp.Expr:
        """1 while a stop is engaged, else 0."""
        s = self.compression(kin)
        return sp.Piecewise((1, s < 0), (1, s > self.s_max.symbol), (0, True))

    def force(self, kin):
        s, v = self.compression(kin), self.compression_rate(kin)
        k, c, smax = self.kstop.symbol, self.cstop.symbol, self.s_max.symbol
        return sp.Piecewise((k * s + c * v, s < 0), (k * (s - smax) + c * v, s > smax), (0, True))

    def parameters(self):
        return [self.kstop, self.cstop, self.s_max]


@dataclass(frozen=True)
class OneSidedTyre(Element):
    """Tyre that can lose contact: Ft = max(k·δ + c·δ', 0) for δ = y − z2 > 0, else 0.

    Parameters
    ----------
    k, c : Quantity
        Tyre stiffness [N/m] and damping [N·s/m].
    """

    LINEAR_FORCE = False

    k: Quantity = None
    c: Quantity = None

    def force(self, kin):
        d, dd = self.compression(kin), self.compression_rate(kin)
        return sp.Piecewise((sp.Max(self.k.symbol * d + self.c.symbol * dd, 0), d > 0), (0, True))

    def damping_power(self, kin) -> sp.Expr:
        """Power dissipated in the tyre [W]: Ft·δ' − d/dt(½·k·δ²) while in contact."""
        d, dd = self.compression(kin), self.compression_rate(kin)
        return sp.Piecewise((self.force(kin) * dd - self.k.symbol * d * dd, d > 0), (0, True))

    def parameters(self):
        return [self.k, self.c]

    def outputs(self, kin):
        out = super().outputs(kin)
        out[f"{self.name}_deflection"] = (Quantity(f"{self.name}_deflection", "m", "tyre deflection y - z2"),
                                          self.compression(kin))
        return out


@dataclass(frozen=True)
class BodyLoad(Element):
    """An external vertical load on one body point (gravity, wing lift), up positive.

    Parameters
    ----------
    load : callable
        ``load() -> sympy.Expr``: the force [N], up positive.
    quantities : tuple of Quantity
        Parameters the load uses (beyond the body mass, which the body already declares).
    """

    bottom: object = None
    load: Callable[[], sp.Expr] = None
    quantities: tuple = ()

    def force(self, kin):
        return self.load()

    def loads(self, kin):
        return [(self.top, self.force(kin))]

    def parameters(self):
        return list(self.quantities)

    def inputs(self):
        return []

    def outputs(self, kin):
        return {}


def gravity(body: str, mass: Quantity) -> BodyLoad:
    """Weight −m·g on ``body`` [N]."""
    return BodyLoad(f"weight_{body}", Point(body), load=lambda: -mass.symbol * g.symbol, quantities=(g,))


def wing_lift(body: str, mass: Quantity) -> BodyLoad:
    """Wing lift +λ·m·g on ``body`` [N] (λ = ``lam``)."""
    return BodyLoad(f"lift_{body}", Point(body), load=lambda: lam.symbol * mass.symbol * g.symbol,
                    quantities=(g, lam))


@dataclass(frozen=True)
class EnergyMeter:
    """A block whose states integrate powers: E_k' = P_k(x, u, p) [W], E_k [J].

    Parameters
    ----------
    meters : tuple of (str, str, callable)
        ``(state name, description, power(kin) -> sympy.Expr)``.
    """

    meters: tuple = field(default_factory=tuple)

    def states(self):
        return [(Quantity(name, "J", desc), sym(f"_power_{name}")) for name, desc, _ in self.meters]

    def parameters(self):
        return []

    def inputs(self):
        return []

    def substitutions(self, kin: Kinematics):
        return {f"_power_{name}": power(kin) for name, _, power in self.meters}
