"""Controller blocks composed symbolically with a plant (docs/theory/gear-models.md, PID controller).

A block has ``states()``, ``parameters()``, ``inputs()`` and ``substitutions(kin)``; the
assembler replaces the block's output input symbol (an actuator command, e.g. ``u``) by the
expression the block returns, so the closed loop is derived, exported and linearised like any
other model.

PID (seed Eq. 3.12–3.18)
------------------------
Measured signal, a *selection vector* over the block's signals (parameters, so one generated
module per actuator serves every feedback choice; :mod:`sim.active` sets them by name)::

    ym = w_bd z1 + w_bv z1' + w_st (z1 − z2) + w_sv (z1' − z2')  [+ w_ba z1'' + w_jd d]

Error e = r − ym (reference input ``r``, 0 by default).  States: the integral ``xi`` = ∫e dt and
the first-order filtered error ``ef`` with τf ef' = e − ef, whose rate (e − ef)/τf is the
filtered derivative.  Raw command

    u_raw = Kp e + Ki xi + Kd (e − ef)/τf − Σ_s Ks_s y_s

where the last sum, over the :class:`Sensors` a block is given (body acceleration z1'', body
velocity and displacement, stroke and stroke velocity, jack displacement d), is a static gain
vector on the measured signals (zero by default): with it the block is a multi-signal controller,
a static gain vector with PID action on the selected signal ym.  The command is sat(u_raw,
±limit).  Gains are signed (a negative gain is positive feedback; the optimisers bound them ≥ 0
unless asked otherwise).  Anti-windup by *clamping* (conditional integration): the integrator
holds (xi' = 0) while the raw command is beyond the limit and the integral term would drive it
further out (u_raw ≥ limit and Ki e > 0, or u_raw ≤ −limit and Ki e < 0), else xi' = e.

Sensors
-------
:class:`Sensors` declares what an installation measures, each signal with an output of the model
and a noise density (the measurement noise of the LQG bound, :mod:`sim.active.bound`); the body
acceleration z1'' enters the block as the symbol ``z1_ddot``, which the assembler replaces by the
body's equation of motion (refused if that equation depends on the command itself: an algebraic loop).
"""

from __future__ import annotations

from dataclasses import dataclass

import sympy as sp

from .kinematics import Kinematics, Point, acceleration_symbol
from .symbols import Quantity, param, sym

#: source of the selection weights that are off by default
_ONE_SIGNAL = "assumed: one measured signal at a time, body displacement by default"
Kp = param("Kp", "u/ym", "PID proportional gain (command unit per measured-signal unit)", 0.0,
           "assumed: 0 = passive gear; tuned by ziegler_nichols / optimise_pid", "finite")
Ki = param("Ki", "u/(ym*s)", "PID integral gain", 0.0, "assumed: 0 = passive gear", "finite")
Kd = param("Kd", "u*s/ym", "PID derivative gain", 0.0, "assumed: 0 = passive gear", "finite")
tau_f = param("tau_f", "s", "PID derivative filter time constant", 0.002,
              "assumed: derivative filter 10x faster than the spool")
w_bd = param("w_bd", "-", "feedback selection weight: body displacement z1", 1.0,
             "assumed: the default feedback is the body displacement", "finite")
w_bv = param("w_bv", "-", "feedback selection weight: body velocity z1'", 0.0, _ONE_SIGNAL, "finite")
w_st = param("w_st", "-", "feedback selection weight: stroke z1 - z2", 0.0, _ONE_SIGNAL, "finite")
w_sv = param("w_sv", "-", "feedback selection weight: stroke velocity z1' - z2'", 0.0, _ONE_SIGNAL,
             "finite")
w_ba = param("w_ba", "-", "feedback selection weight: body acceleration z1''", 0.0, _ONE_SIGNAL, "finite")
w_jd = param("w_jd", "-", "feedback selection weight: jack displacement d", 0.0, _ONE_SIGNAL, "finite")

#: feedback signal name -> selection-weight parameter name
FEEDBACK_WEIGHTS = {"body_displacement": "w_bd", "body_velocity": "w_bv", "stroke": "w_st",
                    "stroke_velocity": "w_sv"}


@dataclass(frozen=True)
class Sensor:
    """One measured signal: its name, the model output it reads, its unit and its noise density.

    Parameters
    ----------
    name : str
        Signal name (``"body_acceleration"`` ...), a key of :data:`SIGNALS`.
    output : str
        The model output that is this signal.
    noise : Quantity
        One-sided amplitude spectral density of the sensor's noise [signal unit/√Hz].
    """

    name: str
    output: str
    noise: Quantity


