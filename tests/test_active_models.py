"""Actuator models: passive equivalence at zero command, safe √/branch switches, algebraic loop."""

import casadi as ca
import numpy as np
import pytest

from sim import simulate
from sim.active.hydraulics import hydraulic_cost
from sim.core.loader import load_module
from sim.runway import Bump


@pytest.mark.parametrize("model", ["active", "active_force_pid"])
def test_zero_command_reproduces_passive(model):
    bump = Bump(0.10)
    ref = simulate("passive", runway=bump, t_end=10.0).metrics().to_dict()
    got = simulate(model, runway=bump, t_end=10.0).metrics().to_dict()
    for k, v in ref.items():
        assert got[k] == pytest.approx(v, rel=1e-8, abs=1e-12), f"{model} {k}: {got[k]} vs passive {v}"


def test_explicit_flow_solves_the_algebraic_loop():
    from derive.actuators import solve_flow  # derivation-side check (sympy allowed in tests)

    flows, S = solve_flow()
    a, D, b = S["a"], S["Delta"], S["beta"]
    for branch, av, sign in (("supply", 0.3, 1), ("return", -0.3, -1)):
        q = float(flows[branch].subs({a: av, D: 2.0, b: 0.7}))
        drop = 2.0 - sign * 0.7 * q
        assert q == pytest.approx(av * np.sqrt(drop), rel=1e-12), branch


def _servo_fun():
    mod = load_module("quarter_active_servo_pid")
    from sim import Model

    ServoPIDParams = Model("active").params_class
    P = ServoPIDParams(require_stable=0)
    p = np.array(P.vector([n for n, _, _ in mod.PARAMETERS]))
    x = ca.SX.sym("x", len(mod.STATES))
    xd = mod.build_dynamics()(0, x, ca.DM.zeros(3), p)[0]
    return ca.Function("f", [x], [xd, ca.jacobian(xd, x)]), P


@pytest.mark.parametrize("state", [np.zeros(8),
                                   # supply drop ~ 0: strut force pushes Pj to Ps
                                   np.array([0, 0.0, 0, 0, 1e-3, (20.7e6 - 10.5226e6) * 8.2041e-3 / 324578.6, 0, 0]),
                                   # reservoir drop ~ 0 with xv < 0
                                   np.array([0, 0.0, 0, 0, -1e-3, -(10.5226e6 - 0.345e6) * 8.2041e-3 / 324578.6, 0, 0])])
def test_values_and_gradients_finite_at_switches(state):
    f, P = _servo_fun()
    xd, J = f(state)
    assert np.all(np.isfinite(np.array(xd))) and np.all(np.isfinite(np.array(J))), f"non-finite at {state}"


def test_flow_gain_at_rest_is_kq():
    f, P = _servo_fun()
    J = np.array(f(np.zeros(8))[1])
    assert J[5, 4] == pytest.approx(P.flow_gain / P.Aj, rel=1e-5), "d'/xv at rest must be Kq/Aj"


def test_pressure_smoothing_negligible():
    kw = dict(runway=Bump(0.10), t_end=10.0, Kp=0.0147, Ki=0.0282, Kd=0.00192)
    a = simulate("active", **kw).metrics().to_dict()
    b = simulate("active", dp_eps=1.0, **kw).metrics().to_dict()
    for k in ("peak_body_displacement_m", "peak_body_acceleration_m_s2", "peak_stroke_m"):
        assert b[k] == pytest.approx(a[k], rel=1e-6), f"{k} changes with the smoothing: {a[k]} vs {b[k]}"


def test_hydraulic_cost_reported():
    r = simulate("active", runway=Bump(0.10), t_end=10.0, Kp=0.0147, Ki=0.0282, Kd=0.00192)
    c = hydraulic_cost(r)
    q = r.outputs["jack_flow"]
    assert c.peak_flow_m3_s == pytest.approx(np.abs(q).max())
    assert 0 < c.supply_energy_J == pytest.approx(np.trapezoid(20.7e6 * np.clip(q, 0, None), r.t))
    assert c.peak_spool_travel_m <= 2e-3 + 1e-12
