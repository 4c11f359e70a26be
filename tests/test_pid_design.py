"""The default optimise_pid() design: damped (ζ floor), settling, better than passive; the objectives
a designer uses (Wk, settling-aware, H2); loop figures; robust gains over conditions.

Every figure is checked against an independent computation: NumPy eigenvalues, a CVODES
re-simulation of the nonlinear closed loop with the report's FFT Wk weighting, the NumPy
Lyapunov / frequency-domain stationary RMS, central differences.
"""

import casadi as ca
import numpy as np
import pytest

from sim import Model, simulate
from sim.core import metrics as M
from sim.active.conditions import ROBUST_DAMPING_FLOOR, Condition, robust_conditions
from sim.active.h2 import closed_loop_matrices, stationary_wk_rms, wk_rms_by_frequency
from sim.active.optimise import optimise_pid
from sim.active.shooting import ShootingProblem
from sim.active.stability import damping_ratios, sector_margin
from sim.active.ziegler_nichols import ziegler_nichols
from sim.core.comfort import weighted
from sim.covariance import ShapingFilter
from sim.errors import InputError
from sim.runway import Bump
from sim.core.traits import feedback_weights

ACTIVE = Model("active")
BASE = ACTIVE.params(**feedback_weights("body_displacement"), require_stable=0)
BUMP = Bump(height=0.10)
XV_MAX = BASE.xv_max


def _run(gains, runway=BUMP, params=BASE):
    return simulate(ACTIVE, params.replace(**gains), runway, t_end=10.0)


def _wk(r):
    """Wk RMS of z1'' over the run, as the report computes it (FFT weighting of the 1 ms output)."""
    return float(np.sqrt(np.mean(weighted(r.t, r.outputs["body_acceleration"]) ** 2)))


PASSIVE = {"Kp": 0.0, "Ki": 0.0, "Kd": 0.0}


@pytest.fixture(scope="module")
def default():
    return optimise_pid()


def test_default_is_damped_settles_and_beats_passive(default):
    assert default.success and default.status == "Solve_Succeeded", default.status
    assert default.objective_name == "wk"
    zeta = damping_ratios(ACTIVE.linearise(BASE.replace(**default.values), outputs=()).A)
    assert zeta.min() >= 0.25 - 1e-6, f"closed-loop damping {np.sort(zeta)} below the 0.25 floor"
    r, p = _run(default.values), _run(PASSIVE)
    ts = M.settling_time(r.t, r.states["z1"], BUMP.start)
    assert ts is not None and ts + BUMP.start < 10.0, f"did not settle within the run (settling time {ts})"
    assert M.peak(r.outputs["body_acceleration"]) < M.peak(p.outputs["body_acceleration"])
    assert _wk(r) < _wk(p), f"Wk RMS {_wk(r):.4g} not below passive {_wk(p):.4g}"
    assert M.peak(r.outputs["stroke"]) <= 0.15
    assert M.peak(r.outputs["spool"]) <= XV_MAX * (1 + 1e-12), "spool beyond its travel"
    # the unsaturated command within its headroom (2 x xv_max), 1 % for the 2 ms nodes vs the 1 ms grid
    assert M.peak(r.outputs["control_raw"]) <= 2 * XV_MAX * 1.01
    # the NLP's objective (RK4 h = 0.5 ms, Wk filter states from rest) vs the report's computation
    assert default.objective == pytest.approx(_wk(r), rel=1e-3)
    # the design figures come from CVODES, the run here from the fixed-step RK4 rule: within one 1 ms sample
    assert default.loop["integrator"] == "cvodes"
    assert default.loop["settling_time_s"] == pytest.approx(ts, abs=1e-3 + 1e-9)


def test_default_grid_is_as_accurate_as_an_eight_times_finer_one(default):
    """The default RK4 grid (1 ms) against 0.125 ms at the optimum: the Wk objective within 3e-5.

    The saturating spool makes the run's error irregular in h (1.0e-5 at 1 ms, 2.1e-5 at 0.5 ms
    measured against 0.125 ms), so halving the step would buy no accuracy.
    """
    assert default.settings["step_s"] == 1e-3 and default.settings["constraint_node_interval_s"] == 2e-3
    names = ("Kp", "Ki", "Kd")
    fine = ShootingProblem(ACTIVE, BASE, names, np.array([default.values[k] for k in names]), BUMP,
                           h=0.125e-3, block=16, objective="wk")
    J_fine, u_fine = (np.array(v).ravel() for v in fine.function(fine.cost(), fine.output("control_raw"))(np.ones(3)))
    assert default.objective == pytest.approx(float(J_fine[0]), rel=3e-5)
    # the command limit (2 x xv_max at the nodes) holds on the fine grid to the same order
    assert np.abs(u_fine).max() <= 2 * XV_MAX * (1 + 3e-5)


