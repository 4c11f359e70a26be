"""The bound at one spool budget: the LQR of a multiplier λ, the root find on ln λ, and the result objects.

:func:`lqr_point` solves the LQR of E[aw² + q_d d² + λ xv² + ρ_u u²] on the augmented system of
:mod:`sim.active.bound.lqg` and :func:`spool_weight_for_budget` finds the λ of a spool budget (the
Lagrangian argument of :mod:`sim.active.bound`).  :class:`H2Bound` is what
:func:`sim.active.bound.h2_bound` returns; it keeps its system, so that :meth:`H2Bound.at` solves
the bound at any other σ(xv) (the frontier's interpolation would not be a bound).
"""

from __future__ import annotations

import json
import math
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import brentq

from ...errors import InputError
from . import lqg

#: root bracket for ln λ: a first step of this many decades from the start, doubling, up to BRACKET_DECADES
#: either way (a start within a quarter decade, as :meth:`H2Bound.at` near the budget, gives a narrow bracket)
BRACKET_FIRST_STEP, BRACKET_DECADES = 0.25, 14
#: Brent tolerance on ln λ (σ(xv) ∝ λ^(−1/2) near the budget: 10⁻¹² on ln λ is 5 × 10⁻¹³ relative on σ)
LOG_WEIGHT_TOL = 1e-12


@dataclass(frozen=True)
class LQRPoint:
    """The LQR of one spool weight λ: its loop's stationary figures and its optimal cost.

    Attributes
    ----------
    spool_weight, command_weight, jack_weight : float
        λ, ρ_u, q_d [1/s⁴].
    wk_rms : float
        The loop's Wk RMS [m/s²].
    rms_spool_m, rms_command_m, rms_jack_m : float
        σ(xv), σ(u), σ(d) of the loop [m].
    cost : float
        J*(λ) = Gᵀ X G = E[aw² + q_d d² + λ xv² + ρ_u u²] [(m/s²)²], the least J of any causal controller.
    """

    spool_weight: float
    wk_rms: float
    rms_spool_m: float
    rms_command_m: float
    rms_jack_m: float
    cost: float
    command_weight: float
    jack_weight: float

    def floor(self, rms_command: float, rms_jack: float) -> float:
        """Weak duality's floor [m/s²] on the Wk RMS of any controller with σ(xv) = :attr:`rms_spool_m`.

        √(J*(λ) − λ σ(xv)² − q_d σ(d)² − ρ_u σ(u)²) with the controller's own σ(u) = ``rms_command``
        and σ(d) = ``rms_jack`` [m]; 0 if the bracket is negative.  For the LQR itself it is :attr:`wk_rms`.
        """
        rest = (self.cost - self.spool_weight * self.rms_spool_m ** 2 - self.jack_weight * rms_jack ** 2
                - self.command_weight * rms_command ** 2)
        return math.sqrt(max(rest, 0.0))


@dataclass(frozen=True)
class LQRGain:
    """The LQR gain u = −K X and its Riccati solution.

    Attributes
    ----------
    K : numpy.ndarray, shape (N,)
        Gain [m of command per state unit], in the order of ``state_names``.
    riccati : numpy.ndarray, shape (N, N)
        X of AᵀX + XA − X b ρ_u⁻¹ bᵀ X + Q = 0.
    state_names : tuple of str
        X = plant states, runway filter ``eta_y``, ``eta_y_dot`` (the states of
        ``ShapingFilter(speed, roughness).state_space()``, driven by the unit white noise), Wk filter
        ``wk_1`` … ``wk_8`` (of :func:`sim.core.comfort.wk_state_space`, driven by the body acceleration).
    """

    K: np.ndarray
    riccati: np.ndarray
    state_names: tuple

    def as_dict(self) -> dict:
        """``{"state_names", "K": {state: gain}}``."""
        return {"state_names": list(self.state_names), "K": dict(zip(self.state_names, self.K.tolist()))}


