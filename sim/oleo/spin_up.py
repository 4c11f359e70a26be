"""Wheel spin-up and spring-back of a drop test with forward speed (docs/theory/spin-up.md).

A gear with drag loads (a description with ``extra["drag"]``, e.g. ``quarter_nonlinear_drag``) has
the wheel's rotation and the axle's fore-aft deflection.  With the smooth slip law the drop test
integrates it as any other (CVODES); this module

- integrates the **Coulomb sliding law with lock-up** (:func:`coulomb_run`): the phase parameter
  (+1 or −1 sliding, 0 rolling) is held while CVODES runs on the output grid; an event — the slip
  velocity reaching zero with load on the tyre (lock-up), or the rolling force exceeding μc·F_z
  (break-away) — is located by bisection to :data:`EVENT_TIME_TOL`, the phase changes there and
  the run restarts from the event state;
- reads the drag figures (:class:`DragLoads`): the spin-up time, the spin-up drag peak (aft), the
  spring-back peak (forward), the vertical load at each of those instants, the strut drag load's
  dynamic overshoot and the largest ground drag/vertical ratio.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import lru_cache

import casadi as ca
import numpy as np

from ..errors import InputError, IntegrationError, check_finite
from .grid_run import evaluate_outputs, grid_integrator

#: event times are located to this [s] by bisection of the output interval
EVENT_TIME_TOL = 1e-13
#: a slip velocity this small [m/s] at an event is a lock-up (the wheel rolls), larger a re-contact
LOCK_SLIP_TOL = 1e-6
#: more phase changes than this in one run is chatter (a tyre bouncing on and off the runway)
MAX_EVENTS = 200
#: the ground drag/vertical ratio is read where the tyre carries more than this fraction of its peak load
RATIO_LOAD_FRACTION = 0.01


def drag_names(model) -> dict:
    """The parameter and output names of a gear with drag loads (``extra["drag"]`` of its description).

    Parameters
    ----------
    model : Model

    Returns
    -------
    dict
        ``speed``, ``law``, ``phase``, ``sliding_friction`` (parameters), ``slip``, ``lock``,
        ``ground``, ``strut``, ``wheel_speed`` (outputs).

    Raises
    ------
    InputError
        A model without the wheel's rotation (the message names the models that have it).
    """
    from ..core.model import bundled_models

    info = model.module.EXTRA.get("drag")
    if not info:
        have = [m.alias for m in bundled_models(lambda k, t: k == "oleo")
                if m.module.EXTRA.get("drag")]
        raise InputError(f"model {model.name!r} has no wheel rotation or fore-aft compliance (no drag loads); "
                         f"a forward speed needs one of: {', '.join(have)}")
    return info


def forward_speed_value(v) -> float:
    """A forward speed, checked.

    Parameters
    ----------
    v : float
        Forward speed [m/s].

    Returns
    -------
    float

    Raises
    ------
    InputError
        Not finite, or ≤ 0.
    """
    v = check_finite("forward_speed", v, "m/s")
    if not v > 0:
        raise InputError(f"forward_speed must be > 0 m/s (the aircraft moves forward), got {v!r}")
    return v


@lru_cache(maxsize=8)
def _step(m, rtol: float, atol: float, max_step: float, dt: float, quad: tuple):
    """CVODES over one variable step h ≤ dt: ``(x0, [p; h]) -> (xf, qf)`` in the scaled time τ ∈ [0, 1]."""
    x = ca.SX.sym("x", len(m.state_names))
    p = ca.SX.sym("p", len(m.parameter_names))
    h = ca.SX.sym("h")
    out = m.dynamics(0.0, x, ca.DM.zeros(len(m.input_names)), p)
    q = ca.SX(1.0) if quad else ca.SX(0.0)
    for name in quad:
        q = q * out[1 + m.output_names.index(name)]
    # the maximum step is in τ: max_step/dt caps the real step at max_step for every h <= dt
    opts = {"reltol": rtol, "abstol": atol, "max_step_size": max_step / dt, "max_num_steps": 10 ** 7}
    dae = {"x": x, "p": ca.vertcat(p, h), "ode": h * out[0], "quad": h * q}
    return ca.integrator("event_step", "cvodes", dae, 0.0, 1.0, opts)


def _signals(m, names, X, p):
    """(slip velocity, lock force, tyre force) along states ``X`` (nx, k)."""
    o = evaluate_outputs(m, np.asarray(X, float).reshape(len(m.state_names), -1), p)
    return o[names["slip"]], o[names["lock"]], o["tyre_force"]


def _triggered(phase: float, slip, lock, fz, mu_c: float):
    """Boolean array: the phase's event condition holds (module docstring)."""
    if phase == 0:
        return np.abs(lock) > mu_c * fz
    return (phase * slip < 0) & (fz > 0)


