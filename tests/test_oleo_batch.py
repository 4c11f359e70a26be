"""The nonlinear oleo gear in the fixed-step compiled Monte Carlo batch, and its step rule (issue 18, item 4).

References: the per-sample CVODES batch (:class:`CvodesBatchSimulator`, BDF at rtol 1e-8, or tighter)
on the same samples, parameters and static-equilibrium start; the CVODES drop test (``drop_test``,
peaks located between output points).  The requirement is 1e-4 relative on every metric; the fixed
step meets it with a wide margin (docs/guide/montecarlo.md), so a wrong equilibrium start, a wrong
metric definition or a step that is too large shows at 1e-3 or more.
"""

import warnings

import numpy as np
import pytest

from sim.errors import InputError
from sim.core.model import Model
from sim.montecarlo import monte_carlo
from sim.montecarlo.config import MonteCarloConfig
from sim.montecarlo.engines.cvodes import CvodesBatchSimulator
from sim.montecarlo.evaluate import simulator_from_spec
from sim.montecarlo.engines.oleo_rk4 import OleoBatchSimulator, run_substeps
from sim.oleo.fixed_step import (OLEO_H_LAMBDA, RK4_STABLE, StepRuleWarning, fastest_rate, fixed_step_drop,
                                 oleo_substeps)

REL = 1e-4  # the requirement (issue 18): fixed-step metrics within 1e-4 relative of CVODES


def _case(t_end: float, samples: int, seed: int = 8, **overrides):
    """Model, parameter vectors (Ao drawn ±5 %), runways of a class-C run at 55 m/s, from sample 0."""
    m = Model("nonlinear")
    prm = m.params(None, **{"lam": 0.0, **overrides})
    m = m.fit(prm)
    p = m.parameter_vector(prm)
    rng = np.random.default_rng(seed)
    P = np.tile(p, (samples, 1))
    P[:, m.parameter_names.index("Ao")] *= 1 + 0.05 * rng.standard_normal(samples)
    cfg = MonteCarloConfig(m.name, samples, seed, "C", 55.0, t_end, 1e-3, min(1.0, t_end / 4), 1, samples)
    return m, P, [cfg.runway(i) for i in range(samples)], cfg


def _cvodes(m, P, runways, cfg):
    rw = runways[0]
    cv = CvodesBatchSimulator(m, round(cfg.t_end / cfg.dt), cfg.dt, cfg.t_skip, cfg.speed, rw.grid_spacing,
                              rw.realisation_length)
    return cv, cv.evaluate_runways(None, P, runways)


def test_batch_metrics_match_the_cvodes_batch_on_the_same_samples():
    """Three samples (Ao ±5 %) of 0.4 s: every peak and RMS within 1e-4 of the CVODES batch; same metric names,
    same equilibrium start (x0 = None and the zeros evaluate_chunk passes give the same numbers)."""
    m, P, runways, cfg = _case(0.4, 3)
    cv, ref = _cvodes(m, P, runways, cfg)
    s = run_substeps(m, P, cfg.dt, cfg.speed)
    sim = OleoBatchSimulator(m, round(cfg.t_end / cfg.dt), cfg.dt, s, cfg.t_skip)
    assert sim.metric_names == cv.metric_names
    got = sim.evaluate_runways(None, P, runways, n_threads=2)
    np.testing.assert_allclose(got, ref, rtol=REL, atol=0)
    np.testing.assert_array_equal(sim.evaluate_runways(np.zeros(len(m.state_names)), P, runways), got)
    # about the equilibrium, not the absolute state: the static stroke (0.32 m) is not in the stroke metrics
    assert got[:, sim.metric_names.index("peak_stroke_m")].max() < 0.1


def test_batch_is_what_monte_carlo_runs_by_default_and_cvodes_on_request(tmp_path):
    """monte_carlo("nonlinear") uses the fixed-step batch (its step rule, the integrator in montecarlo.json),
    integrator="cvodes" the CVODES path, and the two tables agree to 1e-4; chunks/threads do not change rows;
    a resume with the other integrator is refused."""
    kw = dict(samples=3, seed=8, runway_class="C", speed=55.0, t_end=0.3, t_skip=0.1, chunk_size=2,
              uncertainty={"Ao": "normal:5%"}, progress=False)
    fixed = monte_carlo("nonlinear", out=tmp_path, **kw)
    ref = monte_carlo("nonlinear", integrator="cvodes", **kw)
    assert fixed.info["integrator"] == "rk4" and ref.info["integrator"] == "cvodes"
    assert fixed.config.integrator == "rk4" and fixed.config.substeps == fixed.info["substeps"] > 1
    assert fixed.metric_names == ref.metric_names
    np.testing.assert_array_equal(fixed.table[:, :3], ref.table[:, :3])  # index, seed, drawn Ao
    np.testing.assert_allclose(fixed.table[:, 3:], ref.table[:, 3:], rtol=REL, atol=0)
    other = monte_carlo("nonlinear", **{**kw, "chunk_size": 3}, workers=2)
    np.testing.assert_array_equal(other.table, fixed.table)
    with pytest.raises(InputError, match="differs in: .*integrator"):
        monte_carlo("nonlinear", out=tmp_path, integrator="cvodes", **kw)


