"""Monte Carlo on the multi-gear aircraft models (docs/guide/aircraft.md, issue 7).

References: simulate() with the per-gear delayed runways of sim.aircraft.gear_runways (same RK4
step) for single samples; a frequency-domain integral written here from the equations of docs/guide/aircraft.md
of motion (hand-assembled M, C, K, delayed cross-spectrum) for the mean RMS.
"""

import json
import subprocess
import sys

import numpy as np
import pytest

from sim.core import metrics as M
from sim.aircraft import gear_runways
from sim.aircraft.response import station_acceleration
from sim.errors import InputError
from sim.core.model import Model
from sim.montecarlo import frequency_domain_rms, monte_carlo
from sim.simulation.simulate import simulate

UNITS = {"body_acceleration": "m_s2", "pitch_acceleration": "rad_s2", "roll_acceleration": "rad_s2",
         "pitch_angle": "rad", "roll_angle": "rad"}
QUICK = dict(t_end=1.0, t_skip=0.2, progress=False)


def _unit(sig):
    if sig in UNITS:
        return UNITS[sig]
    if sig.startswith("station_"):
        return "m_s2"
    return "N" if "force" in sig else "m"


def _reference_metrics(res, t_skip):
    """Peaks and windowed RMS of simulate()'s time series (stations from sim.aircraft.response)."""
    prm = res.params
    cls = type(prm)
    sig = {"body_acceleration": res["body_acceleration"], "pitch_acceleration": res["pitch_acceleration"],
           "body_displacement": res["z1"], "pitch_angle": res["theta"]}
    if cls.ROLL:
        sig["roll_acceleration"], sig["roll_angle"] = res["roll_acceleration"], res["phi"]
    for name, x, y in cls.STATIONS:
        sig[f"station_{name}_acceleration"] = station_acceleration(res, x, y)
    for g in cls.gear_names():
        for base in ("stroke", "strut_force", "tyre_force", "tyre_deflection"):
            sig[f"{base}_{g}"] = res[f"{base}_{g}"]
    keep = res.t >= t_skip - 1e-12
    out = {}
    for k, v in sig.items():
        out[f"peak_{k}_{_unit(k)}"] = M.peak(v)
        out[f"rms_{k}_{_unit(k)}"] = M.rms(res.t[keep], v[keep])
    return out


# exact: the loop's spline-driven steps against simulate's sub-grid Hermite input (exact for the spline up to
# the delayed starts' one-sided rates); measured 2.5e-8 on the full aircraft's peak pitch angle
@pytest.mark.parametrize("integrator, method, rel", [("rk4", None, 1e-9), ("exact", "exact", 1e-7)])
@pytest.mark.parametrize("model, tracks, uncertainty", [
    ("pitch", None, {"xg_nose": "uniform:5%", "x_cg": "uniform:10%"}),  # per-sample delays and stations
    ("full", "independent", {}),
])
def test_sample_equals_simulate_on_delayed_gear_runways(model, tracks, uncertainty, integrator, method, rel):
    """Batch metrics of sample i == metrics of simulate() on gear_runways(sample i's runway), by the same
    integrator: the RK4 batch against simulate's RK4 (same steps), the exact discretisation (its
    spline-driven loop) against simulate(method="exact") (its sub-grid Hermite input, exact for the spline)."""
    t_end, t_skip = 1.5, 0.3
    res = monte_carlo(model, samples=3, seed=17, t_end=t_end, t_skip=t_skip, uncertainty=uncertainty,
                      tracks=tracks, progress=False, theory=False, integrator=integrator)
    m = Model(model)
    for i in (0, 2):
        prm = m.params(**{n: float(res[n][i]) for n in uncertainty})
        rw = res.config.runway(i)
        assert res["runway_seed"][i] == float(rw.seed)  # the float table rounds the 63-bit seed
        gr = gear_runways(prm, rw, tracks=tracks or "same")
        ref_run = simulate(model, params=prm, runway=dict(gr), t_end=t_end, dt=1e-3, method=method)
        if integrator == "rk4":
            assert ref_run.info["substeps"] == res.info["substeps"]
        ref = _reference_metrics(ref_run, t_skip)
        assert set(ref) == set(res.metric_names)
        for k, v in ref.items():
            assert res[k][i] == pytest.approx(v, rel=rel, abs=1e-14), f"sample {i} {k}: batch {res[k][i]!r} vs simulate {v!r}"


