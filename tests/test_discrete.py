"""Exact discretisation of the linear models (sim/numerics/exact/discretise.py) against CVODES, expm, quadrature and the RK4 batch."""

import numpy as np
import pytest
from scipy.integrate import quad_vec
from scipy.linalg import expm

from sim import simulate
from sim.aircraft import gear_runways
from sim.numerics.exact.discretise import discretise, input_substeps_for, run, subgrid_inputs
from sim.errors import InputError, ParameterError
from sim.core.model import get_model
from sim.montecarlo.engines.rk4 import BatchSimulator
from sim.montecarlo.engines.substeps import choose_substeps
from sim.montecarlo.engines.exact import DiscreteBatch
from sim.runway import Bump, RandomRunway

from conftest import PASSIVE_DEFAULTS, spec_matrices

BUMP = Bump(height=0.10)


def _runways(model, runway):
    return gear_runways(get_model(model).params(), runway) if model == "pitch" else runway


@pytest.mark.parametrize("model,runway,t_end", [
    ("passive", BUMP, 5.0), ("passive", RandomRunway("C", duration=3.0, seed=3), 3.0), ("pitch", BUMP, 5.0),
    pytest.param("pitch", RandomRunway("C", duration=6.0, seed=3), 5.0, marks=pytest.mark.slow)],
    ids=["passive-bump", "passive-classC", "pitch-bump", "pitch-classC"])
def test_states_match_cvodes_at_rtol_1e10(model, runway, t_end):
    """Every state within 1e-8 of its peak of CVODES at rtol 1e-10 at 1 ms (worst state: bump 2.1e-9
    passive, 1.9e-9 pitch; class C 6.4e-9 passive, 8.0e-9 pitch).  Those figures are CVODES's own error:
    CVODES at rtol 1e-10 is 6e-9 from CVODES at 1e-12, the exact run 4e-11 (passive class C, 5 s).

    Known limit (docs/guide/simulate.md): a rate that jumps inside the run is sampled one-sided at the
    jump.  The main gear's delayed random runway starts at t = 0.177 s with the slope of the profile
    at x = 0 after ẏ = 0; with ``duration=5.0`` (another realisation, a steeper start) z2_main is
    3.8e-8 of its peak from CVODES."""
    rw = _runways(model, runway)
    ex = simulate(model, runway=rw, method="exact", t_end=t_end)
    cv = simulate(model, runway=rw, method="cvodes", rtol=1e-10, atol=1e-14, t_end=t_end)
    assert ex.info["method"] == "exact"
    for name in get_model(model).state_names:
        peak = np.abs(cv[name]).max()
        if peak < 1e-12:  # a state the input does not excite (no roll in the pitch plane)
            continue
        err = np.abs(ex[name] - cv[name]).max() / peak
        assert err < 1e-8, f"{model} {name}: {err:.3g} of its peak"


def test_phi_against_expm_and_gamma_against_quadrature():
    """At a random parameter point: Φ = expm(A dt) to 1e-13 and Σ G_i u_i = ∫ e^{A(dt−τ)} B u(τ) dτ for a
    random cubic input (y and y' from the Hermite data at the sub-grid points, quadrature by
    scipy.integrate.quad_vec) to 1e-11 of the largest term."""
    rng = np.random.default_rng(7)
    p = {k: v * rng.uniform(0.8, 1.2) for k, v in PASSIVE_DEFAULTS.items()}
    m = get_model("passive")
    A = spec_matrices(p)                                     # docs/theory/gear-models.md, written independently
    B = np.zeros((4, 2))
    B[3] = [p["k2"] / p["m2"], p["c2"] / p["m2"]]
    dt, s = 2e-3, 3
    d = discretise(m, np.array([p[n] for n in m.parameter_names]), dt, input_substeps=s)
    assert np.abs(d.Phi[0] - expm(A * dt)).max() <= 1e-13 * np.abs(expm(A * dt)).max()
    h = dt / s
    yv, ydv = rng.normal(0, 0.05, s + 1), rng.normal(0, 2.0, s + 1)   # y, y' at the sub-grid points

    def u(tau):  # cubic Hermite on the sub-interval holding tau, and its derivative
        i = min(int(tau / h), s - 1)
        x = tau / h - i
        h00, h10, h01, h11 = 2 * x**3 - 3 * x**2 + 1, x**3 - 2 * x**2 + x, -2 * x**3 + 3 * x**2, x**3 - x**2
        d00, d10, d01, d11 = 6 * x**2 - 6 * x, 3 * x**2 - 4 * x + 1, -6 * x**2 + 6 * x, 3 * x**2 - 2 * x
        y = h00 * yv[i] + h * h10 * ydv[i] + h01 * yv[i + 1] + h * h11 * ydv[i + 1]
        yd = (d00 * yv[i] + d01 * yv[i + 1]) / h + d10 * ydv[i] + d11 * ydv[i + 1]
        return np.array([y, yd])

    ref, _ = quad_vec(lambda tau: expm(A * (dt - tau)) @ B @ u(tau), 0.0, dt, epsabs=0, epsrel=1e-13,
                      points=[h * i for i in range(1, s)])
    got = sum(d.G[0, i] @ np.array([yv[i], ydv[i]]) for i in range(s + 1))
    scale = max(np.abs(d.G[0, i] @ np.array([yv[i], ydv[i]])).max() for i in range(s + 1))
    assert np.abs(got - ref).max() <= 1e-11 * scale, (got, ref)


