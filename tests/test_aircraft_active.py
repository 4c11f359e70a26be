"""Active gears on the pitch aircraft (issue 7): servo jack + PID per gear at the attachment point,
and strut-damping optimisation on the aircraft (reusing the quarter's RK4 shooting/IPOPT machinery)."""

import casadi as ca
import numpy as np
import pytest

from sim import Model, simulate
from sim.active.aircraft_pid import station_signal
from sim.active.damping import optimise_damping
from sim.active.shooting import ShootingProblem
from sim.aircraft import aircraft_modes, gear_runways
from sim.runway import Bump

PitchParams = Model("pitch").params_class
PitchActiveParams = Model("pitch_active").params_class

GAINS = {"Kp_nose": 7.4e-3, "Ki_nose": 1.4e-2, "Kd_nose": 9.6e-4,      # half the quarter ZN gains
         "Kp_main": 7.4e-3, "Ki_main": 1.4e-2, "Kd_main": 9.6e-4}


def _run(model, p, t_end=3.0):
    return simulate(model, p, runway=gear_runways(p, Bump(0.10)), t_end=t_end, substeps=4)


def test_zero_gains_reproduce_the_passive_pitch_aircraft():
    ra, rp = _run("pitch_active", PitchActiveParams()), _run("pitch", PitchParams())
    ma, mp = ra.metrics().to_dict(), rp.metrics().to_dict()
    for k, v in mp.items():
        if v is None:
            assert ma[k] is None, k
        else:
            assert ma[k] == pytest.approx(v, rel=1e-12, abs=1e-15), f"{k}: active {ma[k]} vs passive {v}"
    for s in ("z1", "theta", "z2_nose", "z2_main"):
        assert np.max(np.abs(ra[s] - rp[s])) <= 1e-12 * np.max(np.abs(rp[s])), s
    assert np.max(np.abs(ra["d_nose"])) == 0.0 and np.max(np.abs(ra["xv_main"])) == 0.0


def test_zero_gain_modes_are_the_passive_modes_plus_actuator_modes():
    """With the spool closed the jacks are rigid: the airframe modes are the passive ones, and every
    remaining eigenvalue (integrators 0, spool lag -1/tau_v, derivative filters -1/tau_f) is
    an actuator mode — a spool-lag mode must not be paired into a wheel hop."""
    p = PitchActiveParams()
    active = aircraft_modes("pitch_active", p)
    passive = aircraft_modes("pitch", PitchParams())
    airframe = [m for m in active if m.kind != "actuator"]
    assert [m.name for m in airframe] == [m.name for m in passive]
    for a, b in zip(airframe, passive):
        assert a.natural_frequency == pytest.approx(b.natural_frequency, rel=1e-9), a.name
        assert a.damping_ratio == pytest.approx(b.damping_ratio, rel=1e-9), a.name
    rates = sorted(round(-m.eigenvalues[0].real, 6) for m in active if m.kind == "actuator")
    assert len(rates) == 8 and rates[:4] == [0.0] * 4, rates
    assert rates[4:6] == pytest.approx([1 / p.tau_v] * 2, rel=1e-9), "spool lag"
    assert rates[6:] == pytest.approx([1 / p.tau_f_nose, 1 / p.tau_f_main], rel=1e-9), "derivative filters"


def test_pid_measures_the_body_point_above_its_gear():
    p = PitchActiveParams().replace(**GAINS)
    r = _run("pitch_active", p)
    for g in ("nose", "main"):
        # small-angle kinematics written here: z_P = z1 + (x_g - x_cg) theta
        zp = r["z1"] + (getattr(p, f"xg_{g}") - p.x_cg) * r["theta"]
        assert np.max(np.abs(r[f"measured_{g}"] - zp)) < 1e-12, g
        assert np.max(np.abs(r[f"spool_{g}"])) > 1e-6, f"{g}: the PID must move the spool"
    # the jack carries the strut force: (Pj - Pj0) Aj = k1 s + c1 s' (series compression incl. d)
    f = r["actuator_force_main"]
    assert np.max(np.abs(f - r["strut_force_main"])) < 1e-6 * np.max(np.abs(f))


