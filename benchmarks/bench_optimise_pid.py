"""Benchmark: optimise_pid() vs the peer approach (SciPy Nelder–Mead over solve_ivp).

The peer approach is what a Python user would write without this package: the servo-jack PID
closed loop as a NumPy right-hand side written here from docs/theory/gear-models.md (jack in series with the
strut, explicit valve flow from the quadratic the algebraic jack-pressure loop gives, spool lag
and saturation, PID with 2 ms filtered derivative and clamping anti-windup), the objective
∫ z1''² dt over the 0.10 m bump for 10 s by ``scipy.integrate.solve_ivp`` (RK45, rtol 1e-6,
atol 1e-9, with the objective as a quadrature state), and ``scipy.optimize.minimize``
(Nelder–Mead) from the same Ziegler–Nichols start, with quadratic penalties for the peak
stroke (0.15 m), the unsaturated spool command (xv_max) and the stability margin (largest real
part of the eigenvalues of the loop linearised at rest by central differences ≤ −0.1 1/s, as in
optimise_pid), gains kept ≥ 0 by |θ|.

Both final points are re-evaluated with the same 1 ms ``simulate()`` run so the objectives are
compared on equal terms.  Usage: ``python benchmarks/bench_optimise_pid.py [--maxfev N]``.
"""

from __future__ import annotations

import argparse
import os
import math
import time

import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize

# defaults (docs: theory/gear-models, passive gear, actuators, PID controller)
M1, M2, K1, C1, K2, C2 = 8800.0, 260.0, 324578.6, 37411.0, 1.0e6, 3711.6
PS, PR, RHO, CD, W, XV_MAX, TAU_V, AJ, G = 20.7e6, 0.345e6, 850.0, 0.61, 1e-2, 2e-3, 5e-3, 8.2041e-3, 9.81
TAU_F = 2e-3
H, L, V, T0 = 0.10, 44.0, 55.0, 0.5
STROKE_LIMIT = 0.15
MARGIN = 0.1      # 1/s: optimise_pid's default stability margin, Re λ ≤ −0.1
#: the seed's tuning, the problem the peer solves here (∫ z1''² dt, decay margin, never-saturating command)
SEED_TUNING = dict(objective="ise", damping_floor=None, settle_window=None, command_headroom=1.0)


def bump(t):
    """1-cosine bump y, y' [m, m/s] (docs/theory/runway.md)."""
    w = 2 * math.pi * V / L
    if T0 <= t <= T0 + L / V:
        return H / 2 * (1 - math.cos(w * (t - T0))), H / 2 * w * math.sin(w * (t - T0))
    return 0.0, 0.0


def closed_loop(kp, ki, kd):
    """RHS f(t, x) of x = [z1, z2, z1', z2', xv, d, xi, ef, ∫z1''²], and the outputs used."""
    pj0 = M1 * G / AJ
    b = C1 / AJ ** 2                       # Pa per (m³/s): strut damping seen by the jack flow

    def parts(t, x):
        z1, z2, v1, v2, xv, d, xi, ef = x[:8]
        y, yd = bump(t)
        e = -z1                            # r = 0, body-displacement feedback
        u_raw = kp * e + ki * xi + kd * (e - ef) / TAU_F
        u = min(max(u_raw, -XV_MAX), XV_MAX)
        hold = (u_raw >= XV_MAX and e > 0) or (u_raw <= -XV_MAX and e < 0)
        fs0 = K1 * (z2 - z1 + d) + C1 * (v2 - v1)   # strut force without the flow term c1 d'
        a = CD * W * abs(xv) * math.sqrt(2 / RHO)
        if xv >= 0:                        # supply -> jack: Q = a sqrt(Ps - Pj), Pj = Pj0 + (fs0 + b Aj Q)/Aj
            dlt = max(PS - pj0 - fs0 / AJ, 0.0)
            q = (-a * a * b + math.sqrt(a ** 4 * b * b + 4 * a * a * dlt)) / 2
        else:                              # jack -> reservoir: Q = -a sqrt(Pj - Pr)
            dlt = max(pj0 + fs0 / AJ - PR, 0.0)
            q = -(-a * a * b + math.sqrt(a ** 4 * b * b + 4 * a * a * dlt)) / 2
        dd = q / AJ
        fs = fs0 + C1 * dd
        acc1 = fs / M1
        acc2 = (-fs + K2 * (y - z2) + C2 * (yd - v2)) / M2
        return (np.array([v1, v2, acc1, acc2, (u - xv) / TAU_V, dd, 0.0 if hold else e, (e - ef) / TAU_F,
                          acc1 * acc1]), z1 - z2, u_raw)

    return parts