def _variants(k, seed=1):
    m = get_model("passive")
    rng = np.random.default_rng(seed)
    P = np.tile(m.parameter_vector(m.params()), (k, 1))
    for name in ("m2", "k1", "c1"):
        P[:, m.parameter_names.index(name)] *= rng.uniform(0.8, 1.2, k)
    return m, P


def _metrics_from_series(model, r, t_skip):
    """Peak |.| over the grid and trapezoid RMS over [t_skip, t_end] of the monitored signals, from a full run."""
    from sim.montecarlo.signals import monitored_signals

    sel = r.t >= t_skip - 1e-12
    peaks, rms = [], []
    for name, kind, src, _ in monitored_signals(model):
        v = r[src]
        peaks.append(np.abs(v).max())
        rms.append(np.sqrt(np.trapezoid(v[sel] ** 2, r.t[sel]) / (r.t[-1] - t_skip)))
    return np.array(peaks + rms)


def test_batch_equals_one_by_one_runs():
    """DiscreteBatch on one shared input (chunks of 3, two threads) = the metrics of simulate(method="exact")
    runs one by one, to 1e-12 of each metric (measured 7e-15; the batch runs the compiled loop)."""
    m, P = _variants(7)
    batch = DiscreteBatch(m, 3000, 1e-3, t_skip=0.5, chunk=3)
    got = batch.evaluate(np.zeros(4), P, batch.input_sequence(BUMP), n_threads=2)
    ref = np.array([_metrics_from_series(m, simulate(m, m.params(**dict(zip(m.parameter_names, p))), runway=BUMP,
                                                     t_end=3.0, method="exact"), 0.5) for p in P])
    assert got.shape == (7, len(batch.metric_names))
    assert np.abs(got - ref).max(axis=0) / np.abs(ref).max(axis=0) == pytest.approx(0, abs=1e-12)
    one = run(discretise(m, P, 1e-3), np.zeros(4), subgrid_inputs(m, {"y": BUMP}, {}, 3000, 1e-3, 1))[0]
    assert one.shape == (7, 3001, 4)


def test_discrete_mc_metrics_equal_rk4_batch_on_random_runways():
    """Per-sample metrics on class-C runways (4 s, 1 ms, RMS from 1 s) equal the RK4 batch's to its accuracy:
    RK4 at h|λ| <= 0.05 (3 steps per ms here) with the input sampled at h/2 is 2e-7 … 7e-6 of each metric
    from exact (worst: peak body acceleration), the tolerance 1e-4."""
    m, P = _variants(4, seed=2)
    runways = [RandomRunway("C", duration=4.0, seed=i) for i in range(4)]
    s = input_substeps_for(runways[:1], 1e-3, 4.0)
    ex = DiscreteBatch(m, 4000, 1e-3, t_skip=1.0, input_substeps=s)
    rk = BatchSimulator(m, 4000, 1e-3, choose_substeps(m, P, np.zeros(4), 1e-3), t_skip=1.0)
    assert ex.metric_names == rk.metric_names
    a = ex.evaluate_runways(np.zeros(4), P, runways)
    b = rk.evaluate_runways(np.zeros(4), P, runways)
    assert np.abs(a - b).max() / np.abs(b).max() < 1e-4
    assert (np.abs(a - b) / np.abs(b)).max() < 1e-4
    again = DiscreteBatch.from_spec(ex.spec()).evaluate_runways(np.zeros(4), P, runways, n_threads=2)
    assert np.abs(again - a).max() <= 1e-13 * np.abs(a).max()


def test_input_substeps_rule():
    """A bump starting on the grid needs no sub-grid; class C at 55 m/s with dx = 1/80 m has its knots every 5/22 ms
    (s = 22 puts them on the sub-grid, also delayed to the nose gear 9.72 m ahead); a bump starting between points
    is aligned by a finer sub-grid."""
    assert input_substeps_for(Bump(), 1e-3, 5.0) == 1
    rw = RandomRunway("C", duration=5.0)
    assert input_substeps_for(rw, 1e-3, 5.0) == 22
    assert input_substeps_for([rw, rw.delayed(9.72 / 55.0)], 1e-3, 5.0) == 22
    assert input_substeps_for(Bump(start=0.5005), 1e-3, 5.0) == 2


