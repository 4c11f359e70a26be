"""`monte_carlo()`: N random runways × parameter uncertainty, chunked, resumable, local or Dask.

Work is split into chunks of consecutive sample indices.  Sample ``i`` depends only on
``(seed, i)`` (runway phases and parameter draws, :mod:`sim.montecarlo.sampling`) and the
numerics are one fixed CasADi Function (:class:`~sim.montecarlo.batch.BatchSimulator`), so a
chunk's rows are the same whichever process, thread count or backend computes them.

Output folder layout (with ``out``)::

    out/montecarlo.json   run configuration + numerics digest (written first)
    out/chunks/chunk_000000.csv ...  one per chunk, each written atomically (temp + os.replace)
    out/samples.csv       every sample exactly once, in index order (written last, atomically)
    out/summary.json      summary statistics (mean, std, 95 % CI, percentiles)

A rerun with the same configuration and ``out`` skips the chunks already on disk (after
checking them) and computes only the missing ones; the final ``samples.csv`` is byte-identical
to an uninterrupted run (floats are written with ``repr``, i.e. round-trip exact).  A different
configuration in an existing folder is refused.

Aircraft models (SPEC §3.6: ``pitch``, ``full``, ``pitch_active``) have a tyre per gear.  Sample
i's runway ``RandomRunway(seed=runway_seed(seed, i))`` is the profile under the foremost gear;
gear g meets it ``(x_front − x_g)/V`` later (:func:`sim.aircraft.runway.gear_runways`, exactly as
for :func:`sim.simulate`, with the gear positions of the sample's parameters).  With
``tracks="independent"`` (models with roll) every distinct lateral gear position k = 0, 1, ...
(in gear order) gets its own realisation with seed ``runway_seed(seed, i) + k``: for the full
aircraft the nose gear on the centreline rides seed + 0, the left mains seed + 1, the right
mains seed + 2 (the ``runway_seed`` column holds the base seed).  ``tracks="same"`` (default)
gives every gear the same (delayed) profile.  The track choice is part of the run
configuration (and so of ``montecarlo.json``); quarter-model runs record no ``tracks`` entry.
"""

from __future__ import annotations

import csv
import io
import json
import math
import os
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from ..atomic import write_text
from ..errors import InputError
from ..runway import RandomRunway
from ..runway.psd import BAND, roughness_gd_n0
from . import sampling
from ..simulate import grid_steps
from .batch import BatchSimulator, choose_substeps
from .signals import SIGNALS, check_batchable, ground_inputs, is_aircraft, monitored_signals, signal_expressions
from .stats import summarise

DEFAULT_CHUNK = 64
FORMAT = 1


