"""Throughput of linear passive random-runway simulations (10 s at 1 ms), local and Dask.

Prints figures; not a test.  Run: ``python benchmarks/bench_montecarlo.py [--samples N]``.
"""

import argparse
import os
import time

from sim.montecarlo import monte_carlo


def rate(**kw):
    t0 = time.perf_counter()
    res = monte_carlo("passive", t_end=10.0, dt=1e-3, progress=False, theory=False, **kw)
    return res.table.shape[0] / (time.perf_counter() - t0)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--samples", type=int, default=256)
    a = ap.parse_args()
    n = a.samples
    rate(samples=8, seed=99)  # compile + warm the cache
    print(f"CPUs available: {len(os.sched_getaffinity(0))}")
    for threads in (1, 2):
        print(f"local, {threads} thread(s): {rate(samples=n, seed=1, workers=threads):8.1f} sims/s "
              "(10 s at 1 ms, incl. runway generation)")
    d1 = rate(samples=n, seed=1, backend="dask", workers=1, chunk_size=16)
    d2 = rate(samples=n, seed=1, backend="dask", workers=2, chunk_size=16)
    print(f"dask LocalCluster 1 worker: {d1:8.1f} sims/s (incl. cluster start-up)")
    print(f"dask LocalCluster 2 workers: {d2:8.1f} sims/s; speedup 2 vs 1 = {d2 / d1:.2f}x")


if __name__ == "__main__":
    main()
