"""Throughput of linear passive random-runway simulations (10 s at 1 ms), local threads and Dask.

Prints figures; not a test.  Run: ``python benchmarks/bench_montecarlo.py [--samples N]``.

Reported separately:

* warm-up: the first (compiling) run in this process, and for Dask the cluster start-up and the
  first run on the fresh workers (scatter of the serialized Function, rebuild and load of the
  compiled library in every worker);
* steady state: samples per second of a run of N samples after warm-up (runway generation,
  input sampling and integration, chunk bookkeeping);
* a per-sample breakdown on one thread: runway realisation (FFT + spline), input sampling (NumPy),
  integration (the compiled C call, which ctypes runs without the GIL);
* the 1-minute load average before and after each measurement, and the speed-up of 2 threads on
  the GIL-free compiled call alone (the CPU the shared machine actually offers at that moment).
"""

import argparse
import os
import time

import numpy as np

from sim.montecarlo import monte_carlo
from sim.montecarlo.evaluate import _build_simulator
from sim.model import get_model

CASE = dict(t_end=10.0, dt=1e-3, t_skip=1.0, progress=False, theory=False)


def load() -> float:
    """1-minute load average."""
    return os.getloadavg()[0]


def timed(**kw):
    l0, t0 = load(), time.perf_counter()
    res = monte_carlo("passive", **CASE, **kw)
    wall = time.perf_counter() - t0
    return res, wall, (l0, load())


def breakdown(n: int = 32):
    """Mean time per sample [s] of runway generation, input sampling and the compiled integration."""
    res = monte_carlo("passive", samples=1, seed=0, **CASE)
    cfg = res.config
    sim = _build_simulator(get_model("passive"), cfg, round(cfg.t_end / cfg.dt))
    p = sim.model.parameter_vector(sim.model.params())
    T = sim.time_input()
    t_gen = t_in = t_int = 0.0
    for i in range(n):
        t0 = time.perf_counter()
        rw = cfg.runway(i)
        rw._spline  # noqa: B018  (realisation: FFT grid + spline coefficients)
        t1 = time.perf_counter()
        U = sim.input_sequence(rw)
        t2 = time.perf_counter()
        sim._call_compiled(np.zeros(4), p, U.reshape(sim.n_steps, -1).T, T)
        t3 = time.perf_counter()
        t_gen, t_in, t_int = t_gen + t1 - t0, t_in + t2 - t1, t_int + t3 - t2
    return t_gen / n, t_in / n, t_int / n, _capacity(sim, p, U, T)


def _capacity(sim, p, U, T, n: int = 64) -> float:
    """Speed-up of 2 threads over 1 on the GIL-free compiled call alone: the CPU the machine
    actually offers at the moment (2.0 on two idle cores)."""
    from concurrent.futures import ThreadPoolExecutor

    args = (np.zeros(4), p, U.reshape(sim.n_steps, -1).T, T)
    with ThreadPoolExecutor(2) as pool:
        list(pool.map(lambda _: sim._call_compiled(*args), range(4)))  # second compiled instance
        t0 = time.perf_counter()
        list(pool.map(lambda _: sim._call_compiled(*args), range(n)))
        two = time.perf_counter() - t0
    t0 = time.perf_counter()
    for _ in range(n):
        sim._call_compiled(*args)
    return (time.perf_counter() - t0) / two


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=1024)
    ap.add_argument("--chunk-size", type=int, default=64)
    ap.add_argument("--no-dask", action="store_true")
    a = ap.parse_args()
    n, cs = a.samples, a.chunk_size
    print(f"CPUs available: {len(os.sched_getaffinity(0))}; load average at start {os.getloadavg()}")
    _, w, ld = timed(samples=8, seed=99)
    print(f"warm-up (first run in this process, compile or cache load): {w:.2f} s, load {ld[0]:.2f}->{ld[1]:.2f}")
    g, u, i, cap = breakdown()
    print(f"per sample on 1 thread: runway realisation {1e3 * g:.2f} ms, input sampling {1e3 * u:.2f} ms, "
          f"compiled integration (GIL released) {1e3 * i:.2f} ms; GIL-free share {i / (g + u + i):.0%} -> "
          f"2-thread bound {1 / (1 - i / (g + u + i) / 2):.2f}x")
    print(f"machine capacity now: 2 threads on the GIL-free compiled call alone run {cap:.2f}x faster than 1")
    for threads in (1, 2):
        res, w, ld = timed(samples=n, seed=1, workers=threads, chunk_size=cs)
        print(f"local, {threads} thread(s): {n / w:8.1f} sims/s ({n} samples in {w:.2f} s, chunk {cs}; "
              f"load {ld[0]:.2f}->{ld[1]:.2f})")
    if a.no_dask:
        return
    from sim.montecarlo.dask_backend import close, connect

    for workers in (1, 2):
        t0 = time.perf_counter()
        owner = connect(None, workers)  # the library's LocalCluster (worker environment included)
        start = time.perf_counter() - t0
        try:
            addr = owner.scheduler.address
            _, warm, _ = timed(samples=2 * workers * 8, seed=98, scheduler=addr, chunk_size=8)
            res, w, ld = timed(samples=n, seed=1, scheduler=addr, chunk_size=cs)
        finally:
            close(owner)
        print(f"dask LocalCluster {workers} worker(s): start-up {start:.2f} s, first run on fresh workers "
              f"{warm:.2f} s; steady state {n / w:8.1f} sims/s ({n} samples in {w:.2f} s incl. client connect; "
              f"load {ld[0]:.2f}->{ld[1]:.2f})")


if __name__ == "__main__":
    main()