def test_spec_round_trip_gives_identical_rows():
    m, P, runways, cfg = _case(0.2, 2)
    sim = OleoBatchSimulator(m, 200, 1e-3, run_substeps(m, P, 1e-3, 55.0), 0.05)
    spec = sim.spec()
    assert spec["kind"] == "oleo_rk4" and spec["tables"] == m.table_sizes
    again = simulator_from_spec(spec)
    assert isinstance(again, OleoBatchSimulator) and again.digest == sim.digest
    np.testing.assert_array_equal(again.evaluate_runways(None, P, runways), sim.evaluate_runways(None, P, runways))


@pytest.mark.slow
def test_dask_gives_identical_rows():
    pytest.importorskip("distributed")
    kw = dict(samples=2, seed=3, t_end=0.2, t_skip=0.05, chunk_size=1, progress=False)
    np.testing.assert_array_equal(monte_carlo("nonlinear", backend="dask", workers=2, **kw).table,
                                  monte_carlo("nonlinear", **kw).table)


def test_fixed_step_drop_matches_drop_test():
    """Default drop test (3.05 m/s, lift = weight) at the rule's step: the compression figures and the energy
    within 1e-4 of the CVODES drop test (measured 5e-6); the balance closes."""
    from sim.oleo.drop import drop_test

    ref, got = drop_test(), fixed_step_drop()
    assert got.info["h_lambda"] <= OLEO_H_LAMBDA
    f, g = got.figures(), ref.figures()
    for key in ("peak_strut_force_n", "peak_tyre_force_n", "max_stroke_m", "strut_efficiency",
                "compression_strut_work_j", "time_of_max_stroke_s", "liftoff_time_s", "rebound_speed_m_s"):
        assert f[key] == pytest.approx(g[key], rel=REL), key
    assert got.energy.dissipated[-1] == pytest.approx(ref.energy.dissipated[-1], rel=REL)
    assert f["energy_balance_residual"] < 1e-6
    assert not f["bottomed_out"]


@pytest.mark.slow
@pytest.mark.parametrize("case", [{"sink_speed": 3.66}, {"mu": 0.1}, {"k2q": 2e7}, {"sink_speed": 1.83, "m1": 9180.0}])
def test_fixed_step_drop_matches_tight_cvodes_over_variants(case):
    """Reserve energy, doubled friction, a stiffening tyre, take-off mass: within 1e-4 of CVODES at rtol 1e-10."""
    from sim.oleo.drop import drop_test

    ref, got = drop_test(rtol=1e-10, atol=1e-12, max_step=2e-4, **case), fixed_step_drop(**case)
    f, g = got.figures(), ref.figures()
    for key in ("peak_strut_force_n", "peak_tyre_force_n", "max_stroke_m", "strut_efficiency",
                "compression_strut_work_j"):
        assert f[key] == pytest.approx(g[key], rel=REL), key


@pytest.mark.slow
def test_ten_second_taxi_runs_match_tight_cvodes():
    """The Monte Carlo nominal case: class C, 55 m/s, 10 s, two samples; every metric within 1e-4 of CVODES at
    rtol 1e-10 (measured ~1e-7)."""
    import sim.montecarlo.engines.cvodes as cb

    m, P, runways, cfg = _case(10.0, 2)
    old = cb.RTOL, cb.ATOL
    cb.RTOL, cb.ATOL = 1e-10, 1e-12
    try:
        _, ref = _cvodes(m, P, runways, cfg)
    finally:
        cb.RTOL, cb.ATOL = old
    sim = OleoBatchSimulator(m, 10000, 1e-3, run_substeps(m, P, 1e-3, 55.0), cfg.t_skip)
    np.testing.assert_allclose(sim.evaluate_runways(None, P, runways), ref, rtol=REL, atol=0)


