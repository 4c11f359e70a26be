"""``Model.linearise()`` returns a named :class:`~sim.core.linear.LinearModel`; python-control agrees with it."""

from __future__ import annotations

import control
import numpy as np
import pytest

from sim import Bump, LinearModel, Model, simulate
from sim.errors import InputError


def test_linearise_returns_named_matrices_of_the_textbook_quarter_model():
    lin = Model("passive").linearise(outputs=["z1", "stroke", "body_acceleration"])
    assert isinstance(lin, LinearModel)
    assert lin.state_names == ("z1", "z2", "z1_dot", "z2_dot") and lin.input_names == ("y", "y_dot")
    assert lin.output_names == ("z1", "stroke", "body_acceleration")
    assert lin.units["body_acceleration"] == "m/s^2" and lin.units["y_dot"] == "m/s"
    m1, m2, k1, c1, k2, c2 = 8800.0, 260.0, 324578.6, 37411.0, 1.0e6, 3711.6
    A = np.array([[0, 0, 1, 0], [0, 0, 0, 1], [-k1 / m1, k1 / m1, -c1 / m1, c1 / m1],
                  [k1 / m2, -(k1 + k2) / m2, c1 / m2, -(c1 + c2) / m2]])
    np.testing.assert_allclose(lin.A, A, rtol=1e-15)
    np.testing.assert_allclose(lin.B, [[0, 0], [0, 0], [0, 0], [k2 / m2, c2 / m2]], rtol=1e-15)
    np.testing.assert_allclose(lin.C, [[1, 0, 0, 0], [1, -1, 0, 0], A[2]], rtol=1e-15)
    np.testing.assert_array_equal(lin.D, np.zeros((3, 2)))
    sub = lin.select(outputs=["stroke"], inputs=["y"])
    assert sub.C.shape == (1, 4) and sub.B.shape == (4, 1) and sub.output_names == ("stroke",)
    with pytest.raises(InputError, match="unknown output 'nope'"):
        Model("passive").linearise(outputs=["nope"])


def test_control_poles_equal_the_model_modes():
    m = Model("passive")
    sys = m.linearise().to_control()
    assert list(sys.state_labels) == list(m.state_names)
    assert list(sys.input_labels) == ["y", "y_dot"] and "body_acceleration" in sys.output_labels
    poles = np.sort_complex(control.poles(sys))
    lam = np.sort_complex(np.linalg.eigvals(m.linearise(outputs=()).A))
    np.testing.assert_allclose(poles, lam, rtol=1e-10)
    upper = sorted((p for p in poles if p.imag > 0), key=abs)
    for mode, p in zip(m.modes(), upper):
        assert mode.eigenvalue == pytest.approx(p, rel=1e-10)


def test_control_forced_response_equals_simulate_over_the_bump():
    """python-control's exact discretisation (linear input interpolation) vs the generated RK4 run."""
    bump = Bump(height=0.06)
    r = simulate("passive", runway=bump, t_end=5.0)
    sys = Model("passive").linearise(outputs=["z1", "z2"]).to_control()
    u = np.vstack([r.inputs["y"], r.inputs["y_dot"]])
    resp = control.forced_response(sys, T=r.t, U=u)
    for k, name in enumerate(("z1", "z2")):
        ref = r.states[name]
        err = np.max(np.abs(resp.outputs[k] - ref)) / np.max(np.abs(ref))
        assert err < 1e-5, (name, err)
