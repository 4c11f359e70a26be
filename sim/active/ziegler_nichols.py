"""Ziegler–Nichols tuning of the active gear's PID (docs/theory/ziegler-nichols.md, seed Table 3.7).

The ultimate gain Ku is the smallest proportional gain at which a complex pole pair of the
P-only closed loop, linearised at rest (the generated symbolic Jacobian of the closed-loop
model), reaches the imaginary axis; Tu = 2π/ω there.  It is found by scanning Kp on a
logarithmic grid for the first sign change of the largest real part among the oscillatory
eigenvalues, then refining with Brent's method (:func:`sim.numerics.scalar.brent_root`) to 1e-12 relative.
A loop in which no pole pair ever crosses (e.g. body-velocity feedback) raises
:class:`~sim.errors.NoUltimateGainError`.

The result is confirmed by simulating the full nonlinear closed loop (RK4) from a small initial
state in the critical eigenvector: the amplitude ratio over 10 periods is reported at 0.9, 1.0
and 1.1 Ku.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from ..errors import InputError, NoUltimateGainError
from ..core.model import Model, as_model, check_kind
from ..runway import Bump
from ..numerics.scalar import brent_root
from ..core.traits import closed_loop_eigenvalues, feedback_weights

#: seed Table 3.7: controller -> (Kp/Ku, Ti/Tu, Td/Tu); None = no such term
ZN_TABLE = {"P": (0.5, None, None), "PI": (1 / 2.2, 1 / 1.2, None), "PID": (0.6, 0.5, 0.125)}


@dataclass(frozen=True)
class ZieglerNicholsResult:
    """Ultimate gain and period, the ZN gains, and the simulation confirmation.

    Attributes
    ----------
    model : str
        Alias of the closed-loop model.
    actuator : str
        ``"servo"`` or ``"force"`` (from the model description).
    feedback : str
    ultimate_gain : float
        Ku [command unit per measured unit].
    ultimate_period_s : float
        Tu = 2π/ω [s].
    crossing_frequency_rad_s : float
        ω of the pole pair on the imaginary axis [rad/s].
    gains : dict
        ``{"P"|"PI"|"PID": {"kp", "ki", "kd"}}`` per seed Table 3.7 (Ki = Kp/Ti, Kd = Kp Td).
    confirmation : dict
        Gain factor (0.9, 1.0, 1.1) → amplitude ratio over 10 periods (empty if not confirmed).
    """

    model: str
    actuator: str
    feedback: str
    ultimate_gain: float
    ultimate_period_s: float
    crossing_frequency_rad_s: float
    gains: dict
    confirmation: dict = field(default_factory=dict)

    @property
    def kp(self) -> float:
        """PID Kp = 0.6 Ku."""
        return self.gains["PID"]["kp"]

    @property
    def ki(self) -> float:
        """PID Ki = Kp / (Tu/2)."""
        return self.gains["PID"]["ki"]

    @property
    def kd(self) -> float:
        """PID Kd = Kp Tu/8."""
        return self.gains["PID"]["kd"]

    def to_dict(self) -> dict:
        """JSON-ready dict (keys ``ultimate_gain``, ``ultimate_period_s``, ``kp``, ``ki``, ``kd``, ...)."""
        return {"model": self.model, "actuator": self.actuator, "feedback": self.feedback, "ultimate_gain": self.ultimate_gain,
                "ultimate_period_s": self.ultimate_period_s,
                "crossing_frequency_rad_s": self.crossing_frequency_rad_s,
                "kp": self.kp, "ki": self.ki, "kd": self.kd, "gains": self.gains,
                "amplitude_ratio_10_periods": {f"{k:g}Ku": v for k, v in self.confirmation.items()}}


def zn_gains(ku: float, tu: float) -> dict:
    """P, PI and PID gains from Ku and Tu (seed Table 3.7).

    Parameters
    ----------
    ku : float
        Ultimate gain.
    tu : float
        Ultimate period [s].

    Returns
    -------
    dict
        ``{"P": {"kp", "ki", "kd"}, "PI": ..., "PID": ...}``.
    """
    out = {}
    for name, (kp_ku, ti_tu, td_tu) in ZN_TABLE.items():
        kp = kp_ku * ku
        out[name] = {"kp": kp, "ki": kp / (ti_tu * tu) if ti_tu else 0.0, "kd": kp * td_tu * tu if td_tu else 0.0}
    return out


def _oscillatory_abscissa(params) -> tuple[float, complex]:
    lam = closed_loop_eigenvalues(params)
    scale = max(1.0, float(np.abs(lam).max()))
    osc = lam[np.abs(lam.imag) > 1e-7 * scale]
    if osc.size == 0:
        return -math.inf, 0j
    k = int(np.argmax(osc.real))
    return float(osc.real[k]), complex(osc[k])


def model_argument(model, what: str) -> Model:
    """``model`` itself, refused unless it is a :class:`~sim.core.model.Model`.

    Below the entry points (:func:`ziegler_nichols`, :func:`sim.active.optimise.optimise_pid`, ...)
    nothing turns a name into a model again: they resolve it once and pass the Model down.

    Parameters
    ----------
    model : Model
    what : str
        The function that needs it, for the message.

    Returns
    -------
    Model

    Raises
    ------
    InputError
        Not a Model (e.g. a name).
    """
    if not isinstance(model, Model):
        raise InputError(f"{what} takes a sim.Model (the entry points resolve a name once, e.g. "
                         f"sim.core.model.get_model({model!r})), got {type(model).__name__}")
    return model


def pid_model(model: Model) -> Model:
    """``model`` checked to be a quarter gear with a PID block (it resolves no name).

    Parameters
    ----------
    model : Model
        Resolved by the caller (an entry point).

    Returns
    -------
    Model

    Raises
    ------
    InputError
        Not a Model, or a model without a PID controller (the message lists the models that have one).
    """
    return check_kind(model_argument(model, "pid_model"), lambda kind, traits: kind == "quarter" and "pid" in traits,
                      "a quarter gear with a PID controller", "(aircraft: optimise_aircraft_pid)")


def _p_only(model: Model, feedback, params):
    m = model_argument(model, "ultimate_gain / amplitude_ratio")
    return m, m.params(params).replace(**feedback_weights(feedback), Ki=0.0, Kd=0.0, require_stable=0.0)


def ultimate_gain(model="active", feedback: str = "body_displacement", params=None,
                  kp_range=(1e-6, 1e12), n_scan: int = 400) -> tuple[float, float, float]:
    """Ku, Tu and ω of the linearised P-only loop.

    Parameters
    ----------
    model : Model
        A quarter gear with a PID block (``"active"``: servo jack; ``"active_force_pid"``),
        resolved by the caller (:func:`ziegler_nichols` resolves a name once).
    feedback : str
        Measured signal.
    params : ParameterGroup, optional
        Base parameters of ``model`` (gains are replaced; default: the model's defaults).
    kp_range : (float, float)
        Scan interval of Kp [command unit per measured unit].
    n_scan : int
        Logarithmic scan points.

    Returns
    -------
    ku : float
    tu : float
        [s]
    omega : float
        [rad/s]

    Raises
    ------
    NoUltimateGainError
        If no oscillatory pole pair crosses into Re > 0 for Kp in ``kp_range``.
    """
    m, base = _p_only(model, feedback, params)

    def g(kp):
        return _oscillatory_abscissa(base.replace(Kp=float(kp)))[0]

    grid = np.logspace(math.log10(kp_range[0]), math.log10(kp_range[1]), n_scan)
    prev_k, prev_g = grid[0], g(grid[0])
    for k in grid[1:]:
        gk = g(k)
        if prev_g < 0 <= gk:
            ku = brent_root(g, prev_k, k, xtol=1e-14, rtol=1e-13, maxiter=200)
            lam = _oscillatory_abscissa(base.replace(Kp=ku))[1]
            omega = abs(lam.imag)
            return float(ku), 2 * math.pi / omega, omega
        prev_k, prev_g = k, gk
    raise NoUltimateGainError(
        f"the P-only loop of {m.alias!r} with {feedback} feedback has no finite ultimate gain: no "
        f"closed-loop pole pair crosses the imaginary axis for Kp in [{kp_range[0]:g}, {kp_range[1]:g}] "
        f"(largest oscillatory real part at Kp = {kp_range[1]:g}: {prev_g:.4g} 1/s, expected a crossing "
        "to Re >= 0); Ziegler-Nichols tuning does not apply, choose another feedback signal")


def amplitude_ratio(model, feedback: str, kp: float, tu: float, *, params=None, periods: int = 10,
                    amplitude: float = 1e-4, critical_kp: float | None = None) -> float:
    """Amplitude growth over ``periods`` periods of the simulated P-only loop at gain ``kp``.

    The initial state is the real part of the critical eigenvector (of the linearisation at
    ``critical_kp``, default ``kp``), scaled so the body displacement starts at ``amplitude``;
    the amplitude of z1 is its peak over one period, taken after one settling period and
    ``periods`` periods later.

    Parameters
    ----------
    model : Model
        A quarter gear with a PID block.
    feedback : str
    kp : float
        Proportional gain of the run.
    tu : float
        Period [s].
    params : optional
        Base parameters.
    periods : int
        Number of periods between the two amplitude windows.
    amplitude : float
        Initial body displacement [m] (small: the linear regime).
    critical_kp : float, optional
        Gain whose critical eigenvector seeds the run.

    Returns
    -------
    float
        A(periods) / A(0).
    """
    from ..simulation.simulate import simulate

    m, base = _p_only(model, feedback, params)
    lam_params = base.replace(Kp=float(critical_kp if critical_kp is not None else kp))
    lam, vec = np.linalg.eig(m.linearise(lam_params, outputs=()).A)
    k = int(np.argmin(np.abs(lam.real) + 1e6 * (np.abs(lam.imag) < 1e-9)))
    v = vec[:, k] / vec[0, k]           # z1 component 1 (real)
    x0 = amplitude * np.real(v)
    dt = 1e-3 if tu > 0.05 else tu / 100
    n_period = tu / dt
    t_end = dt * math.ceil((periods + 2.2) * n_period)
    far = Bump(start=1e6)
    r = simulate(m, base.replace(Kp=float(kp)), far, t_end=t_end, dt=dt, x0=x0)
    z = np.abs(r.states["z1"])
    t = r.t

    def window(t0):
        sel = (t >= t0) & (t < t0 + tu)
        return float(z[sel].max())

    return window((periods + 1) * tu) / window(tu)


def ziegler_nichols(model="active", feedback: str = "body_displacement", params=None, *,
                    confirm: bool = True, periods: int = 10, **overrides) -> ZieglerNicholsResult:
    """Ziegler–Nichols tuning from the ultimate gain and period of the P-only loop.

    Parameters
    ----------
    model : str or Model
        A quarter gear with a PID block: ``"active"`` (servo-hydraulic jack, command: spool
        travel [m]) or ``"active_force_pid"`` (ideal force actuator, command: force [N]).
    feedback : {"body_displacement", "body_velocity", "stroke", "stroke_velocity"}
    params : ParameterGroup, optional
        Base parameters of ``model`` (default: its defaults).
    confirm : bool
        Simulate at 0.9, 1.0 and 1.1 Ku and record the amplitude ratios over ``periods`` periods.
    periods : int
        Periods of the confirmation window.
    **overrides : float
        Parameter overrides (unknown names raise UnknownParameterError).

    Returns
    -------
    ZieglerNicholsResult

    Raises
    ------
    NoUltimateGainError
        If the P-only loop has no finite Ku (e.g. body-velocity feedback).
    InputError
        A model without a PID block, or an unknown feedback.

    Examples
    --------
    >>> zn = ziegler_nichols("active", confirm=False)
    >>> zn.ultimate_gain > 0
    True
    """
    m = pid_model(as_model(model))
    feedback_weights(feedback)  # validates the name
    params = m.params(params, **overrides)
    ku, tu, omega = ultimate_gain(m, feedback, params)
    conf = {}
    if confirm:
        for f in (0.9, 1.0, 1.1):
            conf[f] = amplitude_ratio(m, feedback, f * ku, tu, params=params, periods=periods,
                                      critical_kp=ku)
    return ZieglerNicholsResult(m.alias, m.module.EXTRA.get("actuator", ""), feedback, ku, tu, omega,
                                zn_gains(ku, tu), conf)