def test_step_rule_covers_friction_and_stops_and_the_runway_band():
    """|λ|max is at least the friction mode near s_max and the end-stop mode (hand formulas), and the rule's
    substeps satisfy h·max(|λ|max, ω_in) ≤ OLEO_H_LAMBDA with one step fewer violating it."""
    m = Model("nonlinear")
    prm = m.params(None, lam=0.0)
    p = m.fit(prm).parameter_vector(prm)
    mred = prm.m1 * prm.m2 / (prm.m1 + prm.m2)
    s = prm.s_max
    fair = prm.P0 * prm.Aa * (prm.V0 / (prm.V0 - prm.Aa * s)) ** prm.n
    friction = prm.mu * fair / prm.v_eps / mred  # relative-motion damping rate at ṡ = 0, s = s_max
    stop = np.sqrt(prm.kstop / mred)              # undamped end-stop frequency
    lam = fastest_rate(m.fit(prm), p)
    assert lam >= 0.95 * friction and lam >= 0.95 * stop
    assert lam < 3 * max(friction, stop)          # and not an absurd bound
    w_in = 2 * np.pi * 55.0 * 10.0
    n = oleo_substeps(m.fit(prm), p, 1e-3, omega_in=w_in)
    assert 1e-3 / n * max(lam, w_in) <= OLEO_H_LAMBDA < 1e-3 / (n - 1) * max(lam, w_in)


def test_step_rule_refuses_an_unstable_step_and_warns_below_the_rule():
    m = Model("nonlinear")
    prm = m.params(None, lam=0.0)
    m = m.fit(prm)
    p = m.parameter_vector(prm)
    need = oleo_substeps(m, p, 1e-3)
    assert fastest_rate(m, p) * 1e-3 > RK4_STABLE  # one step per ms is unstable
    with pytest.raises(InputError, match=r"makes RK4 unstable .* expected substeps >= "):
        oleo_substeps(m, p, 1e-3, substeps=1)
    with pytest.warns(StepRuleWarning, match="accuracy beyond the step rule is not shown"):
        assert oleo_substeps(m, p, 1e-3, substeps=need - 2) == need - 2
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        assert oleo_substeps(m, p, 1e-3, substeps=need) == need
    for bad in (0, 2.5, True):
        with pytest.raises(InputError, match="substeps must be an integer >= 1"):
            oleo_substeps(m, p, 1e-3, substeps=bad)


def test_too_stiff_parameters_are_refused_with_the_cvodes_path_named():
    with pytest.raises(InputError, match="too stiff for the fixed-step oleo batch.*integrator='cvodes'"):
        monte_carlo("nonlinear", samples=1, t_end=0.1, t_skip=0.0, progress=False, v_eps=1e-7)


def test_runs_outside_the_rule_warn():
    """A start 3 m/s into compression hits the bottoming stop; a bottoming drop test warns too."""
    m, P, runways, cfg = _case(0.2, 1)
    sim = OleoBatchSimulator(m, 200, 1e-3, run_substeps(m, P, 1e-3, 55.0), 0.05)
    kick = np.zeros(len(m.state_names))
    kick[m.state_names.index("z1_dot")] = -3.0
    with pytest.warns(StepRuleWarning) as rec:
        sim.evaluate_runways(kick, P, runways)
    text = " ".join(str(r.message) for r in rec)
    assert "beyond s_max: the bottoming stop engaged" in text and "beyond the 2 m/s" in text
    with pytest.warns(StepRuleWarning, match="bottoming stop engaged"):
        fixed_step_drop(lift_ratio=0.5)


def test_integrator_option_is_validated():
    kw = dict(samples=1, t_end=0.1, t_skip=0.0, progress=False)
    with pytest.raises(InputError, match="integrator must be 'exact', 'rk4', 'cvodes' or None"):
        monte_carlo("nonlinear", integrator="euler", **kw)
    with pytest.raises(InputError, match="per-sample path of stiff models.*expected integrator=None or 'rk4'"):
        monte_carlo("passive", integrator="cvodes", **kw)
    with pytest.raises(InputError, match="runs oleo quarter gears"):
        OleoBatchSimulator(Model("passive"), 10, 1e-3, 1)


def test_cli_integrator_option_reaches_the_runner():
    """``landing-gear montecarlo --integrator``: the JSON names the integrator; a linear model refuses cvodes."""
    import json
    import subprocess
    import sys

    base = [sys.executable, "-m", "sim.cli", "montecarlo", "--samples", "1", "--t-end", "0.1", "--t-skip", "0",
            "--no-progress", "--json"]
    ok = subprocess.run(base + ["--model", "nonlinear", "--integrator", "rk4"], capture_output=True, text=True)
    assert ok.returncode == 0, ok.stderr
    assert json.loads(ok.stdout)["info"]["integrator"] == "rk4"
    bad = subprocess.run(base + ["--model", "passive", "--integrator", "cvodes"], capture_output=True, text=True)
    assert bad.returncode == 1 and "per-sample path of stiff models" in bad.stderr