@dataclass(frozen=True)
class MonteCarloConfig:
    """Everything that determines a Monte Carlo run's numbers (saved in ``montecarlo.json``).

    Attributes
    ----------
    model : str
        Generated model name.
    samples : int
        N, > 0.
    seed : int
        Run seed, >= 0.
    roughness : str or float
        ISO 8608 class letter or Gd(n0) [m³].
    speed : float
        Ground speed [m/s], > 0.
    t_end, dt : float
        Run length and output interval [s].
    t_skip : float
        Start of the RMS window [s].
    substeps : int
        RK4 steps per output interval.
    chunk_size : int
        Samples per chunk.
    overrides : dict
        Nominal parameter overrides [SI].
    uncertainty : dict
        Parameter name → ``"kind:spread"`` label.
    constants : dict
        Constant non-runway inputs.
    tracks : {"same", "independent"} or None
        Aircraft models: left/right runway tracks (see the module docstring); None for
        single-tyre models (and then not written to the configuration).
    """

    model: str
    samples: int
    seed: int
    roughness: object
    speed: float
    t_end: float
    dt: float
    t_skip: float
    substeps: int
    chunk_size: int
    overrides: dict = field(default_factory=dict)
    uncertainty: dict = field(default_factory=dict)
    constants: dict = field(default_factory=dict)
    tracks: str | None = None

    def to_dict(self) -> dict:
        """JSON-ready dict (no ``tracks`` entry for single-tyre models)."""
        return {"format": FORMAT, **{k: getattr(self, k) for k in self.__dataclass_fields__
                                     if not (k == "tracks" and self.tracks is None)}}

    def chunks(self) -> list[tuple[int, int, int]]:
        """``(chunk index, first sample, stop)`` of every chunk."""
        return [(c, s, min(s + self.chunk_size, self.samples))
                for c, s in enumerate(range(0, self.samples, self.chunk_size))]

    def runway(self, i: int) -> RandomRunway:
        """The random runway of sample ``i`` (seeded from ``(seed, i)``)."""
        return RandomRunway(self.roughness, self.speed, duration=self.t_end, seed=sampling.runway_seed(self.seed, i),
                            n_min=BAND[0], n_max=BAND[1])

    def sample_runway(self, i: int, params=None):
        """The runway argument of sample ``i``: :meth:`runway` for a single-tyre model, or for an
        aircraft model (``tracks`` set) the per-gear profiles of
        :func:`sim.aircraft.runway.gear_runways` (delays from ``params``' gear positions).

        Parameters
        ----------
        i : int
            Sample index.
        params : AircraftParams, optional
            The sample's parameters (needed when ``tracks`` is set).

        Returns
        -------
        RandomRunway or GearRunways
        """
        if self.tracks is None:
            return self.runway(i)
        from ..aircraft.runway import gear_runways

        return gear_runways(params, self.runway(i), speed=self.speed, tracks=self.tracks)


# ---------------------------------------------------------------------------------- chunks
def chunk_columns(config: MonteCarloConfig, metric_names) -> list[str]:
    """Column names of the sample table: index, runway seed, uncertain parameters, metrics.

    Parameters
    ----------
    config : MonteCarloConfig
    metric_names : sequence of str

    Returns
    -------
    list of str
    """
    return ["sample", "runway_seed", *config.uncertainty, *metric_names]


def evaluate_chunk(spec: dict, config: dict, start: int, stop: int, P, n_threads: int = 1) -> np.ndarray:
    """Metrics of samples ``start .. stop-1`` (top-level: runs in Dask workers too).

    Parameters
    ----------
    spec : dict
        :meth:`BatchSimulator.spec` (the serialized CasADi Function and grid).
    config : dict
        :meth:`MonteCarloConfig.to_dict`.
    start, stop : int
        Sample range.
    P : array_like, shape (stop-start, np)
        Parameter vectors [SI].
    n_threads : int
        Threads in this process.

    Returns
    -------
    numpy.ndarray, shape (stop-start, m)
    """
    from ..errors import IntegrationError

    sim = simulator_from_spec(spec)
    cfg = MonteCarloConfig(**{k: v for k, v in config.items() if k != "format"})
    if cfg.tracks is None:
        runways = [cfg.runway(i) for i in range(start, stop)]
    else:  # aircraft: the gear delays follow each sample's (possibly uncertain) gear positions
        names = sim.model.parameter_names
        runways = [cfg.sample_runway(i, sim.model.params(None, **dict(zip(names, map(float, P[i - start])))))
                   for i in range(start, stop)]
    x0 = None if sim.kind == "cvodes" else np.zeros(len(sim.model.state_names))  # cvodes: static equilibrium
    out = sim.evaluate_runways(x0, P, runways, n_threads)
    bad = ~np.all(np.isfinite(out), axis=1)
    if bad.any():
        i = start + int(np.argmax(bad))
        raise IntegrationError(f"sample {i} (runway seed {sampling.runway_seed(cfg.seed, i)}) produced non-finite "
                               f"metrics; parameters {dict(zip(sim.model.parameter_names, P[i - start]))}")
    return out


