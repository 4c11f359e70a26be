"""Batch simulator and sampling: agreement with simulate(), reproducibility, distribution specs."""

import numpy as np
import pytest

from sim.core import metrics as M
from sim.errors import InputError, ParameterError, UnknownParameterError
from sim.core.model import Model
from sim.montecarlo import (BatchSimulator, Distribution, monte_carlo, parse_distribution, parse_uncertainty,
                            runway_seed, sample_parameters, t975)
from sim.montecarlo.engines.substeps import choose_substeps
from sim.runway import RandomRunway
from sim.simulation.simulate import simulate


def _reference_metrics(res, t_skip):
    keep = res.t >= t_skip - 1e-12
    sig = {"body_acceleration": res["body_acceleration"], "body_displacement": res["z1"], "stroke": res["stroke"],
           "tyre_force": res["tyre_force"], "tyre_deflection": res["tyre_deflection"]}
    unit = {"body_acceleration": "m_s2", "tyre_force": "N"}
    out = {}
    for k, v in sig.items():
        out[f"peak_{k}_{unit.get(k, 'm')}"] = M.peak(v)
        out[f"rms_{k}_{unit.get(k, 'm')}"] = M.rms(res.t[keep], v[keep])
    return out


@pytest.mark.parametrize("t_skip", [0.0, 0.5])
def test_batch_metrics_match_simulate_time_series(t_skip):
    """In-loop peaks/RMS equal the metrics of simulate()'s full time series (CasADi runway expr)."""
    m = Model("passive")
    p = m.parameter_vector(m.params())
    s = choose_substeps(m, p[None], np.zeros(4), 1e-3)
    sim = BatchSimulator(m, 2000, 1e-3, s, t_skip)
    rw = RandomRunway("D", 40.0, duration=2.0, seed=11)
    got = dict(zip(sim.metric_names, sim.evaluate_runways(np.zeros(4), p[None], [rw])[0]))
    res = simulate("passive", runway=rw, t_end=2.0, dt=1e-3)
    assert res.info["substeps"] == s
    ref = _reference_metrics(res, t_skip)
    for k, v in ref.items():
        assert got[k] == pytest.approx(v, rel=1e-9), f"{k}: batch {got[k]!r} vs simulate {v!r}"


def test_batch_active_model_with_constant_command():
    """A second model (parallel force actuator, open loop) through the same generic batch path."""
    m = Model("active_force_open_loop")
    prm = m.params()
    p = m.parameter_vector(prm)
    s = choose_substeps(m, p[None], np.zeros(len(m.state_names)), 1e-3)
    sim = BatchSimulator(m, 1500, 1e-3, s, 0.0, constants={"u": 2000.0})
    rw = RandomRunway("C", 55.0, duration=1.5, seed=2)
    got = dict(zip(sim.metric_names, sim.evaluate_runways(np.zeros(len(m.state_names)), p[None], [rw])[0]))
    res = simulate("active_force_open_loop", runway=rw, t_end=1.5, inputs={"u": 2000.0})
    assert got["peak_body_acceleration_m_s2"] == pytest.approx(M.peak(res["body_acceleration"]), rel=1e-9)
    assert got["rms_stroke_m"] == pytest.approx(M.rms(res.t, res["stroke"]), rel=1e-9)


@pytest.mark.parametrize("name", ["active_force_pid", "active_servo_pid"])
def test_closed_loop_models_run_through_the_generic_batch_path(name):
    m = Model(name)
    res = monte_carlo(name, samples=2, seed=1, t_end=1.0, t_skip=0.0, progress=False, theory=False)
    ref = simulate(name, runway=RandomRunway("C", 55.0, duration=1.0, seed=runway_seed(1, 1)), t_end=1.0)
    assert res["peak_body_acceleration_m_s2"][1] == pytest.approx(M.peak(ref["body_acceleration"]), rel=1e-8)
    assert res.info["substeps"] == ref.info["substeps"], m


def test_stiff_model_is_refused_by_the_fixed_step_batch():
    """The RK4 batch refuses CVODES models (monte_carlo() routes them to the per-sample path)."""
    with pytest.raises(InputError, match="integrates with fixed-step RK4 only, expected a model whose default"):
        BatchSimulator(Model("nonlinear"), 100, 1e-3)


