"""Drop test of the nonlinear oleo gear: landing impact at the limit sink speed.

Initial state: the tyre just touches the runway (z2 = 0, δ = 0), the strut is fully extended and
preloaded against the top-out stop (the gas force P0·Aa is balanced by the stop, so the stroke
starts at s0 = −P0·Aa/kstop ≈ −0.28 mm, with zero strut force), and both masses descend at the
sink speed v0.  The run is integrated by CVODES (BDF, rtol 1e-8, atol 1e-10, max step 0.5 ms so
that no contact or stop engagement can be stepped over) on a 1 ms output grid.

Energy bookkeeping (all [J], relative to the initial state, at every output time):

- input: kinetic energy released ``KE(0) − KE(t)``, gravity work ``m1 g (z1(0) − z1) + m2 g (z2(0) − z2)``
  and lift work ``−λ m1 g (z1(0) − z1)`` (negative while the body descends);
- dissipated: orifice, friction, tyre damping and stop damping — integrated as model states by
  the integrator, at its tolerance;
- stored: gas ``∫Fair ds = P0 V0ⁿ ((V0 − Aa s)^{1−n} − V0^{1−n})/(n − 1)`` (``P0 V0 ln(V0/(V0 − Aa s))``
  for n = 1), tyre ``½ k2 δ²`` while in contact, stops ``½ kstop·overrun²``.

The residual ``input − dissipated − stored`` is zero for an exact solution; it is reported
relative to the input energy ``E_in = ½(m1 + m2) v0² + max_t(gravity + lift work)``.
"""

from __future__ import annotations

import math
import warnings

import numpy as np

from ..errors import InputError, IntegrationError, check_finite
from ..core.model import Model, require_model
from ..numerics.peaks import Refiner
from ..io.resources import check_memory
from ..simulation.validity import warn_parameters_outside_limits
from . import spin_up
from .grid_run import STRUT_POWER, evaluate_outputs, grid_integrator  # noqa: F401  (re-exported)
from .drop_result import DropResult, UndefinedFigureWarning
from .energy import DISSIPATION_STATES, EnergyBalance, energy_balance, gas_energy  # noqa: F401  (re-exported)


def oleo_model(model) -> Model:
    """``model`` as a :class:`~sim.core.model.Model`, checked to be a nonlinear oleo quarter gear.

    Parameters
    ----------
    model : str or Model

    Returns
    -------
    Model

    Raises
    ------
    InputError
        A model of another kind (the message lists the oleo models).
    """
    return require_model(model, lambda kind, traits: kind == "oleo", "an oleo-pneumatic quarter gear")


def oleo_setup(model, params, lift_ratio, overrides: dict):
    """The oleo model (built for the set's table sizes) and its parameter set with the lift ratio.

    Parameters
    ----------
    model : Model
        An oleo quarter gear (resolved by the caller, :func:`oleo_model`).
    params : ParameterGroup or None
        Base parameters.
    lift_ratio : float or None
        λ, replacing ``lam`` (given once: not also in ``overrides``).
    overrides : dict
        Parameter overrides.

    Returns
    -------
    (Model, ParameterGroup)

    Raises
    ------
    InputError
        The lift ratio given twice, a model of another kind, bad parameters.
    """
    m = model
    if lift_ratio is not None and "lam" in overrides:
        raise InputError(f"give the lift ratio once: lift_ratio={lift_ratio!r} and lam={overrides['lam']!r} both set it")
    prm = m.params(params, **overrides)
    if lift_ratio is not None:
        prm = prm.replace(lam=lift_ratio)
    return m.fit(prm), prm


