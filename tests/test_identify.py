"""Parameter identification from drop-test records (issue 36): recovery, intervals, identifiability, the command.

The records are written by an independent SciPy solution of the drop-test equations
(tests/drop_reference.py: the equations by hand, every switch an event, DOP853 at rtol 1e-12),
not by the project's simulator, at known parameter values (Cd 0.66, n 1.18, μ 0.07: 10-40 % from
the defaults the fit starts at), with Gaussian noise σ = 1 mm on the stroke and 2 kN on the tyre
force.  The fitted chain is RK4 at the step the fit chooses (250 µs here: h·|λ|max = 1 at the
start, its discretisation error 0.005 of the noise at the estimate or less) unless a test states
another.
"""

from __future__ import annotations

import json
import warnings

import numpy as np
import pytest
from drop_reference import CHANNELS, DEFAULTS, drop_reference

import sim
from sim.cli import main
from sim.identification import IdentifiabilityWarning, Record
from sim.numerics.options import SolverOptions

TRUTH = {"Cd": 0.66, "n": 1.18, "mu": 0.07}
SPEEDS = (2.5, 3.05)
SIGMA = {"stroke": 1e-3, "tyre_force": 2e3}
T = np.arange(0, 0.4 + 1e-9, 1e-3)   # 0.4 s at 1 kHz: the compression stroke and the rebound
STEP = 4e-5                           # the oleo step rule's RK4 step at the true values [s]
#: a metering pin: its area ramps to 0.7 Ao over the first 0.2 m of stroke, then stays
PIN_S = np.linspace(0.0, 0.4, 10)
PIN_A = np.minimum(PIN_S / 0.2, 1.0) * 3e-4


@pytest.fixture(scope="module")
def clean():
    """Noise-free channels of the two drops at the true values."""
    return {v0: drop_reference(T, v0, TRUTH) for v0 in SPEEDS}


def records(clean, seed=None, sigma=SIGMA):
    rng = np.random.default_rng(seed)
    return [Record(T, {c: clean[v0][c] + (0.0 if seed is None else s * rng.standard_normal(T.size))
                       for c, s in sigma.items()}, v0, name=f"drop_{v0:g}") for v0 in SPEEDS]


def test_the_reference_agrees_with_the_projects_cvodes_drop_test():
    """The reference is the model (checked once against CVODES at rtol 1e-11; it is not the records' source)."""
    from sim.oleo.drop import drop_test

    t = np.arange(0, 1.0 + 1e-9, 1e-3)
    ref = drop_reference(t, 3.05, TRUTH)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        r = drop_test("nonlinear", sink_speed=3.05, t_end=1.0, rtol=1e-11, atol=1e-13, max_step=1e-4, **TRUTH)
    for c in CHANNELS:
        cv = r.states["z1"] if c == "body_displacement" else r.outputs[c]
        assert np.max(np.abs(ref[c] - cv)) <= 2e-8 * np.max(np.abs(cv)), c
    assert ref["segments"] >= 5  # top-out exit, rebound onto the stop and off it again


def test_the_chain_matches_the_reference(clean):
    """The fitted chain (switching-aware RK4 at h = 40 µs) against the reference at rtol 1e-12, every channel."""
    import casadi as ca

    from sim.identification.chain import record_outputs

    m = sim.Model("nonlinear")
    p = m.parameter_vector(m.params(**TRUTH))
    q = ca.MX.sym("q", len(p))
    Y = np.array(ca.Function("y", [q], [record_outputs(m, STEP, T, CHANNELS, q, 3.05)])(p))
    err = {c: float(np.max(np.abs(Y[i] - clean[3.05][c])) / np.max(np.abs(clean[3.05][c]))) for i, c in enumerate(CHANNELS)}
    assert err["stroke"] < 1e-10 and err["tyre_force"] < 1e-10, err
    assert max(err.values()) < 1e-7, err


