"""Parameter identification: `sim.identify` against SciPy's least_squares over solve_ivp on the same problem.

Prints figures; not a test.  Run: ``python benchmarks/bench_identify.py [--repeats R] [--no-scipy]
[--json PATH]``.

The problem (issue 36): three parameters (Cd, n, μ) of the nonlinear oleo gear from two 1-s drop
tests at 2.5 and 3.05 m/s sampled at 1 kHz, two channels each (stroke and tyre force: a drop rig's
stroke transducer and platform load cell), Gaussian noise σ = 1 mm and 2 kN given to both
methods, the true values (Cd 0.66, n 1.18, μ 0.07) 10-30 % from the start (the defaults 0.6, 1.1, 0.05).
The records are written by the project's CVODES drop test at rtol 1e-10 (the speed is compared here;
the recovery against an independent SciPy solution is tests/test_identify.py's).

* ``sim.identify``: IPOPT with the Gauss–Newton Hessian and exact derivatives through the RK4 chain
  at the oleo step rule's step.  *Cold*: the first call, compiling (or loading from the disk cache)
  its C libraries, reported as it happened; *warm*: a fresh process with the libraries on disk
  (``--warm-child``, the figure of the issue: <= 10 s on 2 cores), and a repeat in the same process;
* SciPy: ``least_squares`` (trust-region reflective, finite-difference Jacobian '2-point' with a
  relative step of 1e-5, ``x_scale='jac'``) over ``solve_ivp`` (LSODA, rtol 1e-10, atol 1e-12, the
  right-hand side the model's CasADi dynamics compiled to C: the fastest SciPy set-up) at the
  records' times, from the same start with the same weights; its estimates are compared with the
  fit's in standard errors.  (With SciPy's default difference step and rtol 1e-8 the differences
  are the integrator's noise and least_squares stops near its start, μ unchanged.)

Every timing is the median of ``--repeats`` runs, with the 1-minute load average before and after
(the machine is shared: a load above its core count slows every figure).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time
import warnings

import casadi as ca
import numpy as np

from sim.identification import Record, identify
from sim.oleo.drop import drop_initial_state, drop_test, oleo_model

TRUTH = {"Cd": 0.66, "n": 1.18, "mu": 0.07}
NAMES = tuple(TRUTH)
SPEEDS = (2.5, 3.05)
SIGMA = {"stroke": 1e-3, "tyre_force": 2e3}
T_END, DT = 1.0, 1e-3
#: SciPy's set-up: LSODA tolerance, and the finite-difference step relative to the parameter (the
#: default, about 1.5e-8, is below the integrator's error: the differences are noise and the fit
#: stops at its start)
RTOL, DIFF_STEP = 1e-10, 1e-5


def records(seed: int = 0) -> list:
    """The two noisy 1-s records (module docstring)."""
    rng = np.random.default_rng(seed)
    out = []
    for v0 in SPEEDS:
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            r = drop_test("nonlinear", sink_speed=v0, t_end=T_END, dt=DT, rtol=1e-10, atol=1e-12, max_step=1e-4, **TRUTH)
        out.append(Record(r.t, {c: r.outputs[c] + s * rng.standard_normal(r.t.size) for c, s in SIGMA.items()}, v0,
                          name=f"drop_{v0:g}"))
    return out


def run_identify(recs):
    return identify("nonlinear", recs, NAMES, noise=SIGMA)


def scipy_fit(recs):
    """least_squares over solve_ivp (module docstring): (estimates, wall [s], residual evaluations, solve_ivp calls)."""
    from scipy.integrate import solve_ivp
    from scipy.optimize import least_squares

    m = oleo_model("nonlinear")
    x, q = ca.SX.sym("x", len(m.state_names)), ca.SX.sym("p", len(m.parameter_names))
    out = m.dynamics(0.0, x, ca.DM.zeros(len(m.input_names)), q)
    rows = [m.output_names.index(c) for c in SIGMA]
    from sim.numerics.compiled import CompiledFunction

    rhs = CompiledFunction(ca.Function("scipy_rhs", [x, q], [out[0]]))
    outputs = ca.Function("scipy_out", [x, q], [ca.vertcat(*[out[1 + i] for i in rows])]).map(int(T_END / DT) + 1)
    base = m.params()
    idx = [m.parameter_names.index(n) for n in NAMES]
    start = np.array([base.scalar(n) for n in NAMES])
    calls = [0, 0]

    def residual(z):
        calls[0] += 1
        p = m.parameter_vector(base)
        p[idx] = z * start
        res = []
        for r in recs:
            calls[1] += 1
            x0 = drop_initial_state(base, r.sink_speed)
            sol = solve_ivp(lambda t, xx: rhs(xx, p)[0].ravel(), (0.0, r.t[-1]), x0, method="LSODA", t_eval=r.t,
                            rtol=RTOL, atol=RTOL * 1e-2)
            if not sol.success:
                return np.full(sum(rr.t.size for rr in recs) * len(SIGMA), 1e6)
            Y = np.array(outputs(sol.y, p))
            res += [(Y[k] - r.channels[c]) / SIGMA[c] for k, c in enumerate(SIGMA)]
        return np.concatenate(res)

    t0 = time.perf_counter()
    sol = least_squares(residual, np.ones(len(NAMES)), jac="2-point", x_scale="jac", bounds=(0, np.inf),
                        diff_step=DIFF_STEP)
    return dict(zip(NAMES, (sol.x * start).tolist())), time.perf_counter() - t0, calls[0], calls[1], sol.status


def timed(fn, repeats):
    l0, times, out = os.getloadavg()[0], [], None
    for _ in range(repeats):
        t0 = time.perf_counter()
        out = fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times), times, l0, os.getloadavg()[0], out


def warm_child() -> None:
    """One fit in this (fresh) process, the libraries on disk: print its wall time as JSON."""
    recs = records()
    t0 = time.perf_counter()
    r = run_identify(recs)
    print(json.dumps({"wall_s": time.perf_counter() - t0, "estimates": r.estimates, "settings": r.settings}))


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeats", type=int, default=3, help="timed runs per figure (default 3)")
    ap.add_argument("--no-scipy", action="store_true", help="skip the SciPy least_squares runs")
    ap.add_argument("--warm-child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--json", metavar="PATH", help="write the figures to PATH")
    a = ap.parse_args()
    if a.warm_child:
        warm_child()
        return
    print(f"CPUs available: {len(os.sched_getaffinity(0))}; load average at start {os.getloadavg()}")
    recs = records()
    t0 = time.perf_counter()
    r = run_identify(recs)
    cold = time.perf_counter() - t0
    s = r.settings
    print(f"sim.identify, first call: {cold:.2f} s (library {s['library_cache']}, RK4 step {s['step_s']:.3g} s, "
          f"IPOPT iterations {r.iterations}, rounds {[x['step_s'] for x in s['rounds']]})")
    fresh = []
    for _ in range(a.repeats):
        res = subprocess.run([sys.executable, __file__, "--warm-child"], capture_output=True, text=True, check=True)
        fresh.append(json.loads(res.stdout.strip().splitlines()[-1])["wall_s"])
    warm = statistics.median(fresh)
    print(f"sim.identify, warm (fresh process, libraries on disk): {warm:.2f} s (median of {a.repeats}: "
          f"{', '.join(f'{v:.2f}' for v in fresh)} s)")
    med, times, l0, l1, r = timed(lambda: run_identify(recs), a.repeats)
    print(f"sim.identify, repeated in-process: {med:.2f} s (median of {a.repeats}; load {l0:.2f}->{l1:.2f})")
    se = r.uncertainty.std_errors
    print("  estimates: " + ", ".join(f"{n} = {v:.6g} ± {se[n]:.2g} (truth {TRUTH[n]:g})" for n, v in r.estimates.items()))
    out = {"problem": {"params": NAMES, "truth": TRUTH, "sink_speeds_m_s": SPEEDS, "t_end_s": T_END, "dt_s": DT,
                       "noise": SIGMA}, "identify": {"first_call_s": cold, "warm_fresh_process_s": fresh,
                                                     "warm_in_process_s": times, "estimates": r.estimates,
                                                     "std_errors": se, "step_s": s["step_s"]}}
    if not a.no_scipy:
        est, wall, nres, nivp, status = scipy_fit(recs)
        diff = {n: (est[n] - r.estimates[n]) / se[n] for n in NAMES}
        print(f"SciPy least_squares over solve_ivp (LSODA): {wall:.2f} s, {nres} residual evaluations, {nivp} solve_ivp "
              f"runs, status {status}")
        print("  estimates: " + ", ".join(f"{n} = {est[n]:.6g} ({diff[n]:+.2f} standard errors from the fit)" for n in NAMES))
        print(f"ratio SciPy / sim.identify (warm, fresh process): {wall / warm:.1f}x")
        out["scipy"] = {"wall_s": wall, "residual_evaluations": nres, "solve_ivp_runs": nivp, "estimates": est,
                        "difference_in_std_errors": diff, "ratio_to_identify_warm": wall / warm}
    if a.json:
        with open(a.json, "w") as fh:
            json.dump(out, fh, indent=2)


if __name__ == "__main__":
    main()
