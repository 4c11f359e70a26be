"""Metering-pin optimisation with 6, 10 and 20 knots (issue 16): one model, any knot count.

The optimiser takes ``knots=N``: the table is N knots uniform over [0, s_max], the generated
model is built for N (``Model.fit``), and IPOPT gets CasADi's exact derivatives of the RK4 drop
test with respect to the N knot areas (checked against central differences here).  Measured on
this machine (warm compiled-NLP cache): 6 knots η = 0.925 in 0.7 s, 10 knots η = 0.946 in 1.6 s,
20 knots η = 0.978 in 11 s (docs/guide/drop.md); all three run in the default suite (~12 s).
"""

from __future__ import annotations

import numpy as np
import pytest

from sim.core.model import Model
from sim.oleo.pin import optimise_pin, rk4_drop

M = Model("nonlinear")
P = M.params()
#: the optimiser's stroke limit (default 0.95 s_max) and the CVODES check's slack on it
S_LIMIT = 0.95 * P.s_max


@pytest.fixture(scope="module")
def runs():
    cache = {}

    def get(knots):
        if knots not in cache:
            cache[knots] = optimise_pin(knots=knots)
        return cache[knots]

    return get


@pytest.mark.parametrize("knots", [6, 10, pytest.param(20, marks=pytest.mark.slow)])
def test_any_knot_count_optimises_the_pin(runs, knots):
    r = runs(knots)
    assert r.status in ("Solve_Succeeded", "Solved_To_Acceptable_Level"), r.status
    np.testing.assert_allclose(r.strokes, np.linspace(0.0, P.s_max, knots), rtol=0, atol=1e-15)
    assert r.settings["knots"] == knots and len(r.areas) == knots
    opt, base = r.optimised, r.baseline
    assert opt.max_stroke <= S_LIMIT * (1 + 1e-3)
    # a constant orifice absorbs the drop at eta 0.78; any pin of >= 6 knots reaches > 0.9
    assert base.strut_efficiency < 0.8 and opt.strut_efficiency > 0.9, opt.strut_efficiency
    # the RK4 discretisation of the NLP agrees with the CVODES check to 0.5 % (0.5 ms steps)
    assert r.nlp_peak_force == pytest.approx(opt.peak_strut_force, rel=5e-3)


def test_more_knots_absorb_more(runs):
    assert runs(10).optimised.strut_efficiency > runs(6).optimised.strut_efficiency + 0.01


def test_the_gradient_in_the_knot_areas_is_exact():
    """∂(Fs at each RK4 step)/∂(knot areas) by CasADi AD equals central differences (6 knots)."""
    import casadi as ca

    strokes = np.linspace(0.0, P.s_max, 6)
    prm = P.with_orifice_profile(strokes, P.Ao * np.array([0.7, 0.9, 1.0, 1.0, 0.9, 0.8]))
    m = M.fit(prm)
    f = rk4_drop(m, 5e-4, 400)
    a = ca.MX.sym("a", 6)
    p = m.parameter_vector(prm)
    fs = f(a, p, 3.05)[0]
    jac = ca.Function("j", [a], [ca.jacobian(fs, a)])
    a0 = prm.orifice_area(strokes)
    J = np.array(jac(a0))
    h = 1e-9  # m^2, 2.5e-6 of Ao: central differences good to ~1e-7 relative here
    fd = np.stack([(np.array(f(a0 + h * e, p, 3.05)[0]).ravel() - np.array(f(a0 - h * e, p, 3.05)[0]).ravel())
                   / (2 * h) for e in np.eye(6)], axis=1)
    scale = np.abs(J).max()
    assert np.abs(J - fd).max() < 1e-5 * scale, np.abs(J - fd).max() / scale
