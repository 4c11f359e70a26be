"""Drop test (SPEC §3.5): conservative case, energy balance, independent SciPy reference, CLI."""

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from sim.oleo.drop import drop_test
from sim.oleo.params import OleoParams


@pytest.fixture(scope="module")
def default_drop():
    return drop_test()


def test_conservative_drop_rebounds_at_sink_speed_and_keeps_energy():
    r = drop_test(rho=0.0, mu=0.0, c2=0.0, cstop=0.0)
    assert r.energy.relative_residual < 1e-5, f"total energy drift {r.energy.relative_residual:.2e} of input"
    assert r.energy.dissipated[-1] == 0.0
    v = r.rebound_speed_energy
    assert v == pytest.approx(r.sink_speed, rel=1e-3), f"rebound speed {v} vs sink speed {r.sink_speed} m/s"


def test_energy_balance_closes_with_everything_on(default_drop):
    e = default_drop.energy
    assert e.relative_residual < 5e-3, f"energy balance residual {e.relative_residual:.2e} of input"
    for term in ("orifice", "friction", "tyre_damping", "stop_damping"):
        assert getattr(e, term)[-1] > 0, f"{term} dissipation should be positive"
    assert default_drop.bottomed_out is False


def scipy_drop(p: OleoParams, v0: float, t_end=1.5, dt=1e-3, table=None):
    """Independent implementation of SPEC §3.5, LSODA at tight tolerance.

    ``table = (strokes, net_areas)`` gives a metering-pin profile (linear between knots, constant
    outside); default the constant orifice ``p.Ao``.
    """
    def area(s):
        return p.Ao if table is None else float(np.interp(s, table[0], table[1]))

    def forces(z1, z2, v1, v2):
        s, sd = z2 - z1, v2 - v1
        fair = p.P0 * p.Aa * (p.V0 / (p.V0 - p.Aa * s)) ** p.n
        fh = p.rho * p.Ah ** 3 * sd * abs(sd) / (2 * p.Cd ** 2 * area(s) ** 2)
        ff = p.mu * fair * np.tanh(sd / p.v_eps)
        stop = p.kstop * s + p.cstop * sd if s < 0 else (p.kstop * (s - p.s_max) + p.cstop * sd if s > p.s_max else 0.0)
        d, dd = -z2, -v2
        ft = max(p.k2 * d + p.c2 * dd, 0.0) if d > 0 else 0.0
        return fair + fh + ff + stop, ft

    def rhs(t, x):
        fs, ft = forces(*x)
        return [x[2], x[3], (fs - p.m1 * p.g + p.lam * p.m1 * p.g) / p.m1, (-fs + ft - p.m2 * p.g) / p.m2]

    s0 = -p.P0 * p.Aa / p.kstop
    t = np.arange(0, t_end + dt / 2, dt)
    sol = solve_ivp(rhs, (0, t_end), [-s0, 0.0, -v0, -v0], t_eval=t, method="LSODA", rtol=1e-10, atol=1e-12,
                    max_step=2e-4)
    F = np.array([forces(*x) for x in sol.y.T])
    s = sol.y[1] - sol.y[0]
    k = int(np.argmax(s)) + 1
    work = np.sum(0.5 * (F[1:k, 0] + F[:k - 1, 0]) * np.diff(s[:k]))
    return {"peak_strut_force_n": F[:, 0].max(), "peak_tyre_force_n": F[:, 1].max(),
            "load_factor": F[:, 1].max() / (p.m1 * p.g), "max_stroke_m": s.max(),
            "strut_efficiency": work / (F[:k, 0].max() * s[k - 1])}


def test_default_drop_matches_independent_scipy_implementation(default_drop):
    ref = scipy_drop(OleoParams(), 3.05)
    got = default_drop.figures()
    for k, v in ref.items():
        assert got[k] == pytest.approx(v, rel=1e-2), f"{k}: {got[k]} vs SciPy {v}"
    # and the reference figures themselves (SPEC defaults): stroke below s_max, 1.3 < n_z < 1.6
    assert 0.3 < ref["max_stroke_m"] < 0.4 and 1.3 < ref["load_factor"] < 1.6


def test_bottoming_is_reported_with_time():
    r = drop_test(sink_speed=4.5, t_end=0.5)
    assert r.bottomed_out and r.max_stroke > r.params.s_max
    assert 0 < r.bottoming_time < 0.5
    assert r.figures()["bottoming_time_s"] == r.bottoming_time


def test_cli_drop_json():
    out = subprocess.run([sys.executable, "-m", "sim.cli", "drop", "--json", "--t-end", "0.6", "--set", "mu=0.02"],
                         capture_output=True, text=True, check=True).stdout
    d = json.loads(out)
    for key in ("peak_strut_force_n", "peak_tyre_force_n", "load_factor", "max_stroke_m", "strut_efficiency",
                "energy_balance_residual"):
        assert key in d["metrics"], key
    assert d["parameters"]["mu"] == 0.02
    bad = subprocess.run([sys.executable, "-m", "sim.cli", "drop", "--sink-speed", "0"], capture_output=True,
                         text=True)
    assert bad.returncode == 1 and "sink_speed must be > 0 m/s" in bad.stderr


def test_drop_plot_and_csv(tmp_path, default_drop):
    fig = default_drop.plot()
    assert len(fig.axes) == 4
    path = default_drop.to_csv(tmp_path / "drop.csv")
    header = path.read_text().splitlines()[0].split(",")
    assert "strut_force" in header and "energy_residual" in header
