"""Writes tests/data/montecarlo_reference.npz: Monte Carlo sample tables of fixed seeds (issue 18, item 3).

Made on main at commit 0ddeb76 (before the batched runway synthesis and the vectorised parameter
sampling), with ``PYTHONPATH=. python tests/data/montecarlo_reference.py``.  The test
(tests/test_montecarlo_reference.py) reruns every case with the current code and requires the
tables to agree to SIMD round-off (tests/stored.py: 1e-10 relative); the keyword arguments of each
case are stored in the file itself (``<case>_kwargs``, JSON), so the test cannot drift from what
was generated.  Rerunning this script on a later commit whose integrator is unchanged reproduces
the file's tables exactly on a CPU of the writer's NumPy dispatch level (AVX2), and to a few units
in the last place on others.
"""

import json
from pathlib import Path

import numpy as np

from sim.montecarlo import monte_carlo

CASES = {
    # the case (passive, class C, 55 m/s, 10 s at 1 ms) with uncertainty of every kind
    "passive_c": dict(model="passive", samples=40, seed=2024, runway_class="C", speed=55.0, t_end=10.0, dt=1e-3,
                      t_skip=1.0, chunk_size=16, uncertainty={"k1": "normal:10%", "c1": "uniform:5%",
                                                              "m1": "lognormal:3%"}),
    # another class, speed, grid and seed, no uncertainty
    "passive_e": dict(model="passive", samples=12, seed=0, runway_class="E", speed=30.0, t_end=3.0, dt=2e-3,
                      t_skip=0.5, chunk_size=5),
    # a numeric Gd(n0) and a constant non-runway input
    "active_open": dict(model="active_force_open_loop", samples=6, seed=9, runway_class=1e-4, speed=40.0, t_end=2.0,
                        dt=1e-3, t_skip=0.2, inputs={"u": 2000.0}, uncertainty={"k1": "normal:5%"}),
    # aircraft: per-sample gear delays (uncertain gear position) and independent tracks
    "pitch": dict(model="pitch", samples=4, seed=17, t_end=1.5, t_skip=0.3,
                  uncertainty={"xg_nose": "uniform:5%", "x_cg": "uniform:10%"}),
    "full_independent": dict(model="full", samples=3, seed=5, t_end=1.0, t_skip=0.2, tracks="independent"),
}


def main(path=Path(__file__).with_name("montecarlo_reference.npz")):
    arrays = {}
    for name, kw in CASES.items():
        res = monte_carlo(**kw, progress=False, theory=False)
        arrays[f"{name}_table"] = res.table
        arrays[f"{name}_columns"] = np.array(res.columns)
        arrays[f"{name}_kwargs"] = np.array(json.dumps(kw, sort_keys=True))
    np.savez_compressed(path, **arrays)
    print(f"wrote {path}: " + ", ".join(f"{n} {arrays[n + '_table'].shape}" for n in CASES))


if __name__ == "__main__":
    main()
