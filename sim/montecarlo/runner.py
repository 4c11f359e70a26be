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

Aircraft models (docs/guide/aircraft.md: ``pitch``, ``full``, ``pitch_active``) have a tyre per gear.  Sample
i's runway ``RandomRunway(seed=runway_seed(seed, i))`` is the profile under the foremost gear;
gear g meets it ``(x_front − x_g)/V`` later (:func:`sim.aircraft.runway.gear_runways`, exactly as
for :func:`sim.simulate`, with the gear positions of the sample's parameters).  With
``tracks="independent"`` (models with roll) every distinct lateral gear position k = 0, 1, ...
(in gear order) gets its own realisation with seed ``runway_seed(seed, i) + k``: for the full
aircraft the nose gear on the centreline rides seed + 0, the left mains seed + 1, the right
mains seed + 2 (the ``runway_seed`` column holds the base seed).  ``tracks="same"`` (default)
gives every gear the same (delayed) profile.  The track choice is part of the run
configuration (and so of ``montecarlo.json``); quarter-model runs record no ``tracks`` entry.

This module is the driver; the run configuration is :mod:`sim.montecarlo.config`, the chunk
evaluation (also in Dask workers) :mod:`sim.montecarlo.evaluate`, the chunk store
:mod:`sim.montecarlo.store`, the result :mod:`sim.montecarlo.result` and the frequency-domain
values :mod:`sim.montecarlo.theory`.
"""

from __future__ import annotations

import json
import math
import os
from pathlib import Path

import numpy as np

from ..io.atomic import write_text
from ..errors import InputError
from ..io.resources import check_memory
from ..runway.psd import roughness_gd_n0
from . import sampling
from ..simulation.simulate import grid_steps
from .batch import choose_substeps
from .config import DEFAULT_CHUNK, MonteCarloConfig
from .evaluate import _build_simulator, evaluate_chunk
from .result import MonteCarloResult
from .signals import check_batchable, ground_inputs, is_aircraft
from .store import _format_rows, _json_clean, _prepare_out, _read_chunk, chunk_columns, chunk_rows, chunk_text, runway_seeds
from .theory import frequency_domain_rms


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


def _check_integrator(m, integrator) -> str | None:
    """The run's integrator: for linear models ``"exact"`` (the exact discretisation, their default) or
    None (``"rk4"``: the RK4 batch, as runs stored before the exact one); None for the other non-stiff
    models (the RK4 batch only); for stiff models ``"rk4"`` (the oleo gear's fixed-step batch, its
    default) or ``"cvodes"`` (per sample)."""
    if integrator not in (None, "rk4", "exact", "cvodes"):
        raise InputError(f"integrator must be 'exact', 'rk4', 'cvodes' or None (the model's default), "
                         f"got {integrator!r}")
    if m.default_integrator != "cvodes":
        if integrator == "cvodes":
            raise InputError(f"integrator='cvodes' is the per-sample path of stiff models (the nonlinear gear); "
                             f"model {m.alias!r} runs through the RK4 batch (expected integrator=None or 'rk4')")
        if integrator == "exact" and not m.linear:
            raise InputError(f"integrator='exact' is the exact discretisation of linear models; model {m.alias!r} "
                             "is not linear (expected integrator=None or 'rk4')")
        return "exact" if m.linear and integrator in (None, "exact") else None
    if integrator == "exact":
        raise InputError(f"integrator='exact' is the exact discretisation of linear models; model {m.alias!r} is "
                         "stiff and nonlinear (expected integrator=None, 'rk4' or 'cvodes')")
    return integrator or ("rk4" if m.kind == "oleo" else "cvodes")


def _local_chunks(spec: dict, config: dict, chunks, P, threads: int):
    """``((c, start, stop), metrics)`` of every chunk in order, computed in this process.

    The next chunk is already computed (by ``threads`` threads) while the caller stores the
    previous one (its CSV text, a per-sample Python step), so the threads do not wait for it;
    at most two chunks are in flight.
    """
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(max_workers=1) as ahead:
        pending = []
        try:
            for ch in chunks:
                pending.append((ch, ahead.submit(evaluate_chunk, spec, config, ch[1], ch[2], P[ch[1]:ch[2]], threads)))
                if len(pending) == 2:
                    ch0, fut = pending.pop(0)
                    yield ch0, fut.result()
            for ch0, fut in pending:
                yield ch0, fut.result()
        finally:
            for _, fut in pending:
                fut.cancel()


def monte_carlo(model="passive", *, samples: int = 100, seed: int = 0, runway_class="C", speed: float = 55.0,
                t_end: float = 10.0, dt: float = 1e-3, t_skip: float = 1.0, uncertainty: dict | None = None,
                params=None, inputs: dict | None = None, chunk_size: int | None = None, out=None,
                backend: str = "local", workers: int | None = None, scheduler: str | None = None,
                progress: bool = True, theory: bool = True, tracks: str | None = None,
                integrator: str | None = None, **overrides) -> MonteCarloResult:
    """Monte Carlo over random runways (and parameter uncertainty), chunked and resumable.

    Parameters
    ----------
    model : str or Model
        Any single-tyre model: ``"passive"`` (default), ``"active"`` ... through the fixed-step
        RK4 batch; the nonlinear oleo gear (``"nonlinear"``) through its own fixed-step batch
        (:class:`~sim.montecarlo.oleo_batch.OleoBatchSimulator`, the oleo step rule) or, with
        ``integrator="cvodes"``, per sample through
        :class:`~sim.montecarlo.cvodes_batch.CvodesBatchSimulator`; both from the sample's static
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
    integrator : {"exact", "rk4", "cvodes"}, optional
        Linear models (passive quarter gear, pitch and full aircraft): ``"exact"`` the exact
        discretisation (:mod:`sim.montecarlo.discrete_batch`; their default) or ``"rk4"`` the
        RK4 batch (the integrator of runs stored before version 0.5: the same seeds give the same
        table).  Stiff models: ``"rk4"`` the fixed-step oleo batch (default for the oleo gear),
        ``"cvodes"`` the per-sample CVODES path (the reference; about 40x slower or more).
    **overrides : float
        Nominal parameter overrides [SI]; unknown names are errors.

    Returns
    -------
    MonteCarloResult

    Raises
    ------
    InputError
        Unknown class, non-positive speed/sample count/chunk size, unknown model/backend, a stiff
        model without a static-equilibrium initialiser or with several tyres, ``tracks`` or
        ``integrator`` not applicable to the model, parameters too stiff for the oleo step rule
        (use ``integrator="cvodes"``), an output folder holding a different run.
    UnknownParameterError, ParameterError
        Bad overrides or uncertain parameter names, invalid drawn values.
    SchedulerError
        The Dask scheduler cannot be reached (nothing is written).
    """
    import time

    from ..core.model import as_model

    m = as_model(model)
    stiff = m.default_integrator == "cvodes"
    tracks = _check_tracks(m, tracks)
    integrator = _check_integrator(m, integrator)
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
    # parameter draws and the sample table, plus one chunk's runway inputs and signals on the grid
    per_sample = 8.0 * (len(m.parameter_names) + 64)
    per_chunk = 8.0 * min(chunk_size, samples) * (n_steps + 1) * 2 * (len(m.input_names) + 8)
    check_memory(samples * per_sample + per_chunk,
                 f"a Monte Carlo run of {samples} samples of {t_end:g} s at dt = {dt:g} s",
                 "use fewer samples, a smaller chunk size, a shorter t_end or a larger dt")
    if scheduler is not None:
        backend = "dask"
    if backend not in ("local", "dask"):
        raise InputError(f"backend must be 'local' or 'dask', got {backend!r}")
    if workers is not None:
        _check_count("workers", workers)
    base = m.params(params, **overrides)
    m = m.fit(base)  # tables (a metering pin) of the base set's knot counts
    dists = sampling.parse_uncertainty(uncertainty, m.parameter_names)
    P = sampling.sample_parameters(base, dists, m.parameter_names, seed, range(samples))
    x0 = np.zeros(len(m.state_names))
    if integrator == "rk4":  # the oleo gear's fixed-step batch: its step rule over every sample
        from .oleo_batch import run_substeps

        substeps = run_substeps(m, P, dt, float(speed))
    else:
        substeps = 1 if stiff or integrator == "exact" else choose_substeps(m, P, x0, dt)
    roughness = runway_class.strip().upper() if isinstance(runway_class, str) else float(runway_class)
    cfg = MonteCarloConfig(m.name, samples, seed, roughness, float(speed), float(t_end), float(dt),
                           float(t_skip), substeps, chunk_size, dict(sorted(overrides.items())),
                           {k: d.label() for k, d in dists.items()},
                           {k: float(v) for k, v in sorted((inputs or {}).items())}, tracks, integrator)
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
        done: dict[int, str] = {}  # chunk index -> CSV data lines
        rows: dict[int, np.ndarray] = {}  # chunk index -> the same rows as numbers
        chunk_dir = None
        if out is not None:
            out = Path(out)
            chunk_dir = _prepare_out(out, config, sim.digest)
            for c, s, e in cfg.chunks():
                text = _read_chunk(chunk_dir / f"chunk_{c:06d}.csv", header, s, e, cfg, P[s:e], param_idx)
                if text is not None:
                    done[c] = text
        todo = [ch for ch in cfg.chunks() if ch[0] not in done]

        def store(c, s, e, metrics):
            seeds = runway_seeds(cfg, s, e)
            text = _format_rows(cfg, s, e, P[s:e], metrics, param_idx, seeds)
            if chunk_dir is not None:
                write_text(chunk_dir / f"chunk_{c:06d}.csv", chunk_text(header, text))
            done[c] = text
            rows[c] = chunk_rows(cfg, s, e, P[s:e], metrics, param_idx, seeds)

        from tqdm import tqdm

        bar = tqdm(total=samples, initial=samples - sum(e - s for _, s, e in todo), unit="sim",
                   desc=f"montecarlo ({backend})", disable=not progress)
        try:
            if backend == "local":
                threads = workers or os.cpu_count() or 1
                for (c, s, e), metrics in _local_chunks(spec, config, todo, P, threads):
                    store(c, s, e, metrics)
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
    for c, _, _ in cfg.chunks():  # reused chunks: their numbers from their (round-trip exact) text
        if c not in rows:
            rows[c] = np.array([[float(v) for v in line.split(",")] for line in done[c].splitlines()])
    table = np.concatenate([rows[c] for c, _, _ in cfg.chunks()])
    th = frequency_domain_rms(m, base, roughness, speed, tracks) if theory and m.linear else None
    res = MonteCarloResult(cfg, columns, table, sim.metric_names, th,
                           {"backend": backend, "chunks": len(cfg.chunks()), "chunks_computed": len(todo),
                            "chunks_reused": len(cfg.chunks()) - len(todo), "wall_time_s": wall,
                            "compiled": sim.jit, "substeps": substeps,
                            "integrator": integrator or "rk4",
                            "scheduler": scheduler, "workers": workers}, out)
    if out is not None:
        write_text(out / "samples.csv", header + "\n" + text)
        write_text(out / "summary.json", json.dumps(_json_clean(res.summary()), indent=2) + "\n")
    return res