def test_refuses_nonlinear_models_and_bad_arguments():
    for name in ("nonlinear", "active"):
        with pytest.raises(InputError, match="not linear"):
            discretise(name)
        with pytest.raises(InputError, match="not linear"):
            simulate(name, method="exact")
    with pytest.raises(InputError, match="not linear"):
        DiscreteBatch(get_model("nonlinear"), 100, 1e-3)
    for dt in (0.0, -1e-3, float("nan"), "1e-3"):
        with pytest.raises(InputError, match="dt must be > 0"):
            discretise("passive", dt=dt)
    with pytest.raises(InputError, match="input_substeps"):
        discretise("passive", input_substeps=0)
    with pytest.raises(ParameterError, match=r"shape \(k, 6\)"):
        discretise("passive", np.ones((2, 5)))
    with pytest.raises(InputError, match="'rk4', 'cvodes' or 'exact'"):
        simulate("passive", method="euler")


@pytest.mark.parametrize("substeps", [1, 3])
def test_compiled_batch_equals_numpy_block_recursion(substeps):
    """The compiled loop (sim/numerics/exact/kernel.py, 8 samples per lane group; 13 samples: a partial group) gives the
    metrics of the NumPy block recursion on one shared input to 1e-12 of each metric (measured 1.2e-14), on 1 and 2
    threads, with 1 and 3 input points per output interval."""
    m, P = _variants(13, seed=5)
    fast = DiscreteBatch(m, 2000, 1e-3, t_skip=0.3, input_substeps=substeps)
    slow = DiscreteBatch(m, 2000, 1e-3, t_skip=0.3, input_substeps=substeps, compiled=False)
    assert fast.compiled and not slow.compiled
    U = slow.input_sequence(Bump(height=0.10, start=0.2))
    ref = slow.evaluate(np.zeros(4), P, U)
    for th in (1, 2):
        got = fast.evaluate(np.zeros(4), P, U, n_threads=th)
        assert np.abs(got - ref).max(axis=0) / np.abs(ref).max(axis=0) == pytest.approx(0, abs=1e-12)


def test_tyre_pattern_against_brute_force_boundaries():
    """The per-phase sub-intervals of class C at 55 m/s (knots every 5/22 ms) on a 1 ms grid, undelayed and delayed to
    the main gear (t0 = 9.72/55 s), are the merged sorted output and knot times of one period computed directly."""
    from sim.numerics.exact.spline import tyre_pattern

    tau, dt = (1 / 80) / 55.0, 1e-3
    for t0 in (0.0, 9.72 / 55.0):
        pat = tyre_pattern(tau, t0, dt)
        assert (pat.P, pat.K) == (5, 22)
        # knot times t0 + j tau falling in [0, 5 dt], and the output times
        j = np.arange(np.floor(-t0 / tau) - 1, np.ceil((5 * dt - t0) / tau) + 2)
        knots = t0 + j * tau
        cuts = np.unique(np.round(np.concatenate([dt * np.arange(6), knots[(knots > 0) & (knots < 5 * dt)]]), 15))
        got = [0.0]
        for ph, row in enumerate(pat.pieces):
            for _, _, L in row:
                got.append(got[-1] + L * tau)
            assert got[-1] == pytest.approx((ph + 1) * dt, abs=1e-15)
        assert np.abs(np.array(got) - cuts).max() < 1e-15
        # the knot interval and spline parameter of every piece start, from the absolute time
        t = 0.0
        for ph, row in enumerate(pat.pieces):
            for i, u, L in row:
                x = (t - t0) / tau
                assert pat.n0 + i == np.floor(x + 1e-9) and u == pytest.approx(x - np.floor(x + 1e-9), abs=1e-9)
                t += L * tau
    assert tyre_pattern(tau, 0.0, dt * (1 + 1e-3)) is None           # no period <= 64 steps


