"""The H2 / LQ bound of the servo jack (sim.active.bound, sim.active.bound.lqg, sim.active.bound.stationary).

References, each independent of the module's own assembly and solvers:

* the augmented system rebuilt here from the model's linearisation, the runway shaping filter and
  the Wk realisation, its covariance by ``scipy.linalg.solve_continuous_lyapunov`` (not the
  module's balanced solve), the Riccati residual evaluated on it;
* weak duality: static state-feedback loops closed here on the rebuilt system (random gains near
  the LQR's, and the command-weighted LQR of the bound's previous formulation) have a Wk RMS no
  lower than the bound at their own σ(xv), and no lower than the exact dual floor;
* the LQG loop closed here from the reported controller (A_c, B_c, C_c, D_c) and the rebuilt
  plant, its Wk and command RMS by the frequency-domain integral of |H|² over the white-noise
  spectra; the same controller closing the model's own linearisation by output name;
* the gear's own PID and static-gain loops: the frequency-domain Wk RMS (which needs no Lyapunov
  solve, so no removal of zero modes), and reductions written out here (xi = −z1 for an
  integrated body velocity; the unread integral of Ki = 0 dropped);
* the passive gear's stationary Wk RMS from the passive model (its own Lyapunov solution) and the
  report's figure 0.6724 m/s².

Operating point: the default servo-jack gear, ISO 8608 class C at 55 m/s, 3 σ(xv) = x_v,max.
"""

from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.linalg import solve_continuous_lyapunov
from scipy.optimize import brentq

from sim.active.bound import lqg
from sim.active.bound import COMMAND_WEIGHT, JACK_WEIGHT, BoundOptions, h2_bound, wk_rms_floor
from sim.active.h2 import stationary_wk_rms, wk_rms_by_frequency
from sim.active.bound.lqg import loop_figures_stationary
from sim.active.bound.stationary import stationary_figures
from sim.cli import main
from sim.core.comfort import wk_state_space
from sim.core.model import Model
from sim.core.traits import feedback_weights
from sim.covariance import ShapingFilter
from sim.errors import InputError, UnstableError

SPEED = 55.0  # m/s, ground speed
ROUGHNESS = "C"  # ISO 8608 class
#: the report's passive stationary Wk RMS at class C, 55 m/s [m/s²] (docs/guide/active.md)
REPORT_PASSIVE = 0.6724
#: controller parameters of the servo gear (gains, static gains, selection weights), zeroed for the plant
CONTROLLER = ("Kp", "Ki", "Kd", "Ks_ba", "Ks_bv", "Ks_bd", "Ks_st", "Ks_sv", "Ks_jd",
              "w_ba", "w_bd", "w_bv", "w_st", "w_sv", "w_jd")


@pytest.fixture(scope="module")
def model():
    return Model("active")


@pytest.fixture(scope="module")
def bound(model):
    return h2_bound(model, ROUGHNESS, SPEED)


def _rebuild(model, names, sensors=()):
    """A, b, G, c_wk, Cs of [plant, runway filter, Wk filter] in the order ``names``, from the linearisation."""
    zero = {k: 0.0 for k in CONTROLLER if k in model.parameter_names}
    outs = ["body_acceleration", *sensors]
    l0 = model.linearise(model.params(**zero, require_stable=0.0), outputs=outs)
    l1 = model.linearise(model.params(**{**zero, "Kp": 1.0}, require_stable=0.0), outputs=outs)
    plant = [s for s in l0.state_names if s not in ("xi", "ef")]
    ix = [l0.state_names.index(s) for s in plant]
    iy, iyd, ir = (l0.input_names.index(s) for s in ("y", "y_dot", "r"))
    Af, Bf, Cu, _ = ShapingFilter(SPEED, ROUGHNESS).state_space()
    Aw, Bw, Cw, _ = wk_state_space()
    own = [*plant, "eta_y", "eta_y_dot", *(f"wk_{i}" for i in range(1, 9))]
    assert list(names) == own
    n, z = len(plant), np.zeros
    A = z((n + 10, n + 10))
    A[:n, :n] = l0.A[np.ix_(ix, ix)]
    A[:n, n:n + 2] = l0.B[np.ix_(ix, [iy, iyd])] @ Cu
    A[n:n + 2, n:n + 2] = Af
    A[n + 2:, :n] = Bw @ l0.C[:1, ix]
    A[n + 2:, n + 2:] = Aw
    b = z((n + 10, 1))
    b[:n, 0] = l1.B[ix, ir]
    G = z((n + 10, 1))
    G[n:n + 2] = Bf
    c_wk = np.hstack([z((1, n + 2)), Cw])
    assert not np.any(l0.D[:, [iy, iyd]]) and not np.any(l1.D[:, ir])   # no feedthrough to the outputs
    Cs = np.hstack([l0.C[1:][:, ix], z((len(sensors), 10))])
    return A, b, G, c_wk, Cs


