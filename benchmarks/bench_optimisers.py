"""Benchmark: wall time of the optimisers, warm and cold, beside scipy.optimize on the same problem.

Timed, each as a fresh Python process (imports included, as a user calls it), cold (an empty
compiled-library cache: ``LANDING_GEAR_CACHE`` set to a new folder) and warm (that cache again):

* ``optimise_pid()``: the default design of the quarter servo gear (Wk objective, ζ ≥ 0.25,
  settled, command headroom 2);
* ``optimise_pin()``: the metering pin of the default drop;
* ``optimise_pid("pitch_active")``: the aircraft PID tuning (both gears' gains);

and, for scale, the peer approach to the first problem class: ``scipy.optimize.minimize``
(Nelder–Mead) over ``solve_ivp`` on the seed's tuning (``benchmarks/bench_optimise_pid.py``
runs that comparison in full; here its wall time for 120 evaluations).  Medians of ``--runs``
runs (warm) and ``--cold-runs`` runs (cold); the 1-minute load average before each run is noted.

Usage: ``python benchmarks/bench_optimisers.py [--runs N] [--cold-runs N] [--only NAME] [--json PATH]``.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

#: name -> (Python statement run in the fresh process, issue target warm [s], cold [s] or None)
CASES = {
    "optimise_pid default": ("from sim import optimise_pid; r = optimise_pid(); print(r.status, r.iterations)", 5.0, 15.0),
    "optimise_pin default": ("from sim.oleo import optimise_pin; r = optimise_pin(); print(r.status, r.iterations)",
                             None, None),
    "optimise_pid pitch_active": ("from sim import optimise_pid; r = optimise_pid('pitch_active'); "
                                  "print(r.status, r.iterations)", None, None),
}


def one(code: str, cache: str) -> tuple[float, float, str]:
    """(wall s, load before, stdout) of ``code`` in a fresh interpreter on the cache ``cache``."""
    env = {**os.environ, "LANDING_GEAR_CACHE": cache, "MPLBACKEND": "Agg"}
    load, t0 = os.getloadavg()[0], time.perf_counter()
    out = subprocess.run([sys.executable, "-c", code], env=env, check=True, capture_output=True, text=True).stdout
    return time.perf_counter() - t0, load, out.strip()


def peer(maxfev: int = 120) -> float:
    """Wall time [s] of Nelder–Mead over solve_ivp on the seed tuning (bench_optimise_pid's peer)."""
    sys.path.insert(0, str(Path(__file__).parent))
    import numpy as np
    from scipy.optimize import minimize

    from bench_optimise_pid import peer_objective
    from sim.active.ziegler_nichols import ziegler_nichols

    zn = ziegler_nichols("active", confirm=False)
    scale = np.array([zn.kp, zn.ki, zn.kd])
    t0 = time.perf_counter()
    minimize(peer_objective, np.ones(3), args=(scale, [0]), method="Nelder-Mead",
             options={"maxfev": maxfev, "xatol": 1e-4, "fatol": 1e-6})
    return time.perf_counter() - t0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=3, help="warm runs per optimiser (default 3)")
    ap.add_argument("--cold-runs", type=int, default=2, help="cold runs per optimiser (default 2)")
    ap.add_argument("--only", action="append", choices=list(CASES), help="time only this optimiser (repeatable)")
    ap.add_argument("--no-peer", action="store_true", help="skip the scipy.optimize peer")
    ap.add_argument("--json", help="write the figures to this JSON file")
    args = ap.parse_args(argv)
    figures = {}
    for name in args.only or CASES:
        code, target_warm, target_cold = CASES[name]
        cold, warm = [], []
        for _ in range(max(args.cold_runs, 1)):
            with tempfile.TemporaryDirectory() as cache:
                cold.append(one(code, cache))
                for _ in range(args.runs if not warm else 0):
                    warm.append(one(code, cache))
        f = figures[name] = {"cold_s": statistics.median(c[0] for c in cold),
                             "warm_s": statistics.median(w[0] for w in warm),
                             "cold_runs": [c[0] for c in cold], "warm_runs": [w[0] for w in warm],
                             "load": [c[1] for c in cold] + [w[1] for w in warm], "result": warm[-1][2],
                             "target_warm_s": target_warm, "target_cold_s": target_cold}
        ok = lambda v, t: "" if t is None else f" (target <= {t:g} s: {'met' if v <= t else 'NOT met'})"  # noqa: E731
        print(f"{name:28s} warm {f['warm_s']:6.1f} s{ok(f['warm_s'], target_warm)}, cold {f['cold_s']:6.1f} s"
              f"{ok(f['cold_s'], target_cold)}; {f['result']}; load {min(f['load']):.2f}..{max(f['load']):.2f}",
              flush=True)
    if not args.no_peer:
        t = peer()
        figures["scipy Nelder-Mead over solve_ivp (seed tuning, 120 evaluations)"] = {"wall_s": t}
        print(f"scipy.optimize Nelder-Mead over solve_ivp, seed tuning, 120 evaluations: {t:.1f} s")
    if args.json:
        Path(args.json).write_text(json.dumps(figures, indent=2))
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
