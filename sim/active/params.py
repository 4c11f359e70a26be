"""Parameter sets of the closed-loop active gears (SPEC §3.3, §3.4) and the feedback selection.

The PID measures one of four signals, chosen by the selection weights ``w_bd`` (body
displacement), ``w_bv`` (body velocity), ``w_st`` (stroke z1 − z2) and ``w_sv`` (stroke
velocity) of the generated closed-loop models; :func:`feedback_weights` maps a signal name to
them.  ``require_stable`` = 1 (default) makes construction refuse gains whose linearised closed
loop at rest is unstable (:class:`~sim.errors.UnstableError`), which is how ``simulate("active",
Kp=...)`` detects and reports an unstable loop; set it to 0 to simulate one on purpose
(Ziegler–Nichols confirmation at 1.1 Ku).
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import numpy as np

from ..errors import InputError, UnstableError
from ..params import ForceActuatorParams, QuarterParams, spec

#: feedback signal name -> selection-weight parameter (SPEC §3.4); body_displacement is the default
FEEDBACK_WEIGHTS = {"body_displacement": "w_bd", "body_velocity": "w_bv", "stroke": "w_st",
                    "stroke_velocity": "w_sv"}
#: feedback signal name -> unit of the measured signal
FEEDBACK_UNITS = {"body_displacement": "m", "body_velocity": "m/s", "stroke": "m", "stroke_velocity": "m/s"}


def feedback_weights(feedback: str) -> dict[str, float]:
    """Selection weights that make the PID measure ``feedback``.

    Parameters
    ----------
    feedback : {"body_displacement", "body_velocity", "stroke", "stroke_velocity"}

    Returns
    -------
    dict of str to float
        ``{"w_bd": ., "w_bv": ., "w_st": ., "w_sv": .}`` with a single 1.

    Raises
    ------
    InputError
        For an unknown signal name.
    """
    if feedback not in FEEDBACK_WEIGHTS:
        raise InputError(f"unknown feedback signal {feedback!r}; expected one of {', '.join(FEEDBACK_WEIGHTS)}")
    return {w: float(w == FEEDBACK_WEIGHTS[feedback]) for w in FEEDBACK_WEIGHTS.values()}


@lru_cache(maxsize=None)
def _jacobians(generated: str):
    from ..loader import load_module

    return load_module(generated).build_jacobians()


class _PIDMixin:
    """Stability check at construction, shared by the PID parameter sets."""

    _GENERATED = ""

    def validate(self) -> None:
        super().validate()
        if self.require_stable not in (0.0, 1.0):
            raise InputError(f"require_stable must be 0 or 1, got {self.require_stable!r}")
        if self.require_stable:
            lam = closed_loop_eigenvalues(self)
            worst = lam[np.argmax(lam.real)]
            if worst.real > 1e-9 * max(1.0, float(np.abs(lam).max())):
                raise UnstableError(
                    f"the linearised closed loop at rest is unstable for Kp = {self.Kp:g}, Ki = {self.Ki:g}, "
                    f"Kd = {self.Kd:g} (feedback {self.feedback}): eigenvalue {worst:.6g} has Re > 0 "
                    "(expected all Re <= 0); lower the gains, or pass require_stable=0 to simulate it anyway")

    @property
    def feedback(self) -> str:
        """Name of the measured signal selected by the weights (or ``"mixed"``)."""
        for name, w in FEEDBACK_WEIGHTS.items():
            if getattr(self, w) == 1.0 and sum(getattr(self, v) for v in FEEDBACK_WEIGHTS.values()) == 1.0:
                return name
        return "mixed"


def closed_loop_eigenvalues(params) -> np.ndarray:
    """Eigenvalues [1/s] of the closed loop linearised at rest, shape (nx,).

    Parameters
    ----------
    params : ServoPIDParams or ForcePIDParams

    Returns
    -------
    numpy.ndarray of complex
    """
    from ..loader import load_module

    mod = load_module(params._GENERATED)
    names = [n for n, _, _ in mod.PARAMETERS]
    p = np.array([getattr(params, n) for n in names])
    A, _ = _jacobians(params._GENERATED)(np.zeros(len(mod.STATES)), np.zeros(len(mod.INPUTS)), p)
    return np.linalg.eigvals(np.array(A))


_PID_DOC = """
    Kp, Ki, Kd : float
        PID gains (>= 0; default 0, i.e. the passive gear). Units: command per measured unit
        (spool m, or force N, per m or m/s), per second for Ki, times s for Kd.
    tau_f : float
        Derivative filter time constant [s]. Default 0.002 (SPEC §3.4).
    w_bd, w_bv, w_st, w_sv : float
        Feedback selection weights (see :func:`feedback_weights`). Default body displacement.
    require_stable : float
        1: refuse gains with an unstable linearised loop (UnstableError); 0: allow.