@dataclass(frozen=True)
class LQGController:
    """The LQG controller X̂' = A X̂ + B y_m, u = C X̂ + D y_m from the sensor outputs to the spool command u [m].

    For a time simulation: the model with :func:`sim.active.bound.lqg.plant_parameters` at Kp = 1 passes
    its reference input ``r`` to the command (u = r); feed it the controller's output and the
    controller the model outputs ``outputs`` (SI, the model's units).

    Attributes
    ----------
    A : numpy.ndarray, shape (N, N)
        [1/s].
    B : numpy.ndarray, shape (N, ns)
        Kalman gain L (inputs: the sensors in the order of ``sensors``).
    C : numpy.ndarray, shape (1, N)
        −K of the LQG's spool weight.
    D : numpy.ndarray, shape (1, ns)
        Zero (no feedthrough).
    state_names : tuple of str
        ``hat_<state>`` of the augmented state.
    sensors : tuple of str
        Sensor names (``EXTRA["sensors"]``).
    outputs : tuple of str
        The model output each sensor reads (``jack_displacement`` reads ``jack_extension``).
    """

    A: np.ndarray
    B: np.ndarray
    C: np.ndarray
    D: np.ndarray
    state_names: tuple
    sensors: tuple
    outputs: tuple

    def as_dict(self) -> dict:
        """``{"state_names", "inputs", "model_outputs", "output", "A", "B", "C", "D"}`` (nested lists)."""
        return {"state_names": list(self.state_names), "inputs": list(self.sensors),
                "model_outputs": list(self.outputs), "output": "spool command [m]", "A": self.A.tolist(),
                "B": self.B.tolist(), "C": self.C.tolist(), "D": self.D.tolist()}

    def to_control(self):
        """A python-control ``StateSpace``: inputs the model outputs read, output ``spool_command`` [m]."""
        import control

        return control.ss(self.A, self.B, self.C, self.D, states=list(self.state_names), inputs=list(self.outputs),
                          outputs=["spool_command"], name="lqg")


#: units of the scalar fields of :class:`H2Bound`
UNITS = {"passive_wk_rms": "m/s^2", "lqr_wk_rms": "m/s^2", "lqg_wk_rms": "m/s^2", "rms_spool_m": "m",
         "xv_max_m": "m", "lqr_spool_rms_m": "m", "lqg_spool_rms_m": "m", "rms_command_m": "m",
         "lqg_rms_command_m": "m", "lqr_jack_rms_m": "m", "spool_weight": "1/s^4", "lqg_spool_weight": "1/s^4",
         "command_weight": "1/s^4", "jack_weight": "1/s^4", "lqr_cost": "(m/s^2)^2", "improvement_over_passive": "-",
         "lqg_improvement_over_passive": "-", "speed": "m/s", "frontier": "[sigma_xv m, Wk RMS m/s^2]"}
#: the scalar fields of :class:`H2Bound` in its JSON
SCALARS = tuple(k for k in UNITS if k not in ("speed", "frontier"))