def test_closed_loop_linearises_and_is_stable_with_half_zn_gains():
    m = Model("pitch_active")
    p = PitchActiveParams().replace(**GAINS)
    A = m.linearise(p).A
    # independent check: central differences of the dynamics at rest
    f, pv = m.dynamics, m.parameter_vector(p)
    nx, nu = len(m.state_names), len(m.input_names)
    eps = 1e-7
    Afd = np.column_stack([(np.array(f(0, eps * e, np.zeros(nu), pv)[0]) - np.array(f(0, -eps * e, np.zeros(nu), pv)[0]))
                           .ravel() / (2 * eps) for e in np.eye(nx)])
    assert np.max(np.abs(A - Afd)) < 1e-5 * np.max(np.abs(A))
    lam = np.linalg.eigvals(A)
    assert lam.real.max() < -0.1, f"slowest closed-loop pole {lam[np.argmax(lam.real)]} should have Re < -0.1 1/s"
    # the quarter's full ZN gains on both gears couple through pitch into a slightly unstable loop
    lam_zn = np.linalg.eigvals(m.linearise(p.replace(**{k: 2 * v for k, v in GAINS.items()})).A)
    assert lam_zn.real.max() > 0


def test_station_signal_is_the_small_angle_acceleration():
    p = PitchParams()
    assert station_signal(p, "cockpit") == {"body_acceleration": 1.0, "pitch_acceleration": pytest.approx(11.5 - 1.08)}
    assert station_signal(p) == {"body_acceleration": 1.0}
    with pytest.raises(Exception, match="unknown station 'galley'"):
        station_signal(p, "galley")


@pytest.mark.slow
def test_damping_optimisation_on_the_pitch_aircraft():
    limits = {"nose": 0.095, "main": 0.15}
    r = optimise_damping(model="pitch", station="cockpit", t_end=3.0, stroke_limit=limits)
    assert r.success and r.status == "Solve_Succeeded"
    assert r.objective < 0.95 * r.objective_reference["initial"], "must beat the default struts"
    # independent re-simulation at the optimum on the same RK4 grid
    p = PitchParams().replace(**r.values)
    res = simulate("pitch", p, runway=gear_runways(p, Bump(0.10)), t_end=3.0, dt=2e-3, method="rk4", substeps=4)
    az = res.outputs["body_acceleration"] + (11.5 - p.x_cg) * res.outputs["pitch_acceleration"]
    ise = float(np.sum((az[1:] ** 2 + az[:-1] ** 2) / 2) * 2e-3)
    assert ise == pytest.approx(r.objective, rel=5e-3), "objective vs re-simulation (trapezoid on 2 ms nodes)"
    for g, lim in limits.items():
        assert np.max(np.abs(res[f"stroke_{g}"])) <= lim * (1 + 1e-6), f"stroke limit of gear {g}"
    assert np.max(np.abs(res["stroke_nose"])) > 0.99 * limits["nose"], "the nose limit should be active"


def test_shooting_gradient_matches_central_differences_on_the_aircraft():
    p = PitchParams()
    names = ("c1_nose", "c1_main")
    scale = np.array([p.c1_nose, p.c1_main])
    prob = ShootingProblem(Model("pitch"), p, names, scale, gear_runways(p, Bump(0.10)), t_end=1.6,
                           signal=station_signal(p, "aft_cabin"))
    J = prob.function(prob.cost(), name="J")
    G = prob.function(ca.gradient(prob.cost(), prob.theta), name="G")
    th = np.array([1.2, 0.8])
    g = np.array(G(th)).ravel()
    d = 1e-5
    fd = np.array([(float(J(th + d * e)) - float(J(th - d * e))) / (2 * d) for e in np.eye(2)])
    assert np.allclose(g, fd, rtol=1e-5, atol=1e-9 * abs(float(J(th)))), f"AD {g} vs FD {fd}"


