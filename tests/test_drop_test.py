"""Drop test (docs/theory/drop-test.md): conservative case, energy balance, independent SciPy reference, CLI."""

import json
import subprocess
import sys

import numpy as np
import pytest
from scipy.integrate import solve_ivp

from sim.oleo.drop import drop_test
from sim.core.model import Model

OleoParams = Model("nonlinear").params_class


@pytest.fixture(scope="module")
def default_drop():
    return drop_test()


#: the conservative gear: orifice, friction, tyre damping and end-stop damping switched off
CONSERVATIVE = dict(rho=0.0, mu=0.0, c2=0.0, cstop=0.0)
M1, M2, G, K2, P0, AA = 8800.0, 260.0, 9.81, 1.0e6, 2.5e6, 0.011310  # defaults of docs/theory/gear-models.md


def test_conservative_drop_keeps_total_energy():
    """Issue 4: with the dissipative terms off, total energy is constant to 1e-5 of the input."""
    r = drop_test(**CONSERVATIVE)
    assert r.energy.relative_residual < 1e-5, f"total energy drift {r.energy.relative_residual:.2e} of input"
    assert np.all(r.energy.dissipated == 0.0)


def test_conservative_rebound_speed_equals_sink_speed_when_no_internal_energy_remains():
    """Issue 4: rebound speed = sink speed to 1e-3, in a configuration where that is physics.

    The rebound speed is the centre-of-mass velocity (m1 z1' + m2 z2')/(m1 + m2) at lift-off, taken
    from the velocities (not from the energy bookkeeping, which would make the check a restatement
    of energy conservation).  For the two-mass gear it equals the sink speed only if no energy is
    left in the strut's internal motion at lift-off: the kinetic energy is ½ M v_cg² + ½ μ v_rel²,
    and at the default 3.05 m/s the strut–wheel oscillation keeps ~15 % of it (next test).  At a
    sink speed low enough that the peak tyre force stays below the gas preload P0·Aa, the strut
    never leaves its top-out stop: the gear is a stiff link, its internal mode (~600 rad/s) is
    driven quasi-statically by the ~10 rad/s tyre bounce and keeps a negligible energy (checked:
    < 1e-3 of the impact energy), so the bounce of M = m1 + m2 on the conservative tyre must return
    the sink speed.  The
    contact time is checked against the single-mass solution with the wheel weight (λ = 1 cancels
    the body weight): M δ'' = −k2 δ + m2 g, δ(0) = 0, δ'(0) = v0, lift-off when δ = 0 again, to 1 %
    (the series compliance of the stop is 1 % of the tyre's).
    """
    v0 = 0.2
    r = drop_test(sink_speed=v0, t_end=0.6, **CONSERVATIVE)
    assert r.peak_tyre_force < P0 * AA, "precondition: the strut load must stay below the gas preload"
    assert r.max_stroke <= 0.0, f"precondition: the strut must stay on its top-out stop, stroke {r.max_stroke} m"
    assert r.rebound_speed == pytest.approx(v0, rel=1e-3), f"rebound CG speed {r.rebound_speed} m/s vs v0 = {v0}"
    # the precondition of the claim: internal energy at lift-off < 1e-3 of the impact energy, i.e. a
    # rebound-speed deficit < 5e-4 (measured: 1.6e-4 of the energy, 8.7e-5 of the speed)
    assert abs(r.liftoff_internal_energy) < 1e-3 * 0.5 * (M1 + M2) * v0 ** 2
    w = np.sqrt(K2 / (M1 + M2))
    ds = M2 * G / K2
    t_contact = (2 * np.pi - 2 * np.arctan(v0 / (w * ds))) / w
    assert r.liftoff_time == pytest.approx(t_contact, rel=1e-2)


def test_conservative_full_stroke_rebound_accounts_for_internal_strut_energy():
    """At the default sink speed the rebound CG speed is below v0 by exactly the internal strut energy.

    Momentum (independent of any energy bookkeeping): M (v_cg(t_lo) + v0) = ∫ (Ft − m2 g) dt over the
    contact (λ = 1), trapezoid on the 1 ms grid, to 1e-4 of M v0.  Energy split at lift-off:
    ½ M v_cg² + E_internal = ½ M v0² (implied by energy conservation; shown because it says where
    the missing rebound speed is).  The internal share is large (v_cg/v0 ≈ 0.92), which is why the
    issue's rebound-speed statement is tested in the configuration of the previous test instead.
    """
    r = drop_test(**CONSERVATIVE)
    M, v0 = M1 + M2, r.sink_speed
    t_lo, v_cg = r.liftoff_time, r.rebound_speed
    assert 0.3 < t_lo < 1.0 and v_cg > 0
    t, ft = r.t, r["tyre_force"]
    keep = t <= t_lo
    t_c, f_c = np.append(t[keep], t_lo), np.append(ft[keep], 0.0)
    impulse = np.sum(0.5 * (f_c[1:] + f_c[:-1]) * np.diff(t_c)) - M2 * G * t_lo
    assert M * (v_cg + v0) == pytest.approx(impulse, abs=1e-4 * M * v0)
    e_int = r.liftoff_internal_energy
    assert 0.5 * M * v_cg ** 2 + e_int == pytest.approx(0.5 * M * v0 ** 2, rel=1e-5)
    assert v_cg / v0 < 0.99 and e_int > 0.05 * 0.5 * M * v0 ** 2, (
        f"v_cg/v0 = {v_cg / v0:.4f}, internal energy {e_int:.0f} J: expected a substantial internal share")


def test_energy_balance_closes_with_everything_on(default_drop):
    e = default_drop.energy
    assert e.relative_residual < 5e-3, f"energy balance residual {e.relative_residual:.2e} of input"
    for term in ("orifice", "friction", "tyre_damping", "stop_damping"):
        assert getattr(e, term)[-1] > 0, f"{term} dissipation should be positive"
    assert default_drop.bottomed_out is False


def scipy_drop(p: OleoParams, v0: float, t_end=1.5, dt=1e-3, table=None):
    """Independent implementation of docs/theory/drop-test.md, LSODA at tight tolerance.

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
    # and the reference figures themselves (default parameters): stroke below s_max, 1.3 < n_z < 1.6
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
