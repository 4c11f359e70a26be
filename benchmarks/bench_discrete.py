"""Benchmark: exact discretisation (sim/numerics/exact/) against RK4 and SciPy, one run, a 10 000-variant batch, Monte Carlo.

Run: ``python benchmarks/bench_discrete.py [--variants N] [--rk4-variants N] [--samples N] [--repeats R] [--json PATH]``.
Prints figures (not a test):

1. One passive run over the 0.10 m bump (5 s, 1 ms): ``simulate(method="exact")`` (discretisation, input
   sampling and the NumPy recursion), ``simulate()`` (compiled RK4, its default substeps) and ``scipy.integrate.solve_ivp``
   (DOP853, rtol tightened until its state error is no worse than the exact run's, at most 1e-12), with each
   one's max state error relative to the state's peak against a CVODES run at rtol 1e-12.
2. The batch of bench_simulate.py: N variants (k1, c1, m2 scattered ±20 %) on the default bump, metrics only, on 1 and
   2 threads: :class:`~sim.montecarlo.engines.exact.DiscreteBatch` (compiled loop, sim/numerics/exact/kernel.py; the
   discretisation of every variant included) against today's compiled RK4 :class:`~sim.montecarlo.engines.rk4.BatchSimulator`
   (2 steps per ms, as bench_simulate.py, on the first ``--rk4-variants``), the NumPy block recursion it replaces, and
   one solve_ivp run of section 1 per variant.
3. Monte Carlo: 10 s class-C samples at 1 ms, 1 and 2 threads: ``DiscreteBatch.evaluate_runways`` (per-phase matrices,
   spline coefficients read directly; the realisations are built beforehand) beside the RK4 batch with its input
   sequences prepared beforehand, and the NumPy 22-point sub-grid path it replaces (8 samples).

Every figure is the median of ``--repeats`` runs; the 1-minute load average is printed before and after each (the
machine may be shared: a load above the core count slows every figure).
"""

from __future__ import annotations

import argparse
import json
import os
import time

import numpy as np
from scipy.integrate import solve_ivp

from sim import simulate
from sim.numerics.exact.discretise import input_substeps_for
from sim.core.model import get_model
from sim.montecarlo.engines.rk4 import BatchSimulator
from sim.montecarlo.engines.substeps import choose_substeps
from sim.montecarlo.engines.exact import DiscreteBatch
from sim.runway import Bump, RandomRunway


def load() -> float:
    """1-minute load average."""
    return os.getloadavg()[0]


