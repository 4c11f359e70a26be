"""Drop test of the nonlinear gear (SPEC §3.5): landing impact at the limit sink speed.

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
from dataclasses import dataclass, field
from functools import lru_cache

import casadi as ca
import numpy as np

from ..errors import InputError, IntegrationError, check_finite
from ..model import Model
from .params import OleoParams

DISSIPATION_STATES = ("E_orifice", "E_friction", "E_tyre_damping", "E_stop_damping")


@lru_cache(maxsize=1)
def nonlinear_model() -> Model:
    """The (cached) generated nonlinear quarter model ``quarter_nonlinear``."""
    return Model("nonlinear")


def drop_initial_state(params: OleoParams, sink_speed: float) -> np.ndarray:
    """Drop-test initial state x0, shape (8,): preloaded top-out, tyre touching, both masses at −v0.

    Parameters
    ----------
    params : OleoParams
    sink_speed : float
        Sink speed v0 > 0 [m/s].

    Returns
    -------
    numpy.ndarray
        ``[z1, z2, z1_dot, z2_dot, E_orifice, E_friction, E_tyre_damping, E_stop_damping]`` with
        z1 = P0·Aa/kstop, z2 = 0, velocities −v0, energies 0.
    """
    v0 = _sink_speed(sink_speed)
    s0 = -params.P0 * params.Aa / params.kstop
    return np.array([-s0, 0.0, -v0, -v0, 0.0, 0.0, 0.0, 0.0])


def _sink_speed(v) -> float:
    v = check_finite("sink_speed", v, "m/s")
    if not v > 0:
        raise InputError(f"sink_speed must be > 0 m/s (descending), got {v!r}")
    return v


def gas_energy(params: OleoParams, s) -> np.ndarray:
    """Polytropic gas energy ∫₀ˢ Fair ds [J] at strokes ``s`` [m] (negative for s < 0).

    Parameters
    ----------
    params : OleoParams
    s : array_like
        Strokes [m].

    Returns
    -------
    numpy.ndarray
        Stored gas energy [J], same shape as ``s``.
    """
    s = np.asarray(s, float)
    P0, V0, Aa, n = params.P0, params.V0, params.Aa, params.n
    V = V0 - Aa * s
    if abs(n - 1.0) < 1e-12:
        return P0 * V0 * np.log(V0 / V)
    return P0 * V0 ** n * (V ** (1 - n) - V0 ** (1 - n)) / (n - 1)


@dataclass(frozen=True)
class EnergyBalance:
    """Energy terms of a drop test [J] at every output time (arrays, shape (n,)).

    Attributes
    ----------
    kinetic_in, gravity_work, lift_work : numpy.ndarray
        Energy put in: kinetic energy released, work of gravity, work of the wing lift.
    orifice, friction, tyre_damping, stop_damping : numpy.ndarray
        Energy dissipated.
    gas, tyre, stops : numpy.ndarray
        Energy stored (change from the initial state).
    input_energy : float
        ½(m1+m2)v0² + max_t(gravity_work + lift_work) [J]: the normaliser of the residual.
    """

    kinetic_in: np.ndarray
    gravity_work: np.ndarray
    lift_work: np.ndarray
    orifice: np.ndarray
    friction: np.ndarray
    tyre_damping: np.ndarray
    stop_damping: np.ndarray
    gas: np.ndarray
    tyre: np.ndarray
    stops: np.ndarray
    input_energy: float

    @property
    def energy_in(self) -> np.ndarray:
        """Kinetic + potential energy put in (lift work included) [J]."""
        return self.kinetic_in + self.gravity_work + self.lift_work

    @property
    def dissipated(self) -> np.ndarray:
        """Total dissipated energy [J]."""
        return self.orifice + self.friction + self.tyre_damping + self.stop_damping

    @property
    def stored(self) -> np.ndarray:
        """Total stored energy [J]."""
        return self.gas + self.tyre + self.stops

    @property
    def residual(self) -> np.ndarray:
        """energy_in − dissipated − stored [J] (0 for an exact solution)."""
        return self.energy_in - self.dissipated - self.stored

    @property
    def relative_residual(self) -> float:
        """max_t |residual| / input_energy [-]."""
        return float(np.max(np.abs(self.residual)) / self.input_energy)

    def final(self) -> dict[str, float]:
        """Every term at the end of the run [J], plus the relative residual."""
        keys = ("kinetic_in", "gravity_work", "lift_work", "orifice", "friction", "tyre_damping",
                "stop_damping", "gas", "tyre", "stops")
        out = {f"{k}_j": float(getattr(self, k)[-1]) for k in keys}
        out.update(input_energy_j=self.input_energy, residual_j=float(self.residual[-1]),
                   relative_residual=self.relative_residual)
        return out


@dataclass(frozen=True)
class DropResult:
    """A drop test: time series, SPEC §3.5 figures, energy balance, plots.

    Attributes
    ----------
    params : OleoParams
    sink_speed : float
        v0 [m/s].
    t : numpy.ndarray, shape (n,)
        Times [s].
    states, outputs : dict of str to numpy.ndarray, shape (n,)
        Model states and outputs (``stroke`` [m], ``strut_force`` [N], ``tyre_force`` [N], ...).
    energy : EnergyBalance
    info : dict
        Integration settings and wall time.
    """

    params: OleoParams
    sink_speed: float
    t: np.ndarray
    states: dict
    outputs: dict
    energy: EnergyBalance
    info: dict = field(default_factory=dict)

    def __getitem__(self, name):
        return self.states[name] if name in self.states else self.outputs[name]

    # SPEC §3.5 figures ------------------------------------------------------------------------
    @property
    def compression_end(self) -> int:
        """Grid index of the maximum stroke (end of the compression stroke)."""
        return int(np.argmax(self.outputs["stroke"]))

    @property
    def peak_strut_force(self) -> float:
        """max Fs [N] over the run."""
        return float(np.max(self.outputs["strut_force"]))

    @property
    def peak_tyre_force(self) -> float:
        """max Ft [N] over the run."""
        return float(np.max(self.outputs["tyre_force"]))

    @property
    def load_factor(self) -> float:
        """Ft_max / (m1 g) [-]."""
        return self.peak_tyre_force / (self.params.m1 * self.params.g)

    @property
    def max_stroke(self) -> float:
        """max s [m]."""
        return float(np.max(self.outputs["stroke"]))

    @property
    def strut_efficiency(self) -> float:
        """η = ∫Fs ds / (Fs_max · s_max reached) over the compression stroke (t = 0 to max stroke)."""
        k = self.compression_end + 1
        s, F = self.outputs["stroke"][:k], self.outputs["strut_force"][:k]
        work = float(np.sum(0.5 * (F[1:] + F[:-1]) * np.diff(s)))
        return work / (float(np.max(F)) * float(s[-1]))

    @property
    def bottomed_out(self) -> bool:
        """True when the stroke exceeded s_max (the bottoming stop was hit)."""
        return self.max_stroke > self.params.s_max

    @property
    def bottoming_time(self) -> float | None:
        """First time the stroke exceeds s_max [s], or None."""
        over = np.flatnonzero(self.outputs["stroke"] > self.params.s_max)
        return float(self.t[over[0]]) if over.size else None

    def _liftoff(self) -> tuple[int, float] | None:
        """(k, f): the tyre deflection crosses zero between samples k and k+1 at fraction f, or None."""
        d = self.outputs["tyre_deflection"]
        k = np.flatnonzero((d[:-1] > 0) & (d[1:] <= 0))
        if not k.size:
            return None
        k = int(k[0])
        return k, float(d[k] / (d[k] - d[k + 1]))

    def _at_liftoff(self, series: np.ndarray) -> float | None:
        lo = self._liftoff()
        if lo is None:
            return None
        k, f = lo
        return float(series[k] + f * (series[k + 1] - series[k]))

    @property
    def liftoff_time(self) -> float | None:
        """First time after touchdown the tyre leaves the runway [s] (zero crossing of the tyre
        deflection, interpolated linearly between output samples), or None."""
        return self._at_liftoff(self.t)

    @property
    def cg_velocity(self) -> np.ndarray:
        """Centre-of-mass velocity (m1 z1' + m2 z2')/(m1 + m2) [m/s], shape (n,), up positive."""
        m1, m2 = self.params.m1, self.params.m2
        return (m1 * self.states["z1_dot"] + m2 * self.states["z2_dot"]) / (m1 + m2)

    @property
    def rebound_speed(self) -> float | None:
        """Upward centre-of-mass speed at the first lift-off [m/s] (interpolated to the zero crossing
        of the tyre deflection), or None if the tyre stays down."""
        return self._at_liftoff(self.cg_velocity)

    @property
    def internal_energy(self) -> np.ndarray:
        """Energy of the strut's internal (relative) motion [J], shape (n,), relative to t = 0.

        ½ μ (z2' − z1')² with the reduced mass μ = m1 m2/(m1 + m2), plus the gas and end-stop
        energies.  The kinetic energy of the two masses is ½(m1 + m2) v_cg² + ½ μ (z2' − z1')², so
        whatever this holds at lift-off is not in the rebound (centre-of-mass) motion.
        """
        pr = self.params
        mu = pr.m1 * pr.m2 / (pr.m1 + pr.m2)
        v_rel = self.states["z2_dot"] - self.states["z1_dot"]
        ke = 0.5 * mu * v_rel ** 2
        return ke - ke[0] + self.energy.gas + self.energy.stops

    @property
    def liftoff_internal_energy(self) -> float | None:
        """:attr:`internal_energy` at the first lift-off [J], or None."""
        return self._at_liftoff(self.internal_energy)

    def figures(self) -> dict[str, float | bool | None]:
        """The SPEC §3.5 drop-test figures with units in the key names."""
        return {
            "peak_strut_force_n": self.peak_strut_force,
            "peak_tyre_force_n": self.peak_tyre_force,
            "load_factor": self.load_factor,
            "max_stroke_m": self.max_stroke,
            "strut_efficiency": self.strut_efficiency,
            "energy_balance_residual": self.energy.relative_residual,
            "input_energy_j": self.energy.input_energy,
            "bottomed_out": self.bottomed_out,
            "bottoming_time_s": self.bottoming_time,
            "liftoff_time_s": self.liftoff_time,
            "rebound_speed_m_s": self.rebound_speed,
            "liftoff_internal_energy_j": self.liftoff_internal_energy,
        }

    # output -----------------------------------------------------------------------------------
    def to_csv(self, path):
        """Write every time series and energy term to ``path`` (atomically)."""
        import csv
        import io

        from ..atomic import write_text

        cols = {"t": self.t, **self.states, **self.outputs,
                **{f"energy_{k}": getattr(self.energy, k) for k in
                   ("kinetic_in", "gravity_work", "lift_work", "gas", "tyre", "stops")},
                "energy_residual": self.energy.residual}
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(list(cols))
        w.writerows(np.column_stack(list(cols.values())).tolist())
        return write_text(path, buf.getvalue())

    def plot(self, *, fig=None):
        """Force–stroke loop and time histories (stroke, forces, energy) as a matplotlib Figure."""
        import matplotlib

        matplotlib.use("Agg", force=False)
        import matplotlib.pyplot as plt

        fig = fig or plt.figure(figsize=(11, 7))
        ax = fig.subplots(2, 2)
        s, o = self.outputs["stroke"], self.outputs
        ax[0, 0].plot(s * 1e3, o["strut_force"] / 1e3, label="strut Fs")
        ax[0, 0].plot(s * 1e3, o["air_spring_force"] / 1e3, "--", label="air spring")
        ax[0, 0].axvline(self.params.s_max * 1e3, color="k", lw=0.8, ls=":", label="s_max")
        ax[0, 0].set(xlabel="stroke s [mm]", ylabel="force [kN]", title="force-stroke")
        ax[0, 1].plot(self.t, o["strut_force"] / 1e3, label="strut Fs")
        ax[0, 1].plot(self.t, o["tyre_force"] / 1e3, label="tyre Ft")
        ax[0, 1].set(xlabel="t [s]", ylabel="force [kN]", title="forces")
        ax[1, 0].plot(self.t, s * 1e3, label="stroke")
        ax[1, 0].plot(self.t, o["tyre_deflection"] * 1e3, label="tyre deflection")
        ax[1, 0].set(xlabel="t [s]", ylabel="[mm]", title="stroke and tyre deflection")
        e = self.energy
        ax[1, 1].plot(self.t, e.energy_in / 1e3, label="input")
        ax[1, 1].plot(self.t, e.dissipated / 1e3, label="dissipated")
        ax[1, 1].plot(self.t, e.stored / 1e3, label="stored")
        ax[1, 1].plot(self.t, e.residual / 1e3, label="residual")
        ax[1, 1].set(xlabel="t [s]", ylabel="energy [kJ]", title="energy balance")
        for a in ax.flat:
            a.grid(True, alpha=0.3)
            a.legend(fontsize=8)
        fig.suptitle(f"Drop test, v0 = {self.sink_speed:g} m/s, lambda = {self.params.lam:g}")
        fig.tight_layout()
        return fig


@lru_cache(maxsize=16)
def _integrator(n_steps: int, dt: float, rtol: float, atol: float, max_step: float):
    m = nonlinear_model()
    x = ca.SX.sym("x", len(m.state_names))
    p = ca.SX.sym("p", len(m.parameter_names))
    ode = m.dynamics(0.0, x, ca.DM.zeros(len(m.input_names)), p)[0]
    grid = dt * np.arange(1, n_steps + 1)
    opts = {"reltol": rtol, "abstol": atol, "max_step_size": max_step, "max_num_steps": 10 ** 7}
    return ca.integrator("drop_cvodes", "cvodes", {"x": x, "p": p, "ode": ode}, 0.0, grid, opts)


def evaluate_outputs(X: np.ndarray, p: np.ndarray) -> dict[str, np.ndarray]:
    """Model outputs along a flat-runway trajectory ``X`` (nx, n) for parameters ``p``.

    Parameters
    ----------
    X : numpy.ndarray, shape (nx, n)
        States along the run.
    p : numpy.ndarray, shape (np,)
        Parameters in the model's order.

    Returns
    -------
    dict of str to numpy.ndarray, shape (n,)
    """
    m = nonlinear_model()
    n = X.shape[1]
    outs = m.dynamics.map(n)(0.0, X, ca.DM.zeros(len(m.input_names), n), ca.repmat(ca.DM(p), 1, n))
    return {name: np.array(v).ravel() for name, v in zip(m.output_names, outs[1:])}


def energy_balance(params: OleoParams, sink_speed: float, X: np.ndarray, outputs: dict) -> EnergyBalance:
    """The :class:`EnergyBalance` of a drop trajectory ``X`` (states × times).

    Parameters
    ----------
    params : OleoParams
    sink_speed : float
        Initial descent speed [m/s].
    X : numpy.ndarray, shape (nx, n)
        States along the run.
    outputs : dict
        Model outputs along the run (:func:`evaluate_outputs`).

    Returns
    -------
    EnergyBalance
    """
    pr = params
    z1, z2, v1, v2 = X[0], X[1], X[2], X[3]
    ke = 0.5 * pr.m1 * v1 ** 2 + 0.5 * pr.m2 * v2 ** 2
    grav = pr.m1 * pr.g * (z1[0] - z1) + pr.m2 * pr.g * (z2[0] - z2)
    lift = -pr.lam * pr.m1 * pr.g * (z1[0] - z1)
    s = z2 - z1
    d = outputs["tyre_deflection"]
    tyre = np.where(d > 0, 0.5 * pr.k2 * d ** 2, 0.0)
    over = np.where(s < 0, s, np.where(s > pr.s_max, s - pr.s_max, 0.0))
    stops = 0.5 * pr.kstop * over ** 2
    gas = gas_energy(pr, s)
    names = nonlinear_model().state_names
    diss = {k: X[names.index(k)] for k in DISSIPATION_STATES}
    e_in = 0.5 * (pr.m1 + pr.m2) * sink_speed ** 2 + float(np.max(grav + lift))
    return EnergyBalance(ke[0] - ke, grav, lift, diss["E_orifice"], diss["E_friction"], diss["E_tyre_damping"],
                         diss["E_stop_damping"], gas - gas[0], tyre - tyre[0], stops - stops[0], e_in)


def drop_test(params: OleoParams | None = None, *, sink_speed: float = 3.05, lift_ratio: float | None = None,
              t_end: float = 1.5, dt: float = 1e-3, rtol: float = 1e-8, atol: float = 1e-10,
              max_step: float = 5e-4, **overrides) -> DropResult:
    """Drop test of the nonlinear gear (SPEC §3.5).

    Parameters
    ----------
    params : OleoParams, optional
        Gear parameters (default SPEC §3.5).
    sink_speed : float
        Sink speed v0 > 0 [m/s], default 3.05 (10 ft/s limit sink speed).
    lift_ratio : float, optional
        Wing lift λ [-] (default ``params.lam`` = 1.0: lift = weight).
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
        completed and reported as such.

    Raises
    ------
    InputError
        sink_speed ≤ 0, bad grid.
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
    m = nonlinear_model()
    prm = m.params(params, **overrides)
    if lift_ratio is not None:
        prm = prm.replace(lam=lift_ratio)
    for name, v in (("t_end", t_end), ("dt", dt)):
        if isinstance(v, bool) or not isinstance(v, (int, float)) or not (0 < v < math.inf):
            raise InputError(f"{name} must be > 0 s and finite, got {v!r}")
    n = round(t_end / dt)
    if n < 2 or abs(n * dt - t_end) > 1e-9 * t_end:
        raise InputError(f"t_end must be a whole number (>= 2) of output steps dt, got {t_end!r} / {dt!r}")
    p = m.parameter_vector(prm)
    x0 = drop_initial_state(prm, v0)
    import time

    t0 = time.perf_counter()
    try:
        X = np.array(_integrator(n, float(dt), rtol, atol, max_step)(x0=x0, p=p)["xf"])
    except RuntimeError as exc:
        raise IntegrationError(f"CVODES drop-test integration failed: {exc}") from exc
    X = np.hstack([x0[:, None], X])
    if not np.all(np.isfinite(X)):
        k = int(np.argmax(~np.all(np.isfinite(X), axis=0)))
        raise IntegrationError(f"drop test produced non-finite states at t = {k * dt:.6g} s")
    outputs = evaluate_outputs(X, p)
    energy = energy_balance(prm, v0, X, outputs)
    return DropResult(prm, v0, dt * np.arange(n + 1), dict(zip(m.state_names, X)), outputs, energy,
                      {"method": "cvodes", "rtol": rtol, "atol": atol, "max_step": max_step, "dt": dt,
                       "wall_time_s": time.perf_counter() - t0})
