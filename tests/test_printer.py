"""Every SymPy → CasADi mapping agrees with SymPy's lambdify (values and gradients)."""

import casadi as ca
import numpy as np
import pytest
import sympy as sp

from derive.casadi_printer import CasadiPrinter

x, y = sp.symbols("x y", real=True)

CASES = {
    "piecewise": sp.Piecewise((x**2, x < 0.3), (sp.sin(x) * y, x < 1.2), (y - x, True)),
    "heaviside": sp.Heaviside(x - 0.2) * y + x,
    "sign": sp.sign(x) * y**2,
    "abs": sp.Abs(x - y) * x,
    "min": sp.Min(x, y, 0.5) * x,
    "max": sp.Max(x**2, y) + sp.Max(x, -y),
    "sqrt": sp.sqrt(x**2 + y**2 + 1),
    "pow_rational": (x**2 + 2) ** sp.Rational(3, 2) / (y**2 + 1) ** 3,
    "elementary": sp.exp(-x) * sp.cos(y) + sp.tanh(x * y) + sp.log(1 + x**2) + sp.atan(y),
    "logic": sp.Piecewise((1.0, sp.And(x > 0, y < 0.5)), (2.0 * y, sp.Or(x < -1, y > 1)), (x, True)),
}


def casadi_function(expr):
    src = CasadiPrinter().doprint(expr)
    X, Y = ca.SX.sym("x"), ca.SX.sym("y")
    e = eval(src, {"ca": ca}, {"x": X, "y": Y})  # test-only: evaluates our own printed source
    e = ca.SX(e)
    return ca.Function("f", [X, Y], [e, ca.gradient(e, ca.vertcat(X, Y))])


@pytest.mark.parametrize("name", sorted(CASES))
def test_values_and_gradients_match_lambdify(name):
    expr = CASES[name]
    f = casadi_function(expr)
    val = sp.lambdify((x, y), expr, "numpy")
    # away from the switches (random points never hit them) the Dirac terms vanish
    grads = [sp.diff(expr, v).replace(sp.DiracDelta, lambda *a: 0) for v in (x, y)]
    grad = sp.lambdify((x, y), grads, "numpy")
    rng = np.random.default_rng(42)
    for xv, yv in rng.uniform(-2, 2, size=(50, 2)):
        v, g = f(xv, yv)
        assert float(v) == pytest.approx(float(val(xv, yv)), rel=1e-12, abs=1e-12), (name, xv, yv)
        gs = [float(np.nan_to_num(gi)) for gi in grad(xv, yv)]
        assert np.allclose(np.array(g).ravel(), gs, rtol=1e-10, atol=1e-10), (name, xv, yv, g, gs)


@pytest.mark.parametrize("expr,point", [
    (sp.Piecewise((sp.sqrt(x), x > 0), (0, True)), (-1.0, 0.0)),   # NaN in the unselected branch
    (sp.Piecewise((1 / x, x > 0), (0, True)), (0.0, 0.0)),         # division by zero there
    (sp.Heaviside(x) * sp.sqrt(sp.Max(x, 0) + 1), (0.0, 0.0)),
    (sp.Abs(x) + sp.sign(x), (0.0, 0.0)),
    (sp.Min(x, y) + sp.Max(x, y), (0.7, 0.7)),
])
def test_switch_points_have_finite_values_and_gradients(expr, point):
    v, g = casadi_function(expr)(*point)
    assert np.isfinite(float(v)) and np.all(np.isfinite(np.array(g))), (expr, point, v, g)


def test_unsupported_node_is_an_error_not_a_fallback():
    with pytest.raises(TypeError, match="no CasADi mapping"):
        CasadiPrinter().doprint(sp.gamma(x))
