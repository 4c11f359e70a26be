"""The result of one simulation: time series, metrics, CSV export and plots."""

from __future__ import annotations

import csv
import io
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..core import comfort
from ..io.atomic import write_text
from ..core import metrics as M
from ..errors import InputError


@dataclass(frozen=True)
class SimulationResult:
    """Time series of one run on a uniform grid.

    Attributes
    ----------
    model : sim.core.model.Model
    params : ParameterGroup
        Parameter values used.
    t : numpy.ndarray, shape (n,)
        Times [s].
    states : dict of str to numpy.ndarray, shape (n,)
        Every state by name (units: ``model.units``).
    outputs : dict of str to numpy.ndarray, shape (n,)
        Every model output by name (``body_acceleration`` [m/s²], ``stroke`` [m], ...).
    inputs : dict of str to numpy.ndarray, shape (n,)
        Every model input by name (runway ``y`` [m], ``y_dot`` [m/s], ...).
    excitation_start : float
        Time the excitation starts [s] (settling time is measured from it).
    about_initial : bool
        If True, displacement metrics are measured from the initial state and modes are those
        of the linearisation there: used for models whose zero state is not a rest point (the
        nonlinear gear, started from its solved static equilibrium).  False for the
        small-motion models, whose metrics are about the equilibrium x = 0 (docs/theory/metrics.md).
    info : dict
        How it was computed: method, steps, tolerances, wall time.
    refiner : sim.numerics.peaks.Refiner, optional
        The way back to the integrator: set for CVODES runs of the nonlinear models (the oleo gear,
        aircraft on oleo gears), whose peak metrics are then located between output points
        (sim/numerics/peaks.py); None for the fixed-step runs, whose peaks are the grid maxima.
    """

    model: object
    params: object
    t: np.ndarray
    states: dict
    outputs: dict
    inputs: dict
    excitation_start: float = 0.0
    info: dict = field(default_factory=dict)
    about_initial: bool = False
    label: str = ""
    refiner: object = field(default=None, repr=False, compare=False)

    def __getitem__(self, name: str) -> np.ndarray:
        """A state, output or input time series by name."""
        for table in (self.states, self.outputs, self.inputs):
            if name in table:
                return table[name]
        raise KeyError(f"no series {name!r}; have {', '.join([*self.states, *self.outputs, *self.inputs])}")

    def metrics(self) -> M.Metrics:
        """The metrics of this run (docs/theory/metrics.md).

        Returns
        -------
        Metrics
        """
        self._require_vertical("metrics")
        body, _ = self._body_and_wheel()
        z1 = self._deviation(self.states["z1"])
        return M.Metrics(
            body_mode_natural_frequency_rad_s=body.natural_frequency if body else None,
            body_mode_damping_ratio=body.damping_ratio if body else None,
            settling_time_s=M.settling_time(self.t, z1, self.excitation_start),
            peak_body_displacement_m=self._peak("z1", deviation=True),
            peak_body_acceleration_m_s2=self._peak("body_acceleration"),
            peak_stroke_m=self._peak("stroke", deviation=True),
            rms_body_acceleration_m_s2=M.rms(self.t, self.outputs["body_acceleration"]),
        )

    def _peak(self, name: str, deviation: bool = False) -> float:
        """max |series| (about the initial value for ``deviation`` when :attr:`about_initial`), refined
        between output points when the run has a :attr:`refiner`."""
        series = self[name]
        offset = float(series[0]) if deviation and self.about_initial else 0.0
        if self.refiner is None:
            return M.peak(series - offset)
        return self.refiner.peak(name, absolute=True, offset=offset).value

    def _deviation(self, series: np.ndarray) -> np.ndarray:
        return series - series[0] if self.about_initial else series

    def _modes(self):
        if not self.about_initial:
            return self.model.modes(self.params)
        x0 = np.array([v[0] for v in self.states.values()])
        u0 = np.array([self.inputs[n][0] for n in self.model.input_names])
        return self.model.modes(self.params, x0, u0)

    def _require_vertical(self, what: str) -> None:
        """Refuse the ride metrics of a run without a body on the gear (a shimmy fork)."""
        if "z1" not in self.states:
            raise InputError(f"{what}() are the ride metrics of a body on its gear (state z1); model "
                             f"{self.model.alias!r} (kind {self.model.kind!r}) has states "
                             f"{', '.join(self.states)}: read them from .states and .outputs")

    def _body_and_wheel(self):
        """(body mode, wheel mode), each None if absent.

        Runs about their initial state of a quarter gear (the nonlinear oleo gear: coordinates z1, z2
        with masses m1, m2) classify the modes by kinetic-energy share
        (:func:`sim.aircraft.modes.classify_modes`): the body mode is the lowest mode whose energy is
        mostly in m1, even when it is overdamped and the only oscillatory pair is the wheel hop (a
        stiff tyre).  Otherwise the lowest and highest oscillatory pairs.
        """
        coords = tuple(getattr(self.model.module, "COORDINATES", ()))
        if self.about_initial and coords == ("z1", "z2") and all(hasattr(self.params, k) for k in ("m1", "m2")):
            from ..aircraft.modes import classify_modes, lowest_mode

            x0 = np.array([v[0] for v in self.states.values()])
            u0 = np.array([self.inputs[n][0] for n in self.model.input_names])
            A = self.model.linearise(self.params, x0, u0, outputs=()).A
            modes = classify_modes(A, coords, (self.params.m1, self.params.m2))
            return lowest_mode(modes, "heave"), lowest_mode(modes, "wheel hop")
        modes = self._modes()
        return (modes[0] if modes else None), (modes[-1] if len(modes) > 1 else None)

    def extra_metrics(self) -> M.ExtraMetrics:
        """Further quantities of docs/theory/metrics.md: damped frequency, wheel mode, tyre deflection, ISO 2631 RMS.

        Returns
        -------
        ExtraMetrics
        """
        self._require_vertical("extra_metrics")
        body, wheel = self._body_and_wheel()
        return M.ExtraMetrics(
            body_mode_damped_frequency_rad_s=body.damped_frequency if body else None,
            wheel_mode_natural_frequency_rad_s=wheel.natural_frequency if wheel else None,
            wheel_mode_damping_ratio=wheel.damping_ratio if wheel else None,
            peak_tyre_deflection_m=self._peak("tyre_deflection", deviation=True),
            rms_weighted_body_acceleration_m_s2=comfort.weighted_rms(self.t, self.outputs["body_acceleration"]),
        )

    def columns(self) -> dict[str, np.ndarray]:
        """All series as ``"name [unit]"`` → array, time first."""
        units = self.model.units
        cols = {"t [s]": self.t}
        for table in (self.inputs, self.states, self.outputs):
            cols.update({f"{k} [{units.get(k, '-')}]": v for k, v in table.items()})
        return cols

    def to_pandas(self):
        """Every series as a pandas table (the optional extra ``landing-gear[pandas]``).

        Returns
        -------
        pandas.DataFrame
            Index ``t`` [s]; one column per input, state and output (the order of :meth:`columns`),
            named as the model names them; ``attrs["units"]`` name → unit (``model.units``, ``-``
            where the model records none).  ``sim.io.frames.with_units(df)`` names the columns
            ``"name [unit]"``, the header of :meth:`to_csv` (docs/guide/interop.md).

        Examples
        --------
        >>> df = simulate("passive").to_pandas()
        >>> df["body_acceleration"].abs().max(), df.attrs["units"]["body_acceleration"]  # doctest: +SKIP
        (2.0864669540220118, 'm/s^2')
        """
        from ..io.frames import series_frame

        return series_frame(self.t, {**self.inputs, **self.states, **self.outputs}, self.model.units)

    def to_csv(self, path) -> Path:
        """Write every series to a CSV file (atomically), one row per output time.

        Parameters
        ----------
        path : path-like
            Target file.

        Returns
        -------
        pathlib.Path
        """
        cols = self.columns()
        data = np.column_stack(list(cols.values()))
        buf = io.StringIO()
        w = csv.writer(buf)
        w.writerow(cols.keys())
        w.writerows([[f"{v:.12g}" for v in row] for row in data])
        return write_text(path, buf.getvalue())

    def plot(self, signals=("body_acceleration", "z1", "stroke"), *, fig=None):
        """Plot selected series against time, one axis each.

        Parameters
        ----------
        signals : sequence of str
            State, output or input names.
        fig : matplotlib.figure.Figure, optional

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        from ..io.plotting import LABELS

        fig = fig or plt.figure(figsize=(8, 2.4 * len(signals)))
        axes = fig.subplots(len(signals), 1, sharex=True, squeeze=False)[:, 0]
        for ax, name in zip(axes, signals):
            ax.plot(self.t, self[name], label=self.label or self.model.alias)
            ax.set_ylabel(LABELS.get(name, f"{name} [{self.model.units.get(name, '-')}]"))
            ax.grid(True, alpha=0.3)
            ax.legend(loc="upper right")
        axes[-1].set_xlabel("time [s]")
        axes[0].set_title(f"{self.model.module.TITLE}: {self.label or 'response'}")
        fig.tight_layout()
        return fig
