"""Throughput of linear passive random-runway Monte Carlo (class C, 55 m/s, 10 s at 1 ms), local threads and Dask.

Prints figures; not a test.  Run: ``python benchmarks/bench_montecarlo.py [--samples N] [--runs R] [--json PATH]``
(the defaults take about a minute on two idle cores); ``--full`` then runs the issue's 10^6 samples (its time
estimate, from the measured rate, is printed first).

Reported:

* warm-up: the first (compiling) run in this process;
* a per-sample breakdown on one thread (mean over a batch of 32): the per-sample API (one RandomRunway
  realisation + ``input_sequence``; the parent commit's own benchmark gives its figures) beside the batched one
  (RandomRunwayBatch synthesis, exact and one-FFT; input sequences for the RK4 layout, 2s+1 points per 1 ms
  interval, and for a grid-point layout, one point per interval, as a discrete-time simulator takes them), the
  parameter sampling (with and without uncertainty), the RK4 substep choice, the chunk store (CSV text and
  table rows) and the compiled RK4 integration (ctypes, GIL released); the speed-up of 2 threads on that call
  alone (the CPU the shared machine offers); the Python-side total per sample, and the rate two cores would
  reach with a 0.5 ms integration (a projection: Python side + 0.5 ms spread over 2 cores);
* steady state: samples/s of runs of N samples, median of R runs, local with 1 and 2 threads and on a Dask
  LocalCluster of 2 workers (started once; first run on the fresh workers reported apart); local (2 threads)
  and Dask runs alternate, and the Dask/local ratio is the median of the pairs' ratios;
* SciPy beside: what a user would otherwise write for the same linear model, ``scipy.signal.lsim`` of the
  state-space model on the 1 ms grid per sample (runway by ``RandomRunway.elevation_on_grid``), 1 thread;
* the 1-minute load average before and after each measurement (the machine is shared: rates scale with it).
"""

import argparse
import dataclasses
import json
import os
import statistics
import time

import numpy as np

from sim.core.model import get_model
from sim.montecarlo import monte_carlo, sampling
from sim.montecarlo.engine import engine_for
from sim.montecarlo.engines.inputs import InputLayout
from sim.montecarlo.store import _format_rows, chunk_rows
from sim.montecarlo.engines.substeps import choose_substeps

CASE = dict(runway_class="C", speed=55.0, t_end=10.0, dt=1e-3, t_skip=1.0, progress=False, theory=False)
UNCERTAINTY = {"k1": "normal:10%", "c1": "uniform:5%", "m1": "lognormal:3%"}


def load() -> float:
    """1-minute load average."""
    return os.getloadavg()[0]


def timed(**kw):
    l0, t0 = load(), time.perf_counter()
    res = monte_carlo("passive", **CASE, **kw)
    return res, time.perf_counter() - t0, (l0, load())


def rate_runs(n: int, runs: int, **kw) -> dict:
    """Median samples/s of ``runs`` runs of n samples (seeds differ) and the loads seen."""
    rates, loads = [], []
    for r in range(runs):
        _, wall, ld = timed(samples=n, seed=1000 + r, **kw)
        rates.append(n / wall)
        loads.append(ld)
    return {"samples": n, "runs": runs, "samples_per_s": statistics.median(rates), "all_samples_per_s": rates,
            "load": loads}


def _per_sample(fn, k: int, repeat: int = 3) -> float:
    """Best of ``repeat`` of ``fn()`` [s], divided by k (per sample)."""
    best = np.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        fn()
        best = min(best, time.perf_counter() - t0)
    return best / k


