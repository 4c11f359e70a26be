"""A linear controller closing the nonlinear servo-jack gear (sim.active.controlled).

References, independent of the module's symbolic composition:

* the gear's own PID block: a static gain r = −Kp·w·y on one signal is the PID with only Kp on
  that signal (selection weight w), simulated by ``sim.simulate`` with the same RK4 rule;
* the closed loop written out here in NumPy around the generated ``f(t, x, u, p)`` evaluated
  numerically (the controller's states, its command, the runway from the profile's own formula),
  integrated by SciPy DOP853 at rtol 10⁻¹² piecewise between the bump's breakpoints.
"""

from __future__ import annotations

import numpy as np
import pytest
from scipy.integrate import solve_ivp

import sim
from sim.active.controlled import LinearController, controller_figures, pass_through_parameters, simulate_controlled
from sim.core.model import Model
from sim.errors import InputError, ParameterError
from sim.runway import Bump

#: servo-gear states compared (the PID block's xi, ef differ: they integrate / filter e = r − ym, not read at Ki = Kd = 0)
GEAR_STATES = ("z1", "z2", "z1_dot", "z2_dot", "xv", "d")
#: a small bump (1 cm × 44 m at 55 m/s from 0.5 s) on which nothing saturates
SMALL_BUMP = Bump(height=0.01)


def _static(gain: float, sensor: str) -> LinearController:
    return LinearController(np.zeros((0, 0)), np.zeros((0, 1)), np.zeros((1, 0)), [[gain]], (sensor,), "static")


def _first_order() -> LinearController:
    """A lag on the body velocity (20 ms) plus a static stroke gain: xc' = (z1' − xc)/τ, r = −kv xc − ks (z1 − z2)."""
    tau, kv, ks = 0.02, 0.005, 0.002  # [s], [m/(m/s)], [m/m]: |r| ~ 2 × 10⁻⁴ m on the small bump, xv_max = 2 mm
    return LinearController([[-1 / tau]], [[1 / tau, 0.0]], [[-kv]], [[0.0, -ks]], ("body_velocity", "stroke"), "lag")


@pytest.mark.parametrize("signal, weight, kp, saturates", [("body_displacement", "w_bd", 0.02, True),
                                                         ("stroke", "w_st", 0.01, False)])
def test_static_gain_equals_the_pid_with_only_kp(signal, weight, kp, saturates):
    m = Model("active")
    r = simulate_controlled(m, _static(-kp * 1.0, signal), Bump(height=0.10), t_end=10.0)
    weights = {w: float(w == weight) for w in ("w_bd", "w_bv", "w_st", "w_sv")}
    ref = sim.simulate(m, runway=Bump(height=0.10), t_end=10.0, Kp=kp, **weights)
    assert r.info["method"] == ref.info["method"] == "rk4" and r.info["substeps"] == ref.info["substeps"]
    assert np.max(np.abs(ref["spool"])) > 1e-4  # the loop acts (spool travel 0.1 mm and more)
    assert (np.max(np.abs(ref["control_raw"])) > ref.params.xv_max) == saturates  # Kp = 0.02: 4 % of the run
    for name in (*GEAR_STATES, *(o for o in m.output_names if o != "measured")):
        scale = max(np.max(np.abs(ref[name])), 1e-30)
        assert np.max(np.abs(r[name] - ref[name])) <= 1e-9 * scale, name
    assert np.array_equal(r["controller_command"], r["control_raw"]) and np.array_equal(r.inputs["r"], r["control_raw"])


def _reference(m: Model, c: LinearController, runway, t):
    """The closed loop written out: x' = f(x, [y, ẏ, r]), xc' = A xc + B ys, r = C xc + D ys, by DOP853."""
    p = m.parameter_vector(pass_through_parameters(m))
    rows = [m.output_names.index(s) for s in c.sensors]
    nx = len(m.state_names)

    def rhs(tt, z):
        x, xc = z[:nx], z[nx:]
        y, yd = (float(v[0]) for v in runway.elevation_on_grid(np.array([tt])))
        outs = m.dynamics(tt, x, [y, yd, 0.0], p)
        ys = np.array([float(outs[1 + k]) for k in rows])
        r = float((c.C @ xc + c.D @ ys)[0])
        return np.concatenate([np.array(m.dynamics(tt, x, [y, yd, r], p)[0]).ravel(), c.A @ xc + c.B @ ys])

    edges = sorted({t[0], t[-1], *(b for b in runway.breakpoints() if t[0] < b < t[-1])})
    z, out = np.zeros(nx + c.order), np.empty((nx + c.order, t.size))
    for a, b in zip(edges[:-1], edges[1:]):
        sel = (t >= a) & (t <= b)
        sol = solve_ivp(rhs, (a, b), z, method="DOP853", rtol=1e-12, atol=1e-14, t_eval=t[sel])
        out[:, sel], z = sol.y, sol.y[:, -1]
    return out


