"""The result of a Monte Carlo run (:class:`MonteCarloResult`): per-sample table, statistics,
summary, histograms and CSV export."""

from __future__ import annotations

import csv
import io
import math
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..io.atomic import write_text
from . import sampling
from .config import MonteCarloConfig
from .stats import summarise

#: unit suffixes of metric names (longest first) and their text in axis labels
_UNITS = ("rad_s2", "m_s2", "rad", "m", "N")
_UNIT_TEXT = {"m_s2": "m/s²", "rad_s2": "rad/s²"}


def split_metric(name: str) -> tuple:
    """``(kind, signal, unit suffix)`` of a metric name, e.g. ``("rms", "stroke_nose", "m")``.

    Parameters
    ----------
    name : str
        ``<peak|rms>_<signal>_<unit>``.

    Returns
    -------
    tuple of (str or None)
        ``(None, None, None)`` for a name of another form.
    """
    kind, _, rest = name.partition("_")
    for unit in _UNITS:
        if kind in ("peak", "rms") and rest.endswith(f"_{unit}") and len(rest) > len(unit) + 1:
            return kind, rest[:-len(unit) - 1], unit
    return None, None, None


@dataclass(frozen=True)
class MonteCarloResult:
    """Per-sample metrics and their statistics.

    Attributes
    ----------
    config : MonteCarloConfig
    columns : list of str
        Table columns (``sample``, ``runway_seed``, uncertain parameters, metrics).
    table : numpy.ndarray, shape (N, len(columns))
        One row per sample, in index order (floats: the ``runway_seed`` column is rounded to
        53 bits; the exact seed is ``runway_seed(config.seed, i)``, as written by :meth:`to_csv`).
    metric_names : tuple of str
    theory : dict or None
        Frequency-domain stationary RMS values (linear models): output → RMS [SI].
    info : dict
        Backend, chunks computed and reused, wall time.
    out : pathlib.Path or None
    units : dict of str to str
        Unit of each uncertain parameter column (the model's); the metrics' are in their names.
    """

    config: MonteCarloConfig
    columns: list
    table: np.ndarray
    metric_names: tuple
    theory: dict | None = None
    info: dict = field(default_factory=dict)
    out: Path | None = None
    units: dict = field(default_factory=dict)

    def __getitem__(self, name: str) -> np.ndarray:
        """A column of the table by name, shape (N,)."""
        if name not in self.columns:
            raise KeyError(f"no column {name!r}; have {', '.join(self.columns)}")
        return self.table[:, self.columns.index(name)]

    def statistics(self) -> dict:
        """Metric name → :func:`~sim.montecarlo.stats.summarise` dict."""
        return {m: summarise(self[m]) for m in self.metric_names}

    def summary(self) -> dict:
        """Flat JSON summary: ``samples``, ``<metric>_mean``, ``_std``, ``_ci95`` ``[lo, hi]``,
        ``_p05``, ``_p95``, plus the run configuration and the frequency-domain values."""
        out = {"samples": int(self.table.shape[0]), "seed": self.config.seed, "model": self.config.model,
               "runway_class": self.config.roughness, "speed_m_s": self.config.speed,
               "t_end_s": self.config.t_end, "dt_s": self.config.dt, "rms_window_start_s": self.config.t_skip,
               "uncertainty": dict(self.config.uncertainty)}
        if self.config.tracks is not None:
            out["tracks"] = self.config.tracks
        for m, st in self.statistics().items():
            for k in ("mean", "std", "ci95", "p05", "median", "p95", "min", "max"):
                out[f"{m}_{k}"] = st[k]
        if self.theory:
            out["frequency_domain"] = dict(self.theory)
        return out

    def to_pandas(self, kind: str = "samples"):
        """A pandas table of the run (the extra ``landing-gear[pandas]``; docs/guide/interop.md).

        Parameters
        ----------
        kind : {"samples", "summary"}
            ``"samples"``: one row per sample (index ``sample``), the columns of :meth:`to_csv`
            (``runway_seed`` the exact integer seed, the uncertain parameters, the metrics);
            ``"summary"``: one row per metric (index ``metric``), its :meth:`statistics` (``ci95`` as
            ``ci95_low``, ``ci95_high``), its ``unit`` and, for a linear model's RMS metrics, the
            frequency-domain value ``frequency_domain``.

        Returns
        -------
        pandas.DataFrame
            ``attrs["units"]``: name → unit.
        """
        from ..io import frames

        if frames.check_kind(kind, ("samples", "summary")) == "summary":
            rows = []
            for m, st in self.statistics().items():
                lo, hi = st.pop("ci95")
                row = {"metric": m, **st, "ci95_low": lo, "ci95_high": hi, "unit": frames.suffix_unit(m)}
                if self.theory:
                    _, sig, _ = split_metric(m)
                    row["frequency_domain"] = self.theory.get(sig, math.nan) if m.startswith("rms_") else math.nan
                rows.append(row)
            df = frames.record_frame(rows, index="metric", units={"unit": ""})
            df.attrs["units"] = {"metric": "", "unit": "", **{r["metric"]: r["unit"] for r in rows}}
            return df
        pd = frames.pandas()
        data = {c: self.table[:, j] for j, c in enumerate(self.columns)}
        data["sample"] = data["sample"].astype(np.int64)
        data["runway_seed"] = np.array([sampling.runway_seed(self.config.seed, int(i)) for i in data["sample"]], np.int64)
        df = pd.DataFrame(data).set_index("sample")
        df.attrs["units"] = {"sample": "", "runway_seed": "", **{c: self.units.get(c, "-") for c in self.config.uncertainty},
                             **{m: frames.suffix_unit(m) for m in self.metric_names}}
        return df

    def plot_histograms(self, metrics=None, *, bins: int = 30):
        """Histograms of selected metrics (default the RMS ones), with mean and 95 % CI marked.

        Parameters
        ----------
        metrics : sequence of str, optional
        bins : int

        Returns
        -------
        matplotlib.figure.Figure
        """
        import matplotlib.pyplot as plt

        if metrics is None:
            metrics = [m for m in self.metric_names if m.startswith("rms_")]
            if self.config.tracks is not None:  # aircraft: the passenger-comfort accelerations
                metrics = [m for m in metrics if m.endswith(("_acceleration_m_s2", "_acceleration_rad_s2"))]
        metrics = list(metrics)
        ncol = len(metrics) if len(metrics) <= 5 else 4
        nrow = -(-len(metrics) // ncol)
        fig, axes = plt.subplots(nrow, ncol, figsize=(3.6 * ncol, 3.2 * nrow), squeeze=False)
        for ax in axes.ravel()[len(metrics):]:
            ax.set_visible(False)
        stats = self.statistics()
        for ax, m in zip(axes.ravel(), metrics):
            ax.hist(self[m], bins=bins, color="C0", alpha=0.75)
            ax.axvline(stats[m]["mean"], color="k", lw=1.2, label="mean")
            for v in stats[m]["ci95"]:
                ax.axvline(v, color="k", ls=":", lw=1)
            kind, sig, unit = split_metric(m)
            if kind == "rms" and self.theory and sig in self.theory and math.isfinite(self.theory[sig]):
                ax.axvline(self.theory[sig], color="C3", ls="--", lw=1.2, label="frequency domain")
            ax.set_xlabel(f"{kind.upper() if kind == 'rms' else kind} {sig.replace('_', ' ')} "
                          f"[{_UNIT_TEXT.get(unit, unit)}]" if sig else m)
            ax.set_ylabel("samples")
            ax.legend(fontsize=7)
        title = (f"Monte Carlo, {self.config.model}, class {self.config.roughness}, "
                 f"{self.config.speed:g} m/s, N = {self.table.shape[0]}")
        fig.suptitle(title + (f", {self.config.tracks} tracks" if self.config.tracks is not None else ""))
        fig.tight_layout()
        return fig

    def to_csv(self, path) -> Path:
        """Write the sample table (atomically, round-trip exact floats).

        Parameters
        ----------
        path : path-like

        Returns
        -------
        pathlib.Path
        """
        path = Path(path)
        path.parent.mkdir(parents=True, exist_ok=True)
        buf = io.StringIO()
        w = csv.writer(buf, lineterminator="\n")
        w.writerow(self.columns)
        for row in self.table:  # the float table rounds 63-bit seeds: write the exact one of (seed, i)
            w.writerow([int(row[0]), sampling.runway_seed(self.config.seed, int(row[0])),
                        *(repr(float(v)) for v in row[2:])])
        write_text(path, buf.getvalue())
        return path