def drop_initial_state(params, sink_speed: float) -> np.ndarray:
    """Drop-test initial state x0, shape (nx,): preloaded top-out, tyre touching, both masses at −v0.

    The strut starts fully extended against its top-out stop with the *preload offset*: the
    stroke s0 = −P0·Aa/kstop at which the stop force kstop·s0 cancels the gas force P0·Aa, so the
    net strut force is zero (the stroke is measured from full extension, s ≥ 0 compresses).

    Parameters
    ----------
    params : ParameterGroup
    sink_speed : float
        Sink speed v0 > 0 [m/s].

    Returns
    -------
    numpy.ndarray
        In the model's state order (``model.state_names``): z1 = −s0·cos α = P0·Aa·cos α/kstop [m]
        (the axial preload of a strut inclined by α, 0 if the model has none), z2 = 0,
        z1_dot = z2_dot = −v0 [m/s], every dissipated-energy meter (``E_*``) 0 [J].
    """
    v0 = _sink_speed(sink_speed)
    s0 = -params.P0 * params.Aa / params.kstop
    names = type(params).MODULE.STATES
    vertical = math.cos(params.alpha) if "alpha" in params.names() else 1.0
    start = {"z1": -s0 * vertical, "z2": 0.0, "z1_dot": -v0, "z2_dot": -v0}
    return np.array([start.get(n, 0.0) for n, _, _ in names])


def _sink_speed(v) -> float:
    v = check_finite("sink_speed", v, "m/s")
    if not v > 0:
        raise InputError(f"sink_speed must be > 0 m/s (descending), got {v!r}")
    return v


#: refined peaks of a drop test: output name → refine |output| (accelerations) or the output itself
PEAK_OUTPUTS = {"strut_force": False, "tyre_force": False, "stroke": False, "body_acceleration": True,
                "wheel_acceleration": True}