def test_shooting_graph_equals_a_plain_rk4_loop_on_the_sampled_runway():
    """The NLP's graph (inputs sampled at the stage times, block steps per node) against RK4 written out.

    A second implementation: classical RK4 in NumPy over the generated dynamics, the bump evaluated
    at each stage time t, t + h/2, t + h; states and the carried outputs at every node to 1e-12.
    """
    gains = {"Kp": 0.015, "Ki": 0.05, "Kd": 0.01}
    names = ("Kp", "Ki", "Kd")
    bump = Bump(height=0.10, start=0.02)
    prob = ShootingProblem(ACTIVE, BASE, names, np.array([gains[k] for k in names]), bump, t_end=0.4, h=1e-3,
                           block=2, objective="ise", outputs=["stroke"])
    X, Y = (np.array(v) for v in prob.function(prob.X, prob.Y)(np.ones(3)))
    mod, p = ACTIVE.module, np.array(BASE.replace(**gains).vector([n for n, _, _ in ACTIVE.module.PARAMETERS]))
    f = mod.build_dynamics()
    inputs, outputs = [n for n, _, _ in mod.INPUTS], [n for n, _, _ in mod.OUTPUTS]
    k_acc, k_stroke = 1 + outputs.index("body_acceleration"), 1 + outputs.index("stroke")

    def rhs(t, x):
        """(d/dt of [states, ∫ z1''² dt], stroke) at time t."""
        y, yd = bump.sample([t])
        u = np.zeros(len(inputs))
        u[inputs.index("y")], u[inputs.index("y_dot")] = y[0], yd[0]
        out = f(t, x[:-1], u, p)
        return np.r_[np.array(out[0]).ravel(), float(out[k_acc]) ** 2], float(out[k_stroke])

    h, x, t = 1e-3, np.zeros(X.shape[0]), 0.0
    for k in range(prob.n_nodes):
        np.testing.assert_allclose(X[:, k], x, rtol=0, atol=1e-12 * max(1.0, np.abs(X).max()))
        assert Y[0, k] == pytest.approx(rhs(t, x)[1], abs=1e-15)
        for _ in range(2):
            k1 = rhs(t, x)[0]
            k2 = rhs(t + h / 2, x + h / 2 * k1)[0]
            k3 = rhs(t + h / 2, x + h / 2 * k2)[0]
            k4 = rhs(t + h, x + h * k3)[0]
            x, t = x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4), t + h
    np.testing.assert_allclose(X[:, -1], x, rtol=0, atol=1e-12 * max(1.0, np.abs(X).max()))
    assert np.ptp(X[0]) > 1e-3  # the bump moved the body


def test_default_reports_loop_figures_consistently(default):
    loop = default.loop["loop"]
    (lp,) = loop["loops"]
    assert lp["gain_margin"] > 1 and 0 < lp["phase_margin_deg"] < 180 and lp["sensitivity_peak"] >= 1
    assert loop["poles"]["min_damping"] == pytest.approx(default.constraints["min_damping_ratio"], abs=1e-12)
    r = _run(default.values)
    q = r.outputs["jack_flow"]
    # CVODES (rtol 1e-8) against the RK4 rule (h·|λ| ≤ 0.05): the same figures to 1e-5
    assert default.loop["supply_energy_J"] == pytest.approx(np.trapezoid(BASE.Ps * np.clip(q, 0, None), r.t), rel=1e-5)
    assert default.loop["peak_flow_m3_s"] == pytest.approx(np.abs(q).max(), rel=1e-5)