_NOISE = "assumed: sensor noise floor for the LQG bound"
#: signal name -> (short key of its weight and static gain, unit, noise density default [unit/√Hz] and its source)
SIGNALS = {
    "body_acceleration": ("ba", "m/s^2", "m/s^1.5", 1e-3, f"{_NOISE}: 100 ug/sqrt(Hz), an industrial MEMS accelerometer"),
    "body_velocity": ("bv", "m/s", "m/s^0.5", 1e-4, f"{_NOISE}: an inertial unit's integrated velocity"),
    "body_displacement": ("bd", "m", "m*s^0.5", 1e-4, f"{_NOISE}: an inertial unit's integrated height"),
    "stroke": ("st", "m", "m*s^0.5", 1e-5, f"{_NOISE}: a stroke LVDT (10 um/sqrt(Hz))"),
    "stroke_velocity": ("sv", "m/s", "m/s^0.5", 1e-4, f"{_NOISE}: the differentiated stroke LVDT"),
    "jack_displacement": ("jd", "m", "m*s^0.5", 1e-5, f"{_NOISE}: a jack LVDT (10 um/sqrt(Hz))"),
}


def sensor(name: str, output: str | None = None) -> Sensor:
    """The :class:`Sensor` of a signal of :data:`SIGNALS`, reading ``output`` (default: the signal's name)."""
    key, _, noise_unit, default, source = SIGNALS[name]
    return Sensor(name, output or name, param(f"sn_{key}", noise_unit, f"noise density of the {name.replace('_', ' ')} "
                                              "sensor (one-sided, amplitude)", default, source))


@dataclass(frozen=True)
class Sensors:
    """The signals an installation measures: a block with parameters (noise densities) only.

    Parameters
    ----------
    sensors : tuple of Sensor
    """

    sensors: tuple

    def names(self) -> tuple:
        return tuple(s.name for s in self.sensors)

    def metadata(self) -> tuple:
        """The ``EXTRA["sensors"]`` entries: name, output, noise parameter, signal unit, and the PID's
        selection weight and static gain of each."""
        return tuple({"name": s.name, "output": s.output, "noise": s.noise.name, "unit": SIGNALS[s.name][1],
                      "weight": selection_weight(s.name).name, "gain": static_gain(s.name).name}
                     for s in self.sensors)

    # block interface --------------------------------------------------------------------
    def states(self):
        return []

    def parameters(self):
        return [s.noise for s in self.sensors]

    def inputs(self):
        return []

    def substitutions(self, kin):
        return {}


def static_gain(name: str) -> Quantity:
    """The static gain ``Ks_<key>`` of a signal of :data:`SIGNALS` (command unit per signal unit)."""
    key, unit = SIGNALS[name][:2]
    return param(f"Ks_{key}", f"u/({unit})", f"static feedback gain on the {name.replace('_', ' ')}", 0.0,
                 "assumed: 0 = no static feedback; tuned by optimise_pid", "finite")