def simulator_from_spec(spec: dict):
    """:class:`BatchSimulator` or :class:`~sim.montecarlo.cvodes_batch.CvodesBatchSimulator` from its spec.

    Parameters
    ----------
    spec : dict
        As returned by the simulator's ``spec()``.

    Returns
    -------
    BatchSimulator or CvodesBatchSimulator
    """
    if spec.get("kind") == "cvodes":
        from .cvodes_batch import CvodesBatchSimulator

        return CvodesBatchSimulator.from_spec(spec)
    return BatchSimulator.from_spec(spec)


def _build_simulator(m, cfg: "MonteCarloConfig", n_steps: int):
    """The simulator of a run: fixed-step RK4 batch, or per-sample CVODES for stiff models."""
    if m.default_integrator == "cvodes":
        from .cvodes_batch import CvodesBatchSimulator

        rw = cfg.runway(0)
        return CvodesBatchSimulator(m, n_steps, cfg.dt, cfg.t_skip, cfg.speed, rw.grid_spacing,
                                    rw.realisation_length, cfg.constants)
    return BatchSimulator(m, n_steps, cfg.dt, cfg.substeps, cfg.t_skip, cfg.constants)


def _format_rows(config, start, stop, P, metrics, param_idx) -> str:
    buf = io.StringIO()
    w = csv.writer(buf, lineterminator="\n")
    for r, i in enumerate(range(start, stop)):
        w.writerow([i, sampling.runway_seed(config.seed, i), *(repr(float(P[r, j])) for j in param_idx),
                    *(repr(float(v)) for v in metrics[r])])
    return buf.getvalue()


def _read_chunk(path: Path, header: str, start: int, stop: int) -> str | None:
    """The chunk's data lines if the file is complete and consistent, else None."""
    try:
        text = path.read_text()
    except OSError:
        return None
    lines = text.splitlines()
    if not lines or lines[0] != header or len(lines) != 1 + stop - start:
        return None
    try:
        if [int(line.split(",", 1)[0]) for line in lines[1:]] != list(range(start, stop)):
            return None
    except ValueError:
        return None
    return "\n".join(lines[1:]) + "\n"


# ---------------------------------------------------------------------------------- result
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
    """

    config: MonteCarloConfig
    columns: list
    table: np.ndarray
    metric_names: tuple
    theory: dict | None = None
    info: dict = field(default_factory=dict)
    out: Path | None = None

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


# ---------------------------------------------------------------------------------- theory
def linear_output_system(model, params):
    """State space of a linear model from its runway input to the monitored signals.

    Parameters
    ----------
    model : sim.model.Model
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
    import casadi as ca

    if not model.linear:
        raise InputError(f"frequency-domain RMS needs a linear model, {model.alias!r} is nonlinear")
    nx, nu = len(model.state_names), len(model.input_names)
    p = model.parameter_vector(params)
    x, u = ca.SX.sym("x", nx), ca.SX.sym("u", nu)
    outs = model.dynamics(0.0, x, u, p)
    rows, names = [], []
    for name, kind, src, _ in SIGNALS:
        if kind == "state" and src in model.state_names:
            rows.append(x[model.state_names.index(src)])
        elif kind == "output" and src in model.output_names:
            rows.append(outs[1 + model.output_names.index(src)])
        else:
            continue
        names.append(name)
    z = ca.vertcat(*rows)
    CD = ca.Function("cd", [x, u], [ca.jacobian(z, x), ca.jacobian(z, u)])
    C, D = (np.array(M) for M in CD(np.zeros(nx), np.zeros(nu)))
    A, B = model.linearise(params)
    g = [n for n in model.input_names if f"{n}_dot" in model.input_names][0]
    cols = [model.input_names.index(g), model.input_names.index(f"{g}_dot")]
    return A, B[:, cols], C, D[:, cols], names