def breakdown(k: int = 32) -> dict:
    """Per-sample times [s] of every step on one thread (module docstring)."""
    res = monte_carlo("passive", samples=1, seed=0, integrator="rk4", **CASE)
    cfg = res.config
    m = get_model("passive")
    sim = engine_for(m, cfg, round(cfg.t_end / cfg.dt))
    p = sim.model.parameter_vector(sim.model.params())
    T, x0 = sim.time_input(), np.zeros(len(m.state_names))
    out = {}

    def old_path():  # the per-sample API (the parent's steps; its sampler now shares the plan code)
        for i in range(k):
            rw = cfg.runway(i)
            sim.input_sequence(rw)

    out["per_sample_api_synthesis_and_inputs_s"] = _per_sample(old_path, k, 1)
    out["batch_synthesis_exact_s"] = _per_sample(lambda: cfg.runway_batch(0, k).coefficients, k)
    out["batch_synthesis_one_fft_s"] = _per_sample(lambda: cfg.runway_batch(0, k, exact=False).coefficients, k)
    batch = cfg.runway_batch(0, k)
    batch.coefficients  # noqa: B018
    out["batch_inputs_rk4_layout_s"] = _per_sample(lambda: sim.inputs.sequences(batch), k)
    n = sim.n_steps
    grid = InputLayout(m, cfg.dt * np.arange(n + 1), np.arange(n + 1)[:, None])
    out["batch_inputs_grid_layout_s"] = _per_sample(lambda: grid.sequences(batch), k)
    base = m.params()
    dists = sampling.parse_uncertainty(UNCERTAINTY, m.parameter_names)
    kp = 2000
    out["parameters_uncertain_s"] = _per_sample(lambda: sampling.sample_parameters(base, dists, m.parameter_names, 1,
                                                                                   range(kp)), kp)
    out["parameters_nominal_s"] = _per_sample(lambda: sampling.sample_parameters(base, {}, m.parameter_names, 1,
                                                                                 range(kp)), kp)
    P = sampling.sample_parameters(base, dists, m.parameter_names, 1, range(kp))
    out["substeps_uncertain_s"] = _per_sample(lambda: choose_substeps(m, P, x0, cfg.dt), kp)
    metrics = np.random.default_rng(0).standard_normal((k, len(sim.metric_names)))

    def store():
        seeds = [sampling.runway_seed(cfg.seed, i) for i in range(k)]
        _format_rows(cfg, 0, k, P[:k], metrics, [], seeds)
        chunk_rows(cfg, 0, k, P[:k], metrics, [], seeds)

    out["store_s"] = _per_sample(store, k)
    U = sim.inputs.sequences(batch)
    out["compiled_rk4_integration_s"] = _per_sample(
        lambda: [sim._call_compiled(x0, p, U[r].reshape(n, -1).T, T) for r in range(k)], k)
    exact = engine_for(m, dataclasses.replace(cfg, integrator="exact"), n)  # the linear models' default
    runways = batch.runways()
    exact.evaluate_runways(x0, P[:k], runways, 1)  # build / load its compiled loop
    out["exact_integration_s"] = _per_sample(lambda: exact.evaluate_runways(x0, P[:k], runways, 1), k)
    out["two_thread_capacity"] = _capacity(sim, (x0, p, U[0].reshape(n, -1).T, T))
    common = out["parameters_nominal_s"] + out["store_s"]
    out["python_side_rk4_s"] = out["batch_synthesis_exact_s"] + out["batch_inputs_rk4_layout_s"] + common
    out["python_side_grid_exact_s"] = out["batch_synthesis_exact_s"] + out["batch_inputs_grid_layout_s"] + common
    out["python_side_grid_one_fft_s"] = out["batch_synthesis_one_fft_s"] + out["batch_inputs_grid_layout_s"] + common
    out["projected_2core_rate_with_0.5ms_integration"] = {
        key: 2.0 / (out[f"python_side_grid_{key}_s"] + 5e-4) for key in ("exact", "one_fft")}
    return out


def _capacity(sim, args, n: int = 32) -> float:
    """Speed-up of 2 threads over 1 on the GIL-free compiled call alone: the CPU the shared machine
    offers at the moment (2.0 on two idle cores)."""
    from concurrent.futures import ThreadPoolExecutor

    with ThreadPoolExecutor(2) as pool:
        list(pool.map(lambda _: sim._call_compiled(*args), range(4)))  # a second compiled instance
        t0 = time.perf_counter()
        list(pool.map(lambda _: sim._call_compiled(*args), range(n)))
        two = time.perf_counter() - t0
    t0 = time.perf_counter()
    for _ in range(n):
        sim._call_compiled(*args)
    return (time.perf_counter() - t0) / two


