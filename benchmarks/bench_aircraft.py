"""Full aircraft (6 DOF): generated CasADi simulation vs a SciPy ``solve_ivp`` of the same equations.

The SciPy reference writes the equations of motion by hand (strut and tyre forces at each gear,
force and moment balance on the body, small angles) in NumPy and integrates them with RK45 at
rtol 1e-8 / atol 1e-10 over the same 10-s run: the 0.06 m x 44 m bump at 55 m/s from 0.5 s,
each gear delayed by its distance behind the nose / speed.  Run: ``python benchmarks/bench_aircraft.py``.
"""

from __future__ import annotations

import math
import time

import numpy as np

from sim import Model, simulate
from sim.aircraft import gear_delays, gear_runways
from sim.runway import Bump

FullParams = Model("full").params_class

GEARS = ("nose", "left", "right")


def bump(t, b: Bump):
    """Bump elevation [m] and rate [m/s] at times ``t`` (seed Eq. 3.21)."""
    w, tau = 2 * math.pi * b.speed / b.length, t - b.start
    on = (tau >= 0) & (tau <= b.length / b.speed)
    return np.where(on, b.height / 2 * (1 - np.cos(w * tau)), 0.0), np.where(on, b.height / 2 * w * np.sin(w * tau), 0.0)


def reference_rhs(p: FullParams, b: Bump):
    """Hand-written ``f(t, x)`` of the full model, x = [z1, theta, phi, z2_n, z2_l, z2_r, rates]."""
    a = np.array([getattr(p, f"xg_{g}") - p.x_cg for g in GEARS])
    c = np.array([getattr(p, f"yg_{g}") - p.y_cg for g in GEARS])
    k1, c1, k2, c2, m2 = (np.array([getattr(p, f"{n}_{g}") for g in GEARS]) for n in ("k1", "c1", "k2", "c2", "m2"))
    delays = np.array(list(gear_delays(p, b.speed).values()))

    def f(t, x):
        z, th, ph, w = x[0], x[1], x[2], x[3:6]
        zd, thd, phd, wd = x[6], x[7], x[8], x[9:12]
        y, yd = bump(t - delays, b)
        zb, zbd = z + a * th - c * ph, zd + a * thd - c * phd        # body point above each gear
        strut = k1 * (w - zb) + c1 * (wd - zbd)                      # compression positive, up on body
        tyre = k2 * (y - w) + c2 * (yd - wd)
        acc = [strut.sum() / p.m1, (a * strut).sum() / p.I_pitch, -(c * strut).sum() / p.I_roll,
               *((tyre - strut) / m2)]
        return np.concatenate([x[6:], acc])

    return f


def run_reference(p, b, t_end, dt):
    """SciPy RK45 solution of :func:`reference_rhs` on the output grid: (t, X (12, n))."""
    from scipy.integrate import solve_ivp

    t = dt * np.arange(round(t_end / dt) + 1)
    sol = solve_ivp(reference_rhs(p, b), (0.0, t_end), np.zeros(12), t_eval=t, rtol=1e-8, atol=1e-10,
                    max_step=1e-2)
    return t, sol.y


def main(t_end: float = 10.0, dt: float = 1e-3, repeats: int = 5) -> None:
    p, b = FullParams(), Bump()
    runway = gear_runways(p, b)
    simulate("full", p, runway=runway, t_end=t_end, dt=dt)             # build + compile once
    ours = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        r = simulate("full", p, runway=runway, t_end=t_end, dt=dt)
        ours.append(time.perf_counter() - t0)
    t0 = time.perf_counter()
    _, X = run_reference(p, b, t_end, dt)
    scipy_time = time.perf_counter() - t0
    err = np.max(np.abs(X[0] - r["z1"]))
    print(f"full aircraft, {t_end:g} s run, {dt * 1e3:g} ms grid ({r.info['method']}, {r.info['substeps']} substeps, "
          f"compiled={r.info['compiled']})")
    print(f"  simulate():        {min(ours) * 1e3:8.2f} ms (best of {repeats})")
    print(f"  SciPy solve_ivp:   {scipy_time * 1e3:8.2f} ms (RK45, rtol 1e-8, atol 1e-10)")
    print(f"  speed-up:          {scipy_time / min(ours):8.1f} x;  max |z1 difference| = {err:.2e} m")


if __name__ == "__main__":
    main()