@dataclass(frozen=True)
class H2Bound:
    """The bound of :func:`~sim.active.bound.h2_bound`: passive, LQR and LQG stationary Wk RMS at one spool budget.

    Attributes
    ----------
    model, roughness, speed
        The gear and the runway (ISO 8608 class or Gd(n0) [m³]; ground speed [m/s]).
    passive_wk_rms, lqr_wk_rms, lqg_wk_rms : float
        Stationary Wk-weighted RMS body acceleration [m/s²]: the zero-gain gear, the LQR (the bound)
        and the LQG from the sensors, both at σ(xv) = ``rms_spool_m``.
    rms_spool_m, xv_max_m : float
        The budget σ(xv) and the spool travel [m].
    lqr_spool_rms_m, lqg_spool_rms_m : float
        σ(xv) reached by each loop [m] (the budget, to the root finder's tolerance).
    rms_command_m, lqg_rms_command_m, lqr_jack_rms_m : float
        σ(u) of the LQR and the LQG loop, σ(d) of the LQR loop [m].
    spool_weight, lqg_spool_weight : float
        λ of the LQR and of the LQG [1/s⁴].
    command_weight, jack_weight : float
        ρ_u and q_d [1/s⁴].
    lqr_cost : float
        J*(λ) of the LQR [(m/s²)²] (the dual: lqr_wk_rms² = J* − λσ² − q_d σ(d)² − ρ_u σ(u)²).
    improvement_over_passive, lqg_improvement_over_passive : float
        1 − lqr/passive and 1 − lqg/passive [-].
    frontier : tuple of (float, float)
        (σ(xv) [m], LQR Wk RMS [m/s²]) over the frontier's spool weights, σ increasing.
    gain : LQRGain
    controller : LQGController
    sensors : tuple of str
    noise_densities : dict
        Sensor → one-sided amplitude spectral density [unit/√Hz] used (after ``noise_scale``).
    sensor_units : dict
        Sensor → signal unit.
    system : ServoSystem
        The augmented system (for :meth:`at`).
    """

    model: str
    roughness: str | float
    speed: float
    passive_wk_rms: float
    lqr_wk_rms: float
    lqg_wk_rms: float
    rms_spool_m: float
    xv_max_m: float
    lqr_spool_rms_m: float
    lqg_spool_rms_m: float
    rms_command_m: float
    lqg_rms_command_m: float
    lqr_jack_rms_m: float
    spool_weight: float
    lqg_spool_weight: float
    command_weight: float
    jack_weight: float
    lqr_cost: float
    improvement_over_passive: float
    lqg_improvement_over_passive: float
    frontier: tuple
    gain: LQRGain = field(repr=False)
    controller: LQGController = field(repr=False)
    sensors: tuple = ()
    noise_densities: dict = field(default_factory=dict)
    sensor_units: dict = field(default_factory=dict)
    system: lqg.ServoSystem | None = field(default=None, repr=False, compare=False)

    def lqr_at(self, rms_spool: float) -> LQRPoint:
        """The LQR bound at σ(xv) = ``rms_spool`` [m] > 0: λ root-found there (λ = 0 if the budget does not bind).

        Raises
        ------
        InputError
            ``rms_spool`` not a positive finite number, or a bound without its system.
        """
        if isinstance(rms_spool, bool) or not isinstance(rms_spool, (int, float, np.integer, np.floating)) \
                or not (math.isfinite(rms_spool) and rms_spool > 0):
            raise InputError(f"rms_spool must be a finite number > 0 m, got {rms_spool!r}")
        if self.system is None:
            raise InputError("this H2Bound carries no system (built by hand?); compute it with h2_bound")
        sys, r_u, q_d = self.system, self.command_weight, self.jack_weight
        free = lqr_point(sys, 0.0, r_u, q_d)[0]
        if free.rms_spool_m <= rms_spool:                          # the budget does not bind: λ = 0
            return free
        lam = spool_weight_for_budget(lambda w: lqr_point(sys, w, r_u, q_d)[0].rms_spool_m, float(rms_spool),
                                      self.spool_weight * (self.rms_spool_m / rms_spool) ** 2, "LQR")
        return lqr_point(sys, lam, r_u, q_d)[0]

    def at(self, rms_spool: float) -> float:
        """The LQR bound's stationary Wk RMS [m/s²] at σ(xv) = ``rms_spool`` [m] (:meth:`lqr_at`)."""
        return self.lqr_at(rms_spool).wk_rms

    def as_dict(self) -> dict:
        """JSON-ready dict: every figure, the frontier, the gain, the controller, the settings and units."""
        return {"model": self.model, **{k: getattr(self, k) for k in SCALARS},
                "frontier": [list(p) for p in self.frontier],
                "settings": {"roughness": self.roughness, "speed": self.speed, "sensors": list(self.sensors),
                             "noise_densities": dict(self.noise_densities),
                             "noise_units": {s: f"{u}/sqrt(Hz)" for s, u in self.sensor_units.items()},
                             "noise_convention": "one-sided amplitude spectral density sn; white-noise intensity "
                                                 "V = sn^2/2", "jack_weight": self.jack_weight,
                             "command_weight": self.command_weight,
                             "cost": "E[aw^2 + jack_weight d^2 + spool_weight xv^2 + command_weight u^2]",
                             "budget": f"sigma(xv) = {self.rms_spool_m:.6g} m"},
                "gain": self.gain.as_dict(), "controller": self.controller.as_dict(), "units": dict(UNITS)}

    def to_json(self, indent: int | None = 2) -> str:
        """:meth:`as_dict` as a JSON string."""
        return json.dumps(self.as_dict(), indent=indent)


