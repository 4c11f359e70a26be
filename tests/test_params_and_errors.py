"""Parameter validation, overrides and the typed errors of docs/reliability.md for the spine."""

import math

import pytest

from sim import Bump, Model, simulate
from sim.errors import InputError, IntegrationError, ParameterError, UnknownParameterError

QuarterParams = Model("passive").params_class


def test_defaults_are_the_spec_numbers():
    p = QuarterParams()
    assert p.as_dict() == {"m1": 8800.0, "m2": 260.0, "k1": 324578.6, "c1": 37411.0, "k2": 1.0e6, "c2": 3711.6}
    # the reconstruction documented in docs/theory/gear-models.md holds for the fixed numbers
    assert math.isclose((p.c1 / (2 * 0.35)) ** 2 / p.m1, p.k1, rel_tol=1e-6)
    assert math.isclose(2 * 0.10 * math.sqrt((p.k1 + p.k2) * p.m2), p.c2, rel_tol=1e-4)


def test_override_does_not_recompute_others():
    p = QuarterParams().replace(k1=1e5)
    assert p.k1 == 1e5 and p.c2 == 3711.6 and p.c1 == 37411.0


@pytest.mark.parametrize("name,value,match", [
    ("m1", -5.0, r"m1 must be > 0 kg, got -5.0"),
    ("m2", 0.0, r"m2 must be > 0 kg, got 0.0"),
    ("k1", float("nan"), r"k1 must be finite \(N/m\), got nan"),
    ("c2", float("inf"), r"c2 must be finite"),
    ("k2", "stiff", r"k2 must be a real number in N/m, got 'stiff'"),
])
def test_invalid_parameters_are_typed_errors(name, value, match):
    with pytest.raises(ParameterError, match=match):
        QuarterParams(**{name: value})


def test_unknown_parameter_names_are_errors():
    with pytest.raises(UnknownParameterError, match=r"unknown parameter 'k3'.*valid names: m1, m2"):
        QuarterParams().replace(k3=1.0)
    with pytest.raises(UnknownParameterError, match="k3"):
        simulate(k3=1.0)
    with pytest.raises(TypeError):
        QuarterParams(k3=1.0)


@pytest.mark.parametrize("kwargs,match", [
    ({"height": -0.06}, r"bump height must be > 0 m, got -0.06"),
    ({"length": 0}, r"bump length must be > 0 m"),
    ({"speed": float("nan")}, r"bump speed must be finite \(m/s\), got nan"),
    ({"start": -1.0}, r"bump start must be >= 0 s"),
])
def test_bad_bump_arguments(kwargs, match):
    with pytest.raises(InputError, match=match):
        Bump(**kwargs)


@pytest.mark.parametrize("kwargs,match", [
    ({"t_end": -1.0}, r"t_end must be > 0 s"),
    ({"dt": 0.0}, r"dt must be > 0 s"),
    ({"t_end": 1.0005}, r"whole number of output steps"),
    ({"x0": [1, 2]}, r"x0 must be 4 finite values"),
    ({"method": "euler"}, r"method must be 'rk4', 'cvodes' or 'exact'"),
    ({"substeps": 0}, r"substeps must be a whole number >= 1"),
    ({"rtol": 0.0, "method": "cvodes"}, r"rtol must be in \(0, 1\)"),
])
def test_bad_time_and_solver_arguments(kwargs, match):
    with pytest.raises(InputError, match=match):
        simulate(**kwargs)


def test_unstable_fixed_step_is_reported_with_time_and_state():
    # wheel mode ~6200 rad/s: h|λ| ≈ 6 > 2.8 (RK4 stability limit) with one step per ms
    with pytest.raises(IntegrationError, match=r"non-finite states at t = [0-9.]+ s \(last finite state: z1="):
        simulate(k2=1e10, substeps=1)


def test_cvodes_failure_is_reported_with_time():
    with pytest.raises(IntegrationError, match=r"cvodes integration of 'passive' failed between t = 0.5 s and "
                                               r"0.6 s \(CVode returned .CV_TOO_MUCH_WORK.\); state at t = 0.5 s: z1=0"):
        simulate(method="cvodes", rtol=1e-300, atol=1e-300)
