"""Nonlinear oleo gear: force laws vs docs/theory/gear-models.md, parameter errors, equilibrium, linearisation."""

import numpy as np
import pytest

from sim.errors import InputError, ParameterError
from sim.core.model import Model
from sim.oleo.drop import drop_test, evaluate_outputs
from sim.oleo.equilibrium import linearise_at_equilibrium, static_equilibrium

OleoParams = Model("nonlinear").params_class
P = OleoParams()


def nonlinear_model():
    return Model("nonlinear")


def _entry(table, k, value):
    """The default metering-pin table ``table`` with entry ``k`` replaced by ``value``."""
    t = list(getattr(P, table))
    t[k] = value
    return tuple(t)


def _state(s, sd, z2=-0.01, z2d=-0.2):
    x = np.zeros(len(Model("nonlinear").state_names))
    x[1], x[0], x[3], x[2] = z2, z2 - s, z2d, z2d - sd
    return x


@pytest.mark.parametrize("s,sd", [(0.1, 1.5), (0.3, -0.7), (-0.001, 0.4), (0.41, 0.2)])
def test_strut_forces_match_spec_formulas(s, sd):
    prm = P.with_orifice_profile(P.pin_strokes, np.linspace(4e-4, 1.5e-4, 10))
    m = nonlinear_model()
    out = evaluate_outputs(m, _state(s, sd)[:, None], m.parameter_vector(prm))
    fair = prm.P0 * prm.Aa * (prm.V0 / (prm.V0 - prm.Aa * s)) ** prm.n
    ao = prm.Ao - np.interp(s, prm.pin_strokes, prm.pin_areas)
    fh = prm.rho * prm.Ah ** 3 * sd * abs(sd) / (2 * prm.Cd ** 2 * ao ** 2)
    ff = prm.mu * fair * np.tanh(sd / prm.v_eps)
    stop = (prm.kstop * s + prm.cstop * sd if s < 0 else
            prm.kstop * (s - prm.s_max) + prm.cstop * sd if s > prm.s_max else 0.0)
    for name, ref in [("air_spring_force", fair), ("orifice_force", fh), ("friction_force", ff),
                      ("stop_force", stop), ("orifice_area", ao), ("strut_force", fair + fh + ff + stop)]:
        assert out[name][0] == pytest.approx(ref, rel=1e-12, abs=1e-9), name


def test_one_sided_tyre_lifts_off():
    m = nonlinear_model()
    p = m.parameter_vector(P)
    X = np.stack([_state(0.1, 0.0, z2=-0.01, z2d=-0.5), _state(0.1, 0.0, z2=-0.01, z2d=+5.0),
                  _state(0.1, 0.0, z2=+0.02, z2d=-0.5)], axis=1)
    ft = evaluate_outputs(m, X, p)["tyre_force"]
    assert ft[0] == pytest.approx(P.k2 * 0.01 + P.c2 * 0.5, rel=1e-12)
    assert ft[1] == 0.0, "k2 d + c2 d' < 0 must give zero force, not pull"
    assert ft[2] == 0.0, "airborne tyre"


@pytest.mark.parametrize("changes,match", [
    ({"V0": 0.011310 * 0.40}, r"V0 must be > Aa\*s_max"),
    ({"Aa": -0.01}, r"Aa must be > 0 m\^2"),
    ({"Ao": 0.0}, r"Ao must be > 0 m\^2"),
    ({"pin_a": _entry("pin_a", 3, 4.0e-4)}, r"net orifice area Ao - pin_a\[3\] must be > 0"),
    ({"pin_s": _entry("pin_s", 4, 0.1)}, r"pin_s must be strictly increasing: pin_s\[4\] = 0.1 is not > pin_s\[3\]"),
    ({"pin_s": (0.0, 0.4)}, r"pin_s and pin_a must have the same number of knots, got 2 and 10"),
    ({"pin_s": (0.0,), "pin_a": (0.0,)}, r"pin_s must have 2 to 10000 entries"),
    ({"tyre_d": (0.01, 0.1)}, r"tyre curve table must start at \(0 m, 0 N\)"),
    ({"n": 0.9}, r"n \(polytropic exponent\) must be >= 1"),
])
def test_parameter_errors(changes, match):
    with pytest.raises(ParameterError, match=match):
        OleoParams(**changes)


def test_profile_and_sink_speed_errors():
    with pytest.raises(ParameterError, match=r"orifice area must be > 0 m\^2 at every knot, got -1e-05"):
        P.with_orifice_profile(P.pin_strokes, [4e-4] * 9 + [-1e-5])
    with pytest.raises(InputError, match=r"sink_speed must be > 0 m/s"):
        drop_test(sink_speed=0.0)
    with pytest.raises(ParameterError, match="unknown parameter 'k1'"):
        drop_test(k1=1.0)


@pytest.mark.parametrize("lam", [0.0, 0.4, 1.0])
def test_static_equilibrium_balances_forces(lam):
    e = static_equilibrium(lift_ratio=lam)
    assert np.max(np.abs(e.residual_forces)) < 1e-6, f"net forces {e.residual_forces} N"
    W = (1 - lam) * P.m1 * P.g
    assert e.strut_force == pytest.approx(W, abs=1e-5)
    assert e.tyre_force == pytest.approx(W + P.m2 * P.g, abs=1e-5)
    if lam < 1:
        # independent: gas force = strut load -> stroke from the polytropic law
        s = (P.V0 - P.V0 * (P.P0 * P.Aa / W) ** (1 / P.n)) / P.Aa
        assert e.stroke == pytest.approx(s, rel=1e-9)


@pytest.mark.parametrize("lam", [0.0, 0.6])
def test_linearisation_matches_central_differences(lam):
    L = linearise_at_equilibrium(lift_ratio=lam)
    m = nonlinear_model()
    p = m.parameter_vector(L.equilibrium.params)
    x0 = L.equilibrium.x
    nx = len(m.state_names)
    J = np.zeros((nx, nx))
    for j in range(nx):
        h = 1e-6 * max(1.0, abs(x0[j])) if j < 2 else 1e-7
        xp, xm = x0.copy(), x0.copy()
        xp[j] += h
        xm[j] -= h
        J[:, j] = (np.array(m.dynamics(0, xp, np.zeros(2), p)[0]).ravel()
                   - np.array(m.dynamics(0, xm, np.zeros(2), p)[0]).ravel()) / (2 * h)
    err = np.max(np.abs(J - L.A_full)) / np.max(np.abs(L.A_full))
    assert err < 1e-6, f"A vs central differences: max rel error {err:.2e}"
    # k1 equivalent = gas stiffness n Aa Fair / (V0 - Aa s); c1 = friction slope mu Fair / v_eps
    e = L.equilibrium
    fair = e.strut_force
    assert L.k1 == pytest.approx(P.n * P.Aa * fair / (P.V0 - P.Aa * e.stroke), rel=1e-9)
    assert L.c1 == pytest.approx(P.mu * fair / P.v_eps, rel=1e-9)
    assert L.k2 == pytest.approx(P.k2) and L.c2 == pytest.approx(P.c2)
    np.testing.assert_allclose(L.K, [[L.k1, -L.k1], [-L.k1, L.k1 + L.k2]], rtol=1e-12)
    np.testing.assert_allclose(L.C, [[L.c1, -L.c1], [-L.c1, L.c1 + L.c2]], rtol=1e-12)