def selection_weight(name: str) -> Quantity:
    """The selection weight ``w_<key>`` of a signal of :data:`SIGNALS`."""
    return {"body_displacement": w_bd, "body_velocity": w_bv, "stroke": w_st, "stroke_velocity": w_sv,
            "body_acceleration": w_ba, "jack_displacement": w_jd}[name]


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
    sensors : Sensors, optional
        The installation's measured signals: each gets a selection weight and a static gain
        ``Ks_<key>`` (the multi-signal controller).  Default: the four displacement and velocity
        signals as selectable PID inputs, no static gains.
    jack : str, optional
        The jack-extension state (the ``jack_displacement`` signal), for a series jack.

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
    sensors: Sensors | None = None
    jack: str | None = None

    #: the measured-signal unit ``ym`` (m or m/s, set by the selection weights at run time) is a
    #: dimension of its own in the dimension check (:mod:`derive.dimensions`)
    ABSTRACT_UNITS = ("ym",)

    def __post_init__(self):
        if self.sensors is not None and "jack_displacement" in self.sensors.names() and self.jack is None:
            raise ValueError("a PID with a jack_displacement sensor needs jack= (the jack-extension state)")

    def selectable(self) -> tuple:
        """The signals the selection weights choose from (legacy four, then the sensors' others)."""
        extra = () if self.sensors is None else self.sensors.names()
        return tuple(dict.fromkeys((*FEEDBACK_WEIGHTS, *extra)))

    def dimension_units(self) -> dict[str, str]:
        """Units of the gains and weights for the dimension check (:mod:`derive.dimensions`).

        The gains are declared in the placeholder command unit ``u`` (here the limit's unit) per
        measured-signal unit ``ym``; the selection weights are declared ``-`` (a selection, 0 or
        1) but convert each signal to ``ym`` (per m, m/s or m/s²); a static gain is the limit's
        unit per its signal's.
        """
        lim = f"({self.limit.unit})"
        units = {Kp: f"{lim}/ym", Ki: f"{lim}/(ym*s)", Kd: f"{lim}*s/ym"}
        units.update({selection_weight(n): f"ym/({SIGNALS[n][1]})" for n in self.selectable()})
        if self.sensors is not None:
            units.update({static_gain(n): f"{lim}/({SIGNALS[n][1]})" for n in self.sensors.names()})
        return {self.gain(q).name: u for q, u in units.items()}

    def gain(self, base: Quantity) -> Quantity:
        """The block's own parameter for a module-level one (``Kp`` → ``Kp<suffix>``)."""
        if not self.suffix:
            return base
        return param(f"{base.name}{self.suffix}", base.unit, f"{base.description} ({self.suffix.lstrip('_')})")

    def _s(self, base: Quantity) -> sp.Symbol:
        return self.gain(base).symbol

    def signal(self, name: str, kin: Kinematics) -> sp.Expr:
        """The expression of a signal of :data:`SIGNALS` (z1'' as the body's acceleration symbols)."""
        z1, z2 = kin.position(self.body), kin.position(self.wheel)
        v1, v2 = kin.velocity(self.body), kin.velocity(self.wheel)
        forms = {"body_displacement": lambda: z1, "body_velocity": lambda: v1, "stroke": lambda: z1 - z2,
                 "stroke_velocity": lambda: v1 - v2, "body_acceleration": lambda: kin.acceleration(self.body),
                 "jack_displacement": lambda: sym(self.jack)}
        return forms[name]()

    def measured(self, kin: Kinematics) -> sp.Expr:
        """ym: the selection-weighted measured signal."""
        return sum((self._s(selection_weight(n)) * self.signal(n, kin) for n in self.selectable()), sp.Integer(0))

    def error(self, kin: Kinematics) -> sp.Expr:
        """e = r − ym."""
        return sym(self.reference) - self.measured(kin)

    def raw_command(self, kin: Kinematics) -> sp.Expr:
        """u_raw = Kp e + Ki xi + Kd (e − ef)/τf − Σ Ks_s y_s (before saturation)."""
        e = self.error(kin)
        static = sum((self._s(static_gain(n)) * self.signal(n, kin) for n in (self.sensors.names() if self.sensors
                                                                                 else ())), sp.Integer(0))
        return (self._s(Kp) * e + self._s(Ki) * sym(self.integral)
                + self._s(Kd) * (e - sym(self.filtered)) / self._s(tau_f) - static)

    def command(self, kin: Kinematics) -> sp.Expr:
        """u = sat(u_raw, ±limit)."""
        lim = self.limit.symbol
        return sp.Min(sp.Max(self.raw_command(kin), -lim), lim)

    # block interface --------------------------------------------------------------------
    def states_with(self, kin: Kinematics) -> list[tuple[Quantity, sp.Expr]]:
        """States and their derivatives given the kinematics."""
        e, raw, lim = self.error(kin), self.raw_command(kin), self.limit.symbol
        push = self._s(Ki) * e  # the integral term's push on the command
        return [(Quantity(self.integral, "ym*s", "PID integral of the error"),
                 sp.Piecewise((sp.Integer(0), sp.And(raw >= lim, push > 0)),
                              (sp.Integer(0), sp.And(raw <= -lim, push < 0)), (e, True))),
                (Quantity(self.filtered, "ym", "PID filtered error (derivative filter state)"),
                 (e - sym(self.filtered)) / self._s(tau_f))]

    def states(self, kin: Kinematics | None = None):
        """States and derivatives; without ``kin`` the measured points must be heave points."""
        return self.states_with(_HeaveKinematics() if kin is None else kin)

    def parameters(self):
        gains = [Kp, Ki, Kd, tau_f, *(selection_weight(n) for n in self.selectable())]
        gains += [static_gain(n) for n in (self.sensors.names() if self.sensors else ())]
        return [self.gain(q) for q in gains]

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

    def acceleration(self, point):
        return sp.Integer(0) if point.body is None else acceleration_symbol(point.body)