def test_design_figures_fall_back_to_the_rk4_rule_where_cvodes_cannot_finish():
    """The ZN loop chatters on the spool's stops: CVODES gives up (too much work), the RK4 rule runs."""
    from sim.active.figures import design_figures

    zn = ziegler_nichols(confirm=False)
    gains = {"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd}
    fig = design_figures(ACTIVE, BASE.replace(**gains), BUMP)
    assert fig["integrator"] == "rk4"
    r = _run(gains)
    q = r.outputs["jack_flow"]
    assert fig["supply_energy_J"] == pytest.approx(np.trapezoid(BASE.Ps * np.clip(q, 0, None), r.t), rel=1e-12)
    assert fig["peak_stroke_m"] == pytest.approx(M.peak(r.outputs["stroke"]), rel=1e-12)


@pytest.mark.slow
@pytest.mark.parametrize("objective", ["wk", "settling"])
def test_new_objectives_have_exact_gradients(objective):
    zn = ziegler_nichols(confirm=False)
    scale = np.array([zn.kp, zn.ki, zn.kd])
    prob = ShootingProblem(ACTIVE, BASE, ("Kp", "Ki", "Kd"), scale, BUMP, objective=objective)
    J = prob.cost()
    fg = prob.function(J, ca.gradient(J, prob.theta))
    for th in ([0.5, 0.5, 0.5], [0.3, 0.6, 1.0]):  # command inside the spool travel: a smooth point
        th = np.array(th)
        g = np.array(fg(th)[1]).ravel()
        for i in range(3):
            e = np.zeros(3)
            e[i] = 1e-4 * th[i]
            fd = (float(fg(th + e)[0]) - float(fg(th - e)[0])) / (2 * e[i])
            assert g[i] == pytest.approx(fd, rel=1e-5), f"{objective} dJ/dθ{i} at {th}: AD {g[i]} vs FD {fd}"


def test_settling_objective_is_its_integral():
    zn = ziegler_nichols(confirm=False)
    prob = ShootingProblem(ACTIVE, BASE, ("Kp", "Ki", "Kd"), np.array([zn.kp, zn.ki, zn.kd]), BUMP,
                           objective="settling")
    J = float(prob.function(prob.cost())(np.ones(3)))
    r = _run({"Kp": zn.kp, "Ki": zn.ki, "Kd": zn.kd})
    assert J == pytest.approx(np.trapezoid(r.t * r.states["z1"] ** 2, r.t), rel=1e-4)


def test_sector_margin_is_positive_inside_and_fails_outside():
    """A pair moved across the ζ = 0.25 sector edge: the constraint is ≥ 0 inside, < 0 or NaN outside."""
    s = ca.MX.sym("s")

    def pair(zeta, wn=2.0):
        return np.array([[0.0, 1.0], [-wn ** 2, -2 * zeta * wn]])

    A = (1 - s) * ca.DM(pair(0.4)) + s * ca.DM(pair(0.1))  # ζ(s) passes 0.25 at some s*
    names = {}
    c = sector_margin(A, 0.25, pair(0.4), 0.25, lambda n, v: names.setdefault(n, ca.DM(v)))
    f = ca.Function("c", [s], [c])
    for si in np.linspace(0.0, 1.0, 41):
        zeta = damping_ratios((1 - si) * pair(0.4) + si * pair(0.1)).min()
        try:
            v = float(f(si))
        except RuntimeError:  # a singular or indefinite Lyapunov form: IPOPT cuts its step there
            v = float("nan")
        if zeta > 0.3:  # well inside (near the edge the trace bound makes the form conservative)
            assert np.isfinite(v) and v >= 0, (si, zeta, v)
        elif zeta < 0.25 - 1e-3:
            assert not (v >= 0), f"outside the sector (ζ = {zeta:.3f}) the constraint must fail, got {v}"


@pytest.mark.slow
def test_h2_optimum_equals_the_numpy_stationary_rms(default):
    r = optimise_pid(objective="h2")
    assert r.success
    shaping = ShapingFilter(BUMP.speed, "C")
    A, B, c, _ = (np.array(v) for v in closed_loop_matrices(ACTIVE, BASE, [r.kp, r.ki, r.kd]))
    assert r.objective == pytest.approx(stationary_wk_rms(A, B, c, shaping=shaping), rel=1e-8)
    A0, B0, c0, _ = (np.array(v) for v in closed_loop_matrices(ACTIVE, BASE, [0.0, 0.0, 0.0]))
    passive = wk_rms_by_frequency(A0, B0, c0, shaping=shaping)
    assert r.objective_passive == pytest.approx(passive, rel=1e-12)
    # the default design meets the same constraints, so the H2 optimum is at least as good on its objective
    Ad, Bd, cd, _ = (np.array(v) for v in closed_loop_matrices(ACTIVE, BASE, [default.kp, default.ki, default.kd]))
    assert r.objective <= stationary_wk_rms(Ad, Bd, cd, shaping=shaping) * (1 + 1e-6)
    assert r.objective < r.objective_reference["start"], "and better than the ZN start"
    zeta = damping_ratios(ACTIVE.linearise(BASE.replace(**r.values), outputs=()).A)
    assert zeta.min() >= 0.25 - 1e-6


def test_passive_stationary_rms_equals_the_passive_model():
    """The zero-gain loop by the frequency-domain integral vs the passive model's Lyapunov solution."""
    shaping = ShapingFilter(55.0, "C")
    A0, B0, c0, _ = (np.array(v) for v in closed_loop_matrices(ACTIVE, BASE, [0.0, 0.0, 0.0]))
    lin = Model("passive").linearise(outputs=["body_acceleration"])
    assert wk_rms_by_frequency(A0, B0, c0, shaping=shaping) == pytest.approx(stationary_wk_rms(lin, shaping=shaping),
                                                                             rel=1e-9)


def _condition_ratio(c: Condition, gains) -> float:
    """A condition's Wk figure relative to the passive gear, recomputed without the NLP."""
    params = c.apply(BASE)
    if c.stationary:
        shaping = ShapingFilter(c.speed, c.roughness)
        A, B, cr, _ = (np.array(v) for v in closed_loop_matrices(ACTIVE, params, [gains[k] for k in ("Kp", "Ki", "Kd")]))
        A0, B0, c0, _ = (np.array(v) for v in closed_loop_matrices(ACTIVE, params, [0.0, 0.0, 0.0]))
        return stationary_wk_rms(A, B, cr, shaping=shaping) / wk_rms_by_frequency(A0, B0, c0, shaping=shaping)
    return _wk(_run(gains, c.runway, params)) / _wk(_run(PASSIVE, c.runway, params))


@pytest.mark.slow  # compiles a 7-condition NLP (~100 s cold), then ~40 s
def test_robust_gains_beat_the_nominal_optimum_in_the_worst_condition(default):
    rob = optimise_pid(conditions="default", damping_floor=ROBUST_DAMPING_FLOOR)
    assert rob.success
    # the nominal-only optimum with the same floor is the default design (its floor is not active)
    assert default.constraints["min_damping_ratio"] > 0.25 > ROBUST_DAMPING_FLOOR
    conds = robust_conditions(BUMP)
    assert set(rob.conditions) == {c.name for c in conds}
    robust = {c.name: _condition_ratio(c, rob.values) for c in conds}
    nominal = {c.name: _condition_ratio(c, default.values) for c in conds}
    for c in conds:
        assert rob.conditions[c.name]["objective"] / rob.conditions[c.name]["objective_passive"] == \
            pytest.approx(robust[c.name], rel=2e-3), c.name
        A = ACTIVE.linearise(c.apply(BASE).replace(**rob.values), outputs=()).A
        assert damping_ratios(A).min() >= ROBUST_DAMPING_FLOOR - 1e-6, c.name
    assert max(robust.values()) < max(nominal.values()), (robust, nominal)
    assert rob.objective == pytest.approx(max(v["objective"] / v["objective_passive"] for v in rob.conditions.values()),
                                          rel=1e-6)


@pytest.mark.parametrize("kwargs, match", [
    (dict(damping_floor=1.2), "damping_floor must satisfy 0 <= damping_floor < 1"),
    (dict(command_headroom=0.5), "command_headroom must be >= 1"),
    (dict(robust="best"), "robust must be one of worst, mean"),
    (dict(conditions=[]), "conditions must be a non-empty sequence"),
    (dict(conditions="all"), "conditions must be a sequence of Condition or 'default'"),
    (dict(objective="peak", conditions="default"), "objective='peak' is for one condition"),
    (dict(objective="damping", damping_floor=None), "needs a damping_floor"),
    (dict(settle_window=20.0), "settle_window must be > 0 s and < t_end"),
])
def test_nonsense_settings_are_refused_before_work(kwargs, match):
    with pytest.raises(InputError, match=match):
        optimise_pid(**kwargs)


def test_condition_validation():
    with pytest.raises(InputError, match="needs either a runway"):
        Condition("x")
    with pytest.raises(InputError, match="needs a speed > 0"):
        Condition("x", roughness="C")
    with pytest.raises(InputError, match="factor of m1 must be > 0"):
        Condition("x", BUMP, factors={"m1": -1.0})
    with pytest.raises(InputError, match="varies a bump's speed and height"):
        robust_conditions(BUMP.delayed(0.1))
