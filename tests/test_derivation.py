"""The derived M, C, K, F and state space equal docs/theory/gear-models.md exactly (symbolic identities)."""

import sympy as sp

from derive.assemble import assemble
from derive.models import quarter

m1, m2, k1, c1, k2, c2, y, yd, Fa, tau, Fmax, u = (
    sp.Symbol(n, real=True) for n in ("m1", "m2", "k1", "c1", "k2", "c2", "y", "y_dot", "Fa", "tau_a", "Fa_max", "u"))
z1, z2, v1, v2 = (sp.Symbol(n, real=True) for n in ("z1", "z2", "z1_dot", "z2_dot"))

M = sp.Matrix([[m1, 0], [0, m2]])
C = sp.Matrix([[c1, -c1], [-c1, c1 + c2]])
K = sp.Matrix([[k1, -k1], [-k1, k1 + k2]])


def _zero(expr):
    return sp.simplify(expr) == sp.zeros(*expr.shape)


def test_passive_mck_equal_spec_exactly():
    d = assemble(quarter.passive())
    assert d.M == M, d.M
    assert _zero(d.C - C), d.C
    assert _zero(d.K - K), d.K
    assert _zero(d.F - sp.Matrix([0, c2 * yd + k2 * y])), d.F
    assert d.linear


def test_passive_state_space_equals_spec():
    d = assemble(quarter.passive())
    A_spec = sp.Matrix.vstack(sp.Matrix.hstack(sp.zeros(2), sp.eye(2)),
                              sp.Matrix.hstack(-M.inv() * K, -M.inv() * C))
    B_spec = sp.Matrix.vstack(sp.zeros(2, 2), M.inv() * sp.Matrix([[0, 0], [k2, c2]]))
    assert _zero(d.A - A_spec)
    assert _zero(d.B - B_spec)
    assert [s.name for s in d.states] == ["z1", "z2", "z1_dot", "z2_dot"]
    assert [s.name for s in d.inputs] == ["y", "y_dot"]


def test_passive_equations_match_seed_eq_3_1_and_3_2():
    d = assemble(quarter.passive())
    a1, a2 = d.xdot[2], d.xdot[3]
    eq31 = m1 * a1 + c1 * (v1 - v2) + k1 * (z1 - z2)
    eq32 = m2 * a2 - c1 * (v1 - v2) - k1 * (z1 - z2) + c2 * (v2 - yd) + k2 * (z2 - y)
    assert sp.simplify(eq31) == 0
    assert sp.simplify(eq32) == 0


def test_active_force_actuator_forcing_vector():
    d = assemble(quarter.active_force())
    assert d.M == M
    assert _zero(d.C - C) and _zero(d.K - K)
    assert _zero(d.F - sp.Matrix([Fa, -Fa + c2 * yd + k2 * y])), d.F
    # lag with saturation: tau Fa' = sat(u, ±Fmax) - Fa
    rhs = d.xdot[4]
    for val in (-3e4, -5e3, 0, 5e3, 3e4):
        sat = max(-2e4, min(2e4, val))
        got = rhs.subs({u: val, Fa: 100.0, tau: 0.01, Fmax: 2e4})
        assert abs(float(got) - (sat - 100.0) / 0.01) < 1e-9
    assert not d.linear  # saturation makes it piecewise linear


def test_outputs_are_defined_from_states():
    d = assemble(quarter.passive())
    out = {q.name: e for q, e in d.outputs}
    assert sp.simplify(out["stroke"] - (z1 - z2)) == 0
    assert sp.simplify(out["body_acceleration"] - d.xdot[2]) == 0
    assert sp.simplify(out["tyre_force"] - (k2 * (y - z2) + c2 * (yd - v2))) == 0