@pytest.mark.slow
def test_nose_and_main_pid_gains_are_tuned_together():
    """optimise_aircraft_pid on the 16-state pitch_active loop (10 s, 0.10 m bump, ∫z1''² dt), checked
    by independent re-simulation, eigenvalues and a gain-perturbation scan (~100 s cold, ~50 s cached)."""
    from scipy import linalg

    from sim.active.aircraft_pid import optimise_aircraft_pid
    from sim.active.stability import OMEGA0, TRACE_RATIO
    from sim.covariance import balance_scaling

    # the seed's tuning (the default adds the damping floor, the settling band and command headroom)
    r = optimise_aircraft_pid("pitch_active", objective="ise", damping_floor=None, settle_window=None,
                              command_headroom=1.0)
    assert r.success and r.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"), r.status
    assert r.objective < 0.7 * r.objective_reference["passive"], "tuned gears must beat the passive aircraft"
    assert r.objective < 0.5 * r.objective_reference["start"], "and the half-ZN start"
    p = PitchActiveParams().replace(**r.values)
    # the NLP's stability constraint, from SciPy: trace of the Lyapunov solution of the 0.1 1/s-shifted
    # loop (balanced at the start, time-scaled) at most TRACE_RATIO times its value at the start
    A0 = np.array(Model("pitch_active").linearise(PitchActiveParams().replace(**r.start)).A)
    t = balance_scaling(A0 + 0.1 * np.eye(16))

    def trace_p(A):
        at = (A + 0.1 * np.eye(16)) / t[:, None] * t[None, :] / OMEGA0
        P = linalg.solve_continuous_lyapunov(at.T, -np.eye(16))
        return np.trace(P) if np.linalg.eigvalsh(P).min() > 0 else np.inf

    def trace_size(A):
        return trace_p(A) / trace_p(A0)

    def evaluate(prm):
        res = simulate("pitch_active", prm, runway=gear_runways(prm, Bump(0.10)), t_end=10.0, dt=2e-3,
                       method="rk4", substeps=4)
        a = res.outputs["body_acceleration"]
        ise = float(np.sum((a[1:] ** 2 + a[:-1] ** 2) / 2) * 2e-3)
        A = np.array(Model("pitch_active").linearise(prm).A)
        lam = np.linalg.eigvals(A)
        # IPOPT stops at its acceptable level (AIRCRAFT_ACCEPTABLE): constraint rows met to 1e-4; the
        # trace row c0 = (R tr0 / tr P - 1) / (R - 1) >= -1e-4 is tr P / tr0 <= R / (1 - 1e-4 (R - 1))
        ok = lam.real.max() <= -0.1 and trace_size(A) <= TRACE_RATIO / (1 - 1e-4 * (TRACE_RATIO - 1)) and all(
            np.max(np.abs(res[f"stroke_{g}"])) <= 0.15 and np.max(np.abs(res.outputs[f"control_raw_{g}"])) <= 2e-3 * (1 + 1e-4)
            for g in ("nose", "main"))
        return ise, ok, res, lam

    ise, ok, res, lam = evaluate(p)
    assert ise == pytest.approx(r.objective, rel=5e-3), "objective vs re-simulation (trapezoid on 2 ms nodes)"
    assert ok, "re-simulated optimum must respect stroke, command and the 0.1 1/s stability margin"
    assert trace_size(np.array(Model("pitch_active").linearise(p).A)) == pytest.approx(TRACE_RATIO, rel=1e-4), \
        "the Lyapunov size bound is the active stability constraint"
    assert lam.real.max() == pytest.approx(r.constraints["max_real_eigenvalue_1_s"], abs=1e-9)
    for g in ("nose", "main"):
        assert np.max(np.abs(res.outputs[f"control_raw_{g}"])) > 0.99 * 2e-3, f"{g}: the spool limit should be active"
    # no feasible ±2 % change of one gain lowers the objective by more than the IPOPT stopping tolerance
    for name, v in r.values.items():
        for f in (0.98, 1.02):
            ise_f, ok_f, _, _ = evaluate(p.replace(**{name: v * f}))
            assert not ok_f or ise_f > ise * (1 - 1e-3), f"{name} x {f}: {ise_f} < {ise} while feasible"


@pytest.mark.slow
def test_body_velocity_feedback_is_tuned_without_ziegler_nichols():
    """Body velocity has no ultimate gain: the gains are scaled by the passive run and started from a
    stabilising point found on rays; the invariant xi_g + z_g of each gear leaves the loop (~80 s)."""
    from sim.active.aircraft_pid import optimise_aircraft_pid
    from sim.active.structure import loop_basis, reduce

    r = optimise_aircraft_pid("pitch_active", "body_velocity", objective="ise", damping_floor=None,
                              settle_window=None, command_headroom=1.0, max_iter=200)
    assert r.success and r.objective < 0.5 * r.objective_reference["passive"]        # measured 0.43 vs 4.09
    p = PitchActiveParams().replace(**{f"{w}_{g}": float(w == "w_bv") for g in ("nose", "main")
                                      for w in ("w_bd", "w_bv", "w_st", "w_sv")}, **r.values)
    lin = Model("pitch_active").linearise(p)
    A = reduce(loop_basis(lin), lin.A)[0]
    assert lin.A.shape[0] - A.shape[0] == 2                                            # one invariant per gear
    assert np.sum(np.abs(np.linalg.eigvals(lin.A)) < 1e-9) == 2
    assert np.linalg.eigvals(A).real.max() <= -0.1 + 1e-4
