"""The aircraft description dataclasses: :class:`Aircraft`, its :class:`Gear` s with their struts
(:class:`LinearStrut`, :class:`OleoStrut`, :class:`ActiveStrut`, :class:`ServoStrut`), optional
:class:`PIDControl`, :class:`Tyre` and fuselage :class:`Station` s, and :class:`AircraftError`."""

from __future__ import annotations

from dataclasses import dataclass


class AircraftError(ValueError):
    """An aircraft description that cannot be derived; the message names the offending entry."""


# -- description dataclasses ------------------------------------------------------------------
@dataclass(frozen=True)
class LinearStrut:
    """Linear strut: spring k [N/m] and damper c [N·s/m] in parallel (docs/theory/gear-models.md, linear passive quarter gear)."""

    k: float
    c: float


@dataclass(frozen=True)
class ActiveStrut:
    """Linear strut plus an ideal parallel force actuator (docs: theory/gear-models, actuators), open-loop command ``u_<g>`` [N].

    Parameters
    ----------
    k, c : float
        Strut stiffness [N/m] and damping [N·s/m].
    tau : float
        Actuator lag τa [s].
    fmax : float
        Actuator force limit [N].
    """

    k: float
    c: float
    tau: float = 0.010
    fmax: float = 20e3


@dataclass(frozen=True)
class ServoStrut:
    """Linear strut in series with a servo-hydraulic jack (docs/theory/gear-models.md, actuators).

    The spool command is the input ``u_<g>`` [m] unless the gear has a :class:`PIDControl`.
    The jack carries the gear's static load (its static pressure is ``ms_<g> g / Aj_<g>`` with
    ``ms_<g>`` the gear's share of the body mass from the moment balance); the hydraulic supply
    (``Ps``, ``Pr``, ``rho_oil``, ``Cd_v``, ``xv_max``, ``tau_v``, ``dp_eps``) is shared by all gears
    with the quarter model's defaults (docs/theory/gear-models.md, actuators).

    Parameters
    ----------
    k, c : float
        Strut stiffness [N/m] and damping [N·s/m].
    Aj : float
        Jack piston area [m²].
    w_v : float
        Servo-valve area gradient [m].
    """

    k: float
    c: float
    Aj: float
    w_v: float


@dataclass(frozen=True)
class PIDControl:
    """PID controller of one gear's actuator (docs/theory/gear-models.md, PID controller), parameters ``Kp_<g>``, ``Ki_<g>`` ....

    Parameters
    ----------
    feedback : str
        Measured signal at the gear: ``"body_displacement"`` (vertical motion of the body point
        above the gear, z_cg + x θ − y φ), ``"body_velocity"``, ``"stroke"`` (that point minus the
        wheel) or ``"stroke_velocity"``.
    Kp, Ki, Kd : float
        Gains (≥ 0; command unit per measured unit, per second, times second).
    tau_f : float
        Derivative filter time constant [s].
    """

    feedback: str = "body_displacement"
    Kp: float = 0.0
    Ki: float = 0.0
    Kd: float = 0.0
    tau_f: float = 0.002


@dataclass(frozen=True)
class OleoStrut:
    """Oleo-pneumatic strut with a constant orifice, defaults from the table of docs/theory/gear-models.md (oleo-pneumatic gear).

    Parameters
    ----------
    P0 [Pa], Aa [m²], V0 [m³], n [-]
        Air spring.
    rho [kg/m³], Ah [m²], Cd [-], Ao [m²]
        Orifice.
    mu [-], v_eps [m/s]
        Friction.
    s_max [m], kstop [N/m], cstop [N·s/m]
        Stroke and end stops.
    recoil [0 or 1], Ar [m²], Cdr [-]
        Recoil orifice switch (0: the compression orifice acts both ways), area and discharge
        coefficient.
    pin : tuple of (float, float), optional
        Metering-pin knots (stroke [m], pin area [m²]), N ≥ 2, strokes strictly increasing; None
        (default) is a constant orifice.
    """

    P0: float = 2.5e6
    Aa: float = 0.011310
    V0: float = 5.655e-3
    n: float = 1.1
    rho: float = 850.0
    Ah: float = 0.011310
    Cd: float = 0.6
    Ao: float = 4.0e-4
    mu: float = 0.05
    v_eps: float = 0.01
    s_max: float = 0.40
    kstop: float = 1e8
    cstop: float = 1e5
    recoil: float = 0.0
    Ar: float = 2.0e-4
    Cdr: float = 0.6
    pin: tuple | None = None


@dataclass(frozen=True)
class Tyre:
    """Tyre stiffness k [N/m] and damping c [N·s/m] (one-sided under an oleo strut); under an oleo
    strut the static curve may add kq·δ² [N/m²] and kc·δ³ [N/m³]."""

    k: float
    c: float
    kq: float = 0.0
    kc: float = 0.0


@dataclass(frozen=True)
class Gear:
    """One landing gear.

    Parameters
    ----------
    name : str
        Identifier (letters and digits), used in parameter and input names (``k1_<name>``).
    x, y : float
        Position of the axle [m] in the aircraft frame (x forward, y to the right).
    strut : LinearStrut, OleoStrut, ActiveStrut or ServoStrut
    unsprung_mass : float
        Wheel, axle and lower strut [kg].
    tyre : Tyre
    controller : PIDControl, optional
        Closed-loop control of an ActiveStrut (force command) or ServoStrut (spool command).
    """

    name: str
    x: float
    y: float
    strut: object
    unsprung_mass: float
    tyre: Tyre
    controller: object = None


@dataclass(frozen=True)
class Station:
    """A fuselage station where the passengers' vertical acceleration is reported, at (x, y) [m]."""

    name: str
    x: float
    y: float = 0.0


@dataclass(frozen=True)
class Aircraft:
    """A rigid aircraft on its gears.

    Parameters
    ----------
    name : str
        Model (and generated module) name, a Python identifier.
    mass : float
        Sprung mass [kg].
    pitch_inertia : float
        Pitch inertia about the CG [kg·m²].
    roll_inertia : float or None
        Roll inertia about the CG [kg·m²]; None for a pitch-plane model (no roll coordinate).
    cg : (float, float)
        CG position (x, y) [m] in the aircraft frame.
    gears : tuple of Gear
    stations : tuple of Station
        Fuselage stations for acceleration outputs (analysis only).
    title : str
        One-line description.
    sources : tuple of (str, str)
        (parameter-name pattern, source) pairs: where each default comes from, ``"seed: ..."``,
        ``"reconstructed: ..."`` or ``"assumed: ..."``; patterns are shell-style
        (``"k1_*"``), the first match wins.  A parameter matched by none is
        ``"assumed: value of the description <name>"``.
    """

    name: str
    mass: float
    pitch_inertia: float
    roll_inertia: float | None
    cg: tuple
    gears: tuple = ()
    stations: tuple = ()
    title: str = ""
    sources: tuple = ()

    @property
    def has_roll(self) -> bool:
        """True when the model has a roll coordinate."""
        return self.roll_inertia is not None

    @property
    def oleo(self) -> bool:
        """True when the gears are oleo-pneumatic (absolute coordinates, gravity)."""
        return any(isinstance(g.strut, OleoStrut) for g in self.gears)