def _next_phase(phase: float, slip: float, lock: float, fz: float, mu_c: float) -> float:
    """The phase after an event at (slip velocity, lock force, tyre force)."""
    if phase == 0:
        return float(np.sign(lock)) or 1.0
    if abs(slip) <= LOCK_SLIP_TOL:   # the slip passes through zero: roll if the friction can hold it
        return 0.0 if abs(lock) <= mu_c * fz else float(np.sign(lock)) or phase
    return float(np.sign(slip))


@dataclass(frozen=True)
class PhaseEvent:
    """One change of the Coulomb law's phase.

    Attributes
    ----------
    time : float
        Event time [s].
    before, after : float
        Phase before and after (+1/−1 sliding, 0 rolling).
    slip_velocity, lock_force, tyre_force : float
        At the event [m/s, N, N].
    """

    time: float
    before: float
    after: float
    slip_velocity: float
    lock_force: float
    tyre_force: float

    @property
    def kind(self) -> str:
        """``"lock-up"``, ``"break-away"`` or ``"reversal"`` (sliding changes direction)."""
        return "lock-up" if self.after == 0 else "break-away" if self.before == 0 else "reversal"


def coulomb_run(m, x0, p, n: int, dt: float, rtol: float, atol: float, max_step: float, quad: tuple = ()):
    """The drop run with the Coulomb slip law: CVODES between the phase events, events by bisection.

    Parameters
    ----------
    m : Model
        A gear with drag loads whose ``slip_law`` is 1.
    x0 : numpy.ndarray, shape (nx,)
    p : numpy.ndarray, shape (np,)
        Parameters (the phase entry is the touchdown phase).
    n : int
        Output steps of ``dt`` [s].
    rtol, atol, max_step : float
        CVODES settings.
    quad : tuple of str
        Outputs whose product is integrated alongside (the absorbed strut energy).

    Returns
    -------
    (X, Q, events, phases)
        States (nx, n + 1), the quadrature (n + 1,), the :class:`PhaseEvent` list and the phase
        held over each output interval (n,).

    Raises
    ------
    IntegrationError
        CVODES failure, or more than :data:`MAX_EVENTS` phase changes (chatter).
    """
    names = drag_names(m)
    p = np.array(p, float)
    ip = m.parameter_names.index(names["phase"])
    mu_c = float(p[m.parameter_names.index(names["sliding_friction"])])
    step = _step(m, rtol, atol, max_step, float(dt), tuple(quad))
    t = dt * np.arange(n + 1)
    X = np.empty((len(x0), n + 1))
    Q = np.zeros(n + 1)
    phases = np.empty(n)
    X[:, 0] = x0
    x, q, ts, k = np.asarray(x0, float), 0.0, 0.0, 0
    events: list[PhaseEvent] = []

    def advance(xa, h):
        sol = step(x0=xa, p=np.append(p, h))
        return np.array(sol["xf"]).ravel(), float(sol["qf"])

    def fire(phase, xa, qa, ta, hb):
        """Bisect (ta, ta + hb] for the first time the event condition holds; returns the event state."""
        lo, hi = 0.0, hb
        xe, qe = advance(xa, hi)
        while hi - lo > EVENT_TIME_TOL:
            mid = 0.5 * (lo + hi)
            xm, qm = advance(xa, mid)
            if _triggered(phase, *(v[:1] for v in _signals(m, names, xm, p)), mu_c)[0]:
                hi, xe, qe = mid, xm, qm
            else:
                lo = mid
        slip, lock, fz = (float(v[0]) for v in _signals(m, names, xe, p))
        new = _next_phase(phase, slip, lock, fz, mu_c)
        events.append(PhaseEvent(float(ta + hi), phase, new, slip, lock, fz))
        if len(events) > MAX_EVENTS:
            raise IntegrationError(f"the Coulomb slip law changed phase more than {MAX_EVENTS} times by "
                                   f"t = {ta + hi:.6g} s (chatter); use the smooth slip law (slip_law = 0)")
        return new, xe, qa + qe, ta + hi

    try:
        while k < n:
            phase = float(p[ip])
            if ts > t[k]:   # restart inside an output interval: reach the next output point first
                h = t[k + 1] - ts
                xb, qb = advance(x, h)
                if _triggered(phase, *_signals(m, names, xb, p), mu_c)[0]:
                    p[ip], x, q, ts = fire(phase, x, q, ts, h)
                    continue
                phases[k] = phase
                k += 1
                X[:, k], Q[k], x, q, ts = xb, q + qb, xb, q + qb, t[k]
                continue
            sol = grid_integrator(m, n - k, float(dt), rtol, atol, max_step, tuple(quad))(x0=x, p=p)
            Xs, Qs = np.array(sol["xf"]), q + np.array(sol["qf"]).ravel()
            hit = np.flatnonzero(_triggered(phase, *_signals(m, names, Xs, p), mu_c))
            j = int(hit[0]) if hit.size else n - k   # output intervals completed before the event's
            X[:, k + 1:k + 1 + j], Q[k + 1:k + 1 + j], phases[k:k + j] = Xs[:, :j], Qs[:j], phase
            k += j
            if not hit.size:
                break
            x, q, ts = X[:, k], Q[k], t[k]
            p[ip], x, q, ts = fire(phase, x, q, ts, dt)
    except RuntimeError as exc:
        raise IntegrationError(f"CVODES drop-test integration with the Coulomb slip law failed: {exc}") from exc
    return X, Q, events, phases


