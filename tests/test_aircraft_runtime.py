"""Aircraft models at run time (issue 7): SciPy reference, modes, stations, tracks, CLI, user models."""

import json
import math
import subprocess
import sys

import numpy as np
import pytest

from sim import Model, simulate
from sim.aircraft import aircraft_modes, gear_loads, gear_runways, static_gear_loads, station_accelerations
from sim.errors import InputError
from sim.runway import Bump, RandomRunway

PitchParams = Model("pitch").params_class
FullParams = Model("full").params_class

GEARS = ("nose", "left", "right")


def _reference(p, b, t_end, dt):
    """solve_ivp of M q'' + C q' + K q = F(t) assembled by hand from per-gear influence vectors.

    The body point above gear g moves by e_g . q with e_g = [1, a_g, -b_g, 0...] (a_g, b_g its
    offsets from the CG); strut g adds k1_g (e_g - w_g)(e_g - w_g)^T to K (w_g the wheel's unit
    vector), the tyre k2_g w_g w_g^T and F gets k2_g y_g + c2_g y_g'.
    """
    from scipy.integrate import solve_ivp

    n = 6
    M, C, K = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    M[:3, :3] = np.diag([p.m1, p.I_pitch, p.I_roll])
    wheel = {}
    for i, g in enumerate(GEARS):
        e = np.zeros(n)
        e[:3] = [1.0, getattr(p, f"xg_{g}") - p.x_cg, -(getattr(p, f"yg_{g}") - p.y_cg)]
        w = np.zeros(n)
        w[3 + i] = 1.0
        wheel[g] = w
        M[3 + i, 3 + i] = getattr(p, f"m2_{g}")
        K += getattr(p, f"k1_{g}") * np.outer(e - w, e - w) + getattr(p, f"k2_{g}") * np.outer(w, w)
        C += getattr(p, f"c1_{g}") * np.outer(e - w, e - w) + getattr(p, f"c2_{g}") * np.outer(w, w)
    Minv = np.linalg.inv(M)
    front = max(getattr(p, f"xg_{g}") for g in GEARS)
    delay = {g: (front - getattr(p, f"xg_{g}")) / b.speed for g in GEARS}
    om = 2 * math.pi * b.speed / b.length

    def rhs(t, x):
        F = np.zeros(n)
        for g in GEARS:
            tau = t - b.start - delay[g]
            if 0 <= tau <= b.length / b.speed:
                y, yd = b.height / 2 * (1 - math.cos(om * tau)), b.height / 2 * om * math.sin(om * tau)
                F += (getattr(p, f"k2_{g}") * y + getattr(p, f"c2_{g}") * yd) * wheel[g]
        return np.concatenate([x[n:], Minv @ (F - C @ x[n:] - K @ x[:n])])

    t = dt * np.arange(round(t_end / dt) + 1)
    sol = solve_ivp(rhs, (0, t_end), np.zeros(2 * n), t_eval=t, rtol=1e-9, atol=1e-12, max_step=5e-3)
    return sol.y


def test_full_model_matches_a_scipy_solution_of_hand_written_equations():
    p = FullParams(x_cg=1.5, y_cg=0.4)                  # asymmetric: heave, pitch and roll all respond
    b = Bump()
    r = simulate("full", p, runway=gear_runways(p, b), t_end=3.0)
    X = _reference(p, b, 3.0, 1e-3)
    for i, name in enumerate(("z1", "theta", "phi", "z2_nose", "z2_left", "z2_right")):
        scale = np.max(np.abs(X[i]))
        assert scale > 0
        assert np.max(np.abs(r[name] - X[i])) < 1e-6 * scale, f"{name} differs from the SciPy reference"


def test_modes_are_classified_and_match_the_eigenvalues():
    modes = aircraft_modes("full")
    names = [m.name for m in modes]
    assert {"heave", "pitch", "roll", "wheel hop (nose)"} <= set(names)
    assert len(modes) == 6 and sum(m.kind == "wheel hop" for m in modes) == 3, names
    A = Model("full").linearise().A
    lam = np.linalg.eigvals(A)
    for m in modes:
        if m.oscillatory:
            assert np.min(np.abs(lam - m.eigenvalues[0])) < 1e-9 * abs(m.eigenvalues[0])
        else:   # overdamped pair: x'' + 2 zeta wn x' + wn^2 x has these two real roots
            wn, z = m.natural_frequency, m.damping_ratio
            roots = np.sort(-z * wn + np.array([-1, 1]) * wn * math.sqrt(z * z - 1))
            assert np.allclose(roots, np.sort([v.real for v in m.eigenvalues]), rtol=1e-9)
    roll = next(m for m in modes if m.kind == "roll")
    assert roll.shares["phi"] > 0.95 and 0 < roll.damping_ratio < 1