def spool_weight_for_budget(spool_rms, target: float, start: float, what: str) -> float:
    """λ with spool_rms(λ) = target by ``brentq`` on ln λ, bracketed from ``start`` by decades.

    Parameters
    ----------
    spool_rms : callable
        λ [1/s⁴] → σ(xv) [m] of the loop; non-increasing in λ (the constraint's value along a
        Lagrangian family).
    target : float
        The budget σ(xv) [m].
    start : float
        First λ tried [1/s⁴].
    what : str
        The loop (``"LQR"``, ``"LQG"``), for the messages.

    Returns
    -------
    float
        λ [1/s⁴].

    Raises
    ------
    InputError
        No λ within about :data:`BRACKET_DECADES` decades either way reaches the target from both sides.
    """
    def f(lr):
        s = spool_rms(math.exp(lr))
        return math.log(s / target) if s > 0 else -math.inf

    lo = hi = math.log(start)
    flo = fhi = f(lo)
    step, reach = BRACKET_FIRST_STEP * math.log(10.0), BRACKET_DECADES * math.log(10.0)
    while not (flo > 0 and fhi < 0) and hi - lo < 2 * reach:
        if flo <= 0:
            lo, flo = lo - step, f(lo - step)
        if fhi >= 0:
            hi, fhi = hi + step, f(hi + step)
        step *= 2.0
    if not flo > 0:
        raise InputError(f"the spool budget sigma(xv) = {target:g} m is not binding for the {what}: even the "
                         f"weakest spool weight (lambda = {math.exp(lo):.3g} 1/s^4) uses only "
                         f"{spool_rms(math.exp(lo)):.6g} m")
    if not fhi < 0:
        raise InputError(f"no spool weight of the {what} up to {math.exp(hi):.3g} 1/s^4 keeps sigma(xv) <= "
                         f"{target:g} m")
    return math.exp(brentq(f, lo, hi, xtol=LOG_WEIGHT_TOL))


def lqr_point(sys: lqg.ServoSystem, spool_weight: float, command_weight: float, jack_weight: float):
    """The LQR of one λ: its figures, gain, Riccati solution and closed-loop covariance.

    Parameters
    ----------
    sys : ServoSystem
    spool_weight, command_weight, jack_weight : float
        λ ≥ 0, ρ_u > 0, q_d > 0 [1/s⁴].

    Returns
    -------
    point : LQRPoint
    K : numpy.ndarray, shape (1, N)
    X, P : numpy.ndarray, shape (N, N)
        Riccati solution and stationary covariance of X.
    """
    K, X = lqg.lqr(sys, spool_weight, command_weight, jack_weight)
    P = lqg.lqr_covariance(sys, K)
    point = LQRPoint(spool_weight=spool_weight, wk_rms=lqg.wk_rms(sys, P),
                     rms_spool_m=lqg.state_rms(sys, P, lqg.SPOOL), rms_command_m=lqg.command_rms(sys, K, P),
                     rms_jack_m=lqg.state_rms(sys, P, lqg.JACK), cost=float((sys.G.T @ X @ sys.G)[0, 0]),
                     command_weight=command_weight, jack_weight=jack_weight)
    return point, K, X, P