def _cost_weights(bound, names, c_wk):
    """Q of E[aw² + q_d d² + λ xv²] on the rebuilt system (R = ρ_u)."""
    Q = c_wk.T @ c_wk
    Q[names.index("d"), names.index("d")] += bound.jack_weight
    Q[names.index("xv"), names.index("xv")] += bound.spool_weight
    return Q


def _figures(A, b, G, c_wk, K, names):
    """(Wk RMS, σ(xv), σ(u), σ(d)) of u = −K X on the rebuilt system, by SciPy's Lyapunov solve."""
    P = solve_continuous_lyapunov(A - b @ K, -G @ G.T)
    xv, d = names.index("xv"), names.index("d")
    return (math.sqrt((c_wk @ P @ c_wk.T)[0, 0]), math.sqrt(P[xv, xv]), math.sqrt((K @ P @ K.T)[0, 0]),
            math.sqrt(P[d, d]))


def test_riccati_residual_is_at_rounding_level(model, bound):
    names = bound.gain.state_names
    A, b, _, c_wk, _ = _rebuild(model, names)
    X, rho_u = bound.gain.riccati, bound.command_weight
    terms = (A.T @ X, X @ A, X @ b @ b.T @ X / rho_u, _cost_weights(bound, names, c_wk))
    residual = terms[0] + terms[1] - terms[2] + terms[3]
    assert np.linalg.norm(residual) / sum(np.linalg.norm(t) for t in terms) < 1e-10
    assert np.allclose(bound.gain.K, (b.T @ X / rho_u).ravel(), rtol=1e-12, atol=0.0)
    assert np.max(np.linalg.eigvals(A - b @ bound.gain.K[None, :]).real) < 0


def test_lqr_figures_and_its_dual_equal_an_independent_lyapunov_solve(model, bound):
    names = bound.gain.state_names
    A, b, G, c_wk, _ = _rebuild(model, names)
    wk, s_xv, s_u, s_d = _figures(A, b, G, c_wk, bound.gain.K[None, :], names)
    assert wk == pytest.approx(bound.lqr_wk_rms, rel=1e-8)
    assert s_xv == pytest.approx(bound.rms_spool_m, rel=1e-8)
    assert s_u == pytest.approx(bound.rms_command_m, rel=1e-8)
    assert s_d == pytest.approx(bound.lqr_jack_rms_m, rel=1e-8)
    # the optimal cost Gᵀ X G (Riccati) is the loop's own E[aw² + q_d d² + λ xv² + ρ_u u²] (Lyapunov)
    cost = wk ** 2 + bound.jack_weight * s_d ** 2 + bound.spool_weight * s_xv ** 2 + bound.command_weight * s_u ** 2
    assert cost == pytest.approx(float((G.T @ bound.gain.riccati @ G)[0, 0]), rel=1e-8)
    assert cost == pytest.approx(bound.lqr_cost, rel=1e-8)
    assert bound.lqr_at(bound.rms_spool_m).floor(s_u, s_d) == pytest.approx(bound.lqr_wk_rms, rel=1e-8)


def test_frontier_is_monotone_and_the_budget_is_met(bound):
    s, w = np.array(bound.frontier).T
    assert len(s) >= 8
    assert np.all(np.diff(s) > 0) and np.all(np.diff(w) < 0)      # more spool travel, less Wk RMS
    assert w[-1] < bound.lqr_wk_rms < w[0] < bound.passive_wk_rms
    assert bound.rms_spool_m == pytest.approx(bound.xv_max_m / 3, rel=1e-12)
    assert bound.lqr_spool_rms_m == pytest.approx(bound.xv_max_m / 3, rel=1e-6)
    assert bound.lqg_spool_rms_m == pytest.approx(bound.xv_max_m / 3, rel=1e-6)
    assert any(p == (bound.lqr_spool_rms_m, bound.lqr_wk_rms) for p in bound.frontier)