def drop_test(model=None, params=None, *, sink_speed: float = 3.05, lift_ratio: float | None = None,
              forward_speed: float | None = None, t_end: float = 1.5, dt: float = 1e-3, rtol: float = 1e-8,
              atol: float = 1e-10, max_step: float = 5e-4, **overrides) -> DropResult:
    """Drop test of the nonlinear gear (docs/theory/drop-test.md), with forward speed the spin-up (spin-up.md).

    Parameters
    ----------
    model : str or Model, optional
        An oleo-pneumatic quarter gear (default ``"nonlinear"``; with ``forward_speed``
        ``"nonlinear_drag"``, the gear with the wheel's rotation and fore-aft compliance).
    params : ParameterGroup, optional
        Gear parameters (default the model's).
    sink_speed : float
        Sink speed v0 > 0 [m/s], default 3.05 (10 ft/s limit sink speed).
    lift_ratio : float, optional
        Wing lift λ [-] (default ``params.lam`` = 1.0: lift = weight).
    forward_speed : float, optional
        Forward speed V > 0 [m/s] of a gear with drag loads, replacing its ``V_fwd``: the wheel
        starts at rest and spins up (``result.drag``, :class:`~sim.oleo.spin_up.DragLoads`).  A gear
        with drag loads runs at its ``V_fwd`` without it.
    t_end, dt : float
        Run length [s] (default 1.5) and output interval [s] (default 1e-3).
    rtol, atol : float
        CVODES tolerances (default 1e-8, 1e-10).
    max_step : float
        CVODES maximum step [s] (default 5e-4).
    **overrides : float
        Parameter overrides by name (``mu=0``, ``Ao=5e-4``, ...).

    Returns
    -------
    DropResult
        Check ``bottomed_out`` / ``bottoming_time``: a run that hits the bottoming stop is
        completed and reported as such.  A strut that did not compress, or a run that ends
        before the maximum stroke, warns (:class:`UndefinedFigureWarning`, saying which) and
        leaves the compression-stroke figures None.

    Raises
    ------
    InputError
        sink_speed ≤ 0, forward_speed ≤ 0 or given to a gear without drag loads, bad grid, a model that
        is not an oleo gear.
    ParameterError, UnknownParameterError
        Invalid or unknown parameters.
    IntegrationError
        CVODES failure (reported with the time reached).

    Examples
    --------
    >>> r = drop_test()
    >>> round(r.max_stroke, 3)
    0.36
    """
    v0 = _sink_speed(sink_speed)
    if model is None:
        model = "nonlinear" if forward_speed is None else "nonlinear_drag"
    m = oleo_model(model)
    if forward_speed is not None:
        names = spin_up.drag_names(m)
        if names["speed"] in overrides:
            raise InputError(f"give the forward speed once: forward_speed={forward_speed!r} and "
                             f"{names['speed']}={overrides[names['speed']]!r} both set it")
        overrides = {**overrides, names["speed"]: spin_up.forward_speed_value(forward_speed)}
    m, prm = oleo_setup(m, params, lift_ratio, overrides)
    drag = m.module.EXTRA.get("drag")
    warn_parameters_outside_limits(m, prm)   # an inclination beyond the stated bearing model
    for name, v in (("t_end", t_end), ("dt", dt)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (0 < v < math.inf):
            raise InputError(f"{name} must be > 0 s and finite, got {v!r}")
    n = round(t_end / dt)
    if n < 2 or abs(n * dt - t_end) > 1e-9 * t_end:
        raise InputError(f"t_end must be a whole number (>= 2) of output steps dt, got {t_end!r} / {dt!r}")
    # states, outputs and energy terms on the grid, a few copies while the result is assembled
    rows = len(m.state_names) + len(m.output_names) + 12
    check_memory(4 * 8.0 * (n + 1) * rows, f"a {t_end:g} s drop test at dt = {dt:g} s ({n + 1} output points)",
                 "shorten t_end or use a larger dt (peaks and efficiency do not depend on dt)")
    p = m.parameter_vector(prm)
    x0 = drop_initial_state(prm, v0)
    import time

    t0 = time.perf_counter()
    coulomb = bool(drag) and float(getattr(prm, drag["law"])) == 1.0
    events = ()
    if coulomb:   # the phases of the Coulomb law, events between them (sim.oleo.spin_up)
        X, W, events, _ = spin_up.coulomb_run(m, x0, p, n, float(dt), rtol, atol, max_step, STRUT_POWER)
    else:
        try:
            sol = grid_integrator(m, n, float(dt), rtol, atol, max_step)(x0=x0, p=p)
        except RuntimeError as exc:
            raise IntegrationError(f"CVODES drop-test integration failed: {exc}") from exc
        X = np.hstack([x0[:, None], np.array(sol["xf"])])
        W = np.concatenate([[0.0], np.array(sol["qf"]).ravel()])
    if not np.all(np.isfinite(X)):
        k = int(np.argmax(~np.all(np.isfinite(X), axis=0)))
        raise IntegrationError(f"drop test produced non-finite states at t = {k * dt:.6g} s")
    outputs = evaluate_outputs(m, X, p)
    energy = energy_balance(prm, v0, X, outputs, m.state_names)
    t = dt * np.arange(n + 1)
    # peaks between output points: CVODES re-run on a fine grid around each candidate (sim/numerics/peaks.py)
    ref = Refiner(m, None, t, X, outputs, p, rtol, atol, max_step, quad=STRUT_POWER, Q=W)
    peaks = {name: ref.peak(name, absolute=a) for name, a in PEAK_OUTPUTS.items()}
    # the efficiency's Fs_max is the compression stroke's (t = 0 to max stroke), not a later bounce's
    peaks["strut_force_compression"] = ref.peak("strut_force", last=int(np.argmax(outputs["stroke"])) + 1)
    loads = None
    if drag:   # the Coulomb law's drag peaks on the output grid: the refiner holds one phase
        loads = spin_up.drag_loads(m, prm, t, outputs, None if coulomb else ref, getattr(prm, drag["speed"]), events)
    result = DropResult(prm, v0, t, dict(zip(m.state_names, X)), outputs, energy,
                        {"method": "cvodes", "rtol": rtol, "atol": atol, "max_step": max_step, "dt": dt,
                         "wall_time_s": time.perf_counter() - t0}, peaks=peaks, strut_work=W, drag=loads)
    why = result.undefined()
    if why:
        warnings.warn(why, UndefinedFigureWarning, stacklevel=2)
    return result