# ------------------------------------------------------------------------------ theory
def _mck(prm):
    """M, C, K and the tyre force vectors of the docs/guide/aircraft.md aircraft, coordinates
    [z1, theta, (phi), z2_g ...]; attachment z1 + (x_g - x_cg) theta - (y_g - y_cg) phi."""
    cls = type(prm)
    gears = cls.gear_names()
    nb = 3 if cls.ROLL else 2
    n = nb + len(gears)
    Mm, Cm, Km = np.zeros((n, n)), np.zeros((n, n)), np.zeros((n, n))
    Mm[0, 0], Mm[1, 1] = prm.m1, prm.I_pitch
    if cls.ROLL:
        Mm[2, 2] = prm.I_roll
    tyre = {}
    for j, g in enumerate(gears):
        a = np.zeros(n)
        a[0], a[1] = 1.0, getattr(prm, f"xg_{g}") - prm.x_cg
        if cls.ROLL:
            a[2] = -(getattr(prm, f"yg_{g}") - prm.y_cg)
        a[nb + j] = -1.0
        Km += getattr(prm, f"k1_{g}") * np.outer(a, a)
        Cm += getattr(prm, f"c1_{g}") * np.outer(a, a)
        Mm[nb + j, nb + j] = getattr(prm, f"m2_{g}")
        Km[nb + j, nb + j] += getattr(prm, f"k2_{g}")
        Cm[nb + j, nb + j] += getattr(prm, f"c2_{g}")
        tyre[g] = (nb + j, getattr(prm, f"k2_{g}"), getattr(prm, f"c2_{g}"))
    return Mm, Cm, Km, tyre


def _hand_rms(prm, speed, gd0, tracks):
    """RMS heave, pitch (, roll) acceleration: trapezoid over 200 001 log-spaced frequencies."""
    Mm, Cm, Km, tyre = _mck(prm)
    cls = type(prm)
    xs = {g: getattr(prm, f"xg_{g}") for g in cls.gear_names()}
    tau = {g: (max(xs.values()) - x) / speed for g, x in xs.items()}
    f = np.geomspace(0.01 * speed, 10 * speed, 200001)
    w = 2 * np.pi * f
    Z = -w[:, None, None] ** 2 * Mm + 1j * w[:, None, None] * Cm + Km
    H = {}
    for g, (row, k2, c2) in tyre.items():
        F = np.zeros((f.size, Mm.shape[0]), complex)
        F[:, row] = (k2 + 1j * w * c2) * np.exp(-1j * w * tau[g])
        H[g] = -w[:, None] ** 2 * np.linalg.solve(Z, F[..., None])[..., 0]  # accelerations per metre
    groups = [list(H)] if tracks == "same" else [[g] for g in H]  # independent: one gear per track here
    power = sum(np.abs(sum(H[g] for g in grp)) ** 2 for grp in groups)
    G = gd0 * (f / speed / 0.1) ** -2 / speed
    rms = np.sqrt(np.trapezoid(power * G[:, None], f, axis=0))
    names = ["body_acceleration", "pitch_acceleration"] + (["roll_acceleration"] if cls.ROLL else [])
    return dict(zip(names, rms))


@pytest.mark.parametrize("model, tracks", [("pitch", "same"), ("full", "same"), ("full", "independent")])
def test_frequency_domain_rms_against_hand_mck_integral(model, tracks):
    """Delayed cross-spectrum: H = sum_g H_g e^{-j w tau_g} per track (tracks independent -> powers add)."""
    m = Model(model)
    prm = m.params()
    got = frequency_domain_rms(m, prm, "C", 55.0, tracks)
    ref = _hand_rms(prm, 55.0, 256e-6, tracks)
    for k, v in ref.items():
        if v < 1e-10:  # symmetric aircraft, same tracks: no roll at all
            assert got[k] < 1e-10, f"{k}: {got[k]!r} should be 0 (left and right on the same profile)"
        else:
            assert got[k] == pytest.approx(v, rel=1e-4), f"{model}/{tracks} {k}: {got[k]!r} vs hand integral {v!r}"
    # the station acceleration is the CG one plus the pitch (and roll) lever arms, combined per frequency:
    # bounded by the triangle inequality of the two RMS values
    lever = 11.5 - prm.x_cg
    assert abs(got["body_acceleration"] - lever * got["pitch_acceleration"]) <= got["station_cockpit_acceleration"] \
        <= got["body_acceleration"] + lever * got["pitch_acceleration"]