@pytest.fixture(scope="module")
def scipy_loop():
    """The first-order loop on the small bump, 2 s on the 1 ms grid, by :func:`_reference`."""
    m, c = Model("active"), _first_order()
    t = 1e-3 * np.arange(2001)
    return t, _reference(m, c, SMALL_BUMP, t)


@pytest.mark.parametrize("method", ["rk4", "cvodes"])
def test_first_order_controller_equals_an_independent_scipy_loop(method, scipy_loop):
    m, c = Model("active"), _first_order()
    r = simulate_controlled(m, c, SMALL_BUMP, t_end=2.0, method=method)
    t, ref = scipy_loop
    assert r.info["method"] == method and np.array_equal(r.t, t)
    xv_max = pass_through_parameters(m).xv_max
    assert 0.05 * xv_max < np.max(np.abs(r["control_raw"])) < xv_max  # acts, never saturates
    series = {**{s: r[s] for s in m.state_names}, "xc_1": r["xc_1"]}
    for k, (name, v) in enumerate(series.items()):
        assert np.max(np.abs(v - ref[k])) <= 1e-6 * np.max(np.abs(ref[k])), name


def test_a_stiff_loop_is_integrated_by_cvodes():
    # spool feedback −500 xv: the spool pole (1 + 500)/tau_v = 1e5 1/s needs 2e6 RK4 steps per second
    r = simulate_controlled("active", _static(-500.0, "spool"), SMALL_BUMP, t_end=0.2)
    assert r.info["method"] == "cvodes" and r.info["closed_loop_max_real_eig"] <= 1e-9


def test_bad_inputs_raise_typed_errors():
    c = _first_order()
    with pytest.raises(InputError, match="expected shapes"):
        LinearController([[-1.0]], [[1.0]], [[1.0]], [[0.0, 0.0]], ("body_velocity", "stroke"))
    with pytest.raises(InputError, match="must be finite"):
        LinearController([[np.nan]], [[1.0]], [[1.0]], [[0.0]], ("stroke",))
    with pytest.raises(InputError, match="distinct"):
        LinearController([], [], [], [1.0, 2.0], ("stroke", "stroke"))
    with pytest.raises(InputError, match="real arrays"):
        LinearController([["a"]], [[1.0]], [[1.0]], [[0.0]], ("stroke",))
    flat = LinearController([], [], [], [-0.01], "body_displacement")  # a static gain given flat
    assert flat.order == 0 and flat.D.shape == (1, 1) and flat.sensors == ("body_displacement",)
    with pytest.raises(InputError, match="unknown sensor"):
        simulate_controlled("active", _static(1.0, "nope"), SMALL_BUMP, t_end=0.1)
    with pytest.raises(InputError, match="algebraic"):
        simulate_controlled("active", _static(0.5, "control_raw"), SMALL_BUMP, t_end=0.1)
    with pytest.raises(InputError, match="PID parameters"):
        simulate_controlled("active", c, SMALL_BUMP, t_end=0.1, params=Model("active").params(Ki=0.5, require_stable=0.0))
    with pytest.raises(ParameterError):
        simulate_controlled("active", c, SMALL_BUMP, t_end=0.1, params=Model("passive").params())
    with pytest.raises(InputError, match="servo"):
        simulate_controlled("passive", c, SMALL_BUMP, t_end=0.1)
    with pytest.raises(InputError, match="RunwayInput"):
        simulate_controlled("active", c, 0.01, t_end=0.1)
    with pytest.raises(InputError, match="method"):
        simulate_controlled("active", c, SMALL_BUMP, t_end=0.1, method="euler")
    with pytest.raises(InputError, match="whole number"):
        simulate_controlled("active", c, SMALL_BUMP, t_end=0.1005)
    with pytest.raises(InputError, match="substeps"):
        simulate_controlled("active", c, SMALL_BUMP, t_end=0.1, substeps=0)
    with pytest.raises(InputError, match="rtol"):
        simulate_controlled("active", c, SMALL_BUMP, t_end=0.1, rtol=2.0)
    with pytest.raises(InputError, match="sim.Model"):
        pass_through_parameters("active")
    with pytest.raises(InputError, match="LinearController"):
        controller_figures("active", object())
