"""The servo-hydraulic series jack (docs/theory/gear-models.md, actuators), with its algebraic loop solved symbolically.

A hydraulic jack of extension ``d`` sits in series with the linear strut, so the strut
compression is ``s = z2 − z1 + d`` and the strut force ``Fs = k1 s + c1 s'``.  A
3-way servo valve with spool travel ``xv`` meters oil into the jack (xv ≥ 0, from the supply at
``Ps``) or out of it (xv < 0, to the reservoir at ``Pr``); the jack pressure is
``Pj = Pj0 + Fs/Aj`` with the static pressure ``Pj0 = m1 g / Aj``, and ``Aj d' = Q``.

The algebraic loop
------------------
``Q`` depends on ``Pj``, which depends on ``Fs``, which depends on ``d' = Q/Aj`` through the strut
damper.  Write ``F0 = k1 s + c1 (z2' − z1')`` (the strut force without the jack rate) and
``β = c1/Aj²``, ``a = Cd w xv √(2/ρ)``.  Per branch the pressure drop across the valve is

- supply branch (xv ≥ 0):    Ps − Pj = Δ − β Q,  Δ = Ps − Pj0 − F0/Aj
- reservoir branch (xv < 0): Pj − Pr = Δ + β Q,  Δ = Pj0 − Pr + F0/Aj

and the orifice law Q = a √(drop) with sign(Q) = sign(a) becomes, in both branches, the quadratic
``Q² + β a |a| Q − a² Δ = 0``, whose root of the sign of ``a`` is, rationalised so that no √ of
a quantity vanishing with ``a`` appears,

    Q = 2 a Δ / (|a| β + √(a² β² + 4 Δ)).

:func:`solve_flow` derives it with SymPy (``sympy.solve`` on each branch) and proves that it is
the same root (the residual of the implicit branch equation simplifies to 0), so nothing is
iterated at run time.  The generated code uses the per-branch forms (|a| = ±a) so that the
symbolic Jacobians have no 0/0 at xv = 0.

Safe switching
--------------
``max(Δ, 0)`` is replaced by the smooth positive part ``Δ⁺ = (Δ + √(Δ² + ε²))/2`` with a small
pressure ``ε = dp_eps`` (default 1 kPa, i.e. 5e-5 of the supply pressure: Δ⁺ − Δ ≈ ε²/(4Δ) ≈ 0.02 Pa
at the operating drop of 10 MPa), so the root argument is ≥ ε/2 > 0 everywhere and its slope is
bounded by 1/√ε.  At xv = 0 both branches give Q = 0 with the same slope
``∂Q/∂xv = Cd w √(2Δ⁺/ρ)`` (= Kq = Cd w √((Ps − Pr)/ρ) at rest, since Pj0 = (Ps + Pr)/2), and
the branch switch is a CasADi ``if_else`` (the unselected branch and its derivative are zeroed),
so values and gradients are finite at xv = 0 and where a pressure difference reaches 0.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .elements import Element
from .kinematics import Point, velocity_symbol
from .symbols import Quantity, param, sym

Ps = param("Ps", "Pa", "supply (accumulator) pressure", 20.7e6, "seed: 3000 psi accumulator")
Pr = param("Pr", "Pa", "reservoir (return) pressure", 0.345e6, "seed: 50 psi (10-90 psi range)")
rho_oil = param("rho_oil", "kg/m^3", "hydraulic oil density", 850.0, "assumed: mineral hydraulic oil")
Cd_v = param("Cd_v", "-", "servo-valve discharge coefficient", 0.61, "assumed: sharp-edged orifice")
w_v = param("w_v", "m", "servo-valve area gradient (orifice width)", 1e-2, "assumed: servo-valve port width")
xv_max = param("xv_max", "m", "spool travel limit", 2e-3, "assumed: servo-valve spool stroke")
tau_v = param("tau_v", "s", "spool time constant", 5e-3, "assumed: servo-valve bandwidth about 30 Hz")
Aj = param("Aj", "m^2", "jack piston area", 8.2041e-3,
           "assumed: m1 g / ((Ps + Pr)/2), so the valve is centred at rest")
g = param("g", "m/s^2", "gravitational acceleration (static jack pressure Pj0 = m1 g / Aj)", 9.81,
          "assumed: standard gravity, rounded")
dp_eps = param("dp_eps", "Pa", "pressure smoothing of the valve's max(drop, 0) (regularised root)", 1e3,
               "assumed: numerical regularisation, 5e-5 Ps")


def smooth_positive(x: sp.Expr, eps: sp.Expr) -> sp.Expr:
    """Smooth positive part (x + √(x² + ε²))/2 ≥ ε/2·min(1, ε/|x|) > 0, → max(x, 0) as ε → 0.

    Parameters
    ----------
    x : sympy.Expr
        Argument [Pa].
    eps : sympy.Expr
        Smoothing pressure ε [Pa], > 0.

    Returns
    -------
    sympy.Expr
    """
    return (x + sp.sqrt(x ** 2 + eps ** 2)) / 2


def solve_flow() -> tuple[dict, dict]:
    """Derive the explicit valve flow per branch, resolving the jack's algebraic loop.

    Solves each branch equation ``Q² = a²·drop(Q)`` (drop = Δ − βQ for the supply branch, a ≥ 0;
    drop = Δ + βQ for the reservoir branch, a < 0) with :func:`sympy.solve`, picks the root with
    the sign of ``a``, and proves that the rationalised forms

    - supply:    Q = 2 a Δ / ( a β + √(a² β² + 4 Δ))
    - reservoir: Q = 2 a Δ / (−a β + √(a² β² + 4 Δ))

    (both ``2 a Δ / (|a| β + √(a² β² + 4 Δ))``; written without ``|a|`` so that symbolic
    derivatives stay finite at a = 0) equal it and satisfy the implicit equation exactly.

    Returns
    -------
    flows : dict
        ``{"supply": Q_s, "return": Q_r}``, sympy expressions [m³/s] in the symbols ``a``
        [m³/(s·√Pa)], ``Delta`` [Pa], ``beta`` [Pa·s/m³].
    symbols : dict
        ``{"a": a, "Delta": Δ, "beta": β}``.

    Raises
    ------
    AssertionError
        If the derivation does not confirm the equivalence (the derivation is then wrong).
    """
    a, D, b, Q = sp.symbols("a Delta beta Q", real=True)
    flows = {"supply": 2 * a * D / (a * b + sp.sqrt(a ** 2 * b ** 2 + 4 * D)),
             "return": 2 * a * D / (-a * b + sp.sqrt(a ** 2 * b ** 2 + 4 * D))}
    for (branch, form), sign, drop in zip(flows.items(), (1, -1), (D - b * Q, D + b * Q)):
        ap = sp.Symbol("a_p", positive=True)          # |a|
        Dp, bp = sp.Symbol("D_p", positive=True), sp.Symbol("b_p", positive=True)
        aa = sign * ap
        drop_p = drop.subs({D: Dp, b: bp})
        roots = sp.solve(sp.Eq(Q ** 2, aa ** 2 * drop_p), Q)
        # the physical root has the sign of a (checked at a sample point)
        sample = {ap: sp.Rational(3, 7), Dp: sp.Rational(5, 2), bp: sp.Rational(2, 3)}
        phys = [r for r in roots if sp.sign(r.subs(sample)) == sign]
        if len(phys) != 1:
            raise ArithmeticError(f"{branch}: expected one root of sign {sign}, got {roots}")
        u = form.subs({a: aa, D: Dp, b: bp})
        if sp.simplify(sp.radsimp(u - phys[0])) != 0:
            raise ArithmeticError(f"{branch}: explicit flow {u} differs from the root {phys[0]}")
        if sp.simplify(u ** 2 - aa ** 2 * drop_p.subs(Q, u)) != 0:
            raise ArithmeticError(f"{branch}: explicit flow does not satisfy the implicit flow equation")
    return flows, {"a": a, "Delta": D, "beta": b}


@dataclass(frozen=True)
class ServoJack(Element):
    """Servo-valve-driven hydraulic jack in series with a linear strut (docs/theory/gear-models.md, actuators).

    The jack carries the strut force (it adds no loads of its own: the strut spring and damper,
    declared with ``series=<state>``, act through it).  States: spool ``xv`` [m] with
    τv xv' = sat(u, ±xv_max) − xv, and jack extension ``d`` [m] with d' = Q/Aj, Q from
    :func:`solve_flow` (explicit, no run-time iteration).  Outputs: ``jack_flow`` [m³/s],
    ``jack_pressure`` [Pa], ``spool`` [m], ``jack_extension`` [m].

    Parameters
    ----------
    k, c : Quantity
        Stiffness [N/m] and damping [N·s/m] of the strut in series with the jack.
    mass : Quantity
        Sprung mass carried statically by the jack [kg] (Pj0 = m g / Aj).
    command : str
        Input name of the spool command [m] (a controller block replaces it).
    state : str
        Jack-extension state name (the strut's ``series`` state).
    spool : str
        Spool-displacement state name.

    area : Quantity, optional
        Jack piston area [m²] (default the module's ``Aj``; a multi-gear model names one per gear).
    valve_width : Quantity, optional
        Valve area gradient [m] (default the module's ``w_v``).
    suffix : str
        Appended to the output names (``jack_flow<suffix>``, ...), one per jack in a multi-gear model.

    Notes
    -----
    The jack law needs the strut compression and rate in ``states()``.  Called with the model's
    :class:`~derive.kinematics.Kinematics` (the assembler passes it), the attachment points may
    be anywhere on a pitching/rolling body (z_P = z + x θ − y φ); without it they must be body
    heave points (x = y = 0), whose motion is the body coordinate itself.
    """

    k: Quantity = None
    c: Quantity = None
    mass: Quantity = None
    command: str = "u"
    state: str = "d"
    spool: str = "xv"
    area: Quantity = None
    valve_width: Quantity = None
    suffix: str = ""

    @property
    def _aj(self) -> sp.Symbol:
        return (self.area or Aj).symbol

    @property
    def _wv(self) -> sp.Symbol:
        return (self.valve_width or w_v).symbol

    def _strut_f0(self, kin=None) -> sp.Expr:
        """Strut force without the jack-rate term, F0 = k s + c (z_b' − z_t') [N]."""
        if kin is not None:
            s = kin.position(self.bottom) - kin.position(self.top) + sym(self.state)
            sd = kin.velocity(self.bottom) - kin.velocity(self.top)
            return self.k.symbol * s + self.c.symbol * sd
        for p in (self.top, self.bottom):
            if not isinstance(p, Point) or p.body is None or p.x != 0 or p.y != 0:
                raise ValueError(f"{self.name}: jack ends must be body heave points without kinematics, got {p}")
        s = sym(self.bottom.body) - sym(self.top.body) + sym(self.state)
        sd = velocity_symbol(self.bottom.body) - velocity_symbol(self.top.body)
        return self.k.symbol * s + self.c.symbol * sd

    def static_pressure(self) -> sp.Expr:
        """Pj0 = m g / Aj [Pa]."""
        return self.mass.symbol * g.symbol / self._aj

    def flow(self, kin=None) -> sp.Expr:
        """Explicit valve flow Q [m³/s] in states and parameters (algebraic loop resolved).

        Parameters
        ----------
        kin : Kinematics, optional
            The model's kinematics (needed for ends off the body's heave point).
        """
        flows, S = solve_flow()
        xv = sym(self.spool)
        aj = self._aj
        f0 = self._strut_f0(kin)
        pj0 = self.static_pressure()
        drop_supply = Ps.symbol - pj0 - f0 / aj
        drop_return = pj0 - Pr.symbol + f0 / aj
        a = Cd_v.symbol * self._wv * xv * sp.sqrt(2 / rho_oil.symbol)
        beta = self.c.symbol / aj ** 2
        eps = dp_eps.symbol
        common = {S["a"]: a, S["beta"]: beta}
        q_supply = flows["supply"].subs({**common, S["Delta"]: smooth_positive(drop_supply, eps)})
        q_return = flows["return"].subs({**common, S["Delta"]: smooth_positive(drop_return, eps)})
        return sp.Piecewise((q_supply, xv >= 0), (q_return, True))

    def pressure(self, kin=None) -> sp.Expr:
        """Jack pressure Pj = Pj0 + Fs/Aj [Pa], Fs = F0 + c Q/Aj (``kin`` as in :meth:`flow`)."""
        fs = self._strut_f0(kin) + self.c.symbol * self.flow(kin) / self._aj
        return self.static_pressure() + fs / self._aj

    def force(self, kin):
        return sp.Integer(0)

    def loads(self, kin):
        return []

    def states(self, kin=None):
        """Spool and jack-extension states with their derivatives (``kin`` as in :meth:`flow`)."""
        u, xm = sym(self.command), xv_max.symbol
        sat = sp.Min(sp.Max(u, -xm), xm)
        return [(Quantity(self.spool, "m", "servo-valve spool displacement"),
                 (sat - sym(self.spool)) / tau_v.symbol),
                (Quantity(self.state, "m", "hydraulic jack extension (in series with the strut)"),
                 self.flow(kin) / self._aj)]

    def parameters(self):
        return [Ps, Pr, rho_oil, Cd_v, self.valve_width or w_v, xv_max, tau_v, self.area or Aj, g, dp_eps]

    def inputs(self):
        return [Quantity(self.command, "m", "spool displacement command")]

    def outputs(self, kin):
        x = self.suffix
        return {
            f"jack_flow{x}": (Quantity(f"jack_flow{x}", "m^3/s", "valve flow into the jack Q"), self.flow(kin)),
            f"jack_pressure{x}": (Quantity(f"jack_pressure{x}", "Pa", "jack pressure Pj"), self.pressure(kin)),
            f"spool{x}": (Quantity(f"spool{x}", "m", "spool displacement xv"), sym(self.spool)),
            f"jack_extension{x}": (Quantity(f"jack_extension{x}", "m", "jack extension d"), sym(self.state)),
        }
