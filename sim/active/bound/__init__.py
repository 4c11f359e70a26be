"""The H2 / LQ bound of the servo jack: the stationary Wk RMS that no controller of this actuator beats at a spool budget.

On an ISO 8608 random runway, with the augmented system of :mod:`sim.active.bound.lqg` (plant, runway
shaping filter, Wk filter; unit white noise w; command u [m]), the bound at a spool budget σ is
the value of  min E[aw²]  s.t.  E[xv²] ≤ σ²  (docs/guide/active.md, "The actuator's limit: the H2
bound").  Its Lagrangian is the LQ cost

    J = E[aw² + q_d d² + λ xv² + ρ_u u²],

aw the Wk-weighted body acceleration [m/s²], xv the spool [m], d the jack extension [m] (an
integrator the Wk cost does not see: without q_d > 0 the Riccati equation has no stabilising
solution) with the small weight q_d = :data:`JACK_WEIGHT`, u the command [m] with the small
regularisation ρ_u = :data:`COMMAND_WEIGHT` (the Riccati equation needs R > 0), and λ [1/s⁴] the
multiplier, found by Brent's method on ln λ so that the LQR loop's σ(xv) equals the budget
(default x_v,max / :data:`BUDGET_SIGMAS`).

Why it is a bound (weak duality).  For every λ ≥ 0 the LQR's cost J*(λ) = Gᵀ X G (X the Riccati
solution) is the least stationary J of *any* causal controller, linear or not, with any
measurements (full state and Gaussian white noise: the LQ optimum).  So a controller with
E[xv²] ≤ σ² has

    E[aw²] ≥ J*(λ) − λ σ² − q_d E[d²] − ρ_u E[u²],

whose right side is largest at the λ whose LQR loop has σ(xv) = σ (d/dλ (J* − λσ²) = E_λ[xv²] − σ²).
There it is the LQR loop's own E[aw²] plus q_d (E_LQR[d²] − E[d²]) + ρ_u (E_LQR[u²] − E[u²]), terms
that vanish as q_d, ρ_u → 0: ``lqr_wk_rms`` is the LQR loop's own Wk RMS, the bound in those limits
(both weights shown small by halving them), and :meth:`LQRPoint.floor` the exact right side for a
controller of known σ(u), σ(d).  A bound on σ(xv) alone: any further limit (the command's
saturation, margins) can only raise what a controller reaches.

Two controllers are evaluated at the budget: the LQR (full state: the bound proper; covariance by a
Lyapunov solve) and the LQG from the model's sensors (each with its noise density; the Kalman
filter of :func:`sim.active.bound.lqg.kalman`; the same cost with its own λ, so that the LQG loop's
σ(xv), driven by w and the sensor noise, is the budget).  The frontier is the LQR's (σ(xv), Wk
RMS) over a range of λ; :meth:`H2Bound.at` solves the bound at any other σ(xv).

The package: :mod:`.lqg` (the augmented system, LQR, Kalman filter, covariances), :mod:`.point`
(the result objects and the budget's root find), :mod:`.stationary` (the stationary figures of any
loop of the gear, without its structural zero modes).  It changes when the bound does.  May import
:mod:`sim.active.h2`, :mod:`sim.active.structure`, :mod:`sim.active.ziegler_nichols` and the layers
below :mod:`sim.active`; nothing else of :mod:`sim.active` imports it but the studies that hold
controllers against it (:mod:`sim.active.limit`, :mod:`sim.active.controlled`).
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import numpy as np

from ...core.model import as_model
from ...covariance import ShapingFilter
from ...errors import InputError, positive_setting
from . import lqg
from .point import H2Bound, LQGController, LQRGain, LQRPoint, lqr_point, spool_weight_for_budget
from ..h2 import wk_rms_by_frequency
from .stationary import servo_model

__all__ = ["BoundOptions", "H2Bound", "LQGController", "LQRGain", "LQRPoint", "h2_bound", "lqr_point",
           "wk_rms_floor"]

#: q_d [1/s⁴], weight of the jack extension d: a 1 cm RMS jack excursion costs 10⁻⁴ (m/s²)², 0.035 % of the
#: bound's aw² (0.2866 (m/s²)²) at class C, 55 m/s; the bound is 2.0 × 10⁻⁴ above its value at q_d = 10⁻⁴ 1/s⁴
#: (0.53535 against 0.53525 m/s², jack RMS 12 mm and 106 mm) and halving q_d moves it 5.8 × 10⁻⁵
JACK_WEIGHT = 1.0
#: ρ_u [1/s⁴], regularisation of the command u (R > 0): a 1 mm RMS command costs 10⁻⁶ (m/s²)²; at the default
#: budget the LQR's 2.3 mm cost 1.8 × 10⁻⁵ of aw², the bound is 8 × 10⁻⁶ above its value at ρ_u = 10⁻⁴ 1/s⁴
#: (0.535350 against 0.535346 m/s², command RMS 2.3 and 22 mm) and halving ρ_u moves it 2.4 × 10⁻⁶; ρ_u → 0
#: drives the fastest LQR pole to ∞ as ρ_u^(−1/2) (−7.6 × 10⁴ 1/s here) and σ(u) as ρ_u^(−1/4)
COMMAND_WEIGHT = 1.0
#: the default budget: 3 σ(xv) = x_v,max (a Gaussian spool inside its travel 99.73 % of the time)
BUDGET_SIGMAS = 3.0
#: frontier: spool weights λ, log-spaced over ± this many decades around the budget's λ (odd: λ itself is one)
FRONTIER_POINTS, FRONTIER_DECADES = 11, 2.0


@dataclass(frozen=True)
class BoundOptions:
    """Settings of :func:`h2_bound` beyond the runway, budget and sensors (checked when built).

    Parameters
    ----------
    jack_weight : float
        q_d [1/s⁴], > 0. Default :data:`JACK_WEIGHT`.
    command_weight : float
        ρ_u [1/s⁴], > 0. Default :data:`COMMAND_WEIGHT`.
    noise_scale : float
        Factor on every sensor noise density [-], > 0 (e.g. 10⁻³: nearly perfect sensors). Default 1.
    frontier_points : int
        Spool weights of the frontier, ≥ 2. Default :data:`FRONTIER_POINTS`.
    frontier_decades : float
        Their span either side of the budget's λ [decades], > 0. Default :data:`FRONTIER_DECADES`.
    params : dict or tuple of (str, float)
        Model parameter overrides [SI] (e.g. ``{"sn_ba": 5e-4, "m1": 9000.0}``). Default none.
    """

    jack_weight: float = JACK_WEIGHT
    command_weight: float = COMMAND_WEIGHT
    noise_scale: float = 1.0
    frontier_points: int = FRONTIER_POINTS
    frontier_decades: float = FRONTIER_DECADES
    params: tuple = ()

    def __post_init__(self):
        for name, unit in (("jack_weight", "1/s^4"), ("command_weight", "1/s^4"), ("noise_scale", "-"),
                           ("frontier_decades", "decades")):
            _positive(f"BoundOptions.{name}", getattr(self, name), unit)
        n = self.frontier_points
        if isinstance(n, bool) or not isinstance(n, (int, np.integer)) or n < 2:
            raise InputError(f"BoundOptions.frontier_points must be an integer >= 2, got {n!r}")
        items = self.params.items() if isinstance(self.params, dict) else self.params
        try:
            pairs = tuple(sorted((str(k), float(v)) for k, v in items))
        except (TypeError, ValueError):
            raise InputError(f"BoundOptions.params must map parameter names to numbers, got {self.params!r}") from None
        object.__setattr__(self, "params", pairs)


_positive = positive_setting  # a finite real > 0, else InputError


def _budget(rms_spool, xv_max: float) -> float:
    if rms_spool is None:
        return xv_max / BUDGET_SIGMAS
    v = _positive("rms_spool", rms_spool, "m")
    if v >= xv_max:
        raise InputError(f"rms_spool must be below the spool travel xv_max = {xv_max:g} m (a linear bound with "
                         f"sigma(xv) beyond the travel means nothing), got {v:g} m")
    if v > xv_max / BUDGET_SIGMAS:
        warnings.warn(f"rms_spool = {v:g} m: {BUDGET_SIGMAS:g} sigma(xv) exceeds the travel xv_max = {xv_max:g} m, "
                      "so the spool would saturate often and the linear bound is optimistic", UserWarning, stacklevel=3)
    return v


def _sensors(m, prm, sensors, noise_scale: float) -> tuple:
    """The selected :class:`~sim.active.bound.lqg.Sensor` objects (checked names, densities from ``prm``)."""
    table = getattr(m.module, "EXTRA", {}).get("sensors")
    if not table:
        raise InputError(f"model {m.alias!r} declares no sensors (EXTRA['sensors']); the LQG of the bound needs them")
    known = {e["name"]: e for e in table}
    names = list(known) if sensors is None else (
        [s.strip() for s in sensors.split(",")] if isinstance(sensors, str) else list(sensors))
    if not names or not all(isinstance(s, str) for s in names):
        raise InputError(f"sensors must be one or more names of {', '.join(known)}, got {sensors!r}")
    unknown = [s for s in names if s not in known]
    if unknown:
        raise InputError(f"unknown sensor(s) {', '.join(map(repr, unknown))} of model {m.alias!r}; known: "
                         f"{', '.join(known)}")
    if len(set(names)) != len(names):
        raise InputError(f"sensors must be distinct, got {names}")
    out = []
    for s in names:
        e = known[s]
        noise = getattr(prm, e["noise"]) if isinstance(e["noise"], str) else e["noise"]
        sn = _positive(f"noise density of sensor {s!r}", float(noise) * noise_scale, f"{e['unit']}/sqrt(Hz)")
        out.append(lqg.Sensor(s, e["output"], e["unit"], sn))
    return tuple(out)


def wk_rms_floor(bound: H2Bound, rms_spool: float) -> float:
    """The LQR bound's stationary Wk RMS [m/s²] at a spool RMS: ``bound.at(rms_spool)``.

    No causal controller of the gear with σ(xv) = ``rms_spool`` has a lower stationary Wk RMS
    (module docstring; in the limits q_d, ρ_u → 0).  Solved at that σ(xv), not interpolated.

    Parameters
    ----------
    bound : H2Bound
        Of :func:`h2_bound` (its gear, runway and weights).
    rms_spool : float
        σ(xv) [m], > 0.

    Returns
    -------
    float
    """
    return bound.at(rms_spool)


def h2_bound(model="active", roughness="C", speed: float = 55.0, rms_spool: float | None = None, sensors=None, *,
             options: BoundOptions | None = None) -> H2Bound:
    """The H2 / LQ bound of the servo-jack gear on a random runway, with the LQG of its sensors.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a servo jack and a PID block. Default ``"active"``.
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³]. Default ``"C"``.
    speed : float
        Ground speed [m/s], > 0. Default 55.
    rms_spool : float, optional
        Spool budget σ(xv) [m], 0 < rms_spool < x_v,max (a warning above x_v,max / 3). Default
        x_v,max / :data:`BUDGET_SIGMAS`.
    sensors : sequence of str or str, optional
        The LQG's measured signals (names of the model's ``EXTRA["sensors"]``, or ``"a,b"``). Default all.
    options : BoundOptions, optional
        Jack and command weights, noise scale, frontier, parameter overrides.

    Returns
    -------
    H2Bound

    Raises
    ------
    InputError
        Unknown roughness, speed ≤ 0, a budget ≤ 0 or ≥ x_v,max, unknown sensors, a model without a
        servo jack and a PID (all before any work), or a model whose structure the bound cannot use.

    Examples
    --------
    >>> b = h2_bound()                                   # class C, 55 m/s, 3 sigma(xv) = xv_max
    >>> round(b.passive_wk_rms, 4), round(b.lqr_wk_rms, 4)  # doctest: +SKIP
    (0.6724, 0.5353)
    """
    m = servo_model(as_model(model))
    options = BoundOptions() if options is None else options
    if not isinstance(options, BoundOptions):
        raise InputError(f"options must be a sim.active.bound.BoundOptions, got {type(options).__name__}")
    shaping = ShapingFilter(speed, roughness)
    prm = m.params(**dict(options.params))
    limit = m.module.EXTRA.get("limit", "xv_max")
    xv_max = float(getattr(prm, limit))
    target = _budget(rms_spool, xv_max)
    chosen = _sensors(m, prm, sensors, options.noise_scale)

    sys = lqg.servo_system(m, prm, shaping, chosen)
    if not np.any(sys.Cs[:, sys.estimated]):
        raise InputError(f"the sensors {', '.join(s.name for s in chosen)} measure only the spool and the jack, which "
                         "the controller knows already: no information about the runway; add a body or stroke sensor")
    passive = wk_rms_by_frequency(*sys.passive, shaping=shaping)
    q_d, r_u = options.jack_weight, options.command_weight

    lam = spool_weight_for_budget(lambda w: lqr_point(sys, w, r_u, q_d)[0].rms_spool_m, target,
                                  (passive / target) ** 2, "LQR")
    point, K, X, _ = lqr_point(sys, lam, r_u, q_d)
    frontier = sorted((p.rms_spool_m, p.wk_rms) for p in (
        lqr_point(sys, float(w), r_u, q_d)[0]
        for w in lam * np.logspace(-options.frontier_decades, options.frontier_decades, options.frontier_points)))

    L, _ = lqg.kalman(sys)

    def lqg_loop(w):
        Kg = lqg.lqr(sys, w, r_u, q_d)[0]
        return Kg, lqg.lqg_covariance(sys, Kg, L)

    lam_g = spool_weight_for_budget(lambda w: lqg.state_rms(sys, lqg_loop(w)[1], lqg.SPOOL), target, lam, "LQG")
    Kg, Pg = lqg_loop(lam_g)
    Ac, Bc, Cc, Dc = lqg.controller(sys, Kg, L)
    lqg_wk = lqg.wk_rms(sys, Pg)
    return H2Bound(
        model=m.alias, roughness=roughness, speed=float(speed), passive_wk_rms=passive, lqr_wk_rms=point.wk_rms,
        lqg_wk_rms=lqg_wk, rms_spool_m=target, xv_max_m=xv_max, lqr_spool_rms_m=point.rms_spool_m,
        lqg_spool_rms_m=lqg.state_rms(sys, Pg, lqg.SPOOL), rms_command_m=point.rms_command_m,
        lqg_rms_command_m=lqg.command_rms(sys, Kg, Pg), lqr_jack_rms_m=point.rms_jack_m, spool_weight=lam,
        lqg_spool_weight=lam_g, command_weight=r_u, jack_weight=q_d, lqr_cost=point.cost,
        improvement_over_passive=1.0 - point.wk_rms / passive, lqg_improvement_over_passive=1.0 - lqg_wk / passive,
        frontier=tuple(frontier), gain=LQRGain(K.ravel().copy(), X, sys.state_names),
        controller=LQGController(Ac, Bc, Cc, Dc, tuple(f"hat_{s}" for s in sys.state_names),
                                 tuple(s.name for s in chosen), tuple(s.output for s in chosen)),
        sensors=tuple(s.name for s in chosen), noise_densities={s.name: s.noise for s in chosen},
        sensor_units={s.name: s.unit for s in chosen}, system=sys)