def aircraft_output_system(model, params):
    """State space of a linear aircraft model from each gear's runway input to the monitored signals.

    Parameters
    ----------
    model : sim.model.Model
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
    A, Bfull = model.linearise(params)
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
    model : sim.model.Model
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

    Uses the band-limited ISO 8608 PSD on the band the random runways are generated on (SPEC
    §4: 0.01–10 cycle/m), i.e. the method matching the realisations.  Output rows C, D are the
    exact Jacobians of the model's outputs at rest.  Aircraft models go through
    :func:`aircraft_frequency_domain_rms` (per-gear delays, ``tracks``).

    Parameters
    ----------
    model : sim.model.Model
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


# ---------------------------------------------------------------------------------- main
def _check_count(name, v, unit="") -> int:
    if isinstance(v, bool) or not isinstance(v, (int, np.integer)) or v <= 0:
        raise InputError(f"{name} must be an integer > 0{unit}, got {v!r}")
    return int(v)


def _check_tracks(m, tracks) -> str | None:
    """The run's ``tracks``: None for single-tyre models, ``"same"``/``"independent"`` for aircraft."""
    if tracks is not None and tracks not in ("same", "independent"):
        raise InputError(f"tracks must be 'same' or 'independent', got {tracks!r}")
    if not is_aircraft(m) or len(ground_inputs(m)) < 2:
        if tracks not in (None, "same"):
            raise InputError(f"tracks={tracks!r} needs a multi-gear aircraft model; model {m.alias!r} has one "
                             "tyre (expected tracks=None)")
        return None
    if tracks == "independent" and not m.params_class.ROLL:
        raise InputError(f"tracks='independent' needs an aircraft model with roll (left and right gears); model "
                         f"{m.alias!r} lumps its mains on one track (expected tracks='same', or model 'full')")
    return tracks or "same"


