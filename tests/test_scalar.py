"""sim.numerics.scalar: Brent's root against scipy.optimize.brentq (bit for bit), golden-section maximum against closed forms."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from scipy.optimize import brentq

from sim.errors import InputError, LandingGearError
from sim.numerics.scalar import brent_root, golden_max

FUNCTIONS = {
    "cubic": lambda x: x ** 3 - 2 * x - 5,
    "cos": lambda x: math.cos(x) - x,
    "exp": lambda x: math.exp(x) - 10.0,
    "flat": lambda x: (x - 1.3) ** 5,
    "steep": lambda x: math.atan(1e4 * (x - 0.7)),
}


@pytest.mark.parametrize("name", FUNCTIONS)
@pytest.mark.parametrize("tol", [{}, {"xtol": 1e-14, "rtol": 1e-13}, {"xtol": 1e-6}])
def test_brent_root_is_scipys_brentq_bit_for_bit(name, tol):
    f = FUNCTIONS[name]
    a, b = {"cubic": (2, 3), "cos": (0, 1), "exp": (0, 5), "flat": (0, 2), "steep": (0, 1)}[name]
    try:
        want = brentq(f, a, b, **tol)
    except RuntimeError:  # SciPy's C code does not converge in 100 iterations: neither does the port
        with pytest.raises(LandingGearError, match="did not converge"):
            brent_root(f, a, b, **tol)
        return
    assert brent_root(f, a, b, **tol) == want


@settings(max_examples=200, deadline=None)
@given(st.floats(-50, 50), st.floats(0.01, 40), st.floats(0.1, 10), st.floats(0, 3))
def test_brent_root_equals_brentq_on_random_brackets(root, width, scale, skew):
    """Increasing functions with their one root anywhere in a random bracket: the same iterates as SciPy's C code."""
    f = lambda x: math.sinh(scale * (x - root)) + skew * (x - root) ** 3  # noqa: E731
    a, b = root - width * 0.3, root + width * 0.7
    x = brent_root(f, a, b)
    assert x == brentq(f, a, b)
    assert abs(x - root) <= 2e-12 + 8.9e-16 * abs(root) + 1e-300


def test_brent_root_refuses_a_bracket_without_a_sign_change_and_stops_at_maxiter():
    with pytest.raises(InputError, match="differ in sign"):
        brent_root(lambda x: x * x + 1, -1, 1)
    with pytest.raises(LandingGearError, match="did not converge"):
        brent_root(lambda x: x ** 3 - 2 * x - 5, 2, 3, xtol=1e-300, rtol=1e-300, maxiter=3)
    assert brent_root(lambda x: x - 1.0, 1.0, 2.0) == 1.0  # an end point that is a root


@pytest.mark.parametrize("peak", [0.1, 0.37, 0.9])
def test_golden_max_finds_the_maximiser_to_its_tolerance(peak):
    f = lambda x: -np.cosh(3 * (x - peak)) + 0.2 * (x - peak) ** 3  # noqa: E731  (unimodal on [0, 1])
    x = golden_max(f, 0.0, 1.0, xatol=1e-12)
    assert abs(x - peak) < 1e-7  # a smooth maximum: f is flat to O(δ²), so the search resolves √eps in x
    assert f(x) >= f(peak) - 1e-15
    assert golden_max(lambda x: x, 0.0, 1.0, xatol=1e-9) > 1 - 1e-9  # maximum at the end of the interval
    with pytest.raises(InputError):
        golden_max(f, 1.0, 0.0)