def test_spline_path_equals_subgrid_path_on_class_c():
    """evaluate_runways on class-C runways (passive, 4 s) takes the per-phase spline path (no input sampling) and gives
    the metrics of the NumPy recursion on the 22-point sub-grid (exact there: knots on the sub-grid) to 1e-9 of each
    metric (measured 5e-11), on 1 and 2 threads; an undelayed runway reads the spline's coefficients without a copy."""
    from sim.numerics.exact.spline import coefficient_stream
    from sim.montecarlo.engines.exact_spline import spline_plan

    m, P = _variants(11, seed=2)
    runways = [RandomRunway("C", duration=4.0, seed=10 + i) for i in range(11)]
    fast = DiscreteBatch(m, 4000, 1e-3, t_skip=1.0)
    plan = spline_plan(fast, [{"y": r} for r in runways])
    assert plan is not None and plan["tyres"][0][2].Q == 9
    shift, length, _ = plan["layout"][0]
    assert coefficient_stream(runways[0], shift, length) is runways[0]._spline._c
    slow = DiscreteBatch(m, 4000, 1e-3, t_skip=1.0, input_substeps=22, compiled=False)
    ref = slow.evaluate_runways(np.zeros(4), P, runways)
    for th in (1, 2):
        got = fast.evaluate_runways(np.zeros(4), P, runways, n_threads=th)
        assert (np.abs(got - ref) / np.abs(ref).max(axis=0)).max() < 1e-9


@pytest.mark.slow
def test_spline_path_on_delayed_runways_matches_cvodes():
    """Pitch model on a class-C realisation reaching the main gear 0.177 s later (gear_runways): the spline path's
    peaks and RMS of every non-station signal are within 1e-8 of each metric's largest value of the same metrics
    from CVODES runs at rtol 1e-10 (measured 2.7e-9, CVODES's own error).  The corrections at the main gear's
    start are needed: without them the error is 1.4e-6."""
    from sim.montecarlo.signals import monitored_signals

    m = get_model("pitch")
    P = np.tile(m.parameter_vector(m.params()), (2, 1))
    P[1, :12] *= np.random.default_rng(0).uniform(0.9, 1.1, 12)      # masses, stiffnesses, dampings (not geometry)
    runways = [gear_runways(m.params(), RandomRunway("C", duration=6.0, seed=3 + i)) for i in range(2)]
    got = DiscreteBatch(m, 3000, 1e-3, t_skip=0.5).evaluate_runways(np.zeros(8), P, runways)
    sig = monitored_signals(m)
    keep = np.array([s[1] != "station" for s in sig] * 2)
    ref = []
    for p, rw in zip(P, runways):
        r = simulate(m, m.params(**dict(zip(m.parameter_names, p))), runway=rw, method="cvodes", rtol=1e-10, atol=1e-14,
                     t_end=3.0)
        sel = r.t >= 0.5 - 1e-12
        vals = [r[s[2]] for s in sig if s[1] != "station"]
        ref.append([np.abs(v).max() for v in vals] + [np.sqrt(np.trapezoid(v[sel] ** 2, r.t[sel]) / 2.5) for v in vals])
    ref = np.array(ref)
    assert (np.abs(got[:, keep] - ref) / np.abs(ref).max(axis=0)).max() < 1e-8


def test_spline_path_on_a_delayed_passive_runway_matches_cvodes():
    """Passive gear on a class-C realisation delayed by 0.2004 s (knots between the output points, the start inside an
    output step): peaks and RMS within 1e-8 of CVODES at rtol 1e-10 (measured 3.1e-9; 2.6e-6 without the corrections at
    the start)."""
    m, P = _variants(1, seed=3)
    rw = RandomRunway("C", duration=3.0, seed=5).delayed(0.2004)
    got = DiscreteBatch(m, 2000, 1e-3, t_skip=0.5).evaluate_runways(np.zeros(4), P, [rw])
    r = simulate(m, m.params(**dict(zip(m.parameter_names, P[0]))), runway=rw, method="cvodes", rtol=1e-10,
                 atol=1e-14, t_end=2.0)
    ref = _metrics_from_series(m, r, 0.5)
    assert (np.abs(got[0] - ref) / np.abs(ref)).max() < 1e-8


def test_runways_without_a_spline_pattern_fall_back_to_the_subgrid_path():
    """A bump is not a spline runway: evaluate_runways falls back to the NumPy sub-grid recursion and gives the compiled
    shared-input metrics of the same bump to 1e-12; a random runway whose knots never repeat on the grid (speed
    55.01 m/s) falls back too."""
    from sim.montecarlo.engines.exact_spline import spline_plan

    m, P = _variants(3, seed=6)
    batch = DiscreteBatch(m, 1500, 1e-3, t_skip=0.2)
    assert spline_plan(batch, [{"y": BUMP}]) is None
    assert spline_plan(batch, [{"y": RandomRunway("C", speed=55.01, duration=2.0)}]) is None
    got = batch.evaluate_runways(np.zeros(4), P, [BUMP] * 3)
    ref = batch.evaluate(np.zeros(4), P, batch.input_sequence(BUMP))
    assert np.abs(got - ref).max(axis=0) / np.abs(ref).max(axis=0) == pytest.approx(0, abs=1e-12)