def test_the_bound_at_any_spool_rms_is_solved_there(bound):
    assert bound.at(bound.rms_spool_m) == pytest.approx(bound.lqr_wk_rms, rel=1e-9)
    for s, w in bound.frontier[1::4]:                               # the frontier's own points, re-solved
        assert bound.at(s) == pytest.approx(w, rel=1e-8)
        assert wk_rms_floor(bound, s) == bound.at(s)
    assert bound.at(4e-4) > bound.at(5e-4) > bound.lqr_wk_rms
    loose = bound.lqr_at(1.0)                                      # 1 m: beyond any spool RMS, the budget is slack
    assert loose.spool_weight == 0.0 and loose.rms_spool_m < 1.0
    for bad in (0.0, -1e-4, math.nan, "x"):
        with pytest.raises(InputError, match="rms_spool"):
            bound.at(bad)


@pytest.mark.parametrize("name, weight", [("jack_weight", JACK_WEIGHT), ("command_weight", COMMAND_WEIGHT)])
def test_halving_a_regularisation_moves_the_bound_less_than_half_a_percent(model, bound, name, weight):
    half = h2_bound(model, ROUGHNESS, SPEED, sensors="body_acceleration", options=BoundOptions(**{name: weight / 2}))
    assert getattr(half, name) == getattr(bound, name) / 2
    assert abs(half.lqr_wk_rms / bound.lqr_wk_rms - 1) < 5e-3
    assert half.lqr_wk_rms <= bound.lqr_wk_rms                      # a lighter weight can only help


def test_no_static_state_feedback_beats_the_bound_at_its_own_spool_rms(model, bound):
    """Weak duality on 20 random stabilising gains near the LQR's and on the previous version's LQR.

    The previous formulation (cost E[aw² + q_d d² + ρ u²], ρ for the budget) reported its LQR's
    0.5370 m/s² as the bound at the budget; the LQR of this one (the first gain) reaches 0.5353 at the
    same σ(xv), so with the old bound this test failed.
    """
    names = bound.gain.state_names
    A, b, G, c_wk, _ = _rebuild(model, names)
    K0 = bound.gain.K[None, :]
    rng = np.random.default_rng(8608)
    gains = [K0]
    while len(gains) < 21:
        K = K0 * rng.uniform(0.7, 1.4) * (1.0 + 0.15 * rng.standard_normal(K0.shape))   # scaled, perturbed
        if np.max(np.linalg.eigvals(A - b @ K).real) < 0:
            gains.append(K)
    def old_lqr(log_rho):                                           # no spool weight, the command weighted by ρ
        return lqg.lqr(bound.system, 0.0, math.exp(log_rho), bound.jack_weight)[0]

    log_rho = brentq(lambda r: _figures(A, b, G, c_wk, old_lqr(r), names)[1] / bound.rms_spool_m - 1,
                     math.log(1e4), math.log(1e7), xtol=1e-10)     # the budget's ρ: 1.28 × 10⁵ 1/s⁴
    gains.append(old_lqr(log_rho))
    margins = []
    for K in gains:
        wk, s_xv, s_u, s_d = _figures(A, b, G, c_wk, K, names)
        point = bound.lqr_at(s_xv)
        assert wk >= point.wk_rms * (1 - 1e-9)
        assert wk >= point.floor(s_u, s_d) * (1 - 1e-9)            # weak duality, exact at any weights
        margins.append(wk / point.wk_rms - 1)
    assert abs(margins[0]) < 1e-9                                   # the LQR itself is on the bound
    assert margins[-1] > 2e-3                                       # the old LQR: 0.3 % above it at the budget
    print("margins over the bound:", ", ".join(f"{m:.2e}" for m in margins))


