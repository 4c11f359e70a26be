"""The result of a fit: estimates with intervals, residual statistics, identifiability, figure, parameter file."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from .records import CHANNELS
from .setup import CONVERGED


def record_keys(records) -> list[str]:
    """A unique key per record: its name, with ``#k`` added to repeated names.

    Parameters
    ----------
    records : sequence of Record

    Returns
    -------
    list of str
    """
    keys, seen = [], {}
    for r in records:
        seen[r.name] = seen.get(r.name, 0) + 1
        keys.append(r.name if seen[r.name] == 1 else f"{r.name}#{seen[r.name]}")
    return keys


@dataclass(frozen=True)
class FitResult:
    """A fit of gear parameters to drop-test records (:func:`sim.identification.identify`).

    Attributes
    ----------
    model : sim.core.model.Model
    names : tuple of str
        Fitted parameters.
    theta : numpy.ndarray, shape (p,)
        Estimates [SI].
    start, bounds : dict
        Starting values and (lo, hi) bounds [SI] per parameter.
    uncertainty : sim.identification.uncertainty.Uncertainty
        Covariance, intervals, correlation, rank and identifiability.
    params : ParameterGroup
        The base gear with the estimates (the records' own conditions, mass and lift, not applied).
    records : tuple of Record
    fitted : tuple of dict
        Per record every channel of the fitted model at the record's times [SI].
    noise : tuple of dict
        Per record the noise level σ [SI] of each recorded channel (the weights W = 1/σ²).
    noise_estimated : bool
        Some σ were estimated from the residuals (the covariance is then scaled by s²).
    status : str
        IPOPT's return status of the last fit.
    iterations : tuple of int
        IPOPT iterations of each fit of the noise-level iteration.
    settings : dict
        RK4 step [s], substeps per ms, solver settings, library cache state, times [s].
    warnings : tuple of str
        Identifiability and bound warnings (also issued as Python warnings).
    advice : tuple of str
        Which channel or test would separate parameters that are not separately identifiable.
    bound_active : tuple of str
        Parameters at a bound (their interval is not valid).
    """

    model: object
    names: tuple
    theta: np.ndarray
    start: dict
    bounds: dict
    uncertainty: object
    params: object
    records: tuple
    fitted: tuple
    noise: tuple
    noise_estimated: bool
    status: str
    iterations: tuple
    settings: dict = field(default_factory=dict)
    warnings: tuple = ()
    advice: tuple = ()
    bound_active: tuple = ()

    @property
    def estimates(self) -> dict:
        """Parameter name → estimate [SI]."""
        return dict(zip(self.names, self.theta.tolist()))

    @property
    def identifiable(self) -> bool:
        """True when the records determine every fitted parameter separately (see ``uncertainty``)."""
        return self.uncertainty.identifiable

    def residuals(self) -> dict:
        """Record key → channel → fitted minus recorded [SI], shape (K,)."""
        return {k: {c: f[c] - y for c, y in r.channels.items()}
                for k, r, f in zip(record_keys(self.records), self.records, self.fitted)}

    def rms_residual(self, normalised: bool = False) -> dict:
        """Record key → channel → RMS residual [channel unit], or divided by the recorded range (max − min)."""
        out = {}
        for (k, res), r in zip(self.residuals().items(), self.records):
            out[k] = {}
            for c, e in res.items():
                rms = float(np.sqrt(np.mean(e ** 2)))
                span = float(np.ptp(r.channels[c]))
                out[k][c] = (rms / span if span > 0 else math.inf) if normalised else rms
        return out

    def table(self) -> list[tuple]:
        """Rows (name, estimate, ± standard error, 95 % interval, unit, description) for a terminal or a page."""
        u, units = self.uncertainty, self.model.units
        info = {r["name"]: r["description"] for r in self.params.info()}
        rows = []
        for n, v in zip(self.names, self.theta):
            se = None if u.std_errors is None else u.std_errors[n]
            ci = None if u.ci95 is None else u.ci95[n]
            rows.append((n, float(v), se, ci, units.get(n, ""), info.get(n, "")))
        return rows

    def to_dict(self) -> dict:
        """The fit as JSON-ready data: estimates, ci95, std_errors, correlation, rms_residual, solver status, ..."""
        u = self.uncertainty
        keys = record_keys(self.records)
        return {
            "model": self.model.name,
            "parameters": list(self.names),
            "units": {n: self.model.units.get(n, "") for n in self.names},
            "estimates": self.estimates,
            "std_errors": u.std_errors,
            "ci95": u.ci95,
            "correlation": None if u.correlation is None else {"names": list(self.names),
                                                                "matrix": u.correlation.tolist()},
            "rms_residual": self.rms_residual(),
            "rms_residual_normalised": self.rms_residual(normalised=True),
            "noise": dict(zip(keys, self.noise)),
            "noise_estimated": self.noise_estimated,
            "residual_variance_factor": u.s2,
            "degrees_of_freedom": u.dof,
            "identifiability": {"identifiable": u.identifiable, "rank": u.rank, "singular_values": u.singular_values.tolist(),
                                "condition_number": u.condition_number, "null_directions": u.null_directions,
                                "correlated_pairs": [list(p) for p in u.weak_pairs]},
            "warnings": list(self.warnings),
            "advice": list(self.advice),
            "bound_active": list(self.bound_active),
            "start": self.start,
            "bounds": {n: list(b) for n, b in self.bounds.items()},
            "solver": {"status": self.status, "success": self.status in CONVERGED,
                       "iterations": list(self.iterations)},
            "records": [r.describe() for r in self.records],
            "settings": self.settings,
        }

    def provenance(self, command: str | None = None) -> dict:
        """Where a parameter file's values come from: the fit, its records, its statistics."""
        u = self.uncertainty
        est = {n: {"value": float(v), "unit": self.model.units.get(n, ""),
                   **({} if u.std_errors is None else {"std_error": u.std_errors[n], "ci95": u.ci95[n]})}
               for n, v in zip(self.names, self.theta)}
        return {"written_by": "landing-gear fit (sim.identify)", **({"command": command} if command else {}),
                "method": "weighted least squares, IPOPT with the Gauss-Newton Hessian J^T W J",
                "step_s": self.settings.get("step_s"), "solver_status": self.status,
                "noise_estimated": self.noise_estimated, "identifiable": u.identifiable,
                "records": [r.name for r in self.records],
                "sink_speeds_m_s": [r.sink_speed for r in self.records],
                "warnings": list(self.warnings), "estimates": est}

    def to_param_file(self, path, command: str | None = None):
        """Write the fitted parameter set as a TOML parameter file (SI units, with the fit's provenance).

        The file holds the estimates and every parameter of the base gear that differs from the
        model's defaults (the records' own test conditions, mass and lift, are not gear
        parameters and are listed in the provenance only).  ``simulate``, ``drop``, ``cases`` and
        ``montecarlo`` read it with ``--param-file FILE``.

        Parameters
        ----------
        path : path-like
        command : str, optional
            The command line that ran the fit, recorded in the provenance.

        Returns
        -------
        pathlib.Path or None
        """
        from ..io.param_file import write_param_file

        default = type(self.params)().as_dict()
        values = {k: v for k, v in self.params.as_dict().items() if v != default[k] and k not in self.names}
        values = {**self.estimates, **values}
        info = {r["name"]: r["description"] for r in self.params.info()}
        return write_param_file(path, self.model.name, values, self.provenance(command), self.model.units, info)

    def plot(self, *, fig=None):
        """Recorded and fitted histories (left) and residuals (right), one row per record and channel.

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        rows = [(k, r, f, c) for k, r, f in zip(record_keys(self.records), self.records, self.fitted) for c in r.channels]
        fig = fig or plt.figure(figsize=(11, 2.6 * len(rows) + 0.6))
        axes = np.atleast_2d(fig.subplots(len(rows), 2, squeeze=False))
        for (key, r, f, c), (a, b) in zip(rows, axes):
            unit = CHANNELS[c][1]
            a.plot(r.t, r.channels[c], ".", ms=2, color="0.55", label="recorded")
            a.plot(r.t, f[c], lw=1.2, label="fitted")
            a.set(xlabel="t [s]", ylabel=f"{c} [{unit}]", title=f"{key} (v0 = {r.sink_speed:g} m/s): {c}")
            a.legend(loc="best", fontsize=8)
            b.plot(r.t, f[c] - r.channels[c], lw=0.8, color="C3", label="fitted − recorded")
            b.axhline(0.0, color="k", lw=0.6)
            b.set(xlabel="t [s]", ylabel=f"residual [{unit}]", title=f"{key}: {c} residual")
            b.legend(loc="best", fontsize=8)
        est = ", ".join(f"{n} = {v:.5g}" for n, v in self.estimates.items())
        fig.suptitle(f"Fit of {self.model.alias} to {len(self.records)} drop test(s): {est}")
        fig.tight_layout()
        return fig
