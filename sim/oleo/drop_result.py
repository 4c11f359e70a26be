"""The result of a drop test: time series, the landing-impact figures, energy balance, plots."""

from __future__ import annotations

import math

from dataclasses import dataclass, field

import numpy as np

from .energy import EnergyBalance

#: figures that only a completed compression stroke defines (None otherwise, :meth:`DropResult.undefined`)
COMPRESSION_FIGURES = ("max_stroke_m", "strut_efficiency", "compression_strut_work_j", "time_of_max_stroke_s")


class UndefinedFigureWarning(UserWarning):
    """A drop-test figure is undefined for this run (the strut did not compress, or the run ended
    before the maximum stroke): it is reported as None, not as a number."""


@dataclass(frozen=True)
class DropResult:
    """A drop test: time series, the figures of docs/theory/drop-test.md, energy balance, plots.

    Attributes
    ----------
    params : ParameterGroup
        Parameters of the oleo gear.
    sink_speed : float
        v0 [m/s].
    t : numpy.ndarray, shape (n,)
        Times [s].
    states, outputs : dict of str to numpy.ndarray, shape (n,)
        Model states and outputs (``stroke`` [m], ``strut_force`` [N], ``tyre_force`` [N], ...).
    energy : EnergyBalance
    info : dict
        Integration settings and wall time.
    peaks : dict of str to sim.numerics.peaks.Peak
        Peaks located between output points (``strut_force``, ``tyre_force``, ``stroke``,
        ``body_acceleration``, ``wheel_acceleration``; the accelerations by absolute value), and
        ``strut_force_compression``, the peak strut force up to the end of the compression stroke.
    strut_work : numpy.ndarray, shape (n,)
        Absorbed strut energy ∫Fs·ṡ dt [J] from t = 0, the integrator's quadrature.
    drag : sim.oleo.spin_up.DragLoads or None
        The spin-up and spring-back figures of a gear with drag loads (None without).
    """

    params: object
    sink_speed: float
    t: np.ndarray
    states: dict
    outputs: dict
    energy: EnergyBalance
    info: dict = field(default_factory=dict)
    peaks: dict = field(default_factory=dict)
    strut_work: np.ndarray | None = None
    drag: object = None

    def __getitem__(self, name):
        return self.states[name] if name in self.states else self.outputs[name]

    # drop-test figures ------------------------------------------------------------------------
    @property
    def compression_end(self) -> int:
        """Grid index of the largest sampled stroke (the sample nearest the end of the compression stroke)."""
        return int(np.argmax(self.outputs["stroke"]))

    @property
    def peak_strut_force(self) -> float:
        """max Fs [N] over the run, located between output points (sim/numerics/peaks.py)."""
        return self.peaks["strut_force"].value

    @property
    def peak_tyre_force(self) -> float:
        """max Ft [N] over the run, located between output points."""
        return self.peaks["tyre_force"].value

    @property
    def load_factor(self) -> float:
        """Ft_max / (m1 g) [-]."""
        return self.peak_tyre_force / (self.params.m1 * self.params.g)

    @property
    def max_stroke(self) -> float:
        """max s [m] over the run, located between output points.

        The largest stroke the run reached; it is the compression stroke's maximum only when
        :meth:`undefined` is None (the figures report None otherwise).
        """
        return self.peaks["stroke"].value

    @property
    def peak_body_acceleration(self) -> float:
        """max |z1''| [m/s²], located between output points."""
        return self.peaks["body_acceleration"].value

    @property
    def peak_wheel_acceleration(self) -> float:
        """max |z2''| [m/s²], located between output points."""
        return self.peaks["wheel_acceleration"].value

    @property
    def time_of_peak_strut_force_s(self) -> float:
        """Time of :attr:`peak_strut_force` [s]."""
        return self.peaks["strut_force"].time

    @property
    def time_of_peak_tyre_force_s(self) -> float:
        """Time of :attr:`peak_tyre_force` [s]."""
        return self.peaks["tyre_force"].time

    @property
    def time_of_max_stroke_s(self) -> float | None:
        """Time of :attr:`max_stroke` [s] (the end of the compression stroke); None without one (:meth:`undefined`)."""
        if self.undefined():
            return None
        return self.peaks["stroke"].time

    @property
    def time_of_peak_body_acceleration_s(self) -> float:
        """Time of :attr:`peak_body_acceleration` [s]."""
        return self.peaks["body_acceleration"].time

    @property
    def time_of_peak_wheel_acceleration_s(self) -> float:
        """Time of :attr:`peak_wheel_acceleration` [s]."""
        return self.peaks["wheel_acceleration"].time

    @property
    def compressed(self) -> bool:
        """True when the strut compressed: its largest stroke is > 0 m (from the fully extended start)."""
        return self.max_stroke > 0.0

    @property
    def reached_max_stroke(self) -> bool:
        """True when the compression stroke ended within the run (the stroke fell after its largest sample)."""
        s = self.outputs["stroke"]
        return int(np.argmax(s)) < s.size - 1

    def undefined(self) -> str | None:
        """Why the compression-stroke figures (:data:`COMPRESSION_FIGURES`) are undefined, or None.

        They need a compression stroke that happened and ended within the run: a strut that never
        compressed (the gas preload above the load it carried, or a strut locked by its damping)
        has no compression stroke; a run that ends while the stroke still rises has not reached
        its maximum stroke.
        """
        p = self.params
        names = "max stroke, its time, the compression work and the strut efficiency are undefined"
        if not self.compressed:
            preload = p.P0 * p.Aa
            if self.peak_strut_force <= preload * (1 + 1e-6):
                why = (f"the gas preload P0*Aa = {preload:.6g} N exceeds the load it carried (peak strut force "
                       f"{self.peak_strut_force:.6g} N)")
            else:
                why = (f"its force (peak {self.peak_strut_force:.6g} N) exceeded the gas preload P0*Aa = {preload:.6g} N "
                       f"but the orifice damping or friction held it (Ao = {p.Ao:.6g} m^2, mu = {p.mu:.6g})")
            return (f"the strut did not compress (largest stroke {self.max_stroke:.6g} m <= 0): {why}; the {names}")
        if not self.reached_max_stroke:
            return (f"the run ended at t = {self.t[-1]:.6g} s before the maximum stroke was reached (the stroke is "
                    f"still rising, {self.outputs['stroke'][-1]:.6g} m); the {names}: lengthen the run (t_end)")
        return None

    @property
    def compression_strut_work(self) -> float | None:
        """∫Fs ds over the compression stroke [J]: the quadrature ∫Fs·ṡ dt at the time of max stroke.

        None when there is no completed compression stroke (:meth:`undefined`).
        """
        if self.undefined():
            return None
        return float(self.peaks["stroke"].at["quad"])

    @property
    def strut_efficiency(self) -> float | None:
        """η = ∫Fs ds / (Fs_max · s_max reached) over the compression stroke (t = 0 to max stroke).

        The work is the integrator's quadrature at the refined time of max stroke, Fs_max the
        refined peak strut force of the compression stroke and s_max the refined max stroke: no
        figure depends on the output grid.  None when there is no completed compression stroke
        (:meth:`undefined`: a strut that did not compress, a run that ended before max stroke).
        """
        if self.undefined():
            return None
        return self.compression_strut_work / (self.peaks["strut_force_compression"].value * self.max_stroke)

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
        """The drop-test figures (docs/theory/drop-test.md) with units in the key names.

        Undefined figures are None (:data:`COMPRESSION_FIGURES` without a completed compression
        stroke, the lift-off figures while the tyre stays down).
        """
        return {
            "peak_strut_force_n": self.peak_strut_force,
            "peak_tyre_force_n": self.peak_tyre_force,
            "load_factor": self.load_factor,
            "max_stroke_m": None if self.undefined() else self.max_stroke,
            "strut_efficiency": self.strut_efficiency,
            "compression_strut_work_j": self.compression_strut_work,
            "peak_body_acceleration_m_s2": self.peak_body_acceleration,
            "peak_wheel_acceleration_m_s2": self.peak_wheel_acceleration,
            "time_of_peak_strut_force_s": self.time_of_peak_strut_force_s,
            "time_of_peak_tyre_force_s": self.time_of_peak_tyre_force_s,
            "time_of_max_stroke_s": self.time_of_max_stroke_s,
            "time_of_peak_body_acceleration_s": self.time_of_peak_body_acceleration_s,
            "time_of_peak_wheel_acceleration_s": self.time_of_peak_wheel_acceleration_s,
            "energy_balance_residual": self.energy.relative_residual,
            "input_energy_j": self.energy.input_energy,
            "bottomed_out": self.bottomed_out,
            "bottoming_time_s": self.bottoming_time,
            "liftoff_time_s": self.liftoff_time,
            "rebound_speed_m_s": self.rebound_speed,
            "liftoff_internal_energy_j": self.liftoff_internal_energy,
            **self._strut_figures(),
            **(self.drag.figures() if self.drag is not None else {}),
        }

    def _strut_figures(self) -> dict:
        """The two-stage spring's onset stroke and piston travel, an inclined strut's angle and bearing loads."""
        o, out = self.outputs, {}
        if "alpha" in self.params.names():
            out["strut_angle_deg"] = math.degrees(self.params.alpha)
        if "bearing_lower" in o:
            out["peak_bearing_lower_n"] = float(np.max(np.abs(o["bearing_lower"])))
            out["peak_bearing_upper_n"] = float(np.max(np.abs(o["bearing_upper"])))
            out["bearing_friction_work_j"] = float(self.energy.bearing[-1])
        if "piston_travel" in o:
            out["onset_stroke_m"] = float(o["onset_stroke"][0])
            out["max_piston_travel_m"] = float(np.max(o["piston_travel"]))
        return out

    # output -----------------------------------------------------------------------------------
    def _series(self) -> dict:
        """Every time series by name: states, outputs, the energy terms [J] and the absorbed strut energy [J]."""
        e = self.energy
        return {**self.states, **self.outputs,
                **{f"energy_{k}": getattr(e, k) for k in ("kinetic_in", "gravity_work", "lift_work", "gas", "tyre", "stops")},
                "energy_residual": e.residual, **({} if self.strut_work is None else {"strut_work": self.strut_work})}

    def to_csv(self, path):
        """Write every time series and energy term to ``path`` (atomically)."""
        import csv
        import io

        from ..io.atomic import write_text

        cols = {"t": self.t, **self._series()}
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(list(cols))
        w.writerows(np.column_stack(list(cols.values())).tolist())
        return write_text(path, buf.getvalue())

    def to_pandas(self, kind: str = "series"):
        """A pandas table of the drop test (the extra ``landing-gear[pandas]``; docs/guide/interop.md).

        Parameters
        ----------
        kind : {"series", "figures", "energy", "events"}
            ``"series"``: index ``t`` [s], the columns of :meth:`to_csv`; ``"figures"``: :meth:`figures`
            (a gear's drag figures among them), one row each with ``value`` and ``unit``; ``"energy"``:
            ``energy.final()``, the terms at the end of the run; ``"events"``: the Coulomb slip law's
            phase changes of a gear with drag loads (``drag.events``), one row each.

        Returns
        -------
        pandas.DataFrame
            ``attrs["units"]``: name → unit.
        """
        from ..errors import InputError
        from ..io import frames

        kind = frames.check_kind(kind, ("series", "figures", "energy", "events"))
        if kind in ("figures", "energy"):
            return frames.quantity_frame(self.figures()) if kind == "figures" else \
                frames.quantity_frame(self.energy.final(), index="term")
        if kind == "events":
            if self.drag is None:
                raise InputError("events are the phase changes of a gear with drag loads; this drop test has none")
            keys = ("event", "time_s", "kind", "phase_before", "phase_after", "slip_velocity_m_s", "lock_force_n",
                    "tyre_force_n")
            return frames.record_frame([dict(zip(keys, (i, e.time, e.kind, e.before, e.after, e.slip_velocity,
                                                        e.lock_force, e.tyre_force))) for i, e in
                                        enumerate(self.drag.events)], index="event", columns=keys, units={"kind": ""})
        module, cols = self.params.MODULE, self._series()
        units = {n: u for table in (module.STATES, module.OUTPUTS) for n, u, _ in table}
        return frames.series_frame(self.t, cols, {**units, **{k: "J" for k in cols if k not in units}})

    def plot(self, *, fig=None):
        """Force–stroke loop and time histories (stroke, forces, energy) as a matplotlib Figure.

        A gear with drag loads adds a row: the drag loads with the vertical load, and the wheel's rim
        speed against the axle's ground speed.
        """
        import matplotlib.pyplot as plt

        rows = 3 if self.drag is not None else 2
        fig = fig or plt.figure(figsize=(11, 3.5 * rows))
        ax = fig.subplots(rows, 2)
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
        title = f"Drop test, v0 = {self.sink_speed:g} m/s, lambda = {self.params.lam:g}"
        if self.drag is not None:
            self._plot_drag(ax[2, 0], ax[2, 1])
            title += f", forward speed {self.drag.forward_speed:g} m/s"
        for a in ax.flat:
            a.grid(True, alpha=0.3)
            a.legend(fontsize=8)
        fig.suptitle(title)
        fig.tight_layout()
        return fig

    def _plot_drag(self, loads, speeds):
        """Drag and vertical loads, and wheel rim speed against axle ground speed, on two axes."""
        o, d = self.outputs, self.drag
        loads.plot(self.t, o["ground_drag_force"] / 1e3, label="ground drag F_x (aft +)")
        loads.plot(self.t, o["strut_drag_load"] / 1e3, label="strut drag load (aft +)")
        loads.plot(self.t, o["tyre_force"] / 1e3, "--", label="vertical F_z")
        loads.plot([d.spin_up_drag_time], [d.spin_up_drag / 1e3], "v", label="spin-up peak")
        if d.spring_back_drag is not None:
            loads.plot([d.spring_back_time], [-d.spring_back_drag / 1e3], "^", label="spring-back peak")
        loads.set(xlabel="t [s]", ylabel="force [kN]", title="drag and vertical loads")
        speeds.plot(self.t, o["wheel_speed"] * o["rolling_radius"], label="wheel rim speed omega R_e")
        speeds.plot(self.t, d.forward_speed + self.states["x2_dot"], "--", label="axle ground speed V + x'")
        if d.spin_up_time is not None:
            speeds.axvline(d.spin_up_time, color="k", lw=0.8, ls=":", label="spin-up")
        speeds.set(xlabel="t [s]", ylabel="speed [m/s]", title="wheel spin-up")
