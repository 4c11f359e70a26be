"""Frequency-domain stationary RMS of linear models under the random runway (the Monte Carlo
``theory`` values): the runway-to-signal state space of a quarter or aircraft model, and its RMS
under the band-limited ISO 8608 PSD (aircraft: per-gear delays, one or independent tracks)."""

from __future__ import annotations

import math

import numpy as np

from ..errors import InputError
from ..runway.psd import BAND
from .signals import SIGNALS, is_aircraft, monitored_signals, signal_expressions


def linear_output_system(model, params):
    """State space of a linear model from its runway input to the monitored signals.

    Parameters
    ----------
    model : sim.core.model.Model
        A linear model (``model.linear``) with one tyre input.
    params : ParameterGroup

    Returns
    -------
    A : numpy.ndarray, shape (n, n)
    B : numpy.ndarray, shape (n, 2)
        Columns of the runway inputs ``[y, y_dot]``.
    C : numpy.ndarray, shape (m, n)
    D : numpy.ndarray, shape (m, 2)
        Exact Jacobians of the signals at rest.
    names : list of str, length m
        Signal names (``body_acceleration``, ``body_displacement``, ``stroke``,
        ``tyre_force``, ``tyre_deflection``, those the model has).
    """
    if not model.linear:
        raise InputError(f"frequency-domain RMS needs a linear model, {model.alias!r} is nonlinear")
    chosen = [(name, src) for name, kind, src, _ in SIGNALS
              if src in (model.state_names if kind == "state" else model.output_names)]
    g = [n for n in model.input_names if f"{n}_dot" in model.input_names][0]
    lin = model.linearise(params, outputs=[src for _, src in chosen]).select(inputs=[g, f"{g}_dot"])
    return lin.A, lin.B, lin.C, lin.D, [name for name, _ in chosen]


def aircraft_output_system(model, params):
    """State space of a linear aircraft model from each gear's runway input to the monitored signals.

    Parameters
    ----------
    model : sim.core.model.Model
        A linear multi-gear aircraft model (``pitch``, ``full``).
    params : AircraftParams

    Returns
    -------
    A : numpy.ndarray, shape (n, n)
    B : dict of str to numpy.ndarray, shape (n, 2)
        Gear name → columns of its runway inputs ``[y_g, y_g_dot]``.
    C : numpy.ndarray, shape (m, n)
    D : dict of str to numpy.ndarray, shape (m, 2)
        Gear name → feedthrough of ``[y_g, y_g_dot]``.
    names : list of str, length m
        Signal names of :func:`~sim.montecarlo.signals.aircraft_signals`.
    """
    import casadi as ca

    if not model.linear:
        raise InputError(f"frequency-domain RMS needs a linear model, {model.alias!r} is nonlinear")
    nx, nu = len(model.state_names), len(model.input_names)
    p = ca.DM(model.parameter_vector(params))
    x, u = ca.SX.sym("x", nx), ca.SX.sym("u", nu)
    signals = monitored_signals(model)
    z = signal_expressions(model, signals, x, model.dynamics(0.0, x, u, p), p)
    CD = ca.Function("cd", [x, u], [ca.jacobian(z, x), ca.jacobian(z, u)])
    C, Dfull = (np.array(M) for M in CD(np.zeros(nx), np.zeros(nu)))
    lin = model.linearise(params, outputs=())
    A, Bfull = lin.A, lin.B
    B, D = {}, {}
    for g in model.params_class.gear_names():
        cols = [model.input_names.index(f"y_{g}"), model.input_names.index(f"y_{g}_dot")]
        B[g], D[g] = np.asarray(Bfull)[:, cols], Dfull[:, cols]
    return np.asarray(A, float), B, C, D, [s[0] for s in signals]


def track_groups(params, tracks: str) -> list[list[str]]:
    """Gears riding one runway realisation: all gears (``"same"``), or one group per distinct
    lateral position (``"independent"``, models with roll; as :func:`sim.aircraft.runway.gear_runways`).

    Parameters
    ----------
    params : AircraftParams
    tracks : {"same", "independent"}

    Returns
    -------
    list of list of str
        Gear names per track, in gear order.
    """
    cls = type(params)
    gears = list(cls.gear_names())
    if tracks != "independent" or not cls.ROLL:
        return [gears]
    groups: dict = {}
    for g in gears:
        groups.setdefault(round(getattr(params, f"yg_{g}"), 9), []).append(g)
    return list(groups.values())