def test_three_parameters_recovered_within_their_95_percent_intervals(clean):
    r = sim.identify("nonlinear", records(clean, seed=1), ["Cd", "n", "mu"], noise=SIGMA)
    assert r.status == "Solve_Succeeded" and r.identifiable and not r.noise_estimated
    assert r.settings["step_s"] == pytest.approx(2.5e-4) and r.settings["step_error_over_noise"] < 0.01
    for name, true in TRUTH.items():
        lo, hi = r.uncertainty.ci95[name]
        assert lo < true < hi, (name, r.estimates[name], lo, hi)
        assert r.uncertainty.std_errors[name] < 0.02 * true
    # the residuals are the noise: RMS within 10 % of σ
    for chans in r.rms_residual().values():
        for c, rms in chans.items():
            assert rms == pytest.approx(SIGMA[c], rel=0.1)


def test_noise_free_records_recovered_to_1e6(clean):
    """Estimated noise levels: the residuals are then the chain's own error, which the step halving
    brings to a tenth of them (250 -> 125 -> 62.5 µs)."""
    r = sim.identify("nonlinear", records(clean), "Cd,n,mu", solver=SolverOptions(tol=1e-10))
    print({n: v / TRUTH[n] - 1 for n, v in r.estimates.items()}, r.settings["rounds"])
    assert r.noise_estimated and r.settings["step_error_over_noise"] <= 0.1
    for name, true in TRUTH.items():
        assert abs(r.estimates[name] / true - 1) < 1e-6, (name, r.estimates[name])


def test_the_step_is_halved_until_its_error_is_a_tenth_of_the_noise(clean):
    """Noise levels of nanometres: 250 µs leaves an error of 0.25 σ, 125 µs one of 0.016 σ."""
    r = sim.identify("nonlinear", records(clean), ["Cd", "n", "mu"], noise={"stroke": 2e-9, "tyre_force": 1e-2})
    steps = [x["step_s"] for x in r.settings["rounds"]]
    assert steps == pytest.approx([2.5e-4, 1.25e-4])
    assert r.settings["rounds"][0]["step_error_over_noise"] > 0.1 >= r.settings["step_error_over_noise"]


def _one_record(pin: bool, seed: int):
    """One drop at 3.05 m/s recording the strut and tyre forces, Cd = 0.62 and Ao = 4.2e-4 m²."""
    truth, sig = {"Cd": 0.62, "Ao": 4.2e-4}, {"strut_force": 2e3, "tyre_force": 2e3}
    out = drop_reference(T, 3.05, truth, *((PIN_S, PIN_A) if pin else ()))
    rng = np.random.default_rng(seed)
    tables = {"pin_s": tuple(PIN_S), "pin_a": tuple(PIN_A)} if pin else {}
    return truth, sig, Record(T, {c: out[c] + s * rng.standard_normal(T.size) for c, s in sig.items()}, 3.05,
                              tables=tables, name="pin" if pin else "constant_orifice")


def test_cd_and_ao_with_a_constant_orifice_are_rank_deficient():
    truth, sig, rec = _one_record(pin=False, seed=2)
    with pytest.warns(IdentifiabilityWarning, match="Cd and Ao enter only as Cd·Ao"):
        r = sim.identify("nonlinear", rec, ["Cd", "Ao"], noise=sig)
    u = r.uncertainty
    assert u.rank == 1 and u.covariance is None and u.ci95 is None and u.correlation is None
    assert u.null_directions[0]["description"] == "Cd and Ao enter only as Cd·Ao"
    assert u.singular_values[1] < 1e-12 * u.singular_values[0]
    assert any("metering pin" in a for a in r.advice)
    # the product is determined: Cd·Ao at the truth's to its noise level
    assert r.estimates["Cd"] * r.estimates["Ao"] == pytest.approx(truth["Cd"] * truth["Ao"], rel=2e-3)
    d = r.to_dict()
    assert d["ci95"] is None and d["identifiability"]["rank"] == 1


def test_cd_and_ao_with_a_metering_pin_are_separable():
    truth, sig, rec = _one_record(pin=True, seed=2)
    with warnings.catch_warnings():
        warnings.simplefilter("error", IdentifiabilityWarning)
        r = sim.identify("nonlinear", rec, ["Cd", "Ao"], noise=sig)
    u = r.uncertainty
    assert u.rank == 2 and r.identifiable and not r.warnings
    assert abs(u.correlation[0, 1]) < 0.98
    for name, true in truth.items():
        lo, hi = u.ci95[name]
        assert lo < true < hi, (name, r.estimates[name], lo, hi)


