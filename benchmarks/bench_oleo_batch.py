"""Per-sample cost of the nonlinear oleo gear in Monte Carlo: CVODES path vs the fixed-step batch, SciPy beside.

Prints figures; not a test.  Run: ``python benchmarks/bench_oleo_batch.py [--samples N] [--repeats R]
[--json PATH]``.

The case is the Monte Carlo nominal of the oleo gear: class C, 55 m/s, 10 s at dt = 1 ms, RMS from
1 s, lift ratio 0 (full weight), default parameters, each sample from its static equilibrium.

* fixed-step batch: :class:`~sim.montecarlo.engines.oleo_rk4.OleoBatchSimulator` at the oleo step rule's
  substeps, one thread; per-sample time = wall time of ``evaluate_runways`` on N samples / N
  (static-equilibrium solve, runway realisation and sampling, compiled integration), after a warm-up
  that compiles (or loads) the C library; the build/compile time is reported separately;
* CVODES path: :class:`~sim.montecarlo.engines.cvodes.CvodesBatchSimulator` (rtol 1e-8), one thread,
  on the first of the N samples;
* SciPy: ``solve_ivp`` (LSODA, the adaptive stiff/non-stiff switcher a user would pick for this
  model) on the same sample, with the right-hand side and the runway spline compiled to C (one ctypes
  call per evaluation: the fastest SciPy set-up, not a Python RHS), metrics from the 1 ms output
  grid, at the loosest rtol of 1e-6, 1e-7, 1e-8 whose metrics are within 1e-4 of the CVODES path
  ("matched accuracy"); one run each (a 10 s LSODA run takes tens of seconds).

Every figure is the median of ``--repeats`` runs (>= 3), with the 1-minute load average before and
after each timed block (the machine is shared: a load above its core count slows every figure).

``--accuracy`` instead measures the error against the step (the table of docs/guide/montecarlo.md):
the worst relative metric difference against CVODES at rtol 1e-10 of three 2 s taxi runs and of the
drop-test figures, per parameter set, at several substep counts (several minutes).
"""

import argparse
import json
import os
import statistics
import time

import casadi as ca
import numpy as np

from sim.numerics.compiled import CompiledFunction
from sim.core.model import Model
from sim.montecarlo.config import MonteCarloConfig
from sim.montecarlo.engines.cvodes import CvodesBatchSimulator
from sim.montecarlo.engines.oleo_rk4 import OleoBatchSimulator, run_substeps

DT, T_SKIP, SPEED = 1e-3, 1.0, 55.0


def load() -> float:
    """1-minute load average."""
    return os.getloadavg()[0]