@dataclass(frozen=True)
class DragLoads:
    """The drag figures of a drop test with forward speed (every force [N], aft positive).

    Attributes
    ----------
    forward_speed : float
        V [m/s].
    spin_up_time : float or None
        First time the wheel's rim speed reaches the axle's ground speed [s] (slip velocity 0);
        None if it does not within the run.
    spin_up_drag : float
        Peak aft drag load of the strut (the spin-up peak) and its time ``spin_up_drag_time`` [s].
    spin_up_vertical : float
        Tyre (vertical) force at that instant; ``spin_up_strut_force`` the strut's axial force.
    spring_back_drag : float or None
        Peak forward drag load after the spin-up peak, as a positive number [N] (None if the strut
        never loads forward), with ``spring_back_time``, ``spring_back_vertical``.
    peak_ground_drag : float
        Largest ground drag force [N].
    drag_overshoot : float
        spin_up_drag / peak_ground_drag [-]: the dynamic overshoot of the strut over the friction.
    drag_to_mu_fz : float
        spin_up_drag / (μ·F_z) at that instant [-] (μ = μmax, or μc of the Coulomb law).
    max_drag_ratio : float
        Largest ground drag / vertical force while the tyre carries load [-] (≤ μmax).
    events : tuple of PhaseEvent
        The Coulomb law's phase changes (empty for the smooth law).
    """

    forward_speed: float
    spin_up_time: float | None
    spin_up_drag: float
    spin_up_drag_time: float
    spin_up_vertical: float
    spin_up_strut_force: float
    spring_back_drag: float | None
    spring_back_time: float | None
    spring_back_vertical: float | None
    peak_ground_drag: float
    drag_overshoot: float
    drag_to_mu_fz: float
    max_drag_ratio: float
    events: tuple = ()

    def figures(self) -> dict:
        """The figures with units in the key names (JSON-ready)."""
        return {"forward_speed_m_s": self.forward_speed, "spin_up_time_s": self.spin_up_time,
                "spin_up_drag_n": self.spin_up_drag, "spin_up_drag_time_s": self.spin_up_drag_time,
                "spin_up_vertical_n": self.spin_up_vertical, "spin_up_strut_force_n": self.spin_up_strut_force,
                "spring_back_drag_n": self.spring_back_drag, "spring_back_time_s": self.spring_back_time,
                "spring_back_vertical_n": self.spring_back_vertical, "peak_ground_drag_n": self.peak_ground_drag,
                "drag_overshoot": self.drag_overshoot, "drag_to_mu_fz": self.drag_to_mu_fz,
                "max_drag_ratio": self.max_drag_ratio,
                "phase_events": [{"time_s": e.time, "kind": e.kind, "phase_after": e.after} for e in self.events]}