def test_pitch_mode_of_a_symmetric_aircraft_is_the_hand_computed_one():
    # identical gears at +-5 m, CG midway, negligible wheel masses and damping: the body pitches on
    # two springs k1 k2/(k1 + k2) at +-a, so wn = sqrt(2 keff a^2 / I)
    k1, k2, I, a = 3e5, 1e12, 4e5, 5.0
    gear = {f"{n}_{g}": v for g in ("nose", "main") for n, v in (("k1", k1), ("c1", 1e-6), ("m2", 1e-3),
                                                                   ("k2", k2), ("c2", 1e-6))}
    p = PitchParams(m1=17600.0, I_pitch=I, x_cg=0.0, xg_nose=a, xg_main=-a, **gear)
    pitch = next(m for m in aircraft_modes("pitch", p) if m.kind == "pitch")
    keff = k1 * k2 / (k1 + k2)
    assert pitch.natural_frequency == pytest.approx(math.sqrt(2 * keff * a * a / I), rel=1e-6)


def test_station_accelerations_and_gear_loads():
    p = PitchParams()
    r = simulate("pitch", p, runway=gear_runways(p, Bump()), t_end=3.0)
    acc = station_accelerations(r)
    assert set(acc) == {"cockpit", "cg", "aft_cabin"}
    assert np.array_equal(acc["cg"], r["body_acceleration"])      # the CG station is at x_cg
    expected = r["body_acceleration"] + (11.5 - p.x_cg) * r["pitch_acceleration"]
    assert np.max(np.abs(acc["cockpit"] - expected)) < 1e-12
    loads = gear_loads(r)
    static = static_gear_loads(p)
    assert loads["main"][0] == pytest.approx(static["main"], rel=1e-12)   # at rest: the static load
    assert np.max(np.abs(loads["nose"] - static["nose"] - r["strut_force_nose"])) < 1e-9


def test_independent_tracks_are_seeded_realisations_and_roll_the_aircraft():
    p = FullParams()
    rw = RandomRunway("C", 55.0, duration=2.0, seed=7)
    same = gear_runways(p, rw, tracks="same")
    ind = gear_runways(p, rw, tracks="independent")
    assert same["y_left"] == same["y_right"]
    assert ind["y_left"].inner.seed == 8 and ind["y_right"].inner.seed == 9 and ind["y_nose"].seed == 7
    r_same = simulate("full", p, runway=same, t_end=2.0)
    r_ind = simulate("full", p, runway=ind, t_end=2.0)
    assert np.max(np.abs(r_same["phi"])) < 1e-12
    assert np.max(np.abs(r_ind["phi"])) > 1e-4
    with pytest.raises(InputError, match="independent tracks need a RandomRunway"):
        gear_runways(p, Bump(), tracks="independent")


def _cli(*args):
    return subprocess.run([sys.executable, "-m", "sim.cli", *args], capture_output=True, text=True)


def test_cli_simulate_and_modes_for_the_aircraft_models():
    res = _cli("simulate", "--model", "full", "--t-end", "2", "--json")
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert out["model"] == "full" and out["metrics"]["peak_body_displacement_m"] > 0.01
    res = _cli("modes", "--model", "pitch", "--json", "--set", "x_cg=2.0")
    assert res.returncode == 0, res.stderr
    out = json.loads(res.stdout)
    assert {m["mode"] for m in out["modes"]} >= {"heave", "pitch", "wheel hop (nose)"}
    assert sum(out["static_gear_loads_n"].values()) == pytest.approx(19800 * 9.81, rel=1e-12)
    res = _cli("simulate", "--model", "passive", "--tracks", "independent")
    assert res.returncode == 1 and "--tracks applies to multi-gear aircraft models" in res.stderr


