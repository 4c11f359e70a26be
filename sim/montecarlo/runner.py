"""`monte_carlo()`: N random runways × parameter uncertainty, chunked, resumable, local or Dask.

Work is split into chunks of consecutive sample indices.  Sample ``i`` depends only on
``(seed, i)`` (runway phases and parameter draws, :mod:`sim.montecarlo.sampling`) and the
numerics are one fixed engine (:class:`~sim.montecarlo.engine.SampleBatchEngine`: one CasADi
Function, or the exact discretisation's matrices), so a chunk's rows are the same whichever
process, thread count or backend computes them.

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

This module is the driver: :func:`monte_carlo` resolves the model once, fills the option objects
(:mod:`sim.montecarlo.options`), plans the run (:mod:`sim.montecarlo.plan`: the checks, the run
configuration :mod:`sim.montecarlo.config`, the parameter draws and the engine,
:mod:`sim.montecarlo.engine`), computes the chunks (:func:`_compute`; the chunk evaluation, also
in Dask workers, :mod:`sim.montecarlo.evaluate`, the chunk store :mod:`sim.montecarlo.store`) and
returns the result (:mod:`sim.montecarlo.result`, with the frequency-domain values of
:mod:`sim.montecarlo.theory`).
"""

from __future__ import annotations

import json
import os
import time
from pathlib import Path

import numpy as np

from ..io.atomic import write_text
from .evaluate import evaluate_chunk
from .options import Execution, TimeGrid, resolve
from .plan import RunPlan, plan_run
from .result import MonteCarloResult
from .store import _format_rows, _json_clean, _prepare_out, _read_chunk, chunk_columns, chunk_rows, chunk_text, runway_seeds
from .theory import frequency_domain_rms


def monte_carlo(model="passive", *, samples: int = 100, seed: int = 0, runway_class="C", speed: float = 55.0,
                grid: TimeGrid | None = None, execution: Execution | None = None, t_end: float | None = None,
                dt: float | None = None, t_skip: float | None = None, uncertainty: dict | None = None, params=None,
                inputs: dict | None = None, chunk_size: int | None = None, out=None, backend: str | None = None,
                workers: int | None = None, scheduler: str | None = None, progress: bool | None = None,
                theory: bool = True, tracks: str | None = None, integrator: str | None = None,
                **overrides) -> MonteCarloResult:
    """Monte Carlo over random runways (and parameter uncertainty), chunked and resumable.

    Parameters
    ----------
    model : str or Model
        Any single-tyre model: ``"passive"`` (default), ``"active"`` ... through the fixed-step
        RK4 batch; the nonlinear oleo gear (``"nonlinear"``) through its own fixed-step batch
        (:class:`~sim.montecarlo.engines.oleo_rk4.OleoBatchSimulator`, the oleo step rule) or, with
        ``integrator="cvodes"``, per sample through
        :class:`~sim.montecarlo.engines.cvodes.CvodesBatchSimulator`; both from the sample's static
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
    grid : TimeGrid, optional
        The time grid (``t_end``, ``dt``, ``t_skip``) as one object; or give its flat keywords.
    execution : Execution, optional
        How the run is computed (``backend``, ``workers``, ``scheduler``, ``chunk_size``,
        ``progress``) as one object; or give its flat keywords.
    t_end : float, optional
        Run length [s]. Default 10 (:class:`TimeGrid`).
    dt : float, optional
        Output interval [s]. Default 1e-3.
    t_skip : float, optional
        RMS metrics cover ``t_skip .. t_end`` [s] (excludes the start from rest). Default 1.
    uncertainty : dict, optional
        Parameter name → distribution, e.g. ``{"k1": "normal:10%"}`` (see
        :mod:`sim.montecarlo.sampling`).
    params : ParameterGroup, optional
        Nominal parameters (default the model's defaults).
    inputs : dict, optional
        Constant non-runway inputs (e.g. open-loop command ``u`` [N]).
    chunk_size : int, optional
        Samples per chunk (default 64, :class:`Execution`).
    out : path-like, optional
        Folder for chunk files and the final table (enables resume); None keeps all in memory.
    backend : {"local", "dask"}, optional
        Threads in this process (default), or Dask distributed.
    workers : int, optional
        Local threads (default: CPU count) or Dask LocalCluster worker processes (default 2).
    scheduler : str, optional
        Address of an existing Dask scheduler (``tcp://host:port``); implies ``backend="dask"``.
    progress : bool, optional
        tqdm progress bar on stderr (default True).
    theory : bool
        Add the frequency-domain RMS values (linear models).
    tracks : {"same", "independent"}, optional
        Aircraft models: every gear on the same (delayed) profile (default), or independent
        realisations per lateral gear position (models with roll only).  Not for single-tyre
        models.
    integrator : {"exact", "rk4", "cvodes"}, optional
        Linear models (passive quarter gear, pitch and full aircraft): ``"exact"`` the exact
        discretisation (:mod:`sim.montecarlo.engines.exact`; their default) or ``"rk4"`` the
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
        (use ``integrator="cvodes"``), an output folder holding a different run; an option object
        together with one of its flat keywords (``grid`` and ``t_end``, say).
    UnknownParameterError, ParameterError
        Bad overrides or uncertain parameter names, invalid drawn values.
    SchedulerError
        The Dask scheduler cannot be reached (nothing is written).
    """
    from ..core.model import as_model

    m = as_model(model)
    grid = resolve(TimeGrid, grid, "grid", t_end=t_end, dt=dt, t_skip=t_skip)
    execution = resolve(Execution, execution, "execution", backend=backend, workers=workers, scheduler=scheduler,
                        chunk_size=chunk_size, progress=progress)
    plan = plan_run(m, samples, seed, runway_class, speed, grid, execution, uncertainty, params, inputs, tracks,
                    integrator, overrides)
    out = None if out is None else Path(out)
    columns = chunk_columns(plan.config, plan.engine.metric_names)
    table, text, info = _compute(plan, execution, columns, out)
    cfg = plan.config
    th = frequency_domain_rms(plan.model, plan.base, cfg.roughness, cfg.speed, cfg.tracks) \
        if theory and plan.model.linear else None
    info.update({"compiled": plan.engine.jit, "substeps": cfg.substeps, "integrator": cfg.integrator or "rk4",
                 "scheduler": execution.scheduler, "workers": execution.workers})
    res = MonteCarloResult(cfg, columns, table, plan.engine.metric_names, th, info, out,
                           {n: plan.model.units.get(n, "-") for n in cfg.uncertainty})
    if out is not None:
        write_text(out / "samples.csv", ",".join(columns) + "\n" + text)
        write_text(out / "summary.json", json.dumps(_json_clean(res.summary()), indent=2) + "\n")
    return res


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