def max_real_eigenvalue(kp, ki, kd) -> float:
    """Largest Re λ [1/s] of the loop linearised at rest (central differences of the NumPy RHS)."""
    parts = closed_loop(kp, ki, kd)
    n, eps = 8, 1e-9
    A = np.zeros((n, n))
    for j in range(n):
        e = np.zeros(9)
        e[j] = eps
        A[:, j] = (parts(0.0, e)[0][:n] - parts(0.0, -e)[0][:n]) / (2 * eps)
    return float(np.linalg.eigvals(A).real.max())


def peer_objective(theta, scale, counter):
    """ISE + penalties of the gains |θ|·scale by solve_ivp (the peer's objective)."""
    kp, ki, kd = np.abs(theta) * scale
    parts = closed_loop(kp, ki, kd)
    sol = solve_ivp(lambda t, x: parts(t, x)[0], (0.0, 10.0), np.zeros(9), method="RK45", rtol=1e-6, atol=1e-9,
                    t_eval=np.arange(0.0, 10.0 + 1e-9, 2e-3))
    counter[0] += 1
    if not sol.success:
        return 1e6
    stroke = np.abs(sol.y[0] - sol.y[1]).max()
    raw = max(abs(parts(t, x)[2]) for t, x in zip(sol.t, sol.y.T))
    pen = max(stroke / STROKE_LIMIT - 1, 0) ** 2 + max(raw / XV_MAX - 1, 0) ** 2 \
        + max(max_real_eigenvalue(kp, ki, kd) + MARGIN, 0) ** 2
    return float(sol.y[8, -1] + 1e3 * pen)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--maxfev", type=int, default=120, help="Nelder-Mead evaluation limit (default 120)")
    args = ap.parse_args(argv)
    from sim import Bump, simulate
    from sim.active.optimise import optimise_pid
    from sim.active.ziegler_nichols import ziegler_nichols

    # cold: an empty compiled-library cache, as on a fresh CI machine (design target: <= 30 s)
    import tempfile

    with tempfile.TemporaryDirectory() as cold_cache:
        old = os.environ.get("LANDING_GEAR_CACHE")
        os.environ["LANDING_GEAR_CACHE"] = cold_cache
        try:
            t0 = time.perf_counter()
            r_cold = optimise_pid("active", **SEED_TUNING)
            t_cold = time.perf_counter() - t0
        finally:
            if old is None:
                os.environ.pop("LANDING_GEAR_CACHE")
            else:
                os.environ["LANDING_GEAR_CACHE"] = old
    print(f"optimise_pid cold (empty cache): {t_cold:.1f} s total, timings {r_cold.timings}, {r_cold.status}")
    t0 = time.perf_counter()
    r = optimise_pid("active", **SEED_TUNING)
    t_ipopt = time.perf_counter() - t0
    zn = ziegler_nichols("active", confirm=False)
    scale = np.array([zn.kp, zn.ki, zn.kd])
    counter = [0]
    t0 = time.perf_counter()
    nm = minimize(peer_objective, np.ones(3), args=(scale, counter), method="Nelder-Mead",
                  options={"maxfev": args.maxfev, "xatol": 1e-4, "fatol": 1e-6})
    t_nm = time.perf_counter() - t0

    def ise(kp, ki, kd):
        s = simulate("active", runway=Bump(0.10), t_end=10.0, Kp=kp, Ki=ki, Kd=kd, require_stable=0)
        return float(np.trapezoid(s.outputs["body_acceleration"] ** 2, s.t)), float(np.abs(s.outputs["stroke"]).max()), \
            float(np.abs(s.outputs["control_raw"]).max())

    g_nm = np.abs(nm.x) * scale
    j_ip, j_nm, j_zn = ise(r.kp, r.ki, r.kd), ise(*g_nm), ise(*scale)
    print(f"optimise_pid (IPOPT, exact AD): {t_ipopt:7.1f} s  cache {r.timings['cache']}, {r.iterations} iterations, "
          f"status {r.status}; gains {r.kp:.5g} {r.ki:.5g} {r.kd:.5g}")
    print(f"Nelder-Mead over solve_ivp    : {t_nm:7.1f} s  {counter[0]} simulations, {nm.nit} iterations, "
          f"message {nm.message!r}; gains {g_nm[0]:.5g} {g_nm[1]:.5g} {g_nm[2]:.5g}")
    print(f"time ratio (Nelder-Mead / optimise_pid): {t_nm / t_ipopt:.1f}")
    print("final objective ∫ z1''² dt by the same 1 ms simulate() [(m/s²)²·s] (peak stroke m, peak raw command m); "
          "linearised loop:")
    for name, (j, s, u), g in (("ZN start", j_zn, scale), ("optimise_pid", j_ip, (r.kp, r.ki, r.kd)),
                               ("Nelder-Mead", j_nm, g_nm)):
        print(f"  {name:13s} {j:.6g}  ({s:.4g}, {u:.4g}); max Re λ {max_real_eigenvalue(*g):.4g} 1/s")
    print(f"  NLP objective of optimise_pid {r.objective:.6g}; peer's own final objective {nm.fun:.6g}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