def _check_mc(res, key, tol):
    st = res.statistics()[f"rms_{key}_{_unit(key)}"]
    theory = res.theory[key]
    lo, hi = st["ci95"]
    rel = st["mean"] / theory - 1
    assert lo <= theory <= hi, f"{key}: theory {theory:.5g} outside MC 95% CI [{lo:.5g}, {hi:.5g}]"
    assert abs(rel) < tol, f"{key}: MC mean {st['mean']:.5g} vs theory {theory:.5g}: {100 * rel:+.2f} %"
    assert (hi - lo) / 2 / theory < 0.015, f"{key}: CI half-width {(hi - lo) / 2 / theory:.2%} too wide"


def test_mc_mean_rms_pitch_model_matches_frequency_domain_class_c_55():
    """200 runways of 10 s (RMS over 1..10 s), nose and mains on the same delayed profile."""
    res = monte_carlo("pitch", samples=200, seed=2024, runway_class="C", speed=55.0, t_end=10.0, t_skip=1.0,
                      progress=False)
    for key in ("body_acceleration", "pitch_acceleration", "station_cockpit_acceleration",
                "station_aft_cabin_acceleration"):
        _check_mc(res, key, 0.03)


def test_mc_mean_rms_full_model_independent_tracks_matches_frequency_domain():
    """Independent left/right realisations: roll excited, RMS within the CI of the uncorrelated-track theory."""
    res = monte_carlo("full", samples=120, seed=99, runway_class="C", speed=55.0, t_end=10.0, t_skip=1.0,
                      tracks="independent", progress=False)
    for key in ("body_acceleration", "roll_acceleration"):
        _check_mc(res, key, 0.04)


# ------------------------------------------------------------------------------ tracks
@pytest.mark.parametrize("integrator, rel", [("rk4", 1e-9), ("exact", 1e-8)])
def test_full_same_tracks_no_roll_and_equal_to_pitch_model(integrator, rel):
    """Symmetric full aircraft on one profile: phi stays 0; it is the pitch model (mains lumped, 2x).
    RK4 keeps left and right bit-equal; the exact discretisation's matrix exponentials to round-off."""
    full = monte_carlo("full", samples=4, seed=3, integrator=integrator, **QUICK)
    pitch = monte_carlo("pitch", samples=4, seed=3, integrator=integrator, **QUICK)
    assert full.config.tracks == "same" and full.summary()["tracks"] == "same"
    assert full.info["substeps"] == pitch.info["substeps"]
    for k in ("rms_roll_acceleration_rad_s2", "peak_roll_acceleration_rad_s2", "peak_roll_angle_rad"):
        assert np.max(np.abs(full[k])) <= 1e-12, f"{k} = {full[k]} with left and right on the same profile"
    if integrator == "rk4":
        assert np.array_equal(full["rms_stroke_left_m"], full["rms_stroke_right_m"])
    else:
        np.testing.assert_allclose(full["rms_stroke_left_m"], full["rms_stroke_right_m"], rtol=1e-12)
    for k in pitch.metric_names:
        if k.endswith("_main_m"):
            assert full[k.replace("_main", "_left")] == pytest.approx(pitch[k], rel=rel), k
        elif k.endswith("_main_N"):  # lumped mains carry both gears' forces
            assert 2 * full[k.replace("_main", "_left")] == pytest.approx(pitch[k], rel=rel), k
        else:
            assert full[k] == pytest.approx(pitch[k], rel=rel, abs=1e-15), k


def test_independent_tracks_roll_and_byte_identical_reruns(tmp_path):
    kw = dict(samples=6, seed=8, tracks="independent", **QUICK)
    a = monte_carlo("full", out=tmp_path / "a", chunk_size=6, workers=1, **kw)
    monte_carlo("full", out=tmp_path / "b", chunk_size=4, workers=2, **kw)
    assert np.all(a["rms_roll_acceleration_rad_s2"] > 0.01), a["rms_roll_acceleration_rad_s2"]
    assert (tmp_path / "a" / "samples.csv").read_bytes() == (tmp_path / "b" / "samples.csv").read_bytes()
    assert a.to_csv(tmp_path / "a.csv").read_bytes() == (tmp_path / "a" / "samples.csv").read_bytes()
    manifest = json.loads((tmp_path / "a" / "montecarlo.json").read_text())
    assert manifest["config"]["tracks"] == "independent"
    # resume after losing a chunk: identical bytes
    before = (tmp_path / "b" / "samples.csv").read_bytes()
    (tmp_path / "b" / "chunks" / "chunk_000001.csv").unlink()
    c = monte_carlo("full", out=tmp_path / "b", chunk_size=4, workers=1, **kw)
    assert c.info["chunks_computed"] == 1 and (tmp_path / "b" / "samples.csv").read_bytes() == before
    # the track choice is part of the run configuration
    with pytest.raises(InputError, match=r"holds a different Monte Carlo run \(differs in: tracks\)"):
        monte_carlo("full", out=tmp_path / "a", chunk_size=6, **{**kw, "tracks": "same"})
    same = monte_carlo("full", **{**kw, "tracks": "same"})
    assert not np.array_equal(same["rms_body_acceleration_m_s2"], a["rms_body_acceleration_m_s2"])


