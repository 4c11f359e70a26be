"""Controller blocks composed symbolically with a plant (docs/theory/gear-models.md, PID controller).

A block has ``states()``, ``parameters()``, ``inputs()`` and ``substitutions(kin)``; the
assembler replaces the block's output input symbol (an actuator command, e.g. ``u``) by the
expression the block returns, so the closed loop is derived, exported and linearised like any
other model.

PID (seed Eq. 3.12–3.18)
------------------------
Measured signal, a *selection vector* over the four feedback signals of the PID controller (parameters, so one
generated module per actuator serves every feedback choice; exactly one weight is 1 in normal
use, :mod:`sim.active` sets them by name)::

    ym = w_bd z1 + w_bv z1' + w_st (z1 − z2) + w_sv (z1' − z2')

Error e = r − ym (reference input ``r``, 0 by default).  States: the integral ``xi`` = ∫e dt and
the first-order filtered error ``ef`` with τf ef' = e − ef, whose rate (e − ef)/τf is the
filtered derivative.  Raw command u_raw = Kp e + Ki xi + Kd (e − ef)/τf; the command is
sat(u_raw, ±limit).  Anti-windup by *clamping* (conditional integration): the integrator holds
(xi' = 0) while the raw command is beyond the limit and the error would drive it further out
(u_raw ≥ limit and e > 0, or u_raw ≤ −limit and e < 0; gains are ≥ 0), else xi' = e.
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .kinematics import Kinematics, Point
from .symbols import Quantity, param, sym

#: source of the selection weights that are off by default
_ONE_SIGNAL = "assumed: one measured signal at a time, body displacement by default"
Kp = param("Kp", "u/ym", "PID proportional gain (command unit per measured-signal unit)", 0.0,
           "assumed: 0 = passive gear; tuned by ziegler_nichols / optimise_pid", ">= 0")
Ki = param("Ki", "u/(ym*s)", "PID integral gain", 0.0, "assumed: 0 = passive gear", ">= 0")
Kd = param("Kd", "u*s/ym", "PID derivative gain", 0.0, "assumed: 0 = passive gear", ">= 0")
tau_f = param("tau_f", "s", "PID derivative filter time constant", 0.002,
              "assumed: derivative filter 10x faster than the spool")
w_bd = param("w_bd", "-", "feedback selection weight: body displacement z1", 1.0,
             "assumed: the default feedback is the body displacement", "finite")
w_bv = param("w_bv", "-", "feedback selection weight: body velocity z1'", 0.0, _ONE_SIGNAL, "finite")
w_st = param("w_st", "-", "feedback selection weight: stroke z1 - z2", 0.0, _ONE_SIGNAL, "finite")
w_sv = param("w_sv", "-", "feedback selection weight: stroke velocity z1' - z2'", 0.0, _ONE_SIGNAL,
             "finite")

#: feedback signal name -> selection-weight parameter name
FEEDBACK_WEIGHTS = {"body_displacement": "w_bd", "body_velocity": "w_bv", "stroke": "w_st",
                    "stroke_velocity": "w_sv"}


@dataclass(frozen=True)
class PID:
    """PID controller block with selectable measurement, filtered derivative, saturation, anti-windup.

    Parameters
    ----------
    body, wheel : Point
        Points whose heave gives z1 (body) and z2 (wheel) for the measured signals.
    limit : Quantity
        Saturation limit of the command (the actuator's, e.g. ``xv_max`` [m] or ``Fa_max`` [N]).
    output : str
        Name of the input the block drives (the actuator command, default ``"u"``).
    integral, filtered : str
        State names of ∫e dt and of the filtered error.
    reference : str
        Input name of the reference r (same unit as ym).
    suffix : str
        Appended to every parameter name (``Kp<suffix>``, ``w_bd<suffix>`` ...) so that several
        blocks (one per gear) have their own gains; default ``""`` (``Kp``, ``Ki``, ...).

    Notes
    -----
    ``body`` may be any point of a pitching/rolling body (the attachment of a gear): the
    measured z1 is then the vertical motion of that point, z = z_cg + x θ − y φ, as given by the
    model's :class:`~derive.kinematics.Kinematics`, which the assembler passes to
    :meth:`states` and :meth:`substitutions`.
    """

    body: Point
    wheel: Point
    limit: Quantity
    output: str = "u"
    integral: str = "xi"
    filtered: str = "ef"
    reference: str = "r"
    suffix: str = ""

    #: the measured-signal unit ``ym`` (m or m/s, set by the selection weights at run time) is a
    #: dimension of its own in the dimension check (:mod:`derive.dimensions`)
    ABSTRACT_UNITS = ("ym",)

    def dimension_units(self) -> dict[str, str]:
        """Units of the gains and weights for the dimension check (:mod:`derive.dimensions`).

        The gains are declared in the placeholder command unit ``u`` (here the limit's unit) per
        measured-signal unit ``ym``; the selection weights are declared ``-`` (a selection, 0 or
        1) but convert each signal to ``ym``: body and stroke displacement per m, velocities per m/s.
        """
        lim = f"({self.limit.unit})"
        units = {Kp: f"{lim}/ym", Ki: f"{lim}/(ym*s)", Kd: f"{lim}*s/ym", w_bd: "ym/m", w_bv: "ym*s/m",
                 w_st: "ym/m", w_sv: "ym*s/m"}
        return {self.gain(q).name: u for q, u in units.items()}

    def gain(self, base: Quantity) -> Quantity:
        """The block's own parameter for a module-level one (``Kp`` → ``Kp<suffix>``)."""
        if not self.suffix:
            return base
        return param(f"{base.name}{self.suffix}", base.unit, f"{base.description} ({self.suffix.lstrip('_')})")

    def _s(self, base: Quantity) -> sp.Symbol:
        return self.gain(base).symbol

    def measured(self, kin: Kinematics) -> sp.Expr:
        """ym: the selection-weighted measured signal."""
        z1, z2 = kin.position(self.body), kin.position(self.wheel)
        v1, v2 = kin.velocity(self.body), kin.velocity(self.wheel)
        return (self._s(w_bd) * z1 + self._s(w_bv) * v1 + self._s(w_st) * (z1 - z2)
                + self._s(w_sv) * (v1 - v2))

    def error(self, kin: Kinematics) -> sp.Expr:
        """e = r − ym."""
        return sym(self.reference) - self.measured(kin)

    def raw_command(self, kin: Kinematics) -> sp.Expr:
        """u_raw = Kp e + Ki xi + Kd (e − ef)/τf (before saturation)."""
        e = self.error(kin)
        return (self._s(Kp) * e + self._s(Ki) * sym(self.integral)
                + self._s(Kd) * (e - sym(self.filtered)) / self._s(tau_f))

    def command(self, kin: Kinematics) -> sp.Expr:
        """u = sat(u_raw, ±limit)."""
        lim = self.limit.symbol
        return sp.Min(sp.Max(self.raw_command(kin), -lim), lim)

    # block interface --------------------------------------------------------------------
    def states_with(self, kin: Kinematics) -> list[tuple[Quantity, sp.Expr]]:
        """States and their derivatives given the kinematics."""
        e, raw, lim = self.error(kin), self.raw_command(kin), self.limit.symbol
        clamp = sp.Or(sp.And(raw >= lim, e > 0), sp.And(raw <= -lim, e < 0))
        return [(Quantity(self.integral, "ym*s", "PID integral of the error"),
                 sp.Piecewise((sp.Integer(0), clamp), (e, True))),
                (Quantity(self.filtered, "ym", "PID filtered error (derivative filter state)"),
                 (e - sym(self.filtered)) / self._s(tau_f))]

    def states(self, kin: Kinematics | None = None):
        """States and derivatives; without ``kin`` the measured points must be heave points."""
        return self.states_with(_HeaveKinematics() if kin is None else kin)

    def parameters(self):
        return [self.gain(q) for q in (Kp, Ki, Kd, tau_f, w_bd, w_bv, w_st, w_sv)]

    def inputs(self):
        return [Quantity(self.reference, "ym", "PID reference r for the measured signal")]

    def substitutions(self, kin):
        return {self.output: self.command(kin)}


class _HeaveKinematics(Kinematics):
    """Kinematics of heave-only attachment points (position = body heave coordinate)."""

    def __init__(self):
        super().__init__(())

    def position(self, point):
        if point.body is None:
            return sp.Integer(0)
        if point.x != 0 or point.y != 0:
            raise ValueError(f"PID measurement points must be heave points, got {point}")
        return sym(point.body)

    def velocity(self, point):
        return sp.Integer(0) if point.body is None else sym(f"{point.body}_dot")