def _compute(plan: RunPlan, execution: Execution, columns: list, out: Path | None):
    """The sample table of a run: chunks reused from ``out`` (checked) or computed, locally or on Dask.

    Returns
    -------
    table : numpy.ndarray, shape (N, len(columns))
    text : str
        The table's CSV data lines (round-trip exact), in index order.
    info : dict
        Backend, chunk counts, wall time [s].
    """
    cfg, P, param_idx = plan.config, plan.P, plan.param_idx
    spec, config, header = plan.engine.spec(), cfg.to_dict(), ",".join(columns)
    client = None
    if execution.backend == "dask":  # connect before anything is written
        from .dask_backend import connect

        client = connect(execution.scheduler, execution.workers or 2)
    t0 = time.perf_counter()
    done: dict[int, str] = {}  # chunk index -> CSV data lines
    rows: dict[int, np.ndarray] = {}  # chunk index -> the same rows as numbers
    try:
        chunk_dir = None if out is None else _prepare_out(out, config, plan.engine.digest)
        for c, s, e in cfg.chunks() if chunk_dir is not None else ():
            text = _read_chunk(chunk_dir / f"chunk_{c:06d}.csv", header, s, e, cfg, P[s:e], param_idx)
            if text is not None:
                done[c] = text
        todo = [ch for ch in cfg.chunks() if ch[0] not in done]
        if client is None:
            results = _local_chunks(spec, config, todo, P, execution.workers or os.cpu_count() or 1)
        else:
            from .dask_backend import run_chunks

            results = run_chunks(client, spec, config, todo, P)
        from tqdm import tqdm

        with tqdm(total=cfg.samples, initial=cfg.samples - sum(e - s for _, s, e in todo), unit="sim",
                  desc=f"montecarlo ({execution.backend})", disable=not execution.progress) as bar:
            for (c, s, e), metrics in results:
                seeds = runway_seeds(cfg, s, e)
                done[c] = _format_rows(cfg, s, e, P[s:e], metrics, param_idx, seeds)
                if chunk_dir is not None:
                    write_text(chunk_dir / f"chunk_{c:06d}.csv", chunk_text(header, done[c]))
                rows[c] = chunk_rows(cfg, s, e, P[s:e], metrics, param_idx, seeds)
                bar.update(e - s)
    finally:
        if client is not None:
            from .dask_backend import close

            close(client)
    wall = time.perf_counter() - t0
    for c, _, _ in cfg.chunks():  # reused chunks: their numbers from their (round-trip exact) text
        if c not in rows:
            rows[c] = np.array([[float(v) for v in line.split(",")] for line in done[c].splitlines()])
    n = len(cfg.chunks())
    info = {"backend": execution.backend, "chunks": n, "chunks_computed": len(todo), "chunks_reused": n - len(todo),
            "wall_time_s": wall}
    return (np.concatenate([rows[c] for c, _, _ in cfg.chunks()]), "".join(done[c] for c, _, _ in cfg.chunks()),
            info)