def median_time(fn, repeats: int):
    """Median wall time [s] of ``repeats`` calls, the last result, and the load average before and after."""
    l0, ts, out = load(), [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return float(np.median(ts)), out, (l0, load())


def variants(m, n: int, seed: int = 1) -> np.ndarray:
    rng = np.random.default_rng(seed)
    P = np.tile(m.parameter_vector(m.params()), (n, 1))
    for name in ("m2", "k1", "c1"):
        P[:, m.parameter_names.index(name)] *= rng.uniform(0.8, 1.2, n)
    return P


def one_run(repeats: int) -> dict:
    m = get_model("passive")
    bump = Bump(height=0.10)
    names = m.state_names
    ref = simulate(m, runway=bump, method="cvodes", rtol=1e-12, atol=1e-16)
    R = np.vstack([ref[n] for n in names])
    peaks = np.abs(R).max(axis=1, keepdims=True)

    def err(X):
        return float((np.abs(X - R) / peaks).max())

    simulate(m, runway=bump, method="exact"), simulate(m, runway=bump)  # warm up (RK4: compile once)
    t_ex, r_ex, l_ex = median_time(lambda: simulate(m, runway=bump, method="exact"), repeats)
    t_rk, r_rk, l_rk = median_time(lambda: simulate(m, runway=bump), repeats)
    e_ex = err(np.vstack([r_ex[n] for n in names]))
    e_rk = err(np.vstack([r_rk[n] for n in names]))
    A, B = (np.array(v) for v in m.jacobians(np.zeros(4), np.zeros(2), m.parameter_vector(m.params())))

    def rhs(t, x):
        y, yd = bump.sample(np.array([t]))
        return A @ x + B @ np.array([y[0], yd[0]])

    # a NumPy right-hand side as a SciPy user would write it (the bump in closed form)
    w, h, t0 = 2 * np.pi * bump.speed / bump.length, bump.height, bump.start

    def rhs_np(t, x):
        on = t0 <= t <= t0 + bump.length / bump.speed
        u = np.array([h / 2 * (1 - np.cos(w * (t - t0))), h / 2 * w * np.sin(w * (t - t0))]) if on else np.zeros(2)
        return A @ x + B @ u

    for rtol in (1e-8, 1e-9, 1e-10, 1e-11, 1e-12):
        t_sp, sol, l_sp = median_time(lambda: solve_ivp(rhs_np, (0, 5), np.zeros(4), method="DOP853", t_eval=ref.t,
                                                        rtol=rtol, atol=rtol * 1e-4, max_step=1e-2), max(1, repeats // 2))
        e_sp = err(sol.y)
        if e_sp <= e_ex:
            break
    out = {"exact_ms": 1e3 * t_ex, "exact_error": e_ex, "exact_wall_ms": 1e3 * r_ex.info["wall_time_s"],
           "rk4_ms": 1e3 * t_rk, "rk4_error": e_rk, "rk4_substeps": r_rk.info["substeps"],
           "scipy_dop853_ms": 1e3 * t_sp, "scipy_dop853_rtol": rtol, "scipy_dop853_error": e_sp,
           "load": [l_ex, l_rk, l_sp]}
    print(f"1. one 5 s bump run (errors relative to each state's peak, against CVODES at rtol 1e-12)\n"
          f"   exact: {out['exact_ms']:.2f} ms (the recursion with discretisation and input sampling: "
          f"{out['exact_wall_ms']:.2f} ms), error {e_ex:.1e}  load {l_ex[0]:.2f}->{l_ex[1]:.2f}\n"
          f"   RK4 compiled ({out['rk4_substeps']} steps/ms): {out['rk4_ms']:.2f} ms, error {e_rk:.1e}  "
          f"load {l_rk[0]:.2f}->{l_rk[1]:.2f}\n"
          f"   solve_ivp DOP853 rtol {rtol:g}: {out['scipy_dop853_ms']:.1f} ms, error {e_sp:.1e}  -> exact is "
          f"{t_sp / t_ex:.0f}x faster than SciPy, RK4/exact time {t_rk / t_ex:.2f}")
    return out


def batch(n_var: int, n_rk4: int, repeats: int, scipy_ms: float) -> dict:
    m = get_model("passive")
    P = variants(m, n_var)
    x0 = np.zeros(4)
    ex = DiscreteBatch(m, 5000, 1e-3)
    ex_np = DiscreteBatch(m, 5000, 1e-3, compiled=False)
    U = ex.input_sequence(Bump())
    rk = BatchSimulator(m, 5000, 1e-3, substeps=2)
    chunk = 250
    Ur = np.broadcast_to(rk.input_sequence(Bump()), (chunk, *rk.input_sequence(Bump()).shape))
    Pr = P[:n_rk4]
    ex.evaluate(x0, P[:16], U), rk.evaluate(x0, P[:2], Ur[:2])   # warm up (compile once)
    n_np = min(n_var, 512)
    t_np, _, l_np = median_time(lambda: ex_np.evaluate(x0, P[:n_np], U, n_threads=2), repeats)
    out = {"variants": n_var, "rk4_variants": n_rk4, "exact_numpy_ms_per_variant_2t": 1e3 * t_np / n_np,
           "load_numpy_2t": l_np}
    print(f"2. batch of {n_var} five-second variants on the bump (metrics only; RK4 on {n_rk4} of them)\n"
          f"   exact, NumPy block recursion (before; {n_np} variants, 2 threads): {1e3 * t_np / n_np:.3f} ms/variant "
          f"(load {l_np[0]:.2f}->{l_np[1]:.2f})")
    for th in (1, 2):
        t_e, a, l_e = median_time(lambda: ex.evaluate(x0, P, U, n_threads=th), repeats)
        t_r, b, l_r = median_time(lambda: np.vstack([rk.evaluate(x0, Pr[i:i + chunk], Ur[:len(Pr[i:i + chunk])],
                                                                 n_threads=th) for i in range(0, n_rk4, chunk)]), repeats)
        e_ms, r_ms = 1e3 * t_e / n_var, 1e3 * t_r / n_rk4
        out[f"exact_ms_per_variant_{th}t"], out[f"rk4_ms_per_variant_{th}t"] = e_ms, r_ms
        out[f"load_{th}t"] = [l_e, l_r]
        print(f"   {th} thread(s): exact compiled {e_ms:.4f} ms/variant (load {l_e[0]:.2f}->{l_e[1]:.2f}), "
              f"RK4 compiled {r_ms:.4f} ms/variant (load {l_r[0]:.2f}->{l_r[1]:.2f}): RK4/exact {r_ms / e_ms:.1f}x, "
              f"solve_ivp (one run, section 1)/exact {scipy_ms / e_ms:.0f}x")
    out["max_metric_difference_rk4_vs_exact"] = float((np.abs(a[:n_rk4] - b) / np.abs(b).max(axis=0)).max())
    print(f"   largest metric difference RK4 vs exact (relative to the metric's largest value): "
          f"{out['max_metric_difference_rk4_vs_exact']:.1e}")
    return out


def monte_carlo(n: int, repeats: int) -> dict:
    m = get_model("passive")
    P = variants(m, n, seed=4)
    x0 = np.zeros(4)
    runways = [RandomRunway("C", duration=10.0, seed=i) for i in range(n)]
    for r in runways:   # the realisations themselves (FFT, spline coefficients) are the sampler's work, not measured
        r._spline
    s = input_substeps_for(runways[:1], 1e-3, 10.0)
    ex = DiscreteBatch(m, 10_000, 1e-3, t_skip=1.0, input_substeps=s)
    ex_np = DiscreteBatch(m, 10_000, 1e-3, t_skip=1.0, input_substeps=s, compiled=False)
    rk = BatchSimulator(m, 10_000, 1e-3, choose_substeps(m, P, x0, 1e-3), t_skip=1.0)
    Ur = np.stack([rk.input_sequence(r) for r in runways])
    ex.evaluate_runways(x0, P[:8], runways[:8]), rk.evaluate(x0, P[:2], Ur[:2])
    n_np = min(n, 8)
    t_np, a_np, l_np = median_time(lambda: ex_np.evaluate_runways(x0, P[:n_np], runways[:n_np]), 1)
    out = {"samples": n, "rk4_substeps": rk.substeps, "exact_numpy_subgrid_ms_per_sample_1t": 1e3 * t_np / n_np,
           "load_numpy": l_np}
    print(f"3. Monte Carlo: {n} samples of 10 s, class C at 55 m/s, 1 ms; exact: spline coefficients read directly "
          f"(per-phase matrices), RK4: its input sequences prepared beforehand (integration only)\n"
          f"   exact, NumPy on the {s}-point sub-grid with its sampling (before; {n_np} samples, 1 thread): "
          f"{1e3 * t_np / n_np:.2f} ms/sample (load {l_np[0]:.2f}->{l_np[1]:.2f})")
    for th in (1, 2):
        t_e, a, l_e = median_time(lambda: ex.evaluate_runways(x0, P, runways, n_threads=th), repeats)
        t_r, b, l_r = median_time(lambda: rk.evaluate(x0, P, Ur, n_threads=th), repeats)
        out[f"exact_ms_per_sample_{th}t"], out[f"rk4_ms_per_sample_{th}t"] = 1e3 * t_e / n, 1e3 * t_r / n
        out[f"load_{th}t"] = [l_e, l_r]
        print(f"   {th} thread(s): exact {1e3 * t_e / n:.3f} ms/sample = {n / t_e:.0f} samples/s (load "
              f"{l_e[0]:.2f}->{l_e[1]:.2f}), RK4 ({rk.substeps} steps/ms) {1e3 * t_r / n:.3f} ms/sample (load "
              f"{l_r[0]:.2f}->{l_r[1]:.2f}): RK4/exact {t_r / t_e:.1f}x")
    out["max_metric_difference_exact_vs_numpy_subgrid"] = float((np.abs(a[:n_np] - a_np) / np.abs(a_np).max(axis=0)).max())
    out["max_metric_difference_rk4_vs_exact"] = float((np.abs(a - b) / np.abs(a).max(axis=0)).max())
    print(f"   largest metric difference, relative to the metric's largest value: exact vs NumPy sub-grid "
          f"{out['max_metric_difference_exact_vs_numpy_subgrid']:.1e}, "
          f"RK4 vs exact {out['max_metric_difference_rk4_vs_exact']:.1e}")
    return out


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--variants", type=int, default=10_000, help="variants of the batch (default 10 000)")
    ap.add_argument("--rk4-variants", type=int, default=2000, help="variants of the RK4 batch (default 2000)")
    ap.add_argument("--samples", type=int, default=256, help="Monte Carlo samples (default 256)")
    ap.add_argument("--repeats", type=int, default=3, help="runs per figure, the median is reported (default 3)")
    ap.add_argument("--json", metavar="PATH", help="write every figure to this JSON file")
    args = ap.parse_args(argv)
    first = one_run(max(3, args.repeats))
    figures = {"cpu_count": os.cpu_count(), "one_run": first,
               "batch": batch(args.variants, min(args.rk4_variants, args.variants), args.repeats, first["scipy_dop853_ms"]),
               "monte_carlo": monte_carlo(args.samples, args.repeats)}
    if args.json:
        with open(args.json, "w") as fh:
            json.dump(figures, fh, indent=2)
        print(f"figures written to {args.json}")


if __name__ == "__main__":
    main()