def test_threads_and_chunking_do_not_change_results():
    kw = dict(samples=12, seed=5, t_end=1.0, t_skip=0.2, progress=False, uncertainty={"k1": "normal:10%", "c1": "uniform:5%"})
    a = monte_carlo(chunk_size=12, workers=1, **kw)
    b = monte_carlo(chunk_size=5, workers=2, **kw)
    assert np.array_equal(a.table, b.table)
    c = monte_carlo(**{**kw, "samples": 5}, chunk_size=2)
    assert np.array_equal(c.table, a.table[:5]), "sample i must depend only on (seed, i)"
    d = monte_carlo(**{**kw, "seed": 6}, chunk_size=12)
    assert not np.array_equal(d.table[:, 2:], a.table[:, 2:])


def test_parameter_sampling_statistics_and_seeds():
    m = Model("passive")
    base = m.params()
    d = parse_uncertainty({"k1": "normal:10%", "m1": ("uniform", 0.2)}, m.parameter_names)
    P = sample_parameters(base, d, m.parameter_names, 3, range(4000))
    k1 = P[:, m.parameter_names.index("k1")] / base.k1
    m1 = P[:, m.parameter_names.index("m1")] / base.m1
    # normal: sd 0.1 (standard error of sd ≈ 0.1/sqrt(2*4000) ≈ 0.0011); uniform ±20 %: sd 0.2/sqrt(3)
    assert abs(k1.mean() - 1) < 0.006 and abs(k1.std() - 0.1) < 0.005, (k1.mean(), k1.std())
    assert m1.min() >= 0.8 and m1.max() <= 1.2 and abs(m1.std() - 0.2 / np.sqrt(3)) < 0.005
    assert np.all(P[:, m.parameter_names.index("c1")] == base.c1), "certain parameters stay nominal"
    assert np.array_equal(P[7], sample_parameters(base, d, m.parameter_names, 3, [7])[0])
    assert runway_seed(0, 1) != runway_seed(1, 0) and runway_seed(2, 9) == runway_seed(2, 9)


def test_distribution_spec_errors():
    assert parse_distribution("lognormal:0.05") == Distribution("lognormal", 0.05)
    with pytest.raises(InputError, match="KIND:SPREAD"):
        parse_distribution("normal")
    with pytest.raises(InputError, match="one of normal, uniform, lognormal"):
        parse_distribution("cauchy:10%")
    with pytest.raises(UnknownParameterError, match="unknown uncertain parameter.*'kk'"):
        monte_carlo(samples=2, t_end=0.1, t_skip=0.0, uncertainty={"kk": "normal:10%"}, progress=False)
    with pytest.raises(ParameterError, match="sample .* drawn parameters are invalid"):
        monte_carlo(samples=50, t_end=0.1, t_skip=0.0, uncertainty={"m2": "normal:200%"}, progress=False)


@pytest.mark.parametrize("kwargs, match", [
    ({"runway_class": "Z"}, "must be one of A, B, C, D, E, F, G, H"),
    ({"speed": 0.0}, r"speed must be > 0 m/s"),
    ({"speed": -3.0}, r"speed must be > 0 m/s"),
    ({"samples": 0}, r"sample count .* must be an integer > 0, got 0"),
    ({"samples": -5}, r"sample count .* must be an integer > 0, got -5"),
    ({"chunk_size": 0}, "chunk size must be an integer > 0"),
    ({"t_skip": 5.0}, r"t_skip must satisfy 0 <= t_skip < t_end"),
])
def test_input_errors(kwargs, match):
    with pytest.raises(InputError, match=match):
        monte_carlo(**{"samples": 2, "t_end": 0.5, "t_skip": 0.1, "progress": False, **kwargs})


def test_t_quantile_against_scipy():
    stats = pytest.importorskip("scipy.stats")
    for df in (1, 2, 4, 5, 9, 30, 199, 5000):
        assert t975(df) == pytest.approx(stats.t.ppf(0.975, df), rel=1e-15), df