def monte_carlo(model="passive", *, samples: int = 100, seed: int = 0, runway_class="C", speed: float = 55.0,
                t_end: float = 10.0, dt: float = 1e-3, t_skip: float = 1.0, uncertainty: dict | None = None,
                params=None, inputs: dict | None = None, chunk_size: int | None = None, out=None,
                backend: str = "local", workers: int | None = None, scheduler: str | None = None,
                progress: bool = True, theory: bool = True, tracks: str | None = None,
                **overrides) -> MonteCarloResult:
    """Monte Carlo over random runways (and parameter uncertainty), chunked and resumable.

    Parameters
    ----------
    model : str or Model
        Any single-tyre model: ``"passive"`` (default), ``"active"`` ... through the fixed-step
        RK4 batch; models declaring CVODES (``"nonlinear"``) per sample through
        :class:`~sim.montecarlo.cvodes_batch.CvodesBatchSimulator`, from their static
        equilibrium (the nonlinear gear's lift ratio ``lam`` defaults to 0 as in ``taxi()``).
        Multi-gear aircraft models (``"pitch"``, ``"full"``, ``"pitch_active"``) through the RK4
        batch with every gear on the sample's runway at its own position (module docstring);
        aircraft models with stiff (oleo) gears are refused.
    samples : int
        Number of samples N, > 0.
    seed : int
        Run seed, >= 0; sample i's runway and parameters depend on (seed, i) only.
    runway_class : str or float
        ISO 8608 class ``"A"`` .. ``"H"`` or Gd(n0) [m³]. Default ``"C"``.
    speed : float
        Ground speed [m/s], > 0. Default 55.
    t_end : float
        Run length [s]. Default 10.
    dt : float
        Output interval [s]. Default 1e-3.
    t_skip : float
        RMS metrics cover ``t_skip .. t_end`` [s] (excludes the start from rest). Default 1.
    uncertainty : dict, optional
        Parameter name → distribution, e.g. ``{"k1": "normal:10%"}`` (see
        :mod:`sim.montecarlo.sampling`).
    params : ParameterGroup, optional
        Nominal parameters (default the model's defaults).
    inputs : dict, optional
        Constant non-runway inputs (e.g. open-loop command ``u`` [N]).
    chunk_size : int, optional
        Samples per chunk (default 64).
    out : path-like, optional
        Folder for chunk files and the final table (enables resume); None keeps all in memory.
    backend : {"local", "dask"}
        Threads in this process, or Dask distributed.
    workers : int, optional
        Local threads (default: CPU count) or Dask LocalCluster worker processes (default 2).
    scheduler : str, optional
        Address of an existing Dask scheduler (``tcp://host:port``); implies ``backend="dask"``.
    progress : bool
        tqdm progress bar on stderr.
    theory : bool
        Add the frequency-domain RMS values (linear models).
    tracks : {"same", "independent"}, optional
        Aircraft models: every gear on the same (delayed) profile (default), or independent
        realisations per lateral gear position (models with roll only).  Not for single-tyre
        models.
    **overrides : float
        Nominal parameter overrides [SI]; unknown names are errors.

    Returns
    -------
    MonteCarloResult

    Raises
    ------
    InputError
        Unknown class, non-positive speed/sample count/chunk size, unknown model/backend, a stiff
        model without a static-equilibrium initialiser or with several tyres, ``tracks`` not
        applicable to the model, an output folder holding a different run.
    UnknownParameterError, ParameterError
        Bad overrides or uncertain parameter names, invalid drawn values.
    SchedulerError
        The Dask scheduler cannot be reached (nothing is written).
    """
    import time

    from ..model import Model
    from ..simulate import get_model

    m = model if isinstance(model, Model) else get_model(model)
    stiff = m.default_integrator == "cvodes"
    tracks = _check_tracks(m, tracks)
    oleo = bool((getattr(m.module, "EXTRA", None) or {}).get("aircraft", {}).get("oleo"))
    if (stiff or oleo) and len(ground_inputs(m)) > 1:
        why = "oleo gears" if oleo else f"stiff {m.default_integrator!r} dynamics, e.g. oleo gears"
        raise InputError(f"Monte Carlo of model {m.alias!r} ({len(ground_inputs(m))} tyres, {why}) is not supported: "
                         "the per-sample CVODES path (from a static equilibrium) drives one tyre and the multi-gear "
                         "(delayed runways) path is fixed-step RK4 from x = 0; expected a single-tyre stiff model "
                         "or an aircraft model with linear/active struts")
    if stiff:
        from .cvodes_batch import NOMINAL_DEFAULTS, check_cvodes_supported

        check_cvodes_supported(m)
        overrides = {**NOMINAL_DEFAULTS.get(m.name, {}), **overrides}
    else:
        check_batchable(m)
    samples = _check_count("sample count (samples)", samples)
    seed = sampling._check_seed(seed)
    roughness_gd_n0(runway_class)
    if isinstance(speed, bool) or not isinstance(speed, (int, float)) or not (0 < speed < math.inf):
        raise InputError(f"speed must be > 0 m/s and finite, got {speed!r}")
    n_steps = grid_steps(t_end, dt)
    chunk_size = _check_count("chunk size", DEFAULT_CHUNK if chunk_size is None else chunk_size)
    if scheduler is not None:
        backend = "dask"
    if backend not in ("local", "dask"):
        raise InputError(f"backend must be 'local' or 'dask', got {backend!r}")
    if workers is not None:
        _check_count("workers", workers)
    base = m.params(params, **overrides)
    dists = sampling.parse_uncertainty(uncertainty, m.parameter_names)
    P = sampling.sample_parameters(base, dists, m.parameter_names, seed, range(samples))
    x0 = np.zeros(len(m.state_names))
    substeps = 1 if stiff else choose_substeps(m, P, x0, dt)
    roughness = runway_class.strip().upper() if isinstance(runway_class, str) else float(runway_class)
    cfg = MonteCarloConfig(m.name, samples, seed, roughness, float(speed), float(t_end), float(dt),
                           float(t_skip), substeps, chunk_size, dict(sorted(overrides.items())),
                           {k: d.label() for k, d in dists.items()},
                           {k: float(v) for k, v in sorted((inputs or {}).items())}, tracks)
    sim = _build_simulator(m, cfg, n_steps)
    spec = sim.spec()
    config = cfg.to_dict()
    param_idx = [m.parameter_names.index(n) for n in dists]
    columns = chunk_columns(cfg, sim.metric_names)
    header = ",".join(columns)

    client = None
    if backend == "dask":  # connect before anything is written
        from .dask_backend import connect

        client = connect(scheduler, workers or 2)
    t0 = time.perf_counter()
    try:
        done: dict[int, str] = {}
        chunk_dir = None
        if out is not None:
            out = Path(out)
            chunk_dir = _prepare_out(out, config, sim.digest)
            for c, s, e in cfg.chunks():
                text = _read_chunk(chunk_dir / f"chunk_{c:06d}.csv", header, s, e)
                if text is not None:
                    done[c] = text
        todo = [ch for ch in cfg.chunks() if ch[0] not in done]

        def store(c, s, e, metrics):
            text = _format_rows(cfg, s, e, P[s:e], metrics, param_idx)
            if chunk_dir is not None:
                write_text(chunk_dir / f"chunk_{c:06d}.csv", header + "\n" + text)
            done[c] = text

        from tqdm import tqdm

        bar = tqdm(total=samples, initial=samples - sum(e - s for _, s, e in todo), unit="sim",
                   desc=f"montecarlo ({backend})", disable=not progress)
        try:
            if backend == "local":
                threads = workers or os.cpu_count() or 1
                for c, s, e in todo:
                    store(c, s, e, evaluate_chunk(spec, config, s, e, P[s:e], threads))
                    bar.update(e - s)
            else:
                from .dask_backend import run_chunks

                for (c, s, e), metrics in run_chunks(client, spec, config, todo, P):
                    store(c, s, e, metrics)
                    bar.update(e - s)
        finally:
            bar.close()
    finally:
        if client is not None:
            from .dask_backend import close

            close(client)
    wall = time.perf_counter() - t0
    text = "".join(done[c] for c, _, _ in cfg.chunks())
    table = np.array([[float(v) for v in line.split(",")] for line in text.splitlines()])
    th = frequency_domain_rms(m, base, roughness, speed, tracks) if theory and m.linear else None
    res = MonteCarloResult(cfg, columns, table, sim.metric_names, th,
                           {"backend": backend, "chunks": len(cfg.chunks()), "chunks_computed": len(todo),
                            "chunks_reused": len(cfg.chunks()) - len(todo), "wall_time_s": wall,
                            "compiled": sim.jit, "substeps": substeps,
                            "integrator": "cvodes" if stiff else "rk4",
                            "scheduler": scheduler, "workers": workers}, out)
    if out is not None:
        write_text(out / "samples.csv", header + "\n" + text)
        write_text(out / "summary.json", json.dumps(_json_clean(res.summary()), indent=2) + "\n")
    return res