def scipy_reference(n: int = 8) -> dict:
    """Samples/s of scipy.signal.lsim per sample (runway by RandomRunway.elevation_on_grid), 1 thread."""
    from scipy.signal import lsim

    m = get_model("passive")
    p = m.parameter_vector(m.params())
    x0, u0 = np.zeros(4), np.zeros(2)
    A, B = (np.array(a) for a in m.jacobians(x0, u0, p))
    C, D = (np.array(a) for a in m.output_jacobians(x0, u0, p))
    names = list(m.output_names)
    pick = [names.index(s) for s in ("body_acceleration", "stroke", "tyre_force", "tyre_deflection")]
    cfg = monte_carlo("passive", samples=1, seed=0, **CASE).config
    t = cfg.dt * np.arange(round(cfg.t_end / cfg.dt) + 1)
    keep = t >= cfg.t_skip - 1e-12
    l0, t0 = load(), time.perf_counter()
    for i in range(n):
        y, yd = cfg.runway(i).elevation_on_grid(t)
        _, out, x = lsim((A, B, C, D), np.column_stack([y, yd]), t)
        sig = np.column_stack([out[:, pick], x[:, 0]])
        np.abs(sig).max(axis=0), np.sqrt(np.trapezoid(sig[keep] ** 2, t[keep], axis=0) / (t[-1] - cfg.t_skip))
    wall = time.perf_counter() - t0
    return {"samples": n, "samples_per_s": n / wall, "load": (l0, load())}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=1024, help="samples per throughput run (default 1024)")
    ap.add_argument("--runs", type=int, default=3, help="runs per throughput figure, median reported (default 3)")
    ap.add_argument("--chunk-size", type=int, default=64)
    ap.add_argument("--no-dask", action="store_true")
    ap.add_argument("--full", action="store_true", help="then run the issue's 10^6 samples on 2 local threads")
    ap.add_argument("--full-samples", type=int, default=10**6, help=argparse.SUPPRESS)
    ap.add_argument("--json", metavar="PATH", help="write every figure to PATH")
    a = ap.parse_args()
    n, cs, runs = a.samples, a.chunk_size, a.runs
    fig = {"case": {**CASE, "model": "passive", "chunk_size": cs}, "cpus": len(os.sched_getaffinity(0)),
           "load_at_start": os.getloadavg()}
    print(f"CPUs available: {fig['cpus']}; load average at start {fig['load_at_start']}")
    _, w, ld = timed(samples=8, seed=99)
    fig["warm_up_s"] = w
    print(f"warm-up (first run in this process, compile or cache load): {w:.2f} s, load {ld[0]:.2f}->{ld[1]:.2f}")

    b = fig["breakdown"] = breakdown()
    ms = {k: 1e3 * v for k, v in b.items() if k.endswith("_s")}
    print("per sample on 1 thread [ms]:")
    print(f"  per-sample API, one RandomRunway + input_sequence:     {ms['per_sample_api_synthesis_and_inputs_s']:.3f}")
    print(f"  batch synthesis, exact (3 FFTs) / one FFT:             {ms['batch_synthesis_exact_s']:.3f} / "
          f"{ms['batch_synthesis_one_fft_s']:.3f}")
    print(f"  batch inputs, RK4 layout (60001 points) / grid (10001): {ms['batch_inputs_rk4_layout_s']:.3f} / "
          f"{ms['batch_inputs_grid_layout_s']:.3f}")
    print(f"  parameters, 3 uncertain / nominal:                      {ms['parameters_uncertain_s']:.4f} / "
          f"{ms['parameters_nominal_s']:.4f}")
    print(f"  RK4 substeps (3 uncertain):                             {ms['substeps_uncertain_s']:.4f}")
    print(f"  chunk store (CSV text + table rows):                    {ms['store_s']:.4f}")
    print(f"  compiled RK4 integration (GIL released):                {ms['compiled_rk4_integration_s']:.3f}")
    print(f"  exact discretisation, spline-driven loop (the default):  {ms['exact_integration_s']:.3f}")
    print(f"  Python side: RK4 path {ms['python_side_rk4_s']:.3f}; grid-point inputs, exact "
          f"{ms['python_side_grid_exact_s']:.3f}, one FFT {ms['python_side_grid_one_fft_s']:.3f}")
    print(f"  machine capacity now: 2 threads on the compiled call alone run {b['two_thread_capacity']:.2f}x faster "
          "than 1 (2.00 on two idle cores)")
    pr = b["projected_2core_rate_with_0.5ms_integration"]
    print(f"  projection, 2 cores with a 0.5 ms integration: {pr['exact']:.0f} samples/s (exact synthesis), "
          f"{pr['one_fft']:.0f} (one FFT)")

    fig["local"] = {1: rate_runs(n, 1, workers=1, chunk_size=cs)}
    owner = addr = None
    if not a.no_dask:
        from sim.montecarlo.dask_backend import close, connect

        t0 = time.perf_counter()
        owner = connect(None, 2)  # the library's LocalCluster (worker environment included)
        start = time.perf_counter() - t0
        addr = owner.scheduler.address
        _, warm, _ = timed(samples=32, seed=98, scheduler=addr, chunk_size=8)
    try:  # local and Dask runs interleaved, so that both see the same (drifting) load
        loc, dsk = [], []
        for r in range(runs):
            loc.append(rate_runs(n, 1, workers=2, chunk_size=cs))
            if addr is not None:
                dsk.append(rate_runs(n, 1, scheduler=addr, chunk_size=cs))
    finally:
        if owner is not None:
            close(owner)

    def merged(rs):
        rates = [x["samples_per_s"] for x in rs]
        return {"samples": n, "runs": len(rs), "samples_per_s": statistics.median(rates), "all_samples_per_s": rates,
                "load": [x["load"][0] for x in rs]}

    fig["local"][2] = merged(loc)
    for threads in (1, 2):
        r = fig["local"][threads]
        print(f"local, {threads} thread(s): {r['samples_per_s']:8.1f} samples/s (median of {r['runs']} runs of {n}; "
              f"chunk {cs}; loads {', '.join(f'{x:.2f}->{y:.2f}' for x, y in r['load'])})")
    if dsk:
        r = fig["dask"] = merged(dsk)
        ratios = [d["samples_per_s"] / lo["samples_per_s"] for d, lo in zip(dsk, loc)]
        r.update(start_up_s=start, first_run_s=warm, pair_ratios_to_local=ratios,
                 ratio_to_local_2_threads=statistics.median(ratios))
        print(f"dask LocalCluster 2 workers: start-up {start:.2f} s, first run on fresh workers {warm:.2f} s; "
              f"{r['samples_per_s']:8.1f} samples/s (median of {runs} runs of {n}, each after a local one, incl. client "
              f"connect; loads {', '.join(f'{x:.2f}->{y:.2f}' for x, y in r['load'])}); Dask/local of the pairs "
              f"{', '.join(f'{q:.2f}' for q in ratios)}, median {r['ratio_to_local_2_threads']:.2f}")
    s = fig["scipy_lsim"] = scipy_reference()
    s["ratio_local_2_threads_to_scipy"] = fig["local"][2]["samples_per_s"] / s["samples_per_s"]
    print(f"SciPy beside: scipy.signal.lsim per sample, 1 thread: {s['samples_per_s']:.1f} samples/s "
          f"(load {s['load'][0]:.2f}->{s['load'][1]:.2f}); local 2 threads is {s['ratio_local_2_threads_to_scipy']:.1f}x")

    if a.full:
        N = a.full_samples
        rate = fig["local"][2]["samples_per_s"]
        print(f"full run: {N} samples at the measured {rate:.0f} samples/s: about {N / rate / 60:.1f} min "
              f"(the issue's target: 15 min, >= 1100 samples/s, with the discrete integrator)", flush=True)
        _, wall, ld = timed(samples=N, seed=2, workers=2, chunk_size=cs)
        fig["full"] = {"samples": N, "wall_s": wall, "samples_per_s": N / wall, "load": ld}
        print(f"full run: {N} samples in {wall / 60:.1f} min = {N / wall:.0f} samples/s (load {ld[0]:.2f}->{ld[1]:.2f})")
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(fig, fh, indent=2, default=float)
        print(f"figures written to {a.json}")


if __name__ == "__main__":
    main()
