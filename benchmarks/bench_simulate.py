"""Benchmark: one passive bump simulation vs SciPy solve_ivp, and a 10 000-variant batch.

Run: ``python benchmarks/bench_simulate.py``.  Prints timings and ratios (not a test).

1. One run (5 s, 1 ms grid, the bump of docs/theory/runway.md) with ``sim.simulate`` (compiled RK4) against
   ``scipy.integrate.solve_ivp`` (RK45 and DOP853, NumPy right-hand side written from docs/theory/gear-models.md)
   at *matched accuracy*: each SciPy method's rtol is tightened until its max state error against a
   very tight reference is no worse than ours.
2. A batch of 10 000 parameter variants (k1, c1, m2 scattered ±20 %) through the Monte Carlo
   batch simulator: one compiled CasADi Function, metrics accumulated inside the RK4 loop (no time
   series kept), two threads.
"""

from __future__ import annotations

import os
import sys
import time

import numpy as np
from scipy.integrate import solve_ivp

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "tests"))
from conftest import PASSIVE_DEFAULTS, quarter_rhs  # noqa: E402

from sim import simulate  # noqa: E402
from sim.runway import Bump  # noqa: E402
from sim.core.model import get_model  # noqa: E402

T = np.arange(0, 5.0005, 1e-3)


def best_of(fn, n=7):
    ts = []
    for _ in range(n):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return min(ts), out


def main():
    rhs = quarter_rhs(PASSIVE_DEFAULTS)
    ref = solve_ivp(rhs, (0, 5), [0, 0, 0, 0], t_eval=T, method="DOP853", rtol=1e-13, atol=1e-15, max_step=2e-3).y
    simulate()  # build + compile once (cached on disk afterwards)
    t_ours, r = best_of(lambda: simulate())
    ours = np.vstack([r.states[n] for n in ("z1", "z2", "z1_dot", "z2_dot")])
    err_ours = np.abs(ours - ref).max()
    print(f"sim.simulate (RK4, {r.info['substeps']} substeps/ms, compiled={r.info['compiled']}): "
          f"{t_ours * 1e3:.3f} ms, max state error {err_ours:.2e}")
    for method in ("RK45", "DOP853"):
        for rtol in (1e-6, 1e-7, 1e-8, 1e-9, 1e-10, 1e-11):
            t_s, sol = best_of(lambda: solve_ivp(rhs, (0, 5), [0, 0, 0, 0], t_eval=T, method=method, rtol=rtol,
                                                 atol=rtol * 1e-2, max_step=1e-2), n=3)
            err = np.abs(sol.y - ref).max()
            if err <= err_ours:
                break
        print(f"solve_ivp {method} at rtol {rtol:g} (error {err:.2e}): {t_s * 1e3:.1f} ms -> "
              f"simulate is {t_s / t_ours:.0f}x faster")

    # batch of 10 000 parameter variants through the Monte Carlo batch simulator (one CasADi
    # Function, metrics accumulated inside the RK4 loop, compiled, 2 threads)
    from sim.montecarlo.engines.rk4 import BatchSimulator

    m = get_model("passive")
    n_var, chunk = 10_000, 250
    rng = np.random.default_rng(1)
    P = np.tile(m.parameter_vector(m.params()), (n_var, 1))
    for name in ("m2", "k1", "c1"):
        P[:, m.parameter_names.index(name)] *= rng.uniform(0.8, 1.2, n_var)
    # Two RK4 steps per ms: from rest over the (C1) bump this is already accurate to ~1e-9 m
    # (checked below against simulate(), which uses the stricter default rule).
    batch = BatchSimulator(m, 5000, 1e-3, substeps=2)
    U = np.broadcast_to(batch.input_sequence(Bump()), (chunk, *batch.input_sequence(Bump()).shape))
    batch.evaluate(np.zeros(4), P[:2], U[:2])  # warm up
    t0 = time.perf_counter()
    out = np.vstack([batch.evaluate(np.zeros(4), P[i:i + chunk], U, n_threads=2) for i in range(0, n_var, chunk)])
    t_b = time.perf_counter() - t0
    k = batch.metric_names.index("peak_body_displacement_m")
    print(f"batch of {n_var} variants (compiled RK4, metrics in-loop, 2 threads): {t_b:.2f} s = "
          f"{t_b / n_var * 1e3:.3f} ms per variant; peak z1 {out[:, k].min():.4f}..{out[:, k].max():.4f} m")
    one = simulate("passive", m.params(**dict(zip(m.parameter_names, P[0]))))
    print(f"check: variant 0 peak z1 {out[0, k]:.12f} m vs simulate() ({one.info['substeps']} steps/ms) "
          f"{one.metrics().peak_body_displacement_m:.12f} m")

if __name__ == "__main__":
    main()