@pytest.mark.slow
def test_derive_a_user_description_and_simulate_it_without_sympy(tmp_path):
    from derive.aircraft import BUNDLED_DIR

    src = (BUNDLED_DIR / "pitch.toml").read_text().replace('name = "aircraft_pitch"', 'name = "my_pitch"') \
        .replace('mass = "19800 kg"', 'mass = "21000 kg"')
    toml = tmp_path / "my.toml"
    toml.write_text(src)
    out = tmp_path / "gen"
    res = _cli("derive", str(toml), "--out", str(out))
    assert res.returncode == 0, res.stderr
    manifest = json.loads((out / "manifest.json").read_text())
    assert "my_pitch" in manifest["models"]
    code = ("import sys, json; from sim import Model, simulate; from sim.aircraft import gear_runways; "
            "from sim.runway import Bump; "
            f"m = Model('my_pitch', directory={str(out)!r}); p = m.params(); "
            "r = simulate(m, p, runway=gear_runways(p, Bump()), t_end=1.0); "
            "bad = sorted(k for k in sys.modules if k.split('.')[0] in ('sympy', 'derive')); "
            "print(json.dumps([p.m1, float(abs(r['z1']).max()), bad]))")
    res = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert res.returncode == 0, res.stderr
    m1, peak, bad = json.loads(res.stdout)
    assert m1 == 21000.0 and peak > 0.01 and bad == []
    # the CLI runs it too: simulate --dir with the per-gear delayed bump, equal to the API run
    res = _cli("simulate", "--dir", str(out), "--model", "my_pitch", "--t-end", "1.0", "--json")
    assert res.returncode == 0, res.stderr
    cli = json.loads(res.stdout)
    m = Model("my_pitch", directory=out)
    api = simulate(m, runway=gear_runways(m.params(), Bump()), t_end=1.0).metrics().to_dict()
    assert cli["model"] == "my_pitch" and cli["parameters"]["m1"] == 21000.0
    for k, v in api.items():  # settling time is None ("did not settle") in a 1 s run
        assert cli["metrics"][k] == (v if v is None else pytest.approx(v, rel=1e-12, abs=1e-15)), k
    res = _cli("simulate", "--dir", str(out), "--model", "nope")
    assert res.returncode == 1 and "nope" in res.stderr
    res = _cli("simulate", "--model", "nope")
    assert res.returncode == 1 and "unknown model 'nope'; expected one of" in res.stderr
    bad_toml = tmp_path / "bad.toml"
    bad_toml.write_text(src.replace('x = "9.72 m"', 'x = "9.72 kg"'))
    res = _cli("derive", str(bad_toml), "--out", str(tmp_path / "gen2"))
    assert res.returncode == 1 and "gears.nose.x: inconsistent unit" in res.stderr
    assert not (tmp_path / "gen2").exists(), "an invalid description must leave nothing behind"


def test_report_section_quotes_loads_modes_and_the_delay(tmp_path):
    from sim.report import ReportContext
    from sim.report.aircraft import section

    from sim.montecarlo import monte_carlo
    from sim.report.aircraft import ROUGH, ROUGH_QUICK_SAMPLES

    ctx = ReportContext(tmp_path, True)
    text = section(ctx)
    v = ctx.values["aircraft"]
    assert v["static_loads_full_n"]["left"] == pytest.approx(8800 * 9.81, rel=1e-12)
    assert v["pitch_bump"]["delay_s"] == pytest.approx(9.72 / 55.0, rel=1e-12)
    assert "| full | roll |" in text and (tmp_path / "figure_aircraft_pitch_bump.png").stat().st_size > 10_000
    # the random-runway rows equal an independent monte_carlo() call of the same case
    rough = v["random_runway"]
    assert rough["samples"] == ROUGH_QUICK_SAMPLES
    res = monte_carlo("full", samples=ROUGH_QUICK_SAMPLES, tracks="independent", progress=False, **ROUGH)
    row = rough["cases"]["full_roll_acceleration"]
    assert row["mean"] == res.statistics()["rms_roll_acceleration_rad_s2"]["mean"]
    assert row["frequency_domain"] == res.summary()["frequency_domain"]["roll_acceleration"]
    assert f"| full | independent | roll acceleration [rad/s²] | {row['mean']:.4g} |" in text
    for case in rough["cases"].values():  # theory within 5 % of the 40-sample means
        assert case["mean"] == pytest.approx(case["frequency_domain"], rel=0.05), case
