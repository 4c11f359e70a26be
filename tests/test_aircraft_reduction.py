"""Reduction tests of the multi-gear aircraft models (issue 7): decoupling, symmetry, static loads."""

import math

import numpy as np
import pytest

from sim import Model, simulate
from sim.aircraft import gear_runways, static_gear_loads
from sim.errors import ParameterError
from sim.runway import Bump

PitchParams = Model("pitch").params_class
FullParams = Model("full").params_class

QUARTER = dict(k1=324578.6, c1=37411.0, m2=260.0, k2=1.0e6, c2=3711.6)


def _identical_pitch(half_wheelbase=5.0):
    """Pitch model with nose and main equal to the quarter gear, CG midway, body mass 2 x 8800 kg."""
    gear = {f"{k}_{g}": v for g in ("nose", "main") for k, v in QUARTER.items()}
    return PitchParams(m1=2 * 8800.0, x_cg=0.0, xg_nose=half_wheelbase, xg_main=-half_wheelbase, **gear)


def test_identical_gears_same_input_decouple_into_the_quarter_model():
    bump = Bump(0.06, 44.0, 55.0, 0.5)
    r = simulate("pitch", _identical_pitch(), runway={"y_nose": bump, "y_main": bump}, t_end=5.0, substeps=4)
    q = simulate("passive", runway=bump, t_end=5.0, substeps=4)   # m1 = 8800 kg = half the body mass
    assert np.max(np.abs(r["z1"] - q["z1"])) < 1e-8, "pitch-model heave differs from the quarter model"
    assert np.max(np.abs(r["z2_main"] - q["z2"])) < 1e-8
    assert np.max(np.abs(r["body_acceleration"] - q["body_acceleration"])) < 1e-6
    assert np.max(np.abs(r["theta"])) < 1e-12, "pitch must stay zero under a symmetric input"
    assert np.max(np.abs(q["z1"])) > 0.05  # the comparison is not of two zero responses


def test_full_model_under_symmetric_input_has_no_roll_and_matches_the_pitch_model():
    bump = Bump(0.06, 44.0, 55.0, 0.5)
    full, pitch = FullParams(), PitchParams()
    rf = simulate("full", full, runway=gear_runways(full, bump), t_end=4.0, substeps=4)
    rp = simulate("pitch", pitch, runway=gear_runways(pitch, bump), t_end=4.0, substeps=4)
    assert np.max(np.abs(rf["phi"])) < 1e-12, "roll must stay zero under a symmetric input"
    assert np.max(np.abs(rf["z2_left"] - rf["z2_right"])) < 1e-12
    for name in ("z1", "theta", "z2_nose"):
        assert np.max(np.abs(rf[name] - rp[name])) < 1e-8, f"{name}: full and pitch models differ"
    assert np.max(np.abs(rf["z2_left"] - rp["z2_main"])) < 1e-8
    assert np.max(np.abs(rp["theta"])) > 1e-3  # a real pitch response was compared


def test_default_static_loads_put_8800_kg_on_each_main_gear():
    g = 9.81
    full = static_gear_loads(FullParams())
    assert full["left"] / g == pytest.approx(8800.0, rel=1e-12)
    assert full["right"] / g == pytest.approx(8800.0, rel=1e-12)
    assert full["nose"] / g == pytest.approx(2200.0, rel=1e-12)
    pitch = static_gear_loads(PitchParams())
    assert pitch["main"] / g == pytest.approx(2 * 8800.0, rel=1e-12), "lumped mains carry two quarter gears"


def test_static_loads_sum_to_the_weight_and_balance_the_moments():
    p = FullParams(x_cg=2.0, y_cg=0.3)
    loads = static_gear_loads(p)
    W = p.m1 * 9.81
    assert sum(loads.values()) == pytest.approx(W, rel=1e-12)
    mx = sum(F * (getattr(p, f"xg_{g}") - p.x_cg) for g, F in loads.items())
    my = sum(F * (getattr(p, f"yg_{g}") - p.y_cg) for g, F in loads.items())
    assert abs(mx) < 1e-9 * W and abs(my) < 1e-9 * W, f"moments not balanced: {mx} N m, {my} N m"
    # statically determinate hand solution: moment about the main axles, then about the centreline
    nose = W * (p.x_cg - p.xg_left) / (p.xg_nose - p.xg_left)
    t = p.yg_right
    right = ((W - nose) + W * p.y_cg / t) / 2
    assert loads["nose"] == pytest.approx(nose, rel=1e-12)
    assert loads["right"] == pytest.approx(right, rel=1e-12)
    assert loads["left"] == pytest.approx(W - nose - right, rel=1e-12)


def test_cg_outside_the_gear_polygon_is_a_parameter_error_naming_the_gear():
    with pytest.raises(ParameterError, match="gear 'nose' would carry a static load of -.* N .*x_cg = -0.5 m.* outside the gear polygon"):
        PitchParams(x_cg=-0.5)
    with pytest.raises(ParameterError, match="gear 'left' .*y_cg = 4 m"):
        FullParams(y_cg=4.0)


def test_pitch_bump_response_shows_the_nose_to_main_delay():
    p = PitchParams()
    bump = Bump(0.06, 44.0, 55.0, 0.5)
    r = simulate("pitch", p, runway=gear_runways(p, bump), t_end=3.0)
    delay = (p.xg_nose - p.xg_main) / bump.speed          # wheelbase / speed = 0.1767 s
    omega = 2 * math.pi * bump.speed / bump.length
    tau = r.t - 0.5 - delay
    expected = np.where((tau >= 0) & (tau <= bump.length / bump.speed), 0.03 * (1 - np.cos(omega * tau)), 0.0)
    assert np.max(np.abs(r["y_main"] - expected)) < 1e-12, "main tyre input is not the nose input delayed"
    # by superposition, the main tyre's own contribution (run minus a nose-only run) is zero until
    # the bump reaches the mains one delay later, then at once non-zero
    nose_only = simulate("pitch", p, runway={"y_nose": bump}, t_end=3.0)   # y_main = 0
    own = np.abs(r["tyre_force_main"] - nose_only["tyre_force_main"])
    t_main = 0.5 + delay
    assert np.max(own[r.t < t_main - 1e-3]) < 1e-6, "the main tyre reacted to its own input before it arrived"
    assert np.max(own[(r.t > t_main) & (r.t < t_main + 0.02)]) > 10.0
    # the nose meets the bump first: the aircraft pitches nose up before the mains lift it
    k = np.argmax(np.abs(r["theta"]) > 1e-5)
    assert r["theta"][k] > 0 and r.t[k] < 0.5 + delay
    assert np.max(np.abs(r["theta"])) > 1e-3