def test_the_fit_command_json_plot_and_parameter_file(clean, tmp_path, capsys):
    from sim.identification.records import write_record_csv
    from sim.io.param_file import read_param_file

    units = {"time": ("ms", 1e-3), "stroke": ("mm", 1e-3), "tyre_force": ("kN", 1e3)}
    for r in records(clean, seed=3):
        write_record_csv(tmp_path / f"{r.name}.csv", r, units)
    (tmp_path / "RECORD.json").write_text(json.dumps({"records": {"drop_2.5.csv": {"sink_speed_m_s": 2.5},
                                                                  "drop_3.05.csv": {"sink_speed_m_s": "3.05 m/s"}}}))
    out = tmp_path / "fitted.toml"
    status = main(["fit", str(tmp_path / "drop_2.5.csv"), str(tmp_path / "drop_3.05.csv"), "--params", "Cd,n,mu",
                   "--noise", "stroke=1mm", "--noise", "tyre_force=2 kN", "--json",
                   "--plot", str(tmp_path / "fit.png"), "--param-out", str(out)])
    assert status == 0
    d = json.loads(capsys.readouterr().out)
    assert set(d["estimates"]) == set(TRUTH) and set(d["ci95"]) == set(TRUTH) and set(d["std_errors"]) == set(TRUTH)
    assert d["correlation"]["names"] == ["Cd", "n", "mu"] and np.allclose(np.diag(d["correlation"]["matrix"]), 1.0)
    assert set(d["rms_residual"]) == {"drop_2.5.csv", "drop_3.05.csv"}
    assert set(d["rms_residual"]["drop_2.5.csv"]) == {"stroke", "tyre_force"}
    assert d["solver"]["status"] == "Solve_Succeeded" and d["solver"]["success"]
    assert (tmp_path / "fit.png").stat().st_size > 10_000
    pf = read_param_file(out)
    assert pf.model == "quarter_nonlinear" and pf.values == pytest.approx(d["estimates"])
    assert pf.provenance["records"] == ["drop_2.5.csv", "drop_3.05.csv"] and "ci95" in pf.provenance["estimates"]["Cd"]
    # the drop test reads the fitted set
    assert main(["drop", "--param-file", str(out), "--t-end", "0.5", "--json"]) == 0
    assert json.loads(capsys.readouterr().out)["parameters"]["Cd"] == pytest.approx(d["estimates"]["Cd"])


def test_fit_inputs_are_checked():
    with pytest.raises(sim.errors.InputError, match="no scalar parameter 'Cdd'"):
        sim.identify("nonlinear", Record(T[:5], {"stroke": T[:5]}, 3.0), ["Cdd"])
    with pytest.raises(sim.errors.InputError, match="an oleo-pneumatic quarter gear"):
        sim.identify("passive", Record(T[:5], {"stroke": T[:5]}, 3.0), ["k1"])
    with pytest.raises(sim.errors.InputError, match="switch"):
        sim.identify("nonlinear", Record(T[:5], {"stroke": T[:5]}, 3.0), ["recoil"])
    with pytest.raises(sim.errors.InputError, match="outside its bounds"):
        sim.identify("nonlinear", Record(T[:5], {"stroke": T[:5]}, 3.0), ["Cd"], bounds={"Cd": (0.7, 0.9)})
    assert DEFAULTS["Cd"] == sim.Model("nonlinear").params().Cd  # the reference's defaults are the model's


@pytest.mark.slow
def test_interval_coverage_over_200_noise_seeds(clean):
    """The 95 % intervals contain the truth in 90-99.5 % of 200 fits, for each parameter."""
    hits = {n: 0 for n in TRUTH}
    for seed in range(200):
        r = sim.identify("nonlinear", records(clean, seed=1000 + seed), ["Cd", "n", "mu"], noise=SIGMA)
        for n, true in TRUTH.items():
            lo, hi = r.uncertainty.ci95[n]
            hits[n] += lo < true < hi
    rates = {n: h / 200 for n, h in hits.items()}
    print("coverage of the 95 % intervals over 200 seeds:", rates)
    assert all(0.90 <= v <= 0.995 for v in rates.values()), rates