def aircraft_frequency_domain_rms(model, params, roughness="C", speed: float = 55.0, tracks: str = "same",
                                  points_per_decade: int = 4000) -> dict:
    """Stationary RMS of an aircraft model's monitored signals under delayed per-gear runways.

    Gear g sees the profile under the foremost gear delayed by ``τ_g = (x_front − x_g)/V``, so
    the signals' transfer function from the profile Y(jω) of one track is

        H(jω) = Σ_{g on the track} [C (jωI − A)⁻¹ (B_g,y + jω B_g,ẏ) + D_g,y + jω D_g,ẏ] e^{−jωτ_g},

    and, the tracks being independent realisations (``tracks="independent"``) or one
    (``"same"``), ``σ² = Σ_tracks ∫ |H_track(j2πf)|² G(f) df`` with the band-limited ISO 8608
    PSD ``G(f) = Gd(f/V)/V`` on ``V·0.01 .. V·10`` Hz (the band the random runways are generated
    on), integrated by Simpson's rule in ln f.  The grid has at least 20 points per period
    ``1/τ_max`` of the delay factor at the top of the band.

    Parameters
    ----------
    model : sim.core.model.Model
        A linear aircraft model.
    params : AircraftParams
    roughness : str or float
        ISO 8608 class or Gd(n0) [m³].
    speed : float
        Ground speed [m/s].
    tracks : {"same", "independent"}
    points_per_decade : int
        Minimum integration points per decade.

    Returns
    -------
    dict
        Signal name → RMS [SI].

    Raises
    ------
    UnstableError
        The linearised model is not stable (no stationary response).
    """
    from ..aircraft.runway import gear_delays
    from ..covariance import frequency_response, log_simpson
    from ..errors import UnstableError
    from ..runway import psd as _psd

    A, B, C, D, names = aircraft_output_system(model, params)
    lam = np.linalg.eigvals(A)
    if np.any(lam.real >= 0):
        raise UnstableError(f"stationary response needs a stable A (all Re(λ) < 0 1/s), got eigenvalue "
                            f"{lam[np.argmax(lam.real)]:.6g}")
    V = float(speed)
    delays = gear_delays(params, V)
    gd0 = _psd.roughness_gd_n0(roughness)
    f_lo, f_hi = V * BAND[0], V * BAND[1]
    ppd = max(int(points_per_decade), int(math.ceil(20 * math.log(10) * f_hi * max(delays.values()))))
    f, wts = log_simpson(f_lo, f_hi, ppd)
    wts = wts * _psd.iso8608_psd(f / V, gd0, 2.0, _psd.N0) / V
    var = np.zeros(len(names))
    for group in track_groups(params, tracks):
        for i in range(0, f.size, 20000):
            sl = slice(i, i + 20000)
            w = 2 * np.pi * f[sl]
            H = sum(frequency_response(A, B[g], C, D[g], w) * np.exp(-1j * w * delays[g])[:, None] for g in group)
            var += np.tensordot(wts[sl], np.abs(H) ** 2, axes=(0, 0))
    return {n: float(math.sqrt(max(v, 0.0))) for n, v in zip(names, var)}


def frequency_domain_rms(model, params, roughness="C", speed: float = 55.0, tracks: str | None = None) -> dict:
    """Stationary RMS of the monitored signals from :func:`sim.covariance.transfer_function_rms`.

    Uses the band-limited ISO 8608 PSD on the band the random runways are generated on (docs/theory/runway.md:
    0.01–10 cycle/m), i.e. the method matching the realisations.  Output rows C, D are the
    exact Jacobians of the model's outputs at rest.  Aircraft models go through
    :func:`aircraft_frequency_domain_rms` (per-gear delays, ``tracks``).

    Parameters
    ----------
    model : sim.core.model.Model
        A linear model (``model.linear``).
    params : ParameterGroup
    roughness : str or float
    speed : float
        [m/s].
    tracks : {"same", "independent"}, optional
        Aircraft models only (default ``"same"``).

    Returns
    -------
    dict
        Signal name (``body_acceleration``, ``body_displacement``, ``stroke``, ``tyre_force``,
        ``tyre_deflection``, those the model has; for aircraft the names of
        :func:`~sim.montecarlo.signals.aircraft_signals`) → RMS [SI].
    """
    from ..covariance import transfer_function_rms

    if is_aircraft(model):
        return aircraft_frequency_domain_rms(model, params, roughness, speed, tracks or "same")
    A, B, C, D, names = linear_output_system(model, params)
    res = transfer_function_rms(A, B, C, D, names, speed=speed, roughness=roughness, band=BAND)
    return dict(res.rms)