def test_quarter_run_configuration_has_no_tracks_entry(tmp_path):
    res = monte_carlo("passive", samples=2, seed=1, out=tmp_path, theory=False, **QUICK)
    assert "tracks" not in json.loads((tmp_path / "montecarlo.json").read_text())["config"]
    assert "tracks" not in res.summary()


@pytest.mark.parametrize("model, kwargs, match", [
    ("pitch", {"tracks": "independent"}, r"tracks='independent' needs an aircraft model with roll"),
    ("passive", {"tracks": "independent"}, r"needs a multi-gear aircraft model; model 'passive' has one tyre"),
    ("full", {"tracks": "left"}, r"tracks must be 'same' or 'independent', got 'left'"),
])
def test_tracks_errors(model, kwargs, match):
    with pytest.raises(InputError, match=match):
        monte_carlo(model, samples=2, **QUICK, **kwargs)


def test_stiff_aircraft_model_refused_with_reason(monkeypatch):
    """No oleo aircraft is bundled: a multi-tyre model declaring CVODES is refused, naming why."""
    m = Model("pitch")
    monkeypatch.setattr(m.module, "INTEGRATOR", "cvodes")
    with pytest.raises(InputError, match=r"2 tyres, stiff 'cvodes' dynamics, e\.g\. oleo gears\) is not supported"):
        monte_carlo(m, samples=2, **QUICK)
    monkeypatch.setattr(m.module, "INTEGRATOR", "rk4")
    monkeypatch.setattr(m.module, "EXTRA", {"aircraft": {**m.module.EXTRA["aircraft"], "oleo": True}})
    with pytest.raises(InputError, match=r"2 tyres, oleo gears\) is not supported: the per-sample CVODES"):
        monte_carlo(m, samples=2, **QUICK)


def test_dask_path_identical_to_local():
    pytest.importorskip("distributed")
    kw = dict(samples=6, seed=5, chunk_size=2, tracks="independent", **QUICK)
    local = monte_carlo("full", **kw)
    dist = monte_carlo("full", backend="dask", workers=2, **kw)
    assert dist.info["backend"] == "dask"
    assert np.array_equal(local.table, dist.table), "Dask and local rows must be bit-identical"


def test_cli_pitch_json(tmp_path):
    r = subprocess.run([sys.executable, "-m", "sim.cli", "montecarlo", "--model", "pitch", "--samples", "8",
                        "--t-end", "1", "--t-skip", "0.2", "--json", "--no-progress", "--out", str(tmp_path)],
                       capture_output=True, text=True, timeout=120)
    assert r.returncode == 0, r.stderr
    d = json.loads(r.stdout)
    assert d["samples"] == 8 and d["model"] == "aircraft_pitch" and d["tracks"] == "same"
    lo, hi = d["rms_station_cockpit_acceleration_m_s2_ci95"]
    assert lo <= d["rms_station_cockpit_acceleration_m_s2_mean"] <= hi
    assert d["peak_strut_force_nose_N_mean"] > 0 and "rms_pitch_acceleration_rad_s2_mean" in d
    assert d["frequency_domain"]["body_acceleration"] == pytest.approx(
        frequency_domain_rms(Model("pitch"), Model("pitch").params(), "C", 55.0)["body_acceleration"], rel=1e-12)
    assert (tmp_path / "histograms.png").is_file()
    r = subprocess.run([sys.executable, "-m", "sim.cli", "montecarlo", "--model", "pitch", "--tracks", "independent",
                        "--samples", "2"], capture_output=True, text=True, timeout=120)
    assert r.returncode == 1 and "needs an aircraft model with roll" in r.stderr, r.stderr
