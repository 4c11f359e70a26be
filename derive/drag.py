"""Drag loads of a landing: wheel spin-up and spring-back (docs/theory/spin-up.md).

At touchdown the wheel does not turn.  The ground slides under the tyre at the forward speed V,
the longitudinal friction F_x (aft on the axle) spins the wheel up and drags the axle aft against
the gear's fore-aft compliance; once the wheel rolls, the bent gear springs the axle forward.

Coordinates (:class:`Wheel`): the axle's fore-aft deflection x [m] relative to the airframe
(forward positive; it carries the unsprung mass m_x fore and aft) and the wheel's rotation θ [rad]
(rolling forward positive, inertia I_w).  The airframe moves forward at the constant speed V
(stated: the aircraft's mass makes its deceleration during the impact negligible); the axle moves
over the ground at V_x = V + ẋ.

- **Rolling radius** (Smiley & Horne, NASA TR R-64, 1960): R_e = R − δ/3 with δ ≥ 0 the tyre
  deflection; the same radius is the lever arm of the ground force on the wheel, so the friction's
  power splits exactly into the wheel's, the axle's and the sliding dissipation.
- **Slip**: the slip velocity v_s = V_x − ω·R_e (ω = θ̇, positive while the wheel turns slower than
  it rolls) and the slip ratio σ = v_s/V_x (1 at touchdown, 0 rolling).
- **Smooth friction law** (:class:`LongitudinalFriction`, ``slip_law = 0``), the shape of Pacejka's
  magic formula (Bakker, Nyborg & Pacejka, SAE 870421, 1987) with the peak μmax at the slip σp:
  μ(σ) = μmax·sin(C·atan(B·σ)), B = tan(π/(2C))/σp, odd in σ.
- **Coulomb sliding law** (``slip_law = 1``): F_x = μc·F_z·sign while the tyre slides (the sign the
  phase parameter ``wheel_phase`` = ±1 carries) and, rolling (``wheel_phase = 0``), the force that
  keeps v_s = 0: with m_x ẍ = Q_x − F_x and I_w ω̇ = F_x·R_e,

      F_lock = (Q_x − m_x·ω·Ṙ_e)/(1 + m_x·R_e²/I_w)     (rigid axle: F_lock = −I_w·ω·Ṙ_e/R_e²),

  Q_x the fore-aft force of the compliance.  The runtime finds lock-up (v_s = 0) and break-away
  (|F_lock| = μc·F_z) as events and changes the phase (sim.oleo.spin_up).

The friction acts only while the tyre carries load: F_x = μ·F_z with F_z the tyre's force.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .kinematics import Kinematics, Point
from .symbols import Quantity, param, sym

V_fwd = param("V_fwd", "m/s", "forward (ground) speed of the airframe, constant through the impact", 45.0,
              "assumed: VL1 = VS0 of a 20 t turboprop at landing weight (about 87 kt), CS 25.479(a)")
R_w = param("R_w", "m", "unloaded tyre radius", 0.42,
            "assumed: a 33-in main-gear tyre of a 20 t turboprop")
Iw = param("Iw", "kg*m^2", "polar moment of inertia of the gear's wheels, tyres and brakes", 10.0,
           "assumed: two wheels of 4.6 kg m^2 each (30 kg tyre at 0.35 m, 40 kg wheel and brake at 0.15 m) "
           "plus 10 %")
mu_max = param("mu_max", "1", "peak tyre-runway friction coefficient (smooth slip law)", 0.8,
               "assumed: dry concrete, up to about 0.8 (Sawyer & Kolnick, NASA TR R-20, 1959)")
slip_peak = param("slip_peak", "1", "slip ratio at the friction peak (smooth slip law)", 0.1,
                  "assumed: 0.1, longitudinal peak slip of pneumatic tyres 0.1-0.2 (Pacejka, Tyre and Vehicle "
                  "Dynamics, 3rd ed., 2012, ch. 1)")
C_mu = param("C_mu", "1", "shape factor C of the smooth slip law (1 < C < 2)", 1.65,
             "assumed: 1.65, the longitudinal shape factor of Bakker, Nyborg & Pacejka (SAE 870421, 1987)")
mu_c = param("mu_c", "1", "sliding friction coefficient (Coulomb slip law)", 0.5,
             "assumed: 0.5, near the smooth law's full-slip value mu_max sin(C atan B) = 0.495 with its "
             "defaults")
slip_law = param("slip_law", "1", "slip-law switch: 0 = smooth slip curve, 1 = Coulomb sliding with lock-up", 0.0,
                 "assumed: the smooth slip curve", "0 or 1")
wheel_phase = param("wheel_phase", "1", "Coulomb phase: +1 sliding (wheel slower than the ground), 0 rolling, "
                    "-1 sliding (wheel faster); set by the runtime's events", 1.0,
                    "assumed: +1, the wheel does not turn at touchdown", "-1, 0 or 1")
kx = param("kx", "N/m", "fore-aft (drag-plane) stiffness of the gear at the axle", 2.31e6,
           "assumed: places the fore-aft mode of the 260 kg unsprung mass at 15 Hz; no measured value "
           "for this gear")
cx = param("cx", "N*s/m", "fore-aft damping of the gear at the axle", 2450.0,
           "assumed: 5 % of critical, 2 zeta sqrt(kx m2), structural damping")


@dataclass(frozen=True)
class Wheel:
    """The wheel's rotation θ and, optionally, the axle's fore-aft deflection x (module docstring).

    Parameters
    ----------
    name : str
        Rotation coordinate name [rad], e.g. ``"theta_w"``.
    inertia : Quantity
        Polar inertia I_w [kg·m²].
    fore_aft : str, optional
        Name of the fore-aft coordinate [m] (none: a fore-aft rigid axle).
    fore_aft_mass : Quantity, optional
        Mass carried fore and aft m_x [kg]; required with ``fore_aft``.
    description : str
        What the body is.
    """

    name: str
    inertia: Quantity
    fore_aft: str | None = None
    fore_aft_mass: Quantity | None = None
    description: str = "wheel"

    def __post_init__(self):
        if (self.fore_aft is None) != (self.fore_aft_mass is None):
            raise ValueError(f"wheel {self.name!r}: a fore-aft coordinate needs its mass and the other way round, "
                             f"got fore_aft={self.fore_aft!r}, fore_aft_mass={self.fore_aft_mass!r}")

    def coordinates(self) -> list[tuple[Quantity, Quantity]]:
        """Generalised coordinates with their inertia: the fore-aft deflection x (if any), then θ.

        Returns
        -------
        list of (Quantity, Quantity)
        """
        out = []
        if self.fore_aft is not None:
            out.append((Quantity(self.fore_aft, "m", f"{self.description}: fore-aft deflection of the axle, "
                                                     "forward positive"), self.fore_aft_mass))
        out.append((Quantity(self.name, "rad", f"{self.description}: rotation angle, rolling forward positive"),
                    self.inertia))
        return out

    def parameters(self) -> list[Quantity]:
        return []

    def vertical(self, point: Point) -> sp.Expr:
        """Vertical position of a wheel point [m]: 0 (the vertical motion belongs to the wheel's heave body)."""
        return sp.Integer(0)

    def speed(self) -> sp.Expr:
        """Wheel angular speed ω = θ̇ [rad/s]."""
        return sym(f"{self.name}_dot")

    def axle_rate(self) -> sp.Expr:
        """Fore-aft deflection rate ẋ [m/s] (0 for a rigid axle)."""
        return sym(f"{self.fore_aft}_dot") if self.fore_aft is not None else sp.Integer(0)


def _wheel(kin: Kinematics, name: str) -> Wheel:
    body = kin.bodies.get(name)
    if not isinstance(body, Wheel):
        raise ValueError(f"{name!r} is not a wheel (derive.drag.Wheel) of the model")
    return body


@dataclass(frozen=True)
class DragCompliance:
    """The gear's fore-aft stiffness and damping at the axle: Q_x = −kx·x − cx·ẋ on the fore-aft coordinate.

    Parameters
    ----------
    name : str
    wheel : str
        Rotation-coordinate name of the :class:`Wheel` (which has a fore-aft coordinate).
    k, c : Quantity
        Stiffness [N/m] and damping [N·s/m].
    """

    name: str
    wheel: str
    k: Quantity = kx
    c: Quantity = cx

    LINEAR_FORCE = True

    def coordinate(self, kin: Kinematics) -> sp.Symbol:
        w = _wheel(kin, self.wheel)
        if w.fore_aft is None:
            raise ValueError(f"element {self.name!r}: wheel {self.wheel!r} has no fore-aft coordinate")
        return sym(w.fore_aft)

    def load(self, kin: Kinematics) -> sp.Expr:
        """Fore-aft force of the gear on the axle Q_x [N], forward positive (the axle's reaction on the
        gear, aft positive, is the same number: the drag load)."""
        x = self.coordinate(kin)
        return -self.k.symbol * x - self.c.symbol * sym(f"{x.name}_dot")

    def work(self, kin: Kinematics) -> list[tuple[sp.Expr, sp.Expr]]:
        return [(self.coordinate(kin), self.load(kin))]

    def damping_power(self, kin: Kinematics) -> sp.Expr:
        """Power dissipated by the fore-aft damping cx·ẋ² [W]."""
        return self.c.symbol * sym(f"{self.coordinate(kin).name}_dot") ** 2

    def stored_energy(self, kin: Kinematics) -> sp.Expr:
        """Energy of the fore-aft spring ½·kx·x² [J]."""
        return self.k.symbol * self.coordinate(kin) ** 2 / 2

    def states(self):
        return []

    def parameters(self):
        return [self.k, self.c]

    def inputs(self):
        return []

    def outputs(self, kin):
        return {f"{self.name}_load": (Quantity(f"{self.name}_load", "N", "drag load the axle puts on the gear, "
                                               "aft positive"), self.load(kin))}


def smooth_friction(sigma: sp.Expr, peak: sp.Expr, slip: sp.Expr, shape: sp.Expr) -> sp.Expr:
    """μ(σ) = μmax·sin(C·atan(B·σ)) with B = tan(π/(2C))/σp: the peak μmax at σ = σp, odd in σ.

    Parameters
    ----------
    sigma : sympy.Expr
        Slip ratio σ [-].
    peak, slip, shape : sympy.Expr
        μmax [-], σp [-] and C [-] (1 < C < 2: a peak, and a positive sliding value at σ = 1).

    Returns
    -------
    sympy.Expr
    """
    b = sp.tan(sp.pi / (2 * shape)) / slip
    return peak * sp.sin(shape * sp.atan(b * sigma))


@dataclass(frozen=True)
class LongitudinalFriction:
    """Tyre-runway friction in the drag plane: the ground force on the axle and the moment on the wheel.

    Parameters
    ----------
    name : str
    wheel : str
        Rotation-coordinate name of the :class:`Wheel`.
    tyre : Element
        The tyre: ``force(kin)`` is F_z [N] (0 airborne), ``compression(kin)`` its deflection δ [m].
    compliance : DragCompliance, optional
        The fore-aft compliance (its force enters the rolling force of the Coulomb law); None for a
        rigid axle.
    """

    name: str
    wheel: str
    tyre: object = None
    compliance: DragCompliance | None = None
    speed: Quantity = V_fwd
    radius: Quantity = R_w
    mu_max: Quantity = mu_max
    slip_peak: Quantity = slip_peak
    shape: Quantity = C_mu
    mu_c: Quantity = mu_c
    law: Quantity = slip_law
    phase: Quantity = wheel_phase

    LINEAR_FORCE = False

    def rolling_radius(self, kin) -> sp.Expr:
        """R_e = R − δ/3 while the tyre is deflected, R otherwise [m]."""
        d = self.tyre.compression(kin)
        return self.radius.symbol - sp.Piecewise((d / 3, d > 0), (0, True))

    def ground_speed(self, kin) -> sp.Expr:
        """Axle speed over the ground V_x = V + ẋ [m/s]."""
        return self.speed.symbol + _wheel(kin, self.wheel).axle_rate()

    def slip_velocity(self, kin) -> sp.Expr:
        """v_s = V_x − ω·R_e [m/s]."""
        return self.ground_speed(kin) - _wheel(kin, self.wheel).speed() * self.rolling_radius(kin)

    def slip_ratio(self, kin) -> sp.Expr:
        """σ = v_s/V_x [-]."""
        return self.slip_velocity(kin) / self.ground_speed(kin)

    def lock_force(self, kin) -> sp.Expr:
        """The rolling (no-slip) force F_lock [N] of the Coulomb law (module docstring)."""
        w = _wheel(kin, self.wheel)
        d, dd = self.tyre.compression(kin), self.tyre.compression_rate(kin)
        re, re_dot = self.rolling_radius(kin), -sp.Piecewise((dd / 3, d > 0), (0, True))
        iw, om = w.inertia.symbol, w.speed()
        if w.fore_aft is None:
            return -iw * om * re_dot / re ** 2
        q_x = self.compliance.load(kin) if self.compliance is not None else sp.Integer(0)
        mx = w.fore_aft_mass.symbol
        return (q_x - mx * om * re_dot) / (1 + mx * re ** 2 / iw)

    def friction_coefficient(self, kin) -> sp.Expr:
        """μ of the slip law: the smooth curve μ(σ), or the Coulomb phase's ±μc (0 rolling) [-]."""
        smooth = smooth_friction(self.slip_ratio(kin), self.mu_max.symbol, self.slip_peak.symbol, self.shape.symbol)
        t = self.law.symbol
        return (1 - t) * smooth + t * self.phase.symbol * self.mu_c.symbol

    def force(self, kin) -> sp.Expr:
        """Ground force on the tyre F_x [N], aft positive (μ·F_z, or the rolling force of the Coulomb law)."""
        fz, t, ph = self.tyre.force(kin), self.law.symbol, self.phase.symbol
        rolling = t * (1 - ph ** 2) * self.lock_force(kin)
        return self.friction_coefficient(kin) * fz + rolling

    def work(self, kin: Kinematics) -> list[tuple[sp.Expr, sp.Expr]]:
        """−F_x on the fore-aft coordinate, the moment F_x·R_e on the rotation."""
        w, fx = _wheel(kin, self.wheel), self.force(kin)
        out = [(sym(w.name), fx * self.rolling_radius(kin))]
        if w.fore_aft is not None:
            out.append((sym(w.fore_aft), -fx))
        return out

    def sliding_power(self, kin) -> sp.Expr:
        """Power dissipated by sliding F_x·v_s [W] (≥ 0: the slip law's sign is the slip's)."""
        return self.force(kin) * self.slip_velocity(kin)

    def forward_power(self, kin) -> sp.Expr:
        """Power the forward motion puts in, F_x·V [W]: the airframe's forward kinetic energy spent."""
        return self.force(kin) * self.speed.symbol

    def states(self):
        return []

    def parameters(self):
        return [self.speed, self.radius, self.mu_max, self.slip_peak, self.shape, self.mu_c, self.law, self.phase]

    def inputs(self):
        return []

    def outputs(self, kin):
        q = {"ground_drag_force": ("N", "ground force on the tyre in the drag plane, aft positive", self.force(kin)),
             "slip_velocity": ("m/s", "slip velocity V_x - omega R_e", self.slip_velocity(kin)),
             "slip_ratio": ("1", "slip ratio (V_x - omega R_e)/V_x", self.slip_ratio(kin)),
             "rolling_radius": ("m", "rolling radius R - delta/3", self.rolling_radius(kin)),
             "lock_force": ("N", "no-slip force of the Coulomb law's rolling phase", self.lock_force(kin))}
        return {k: (Quantity(k, u, d), e) for k, (u, d, e) in q.items()}


#: the shape factors for which the smooth law has a peak at σp and a positive sliding value (1 < C < 2)
SHAPE_RANGE = (1.0 + 1e-9, 2.0 - 1e-9, "the smooth slip law peaks at slip_peak only for 1 < C_mu < 2")
#: forward speeds the model is stated for [m/s]: taxi to beyond 1.25 VL2 of transport aircraft
SPEED_RANGE = (1.0, 120.0, "spin-up at touchdown forward speeds; V_x = V + x' > 0 needs V well above |x'|")

__all__ = ["Wheel", "DragCompliance", "LongitudinalFriction", "smooth_friction", "V_fwd", "R_w", "Iw", "mu_max",
           "slip_peak", "C_mu", "mu_c", "slip_law", "wheel_phase", "kx", "cx", "SHAPE_RANGE", "SPEED_RANGE"]