def _lqg_loop_by_frequency(A, b, G, c_wk, Cs, ctrl, V):
    """Wk and command RMS of plant + controller: ∫ (|H_w|² + Σ V_i |H_vi|²) dω / 2π over −∞ < ω < ∞, Simpson in ln ω."""
    N, nc = A.shape[0], ctrl.A.shape[0]
    assert not np.any(ctrl.D)
    Acl = np.block([[A, b @ ctrl.C], [ctrl.B @ Cs, ctrl.A]])
    Bcl = np.block([[G, np.zeros((N, Cs.shape[0]))], [np.zeros((nc, 1)), ctrl.B]])
    Ccl = np.vstack([np.hstack([c_wk, np.zeros((1, nc))]), np.hstack([np.zeros((1, N)), ctrl.C])])
    w = np.geomspace(1e-3, 1e8, 11001)                             # rad/s; Wk ~ ω² below 2.5 rad/s
    weights = np.concatenate([[1.0], np.diag(V)])
    H = np.stack([Ccl @ np.linalg.solve(1j * wi * np.eye(N + nc) - Acl, Bcl) for wi in w])
    g = (np.abs(H) ** 2 @ weights) * w[:, None] / math.pi          # both signs of ω
    u = np.log(w)
    simpson = (u[1] - u[0]) / 3 * (g[0] + g[-1] + 4 * g[1:-1:2].sum(axis=0) + 2 * g[2:-1:2].sum(axis=0))
    tail = (np.abs(Ccl @ Bcl) ** 2 @ weights) / (math.pi * w[-1])  # H ≈ C B / jω beyond the fastest pole (7.6e4)
    return np.sqrt(simpson + tail)


def test_lqg_is_no_better_than_lqr_and_its_loop_is_what_it_reports(model, bound):
    assert bound.lqg_wk_rms >= bound.lqr_wk_rms * (1 - 1e-12)
    assert bound.controller.sensors == bound.sensors == ("body_acceleration", "body_velocity", "body_displacement",
                                                         "stroke", "stroke_velocity", "jack_displacement")
    outputs = [e["output"] for e in model.module.EXTRA["sensors"]]
    assert list(bound.controller.outputs) == outputs
    A, b, G, c_wk, Cs = _rebuild(model, bound.gain.state_names, outputs)
    V = np.diag([bound.noise_densities[s] ** 2 / 2 for s in bound.sensors])    # intensity of a one-sided ASD
    wk, s_u = _lqg_loop_by_frequency(A, b, G, c_wk, Cs, bound.controller, V)
    assert wk == pytest.approx(bound.lqg_wk_rms, rel=1e-5)
    assert s_u == pytest.approx(bound.lqg_rms_command_m, rel=1e-5)


def test_the_lqg_controller_closes_the_models_own_loop_by_output_name(model, bound):
    """The controller on the model's linearisation (u = r at Kp = 1), noise-free sensors, vs the rebuilt loop."""
    ctrl = bound.controller
    ss = ctrl.to_control()
    assert list(ss.input_labels) == list(ctrl.outputs) and list(ss.output_labels) == ["spool_command"]
    lin = model.linearise(lqg.plant_parameters(model, model.params(), 1.0),
                          outputs=["body_acceleration", "spool", "control_raw", *ctrl.outputs])
    iy, ir = [lin.input_names.index(s) for s in ("y", "y_dot")], lin.input_names.index("r")
    Cm, Dm = lin.C[3:], lin.D[3:, iy]
    assert not np.any(lin.D[3:, ir])                              # the sensors do not see the command: no algebraic loop
    Acl = np.block([[lin.A, lin.B[:, ir:ir + 1] @ ctrl.C], [ctrl.B @ Cm, ctrl.A]])
    Bcl = np.vstack([lin.B[:, iy], ctrl.B @ Dm])
    Ccl = np.hstack([lin.C[:3], lin.D[:3, ir:ir + 1] @ ctrl.C])
    wk, rms = stationary_figures(Acl, Bcl, Ccl, shaping=ShapingFilter(SPEED, ROUGHNESS))
    A, b, G, c_wk, Cs = _rebuild(model, bound.gain.state_names, list(ctrl.outputs))
    ref_wk, ref_u = _lqg_loop_by_frequency(A, b, G, c_wk, Cs, ctrl, np.zeros((len(ctrl.outputs),) * 2))
    assert wk == pytest.approx(ref_wk, rel=1e-5) and rms[2] == pytest.approx(ref_u, rel=1e-5)
    assert bound.at(rms[1]) < wk < bound.lqg_wk_rms                 # no sensor noise: above the bound, below the LQG