def zero_crossing(ref, name: str) -> float | None:
    """First time [s] series ``name`` falls from > 0 to ≤ 0, refined on the refiner's fine windows.

    Parameters
    ----------
    ref : sim.numerics.peaks.Refiner
    name : str

    Returns
    -------
    float or None
    """
    y = ref.outputs[name]
    hit = np.flatnonzero((y[1:] <= 0) & (y[:-1] > 0))
    if not hit.size:
        return None
    tf, series = ref.window(int(hit[0]) + 1)
    s = series[name]
    j = int(np.flatnonzero((s[1:] <= 0) & (s[:-1] > 0))[0])
    return float(tf[j] + (tf[j + 1] - tf[j]) * s[j] / (s[j] - s[j + 1]))


def drag_loads(m, params, t, outputs, ref, forward_speed: float, events=()) -> DragLoads:
    """The :class:`DragLoads` of a drop run.

    Parameters
    ----------
    m : Model
        The gear with drag loads.
    params : ParameterGroup
    t : numpy.ndarray, shape (n,)
        Output times [s].
    outputs : dict of str to numpy.ndarray
        Outputs on the output grid.
    ref : sim.numerics.peaks.Refiner
        Refines the peaks between output points (the smooth law's run; None: grid values, the
        Coulomb law's phases are not re-run by the refiner).
    forward_speed : float
        V [m/s].
    events : sequence of PhaseEvent
        The Coulomb law's phase changes.

    Returns
    -------
    DragLoads
    """
    names = drag_names(m)
    strut, ground = outputs[names["strut"]], outputs[names["ground"]]
    coulomb = float(getattr(params, names["law"])) == 1.0
    mu = params.mu_c if coulomb else params.mu_max
    fz = outputs["tyre_force"]
    loaded = fz > RATIO_LOAD_FRACTION * float(np.max(fz))
    ratio = float(np.max(ground[loaded] / fz[loaded])) if loaded.any() else 0.0
    if coulomb or ref is None:
        locks = [e.time for e in events if e.kind == "lock-up"]
        spin = locks[0] if locks else None
        i = int(np.argmax(strut))
        peak = (float(strut[i]), float(t[i]), float(fz[i]), float(outputs["strut_force"][i]))
        after = -strut[i:]
        back = None
        if after.size and float(np.max(after)) > 0:
            j = i + int(np.argmax(after))
            back = (float(-strut[j]), float(t[j]), float(fz[j]))
    else:
        spin = zero_crossing(ref, names["slip"])
        pk = ref.peak(names["strut"])
        peak = (pk.value, pk.time, pk.at["tyre_force"], pk.at["strut_force"])
        i = int(round(pk.time / ref.dt))
        back = None
        if i < len(strut) - 1 and float(np.max(-strut[i:])) > 0:
            bk = ref.peak(names["strut"], negate=True, first=i)
            back = (bk.value, bk.time, bk.at["tyre_force"])
    return DragLoads(forward_speed, spin, peak[0], peak[1], peak[2], peak[3],
                     *(back if back else (None, None, None)), float(np.max(ground)),
                     peak[0] / float(np.max(ground)), peak[0] / (mu * peak[2]) if peak[2] > 0 else float("inf"),
                     ratio, tuple(events))