def timed(fn, repeats: int):
    """(median wall time [s], all times, load before, load after, last result) of ``fn()``."""
    l0, times, out = load(), [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times, l0, load(), out


def case(samples: int, t_end: float):
    m = Model("nonlinear")
    prm = m.params(None, lam=0.0)
    m = m.fit(prm)
    P = np.tile(m.parameter_vector(prm), (samples, 1))
    cfg = MonteCarloConfig(m.name, samples, 0, "C", SPEED, t_end, DT, min(T_SKIP, t_end / 4), 1, samples)
    return m, P, cfg


def scipy_metrics(m, p, x0, runway, signals, rtol, t_end, t_skip):
    """Metrics of one sample by solve_ivp LSODA (compiled RHS), about the equilibrium, as the batches define them."""
    from scipy.integrate import solve_ivp

    from sim.montecarlo.engines.cvodes import _metrics
    from sim.montecarlo.signals import signal_expressions

    t, x = ca.SX.sym("t"), ca.SX.sym("x", len(m.state_names))
    y, yd = runway.expr(t)
    u = ca.vertcat(y, yd)
    rhs = CompiledFunction(ca.Function("scipy_rhs", [t, x], [m.dynamics(t, x, u, p)[0]]))
    n = round(t_end / DT)
    grid = DT * np.arange(n + 1)
    t0 = time.perf_counter()
    sol = solve_ivp(lambda tt, xx: rhs(np.array([tt]), xx)[0].ravel(), (0.0, t_end), x0, method="LSODA",
                    t_eval=grid, rtol=rtol, atol=rtol * 1e-2)
    wall = time.perf_counter() - t0
    zfun = ca.Function("z", [t, x], [signal_expressions(m, signals, x, m.dynamics(t, x, u, p), p)])
    Z = np.array(zfun.map(n + 1)(grid[None, :], sol.y))
    zeq = np.array(ca.Function("zeq", [x], [signal_expressions(m, signals, x, m.dynamics(0, x, ca.DM.zeros(2), p),
                                                                p)])(x0)).ravel()
    return _metrics((Z - zeq[:, None])[None], DT, t_skip, n)[0], wall, sol.nfev


TAXI_SETS = {"default": {}, "mu=0.1": {"mu": 0.1}, "v_eps=5mm/s": {"v_eps": 0.005}, "Ao=2e-4": {"Ao": 2e-4},
             "m2=130": {"m2": 130.0}, "lam=0.5": {"lam": 0.5}}
DROP_CASES = {"default": {}, "3.66 m/s": {"sink_speed": 3.66}, "mu=0.1": {"mu": 0.1}, "v_eps=5mm/s": {"v_eps": 0.005},
              "Ao=3e-4": {"Ao": 3e-4}, "recoil": {"recoil": 1.0}, "k2q=2e7": {"k2q": 2e7},
              "1.83 m/s, 9180 kg": {"sink_speed": 1.83, "m1": 9180.0}, "bottoming, lam=0.5": {"lift_ratio": 0.5}}
DROP_FIGURES = ("peak_strut_force_n", "peak_tyre_force_n", "max_stroke_m", "strut_efficiency", "compression_strut_work_j")


def accuracy() -> dict:
    """Worst relative metric error against tight CVODES per parameter set and substep count, with h·max(|λ|, ω_in)."""
    import math
    import warnings

    import sim.montecarlo.engines.cvodes as cb
    from sim.oleo.drop import drop_test
    from sim.oleo.fixed_step import fastest_rate, fixed_step_drop

    res = {"taxi": {}, "drop": {}}
    w_in = 2 * math.pi * SPEED * 10.0
    for name, ov in TAXI_SETS.items():
        m = Model("nonlinear")
        prm = m.params(None, **{"lam": 0.0, **ov})
        m = m.fit(prm)
        P = np.tile(m.parameter_vector(prm), (3, 1))
        cfg = MonteCarloConfig(m.name, 3, 0, "C", SPEED, 2.0, DT, 0.5, 1, 3)
        rws = [cfg.runway(i) for i in range(3)]
        old, (cb.RTOL, cb.ATOL) = (cb.RTOL, cb.ATOL), (1e-10, 1e-12)
        try:
            ref = CvodesBatchSimulator(m, 2000, DT, 0.5, SPEED, rws[0].grid_spacing,
                                       rws[0].realisation_length).evaluate_runways(None, P, rws)
        finally:
            cb.RTOL, cb.ATOL = old
        rate = max(fastest_rate(m, P[0]), w_in)
        row = {}
        for s in (2, 4, 8, 16, 32):
            got = OleoBatchSimulator(m, 2000, DT, s, 0.5).evaluate_runways(None, P, rws)
            row[s] = (DT / s * rate, float(np.max(np.abs(got / ref - 1))))
        res["taxi"][name] = row
        print(f"taxi {name:18s}", "  ".join(f"h·rate {hl:.2f}: {e:.1e}" for hl, e in row.values()), flush=True)
    for name, ov in DROP_CASES.items():
        rd = drop_test(rtol=1e-10, atol=1e-12, max_step=2e-4, **ov)
        ref = {**rd.figures(), "dissipated_j": float(rd.energy.dissipated[-1])}
        row = {}
        for s in (4, 8, 16, 32):
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                r = fixed_step_drop(substeps_per_ms=s, **ov)
            f = {**r.figures(), "dissipated_j": float(r.energy.dissipated[-1])}
            row[s] = (r.info["h_lambda"], max(abs(f[k] / ref[k] - 1) for k in (*DROP_FIGURES, "dissipated_j")))
        res["drop"][name] = row
        print(f"drop {name:18s}", "  ".join(f"h·|λ| {hl:.2f}: {e:.1e}" for hl, e in row.values()), flush=True)
    return res


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=8, help="samples per fixed-step timing (default 8)")
    ap.add_argument("--repeats", type=int, default=3, help="timed runs per figure, >= 3 (default 3)")
    ap.add_argument("--no-scipy", action="store_true", help="skip the SciPy LSODA runs")
    ap.add_argument("--t-end", type=float, default=10.0, help="run length [s] (default 10; shorter for a quick look)")
    ap.add_argument("--accuracy", action="store_true", help="measure the error against the step instead")
    ap.add_argument("--json", metavar="PATH", help="write the figures to PATH")
    a = ap.parse_args()
    if a.repeats < 3 or a.samples < 1:
        ap.error("--repeats must be >= 3 and --samples >= 1")
    print(f"CPUs available: {len(os.sched_getaffinity(0))}; load average at start {os.getloadavg()}")
    if a.accuracy:
        res = accuracy()
        if a.json:
            with open(a.json, "w") as fh:
                json.dump(res, fh, indent=2)
        return
    m, P, cfg = case(a.samples, a.t_end)
    runways = [cfg.runway(i) for i in range(a.samples)]
    n, t_end, t_skip = round(a.t_end / DT), cfg.t_end, cfg.t_skip
    out = {"case": {"model": m.name, "roughness": "C", "speed_m_s": SPEED, "t_end_s": t_end, "dt_s": DT,
                    "t_skip_s": t_skip, "lam": 0.0, "samples": a.samples, "repeats": a.repeats}}

    t0 = time.perf_counter()
    s = run_substeps(m, P, DT, SPEED)
    t1 = time.perf_counter()
    fixed = OleoBatchSimulator(m, n, DT, s, t_skip)
    fixed.evaluate_runways(None, P[:1], runways[:1])  # warm-up: compiled library loaded, plans built
    t2 = time.perf_counter()
    print(f"fixed-step batch: {s} RK4 steps per ms (h = {1e3 * DT / s:.4f} ms); step rule {t1 - t0:.2f} s, "
          f"build + compile (or cache load) + first sample {t2 - t1:.2f} s")
    med, times, l0, l1, got = timed(lambda: fixed.evaluate_runways(None, P, runways, n_threads=1), a.repeats)
    per_fixed = med / a.samples
    print(f"fixed-step batch, 1 thread: {1e3 * per_fixed:.1f} ms per {t_end:g} s sample (median of {a.repeats} runs of "
          f"{a.samples}: {', '.join(f'{v:.2f}' for v in times)} s; load {l0:.2f}->{l1:.2f})")
    eq_med, _, _, _, _ = timed(lambda: fixed.initial_states(P), a.repeats)
    print(f"  of which the static-equilibrium solves: {1e3 * eq_med / a.samples:.1f} ms per sample")
    out["fixed"] = {"per_simulated_second_s": per_fixed / t_end, "substeps": s, "h_s": DT / s, "rule_s": t1 - t0,
                    "build_and_first_sample_s": t2 - t1,
                    "per_sample_s": per_fixed, "runs_s": times, "equilibrium_per_sample_s": eq_med / a.samples,
                    "load": [l0, l1]}

    rw0 = runways[0]
    cv = CvodesBatchSimulator(m, n, DT, t_skip, SPEED, rw0.grid_spacing, rw0.realisation_length)
    med, times, l0, l1, ref = timed(lambda: cv.evaluate_runways(None, P[:1], runways[:1]), a.repeats)
    print(f"CVODES path, 1 thread: {med:.2f} s per {t_end:g} s sample ({med / t_end:.3f} s per simulated second; "
          f"median "
          f"of {a.repeats}: {', '.join(f'{v:.2f}' for v in times)} s; load {l0:.2f}->{l1:.2f})")
    err = float(np.max(np.abs(got[0] / ref[0] - 1)))
    print(f"ratio CVODES / fixed-step per sample: {med / per_fixed:.0f}x; fixed-step metrics vs CVODES: max "
          f"relative difference {err:.2e} over the {len(ref[0])} metrics")
    out["cvodes"] = {"per_simulated_second_s": med / t_end, "per_sample_s": med, "runs_s": times, "load": [l0, l1]}
    out["ratio_cvodes_over_fixed"] = med / per_fixed
    out["fixed_vs_cvodes_max_rel"] = err

    if not a.no_scipy:
        x0 = fixed.initial_states(P[:1])[0]
        rows = []
        for rtol in (1e-6, 1e-7, 1e-8):
            l0 = load()
            mets, wall, nfev = scipy_metrics(m, P[0], x0, rw0, fixed.signals, rtol, t_end, t_skip)
            e = float(np.max(np.abs(mets / ref[0] - 1)))
            rows.append({"rtol": rtol, "wall_s": wall, "nfev": int(nfev), "max_rel_vs_cvodes": e, "load": [l0, load()]})
            print(f"SciPy solve_ivp LSODA rtol {rtol:g}: {wall:.2f} s, {nfev} RHS evaluations, metrics vs CVODES "
                  f"{e:.2e} (load {l0:.2f}->{load():.2f})")
            if e <= 1e-4:
                break
        matched = next((r for r in rows if r["max_rel_vs_cvodes"] <= 1e-4), None)
        if matched:
            print(f"SciPy at matched accuracy (rtol {matched['rtol']:g}): {matched['wall_s']:.2f} s per sample, "
                  f"{matched['wall_s'] / per_fixed:.0f}x the fixed-step batch")
        out["scipy_lsoda"] = {"runs": rows, "matched": matched}
    out["load_end"] = load()
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=2)
        print(f"wrote {a.json}")


if __name__ == "__main__":
    main()