"""


def _pid_fields():
    return dict(
        Kp=spec(0.0, "u/ym", "PID proportional gain", "user (tuned by ziegler_nichols/optimise_pid)", ">= 0"),
        Ki=spec(0.0, "u/(ym*s)", "PID integral gain", "user", ">= 0"),
        Kd=spec(0.0, "u*s/ym", "PID derivative gain", "user", ">= 0"),
        tau_f=spec(0.002, "s", "PID derivative filter time constant", "SPEC §3.4"),
        w_bd=spec(1.0, "-", "feedback weight: body displacement", "SPEC §3.4 default feedback", "finite"),
        w_bv=spec(0.0, "-", "feedback weight: body velocity", "SPEC §3.4", "finite"),
        w_st=spec(0.0, "-", "feedback weight: stroke", "SPEC §3.4", "finite"),
        w_sv=spec(0.0, "-", "feedback weight: stroke velocity", "SPEC §3.4", "finite"),
        require_stable=spec(1.0, "-", "1 = refuse an unstable linearised closed loop", "design", ">= 0"),
    )


@dataclass(frozen=True)
class ServoPIDParams(_PIDMixin, QuarterParams):
    """Quarter aircraft + servo-hydraulic series jack (SPEC §3.3 b) + PID on the spool (SPEC §3.4).

    Parameters
    ----------
    m1, m2, k1, c1, k2, c2 : float
        See :class:`~sim.params.QuarterParams`.
    Ps : float
        Supply pressure [Pa]. Default 20.7e6 (3000 psi, seed).
    Pr : float
        Reservoir pressure [Pa]. Default 0.345e6 (50 psi, seed).
    rho_oil : float
        Oil density [kg/m³]. Default 850.
    Cd_v : float
        Valve discharge coefficient [-]. Default 0.61.
    w_v : float
        Valve area gradient [m]. Default 0.01.
    xv_max : float
        Spool travel limit [m]. Default 2e-3.
    tau_v : float
        Spool time constant [s]. Default 5e-3.
    Aj : float
        Jack area [m²]. Default 8.2041e-3 = m1 g / ((Ps + Pr)/2).
    g : float
        Gravity [m/s²] for the static jack pressure m1 g / Aj. Default 9.81.
    dp_eps : float
        Pressure smoothing of the valve's max(drop, 0) [Pa]. Default 1e3 (5e-5 Ps; see
        :mod:`derive.actuators`).
    """ + _PID_DOC

    _GENERATED = "quarter_active_servo_pid"
    Ps: float = spec(20.7e6, "Pa", "supply (accumulator) pressure", "seed (3000 psi)")
    Pr: float = spec(0.345e6, "Pa", "reservoir pressure", "seed (50 psi; 10-90 psi range)")
    rho_oil: float = spec(850.0, "kg/m^3", "hydraulic oil density", "assumed (SPEC §3.3)")
    Cd_v: float = spec(0.61, "-", "valve discharge coefficient", "assumed (SPEC §3.3)")
    w_v: float = spec(1e-2, "m", "valve area gradient", "assumed (SPEC §3.3)")
    xv_max: float = spec(2e-3, "m", "spool travel limit", "assumed (SPEC §3.3)")
    tau_v: float = spec(5e-3, "s", "spool time constant", "assumed (SPEC §3.3)")
    Aj: float = spec(8.2041e-3, "m^2", "jack area", "SPEC §3.3: m1 g / ((Ps + Pr)/2)")
    g: float = spec(9.81, "m/s^2", "gravitational acceleration", "SPEC §3.3")
    dp_eps: float = spec(1e3, "Pa", "valve pressure-drop smoothing", "design (regularised root)")
    Kp: float = _pid_fields()["Kp"]
    Ki: float = _pid_fields()["Ki"]
    Kd: float = _pid_fields()["Kd"]
    tau_f: float = _pid_fields()["tau_f"]
    w_bd: float = _pid_fields()["w_bd"]
    w_bv: float = _pid_fields()["w_bv"]
    w_st: float = _pid_fields()["w_st"]
    w_sv: float = _pid_fields()["w_sv"]
    require_stable: float = _pid_fields()["require_stable"]

    def validate(self) -> None:
        if self.Pr >= self.Ps:
            raise InputError(f"Pr must be < Ps, got Pr = {self.Pr:g} Pa, Ps = {self.Ps:g} Pa")
        super().validate()

    @property
    def flow_gain(self) -> float:
        """Kq = Cd w √((Ps − Pr)/ρ) [m²/s], the valve flow gain at rest (SPEC §3.3)."""
        return self.Cd_v * self.w_v * float(np.sqrt((self.Ps - self.Pr) / self.rho_oil))


@dataclass(frozen=True)
class ForcePIDParams(_PIDMixin, ForceActuatorParams):
    """Quarter aircraft + ideal parallel force actuator (SPEC §3.3 a) + PID on the force (SPEC §3.4).

    Parameters
    ----------
    m1, m2, k1, c1, k2, c2, tau_a, Fa_max : float
        See :class:`~sim.params.ForceActuatorParams`.
    """ + _PID_DOC

    _GENERATED = "quarter_active_force_pid"
    Kp: float = _pid_fields()["Kp"]
    Ki: float = _pid_fields()["Ki"]
    Kd: float = _pid_fields()["Kd"]
    tau_f: float = _pid_fields()["tau_f"]
    w_bd: float = _pid_fields()["w_bd"]
    w_bv: float = _pid_fields()["w_bv"]
    w_st: float = _pid_fields()["w_st"]
    w_sv: float = _pid_fields()["w_sv"]
    require_stable: float = _pid_fields()["require_stable"]


#: actuator name -> (model alias, parameter class)
ACTUATORS = {"servo": ("active_servo_pid", ServoPIDParams), "force": ("active_force_pid", ForcePIDParams)}


def active_params(actuator: str = "servo", feedback: str = "body_displacement", **values):
    """A validated closed-loop parameter set.

    Parameters
    ----------
    actuator : {"servo", "force"}
    feedback : str
        Measured signal (see :func:`feedback_weights`).
    **values : float
        Other parameters by name (``Kp``, ``Ki``, ``Kd``, ``k1``, ...).

    Returns
    -------
    ServoPIDParams or ForcePIDParams

    Raises
    ------
    InputError
        Unknown actuator or feedback.
    """
    if actuator not in ACTUATORS:
        raise InputError(f"unknown actuator {actuator!r}; expected one of {', '.join(ACTUATORS)}")
    cls = ACTUATORS[actuator][1]
    return cls().replace(**{**feedback_weights(feedback), **values})