def test_lqg_tends_to_lqr_as_the_sensor_noise_vanishes(model, bound):
    quiet = h2_bound(model, ROUGHNESS, SPEED, options=BoundOptions(noise_scale=1e-4))
    assert quiet.lqr_wk_rms == pytest.approx(bound.lqr_wk_rms, rel=1e-12)   # the LQR does not see the sensors
    assert bound.lqr_wk_rms <= quiet.lqg_wk_rms <= bound.lqg_wk_rms
    assert quiet.lqg_wk_rms / quiet.lqr_wk_rms - 1 < 1e-2
    assert quiet.lqg_wk_rms / quiet.lqr_wk_rms - 1 < 0.1 * (bound.lqg_wk_rms / bound.lqr_wk_rms - 1)


def test_passive_equals_the_passive_model_and_the_report(bound):
    passive = Model("passive")
    lin = passive.linearise(outputs=["body_acceleration"])
    reference = stationary_wk_rms(lin, shaping=ShapingFilter(SPEED, ROUGHNESS))
    assert bound.passive_wk_rms == pytest.approx(reference, rel=1e-6)
    assert bound.passive_wk_rms == pytest.approx(REPORT_PASSIVE, rel=1e-3)
    assert bound.improvement_over_passive == pytest.approx(1 - bound.lqr_wk_rms / bound.passive_wk_rms, rel=1e-12)


def _model_loop(model, params):
    lin = model.linearise(params, outputs=["body_acceleration", "spool", "control_raw"])
    return lin.A, lin.B[:, [lin.input_names.index("y"), lin.input_names.index("y_dot")]], lin.C, lin.state_names


def _augmented_figures(A, B, C):
    """(Wk RMS of row 0, RMS of rows 1, 2) of a Hurwitz loop with the runway and Wk filters, by SciPy's Lyapunov."""
    Af, Bf, Cu, Du = ShapingFilter(SPEED, ROUGHNESS).state_space()
    Aw, Bw, Cw, _ = wk_state_space()
    n, z = A.shape[0], np.zeros
    Aa = np.block([[A, B @ Cu, z((n, 8))], [z((2, n)), Af, z((2, 8))], [Bw @ C[:1], z((8, 2)), Aw]])
    Ga = np.vstack([B @ Du, Bf, z((8, 1))])
    P = solve_continuous_lyapunov(Aa, -Ga @ Ga.T)
    rows = np.vstack([np.hstack([z((1, n + 2)), Cw]), np.hstack([C[1:], z((2, 10))])])
    return tuple(math.sqrt(r @ P @ r) for r in rows)


def _drop_integral(A, B, C, names):         # Ki = 0: xi is read by nothing and feeds nothing
    keep = [i for i, s in enumerate(names) if s != "xi"]
    return A[np.ix_(keep, keep)], B[keep], C[:, keep]


def _integral_is_minus_z1(A, B, C, names):  # xi' = −z1': xi + z1 is invariant, zero in the stationary state
    i, z1 = names.index("xi"), names.index("z1")
    A, C = A.copy(), C.copy()
    A[:, z1] -= A[:, i]
    C[:, z1] -= C[:, i]
    return _drop_integral(A, B, C, names)


PID_LOOPS = [  # (feedback, gains, the reference's reduction)
    ("body_displacement", {"Kp": 0.011, "Ki": 0.013}, None),
    ("body_displacement", {"Kp": 0.011, "Kd": 0.001}, _drop_integral),
    ("body_velocity", {"Kp": 0.003, "Ki": 0.01}, _integral_is_minus_z1),
]


@pytest.mark.parametrize("feedback, gains, reduce", PID_LOOPS)
def test_loop_figures_of_the_gears_own_pid_and_the_bound_below_them(model, bound, feedback, gains, reduce):
    p = model.params(**feedback_weights(feedback), **gains)
    wk, s_xv, s_u = loop_figures_stationary(model, p, ROUGHNESS, SPEED)
    A, B, C, names = _model_loop(model, p)
    ref = _augmented_figures(*(reduce(A, B, C, names) if reduce else (A, B, C)))
    assert (wk, s_xv, s_u) == pytest.approx(ref, rel=1e-8)
    assert wk == pytest.approx(wk_rms_by_frequency(A, B, C[:1], shaping=ShapingFilter(SPEED, ROUGHNESS)), rel=1e-8)
    assert loop_figures_stationary(model, {**feedback_weights(feedback), **gains}, ROUGHNESS, SPEED) == (wk, s_xv, s_u)
    assert wk > bound.at(s_xv)                                      # the PID is above the bound at its σ(xv)


