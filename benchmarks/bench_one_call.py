"""One ``simulate()`` call, per method and model, against SciPy ``solve_ivp`` and the parent commit in the same run.

Prints figures; not a test.  Run: ``python benchmarks/bench_one_call.py [--runs N] [--parent REV] [--json PATH]``.

Cases: the passive gear over the 0.06 m bump (5 s, 1 ms grid) and the servo-PID gear over the 0.10 m bump
(10 s).  For each, ``simulate()`` with RK4 (the default), the exact discretisation (linear models) and CVODES,
warm (the simulator built and compiled once, then the minimum of ``--runs`` calls), against:

* ``scipy.integrate.solve_ivp`` (RK45 and DOP853 at rtol 1e-10, atol 1e-12, ``t_eval`` on the same grid)
  on the same model's right-hand side (the generated CasADi function evaluated point by point, with the
  bump in NumPy): what a user would otherwise write around the model;
* the parent commit (``--parent``, default ``HEAD~1``): the same calls timed by this script in a
  ``git worktree`` of that commit, in a subprocess of this run (``--no-parent`` to skip).

The states of the parent and of this tree are compared too (largest difference relative to each state's
peak), so a speed-up that changed the numbers shows.  The 1-minute load average is printed beside.
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

HERE = Path(__file__).resolve().parent
#: (label, model, bump height [m], run length [s], methods)
CASES = (("passive 5 s bump", "passive", 0.06, 5.0, ("rk4", "exact", "cvodes")),
         ("servo PID 10 s bump", "active_servo_pid", 0.10, 10.0, ("rk4", "cvodes")))


def _best(fn, runs: int) -> tuple[float, object]:
    out, ts = None, []
    for _ in range(runs):
        t0 = time.perf_counter()
        out = fn()
        ts.append(time.perf_counter() - t0)
    return min(ts), out


def time_simulate(runs: int, states_to: str | None = None) -> dict:
    """ms per warm call of every case and method; the states written to ``states_to`` (npz) if given."""
    from sim import simulate
    from sim.runway import Bump

    out, keep = {}, {}
    for label, model, h, t_end, methods in CASES:
        for method in methods:
            def run():
                return simulate(model, runway=Bump(height=h), t_end=t_end, method=method)
            run()                                                      # build, compile, cache
            t, r = _best(run, runs)
            out[f"{label} / {method}"] = 1e3 * t
            keep.update({f"{label}/{method}/{k}": v for k, v in r.states.items()})
    if states_to:
        np.savez(states_to, **keep)
    return out


def time_solve_ivp(runs: int) -> dict:
    """ms per call of solve_ivp (RK45, DOP853 at rtol 1e-10) on each case's model."""
    from scipy.integrate import solve_ivp

    from sim.core.model import get_model
    from sim.runway import Bump

    out = {}
    for label, model, h, t_end, _ in CASES:
        m = get_model(model)
        p = m.parameter_vector(m.params())
        f = m.dynamics
        bump = Bump(height=h)
        iy, iyd = m.input_names.index("y"), m.input_names.index("y_dot")
        u = np.zeros(len(m.input_names))

        def rhs(t, x):
            y, yd = bump.sample(np.array([t]))
            u[iy], u[iyd] = y[0], yd[0]
            return np.array(f(t, x, u, p)[0]).ravel()

        grid = np.arange(0.0, t_end + 5e-4, 1e-3)
        x0 = np.zeros(len(m.state_names))
        for method in ("RK45", "DOP853"):
            t, _ = _best(lambda: solve_ivp(rhs, (0.0, t_end), x0, method=method, t_eval=grid, rtol=1e-10,
                                           atol=1e-12, max_step=1e-2), max(1, runs // 5))
            out[f"{label} / solve_ivp {method}"] = 1e3 * t
    return out


def parent_figures(rev: str, runs: int, states_to: str) -> dict:
    """Run this script's ``--child`` mode in a worktree of ``rev``; its ms per call."""
    root = HERE.parent
    with tempfile.TemporaryDirectory() as tmp:
        tree = Path(tmp) / "parent"
        subprocess.run(["git", "-C", str(root), "worktree", "add", "-q", "--detach", str(tree), rev], check=True)
        try:
            env = {**os.environ, "PYTHONPATH": str(tree), "MPLBACKEND": "Agg"}
            res = subprocess.run([sys.executable, str(HERE / "bench_one_call.py"), "--child", "--runs", str(runs),
                                  "--states", states_to], cwd=tree, env=env, capture_output=True, text=True)
            if res.returncode != 0:
                raise RuntimeError(f"the parent's run failed: {res.stderr[-2000:]}")
            return json.loads(res.stdout.strip().splitlines()[-1])
        finally:
            subprocess.run(["git", "-C", str(root), "worktree", "remove", "--force", str(tree)], check=False)


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", type=int, default=20, help="calls per figure, the minimum reported (default 20)")
    ap.add_argument("--parent", default="HEAD~1", help="the commit to compare with (default HEAD~1)")
    ap.add_argument("--no-parent", action="store_true", help="skip the parent commit")
    ap.add_argument("--json", help="write the figures to this JSON file")
    ap.add_argument("--child", action="store_true", help=argparse.SUPPRESS)
    ap.add_argument("--states", help=argparse.SUPPRESS)
    args = ap.parse_args(argv)
    if args.child:   # the parent's worktree: its own sim, timed the same way
        print(json.dumps(time_simulate(args.runs, args.states)))
        return 0
    print(f"load average {os.getloadavg()[0]:.2f}", flush=True)
    with tempfile.TemporaryDirectory() as tmp:
        ours_states, parent_states = Path(tmp) / "ours.npz", Path(tmp) / "parent.npz"
        ours = time_simulate(args.runs, str(ours_states))
        scipy_ms = time_solve_ivp(args.runs)
        parent = {} if args.no_parent else parent_figures(args.parent, args.runs, str(parent_states))
        diffs = {}
        if parent:
            a, b = np.load(ours_states), np.load(parent_states)
            for key in a.files:
                if key in b.files:
                    case = key.rsplit("/", 1)[0]
                    d = float(np.max(np.abs(a[key] - b[key])) / max(np.max(np.abs(b[key])), 1e-300))
                    diffs[case] = max(diffs.get(case, 0.0), d)
    print(f"{'case / method':40s} {'ms/call':>9s} {'parent':>9s} {'parent/now':>10s} {'RK45/now':>9s} "
          f"{'DOP853/now':>10s} {'states vs parent':>17s}")
    for key, ms in ours.items():
        label = key.split(" / ")[0]
        rk45, dop = scipy_ms[f"{label} / solve_ivp RK45"], scipy_ms[f"{label} / solve_ivp DOP853"]
        par = parent.get(key)
        diff = diffs.get(key.replace(" / ", "/"))
        print(f"{key:40s} {ms:9.3f} {par if par is not None else float('nan'):9.3f} "
              f"{(par / ms) if par else float('nan'):10.2f} {rk45 / ms:9.0f} {dop / ms:10.0f} "
              f"{diff if diff is not None else float('nan'):17.2e}")
    for key, ms in scipy_ms.items():
        print(f"{key:40s} {ms:9.1f}")
    print(f"load average {os.getloadavg()[0]:.2f}")
    if args.json:
        Path(args.json).write_text(json.dumps({"ms_per_call": ours, "parent_ms_per_call": parent,
                                               "solve_ivp_ms": scipy_ms, "states_vs_parent": diffs}, indent=2))
    return 0


if __name__ == "__main__":
    sys.exit(main())