def _json_clean(obj):
    if isinstance(obj, float) and not math.isfinite(obj):
        return None
    if isinstance(obj, dict):
        return {k: _json_clean(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_json_clean(v) for v in obj]
    return obj


def _prepare_out(out: Path, config: dict, digest: str) -> Path:
    """Create/validate the output folder; returns the chunk folder."""
    manifest = {"config": config, "numerics_sha256": digest}
    path = out / "montecarlo.json"
    if path.exists():
        try:
            old = json.loads(path.read_text())
        except (OSError, ValueError):
            raise InputError(f"{path} is not a readable Monte Carlo manifest; use another output folder") from None
        if old != json.loads(json.dumps(manifest)):
            diff = sorted(k for k in set(config) | set(old.get("config", {}))
                          if old.get("config", {}).get(k) != json.loads(json.dumps(config)).get(k))
            raise InputError(f"output folder {out} holds a different Monte Carlo run (differs in: "
                             f"{', '.join(diff) or 'numerics'}); expected the same configuration to resume, "
                             "or use another --out")
    out.mkdir(parents=True, exist_ok=True)
    chunk_dir = out / "chunks"
    chunk_dir.mkdir(exist_ok=True)
    for stale in chunk_dir.glob(".*.tmp"):  # leftovers of a killed writer
        stale.unlink()
    if not path.exists():
        write_text(path, json.dumps(manifest, indent=2) + "\n")
    return chunk_dir