def test_loop_figures_of_static_gains_equal_the_rebuilt_state_feedback(model, bound):
    static = {"Ks_bd": 0.005, "Ks_bv": 0.001, "Ks_sv": 0.001, "Ks_ba": 1e-4}   # m per sensor unit
    wk, s_xv, s_u = loop_figures_stationary(model, static, ROUGHNESS, SPEED)
    signals = ["body_displacement", "body_velocity", "stroke_velocity", "body_acceleration"]
    A, b, G, c_wk, Cs = _rebuild(model, bound.gain.state_names, signals)
    K = np.array([[static[k] for k in ("Ks_bd", "Ks_bv", "Ks_sv", "Ks_ba")]]) @ Cs     # u = −Σ Ks y_s
    ref = _figures(A, b, G, c_wk, K, bound.gain.state_names)
    assert (wk, s_xv, s_u) == pytest.approx(ref[:3], rel=1e-8)
    assert wk > bound.at(s_xv)
    zero = loop_figures_stationary(model)                          # zero gains: the passive gear, the jack held
    assert zero[0] == pytest.approx(bound.passive_wk_rms, rel=1e-8) and zero[1] < 1e-6 * bound.xv_max_m
    assert zero[2] == 0.0


def test_loop_figures_refuse_an_unstable_loop_and_bad_inputs(model):
    with pytest.raises(UnstableError, match="Re < 0"):
        loop_figures_stationary(model, {**feedback_weights("body_displacement"), "Kp": -0.05, "require_stable": 0.0})
    with pytest.raises(InputError, match="servo-hydraulic jack"):
        loop_figures_stationary(Model("passive"))
    with pytest.raises(InputError, match="takes a sim.Model"):
        loop_figures_stationary("active")
    with pytest.raises(InputError, match="speed"):
        loop_figures_stationary(model, speed=0.0)


def test_cli_json_holds_every_key(capsys, bound):
    assert main(["bound", "--json"]) == 0
    out = json.loads(capsys.readouterr().out)
    assert set(bound.as_dict()) <= set(out)
    for key in ("passive_wk_rms", "lqr_wk_rms", "lqg_wk_rms", "rms_spool_m", "improvement_over_passive", "frontier",
                "rms_command_m", "lqg_rms_command_m", "spool_weight", "command_weight", "jack_weight", "lqr_cost",
                "settings", "units", "gain", "controller"):
        assert key in out
    assert {"roughness", "speed", "sensors", "noise_densities", "jack_weight", "command_weight"} <= set(out["settings"])
    assert {"A", "B", "C", "D", "model_outputs"} <= set(out["controller"])
    assert out["lqr_wk_rms"] == pytest.approx(bound.lqr_wk_rms, rel=1e-12)
    assert len(out["frontier"]) == len(bound.frontier) and json.loads(bound.to_json()) == out


@pytest.mark.parametrize("kwargs, match", [
    ({"roughness": "Z"}, "roughness"), ({"speed": 0.0}, "speed"), ({"speed": -5.0}, "speed"),
    ({"rms_spool": 0.0}, "rms_spool"), ({"rms_spool": 0.002}, "travel"), ({"rms_spool": "x"}, "rms_spool"),
    ({"sensors": "stroke,gyro"}, "known: body_acceleration"), ({"sensors": []}, "sensors"),
    ({"sensors": "stroke,stroke"}, "distinct"), ({"sensors": "jack_displacement"}, "no information"),
    ({"model": "passive"}, "servo-hydraulic jack"), ({"model": "active_force_pid"}, "active_servo_pid"),
    ({"options": {"jack_weight": 1.0}}, "BoundOptions"),
])
def test_bad_inputs_are_refused(kwargs, match):
    with pytest.raises(InputError, match=match):
        h2_bound(**kwargs)


def test_bad_options_and_a_loose_budget(model, capsys):
    for bad in ({"jack_weight": 0.0}, {"command_weight": -1.0}, {"noise_scale": -1.0}, {"frontier_points": 1},
                {"params": 3}):
        with pytest.raises(InputError, match="BoundOptions"):
            BoundOptions(**bad)
    with pytest.warns(UserWarning, match="exceeds the travel"):
        b = h2_bound(model, rms_spool=1e-3, sensors="body_acceleration")
    assert b.lqr_spool_rms_m == pytest.approx(1e-3, rel=1e-6)
    assert main(["bound", "--rms-spool", "-1"]) == 1
    assert "rms_spool must be > 0" in capsys.readouterr().err
