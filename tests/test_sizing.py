"""Preliminary shock-absorber sizing (sim/oleo/sizing.py, docs/theory/sizing.md).

The closed-form checks recompute each sized figure from the returned ones with the equations
written out here; the limit drop test of the sized gear is the independent, simulated check.
"""

from __future__ import annotations

import json
import math

import pytest

import sim
from sim.errors import InputError, ParameterError
from sim.oleo.drop import drop_test
from sim.oleo.sizing import size_shock_absorber

G = 9.81
M = 8800.0
V = 3.05


@pytest.fixture(scope="module")
def plain():
    return size_shock_absorber("nonlinear", M, V, 2.0, 0.80, refine=False)


@pytest.fixture(scope="module")
def refined():
    return size_shock_absorber("nonlinear", M, V, 2.0, 0.80, refine=True)


def _balance(z, m2=260.0):
    """Both sides of ½ m v² + (1 − λ) m g (S + δt) = η Fs S + ηt Ft δt, from the returned figures."""
    i = z.inputs
    m, v, lam, eta = i["mass_per_gear_kg"], i["sink_speed_m_s"], i["lift_ratio"], i["efficiency"]
    ft = i["load_factor"] * m * G
    fs = ft - m2 * G
    lhs = 0.5 * m * v * v + (1 - lam) * m * G * (z.stroke + z.tyre_deflection)
    rhs = eta * fs * z.stroke + z.tyre_efficiency * ft * z.tyre_deflection
    return lhs, rhs


def test_refined_limit_drop_meets_the_load_factor_within_the_stroke(refined):
    r = drop_test("nonlinear", refined.params, sink_speed=3.05, lift_ratio=1.0)
    # measured: load factor 1.925 (−3.7 %), max stroke 0.2024 m vs S 0.1912 m, s_max 0.2166 m
    assert r.load_factor == pytest.approx(2.0, rel=0.10)
    assert not r.bottomed_out and r.max_stroke < refined.s_max
    assert r.max_stroke == pytest.approx(refined.stroke, rel=0.10)
    assert r.strut_efficiency == pytest.approx(0.80, abs=0.05)
    # the figures the sizing reports are those of this independent run
    assert refined.drop["load_factor"] == pytest.approx(r.load_factor, rel=1e-9)
    assert refined.drop["max_stroke_m"] == pytest.approx(r.max_stroke, rel=1e-9)
    # the refined orifice is the constant-orifice optimum: ±5 % of Ao both raise the peak tyre force
    for f in (0.95, 1.05):
        other = drop_test("nonlinear", refined.params, sink_speed=3.05, lift_ratio=1.0, Ao=f * refined.orifice_area)
        assert other.peak_tyre_force > r.peak_tyre_force


def test_plain_textbook_orifice_overshoots_the_load_factor(plain):
    """The orifice law at v0 with Fh = Fs − P0 Aa gives too large an orifice (docs: 2.32, +16 %)."""
    r = drop_test("nonlinear", plain.params, sink_speed=3.05, lift_ratio=1.0)
    assert 2.2 < r.load_factor < 2.45
    assert r.strut_efficiency < 0.6                       # the gas spring peaks at the end of the stroke
    assert not r.bottomed_out and r.max_stroke < plain.s_max


def test_stroke_satisfies_the_energy_balance(plain):
    lhs, rhs = _balance(plain)
    assert lhs == pytest.approx(rhs, rel=1e-12)
    assert plain.s_max == pytest.approx(plain.stroke + 0.0254, abs=1e-15)
    # with lift below weight and a cubic tyre the balance still closes, and the tyre is on its curve
    z = size_shock_absorber("nonlinear", M, V, 2.5, 0.75, lift_ratio=0.5, tyre={"k2": 8e5, "k2c": 3e7})
    lhs, rhs = _balance(z)
    assert lhs == pytest.approx(rhs, rel=1e-12)
    d = z.tyre_deflection
    assert 8e5 * d + 3e7 * d ** 3 == pytest.approx(2.5 * M * G, rel=1e-10)
    assert z.tyre_efficiency == pytest.approx((4e5 * d * d + 7.5e6 * d ** 4) / (2.5 * M * G * d), rel=1e-10)


def test_pressures_at_extended_static_and_compressed_strokes_have_the_declared_ratios(plain):
    def p(z, s, n):
        return z.P0 * (z.V0 / (z.V0 - z.piston_area * s)) ** n

    n = plain.params.n
    assert p(plain, 0.0, n) == pytest.approx(1500 * 6894.757 / 4, rel=1e-12)
    assert p(plain, plain.static_stroke, n) / p(plain, 0.0, n) == pytest.approx(4.0, rel=1e-12)
    assert p(plain, plain.s_max, n) / p(plain, 0.0, n) == pytest.approx(12.0, rel=1e-12)
    assert plain.piston_area * p(plain, plain.static_stroke, n) == pytest.approx(M * G, rel=1e-12)
    assert plain.V0 > plain.piston_area * plain.s_max
    # isothermal gas (base n = 1) and other ratios: P V = const
    base = sim.Model("nonlinear").params(n=1.0)
    z = size_shock_absorber("nonlinear", M, base=base, pressure_ratios=(2, 6, 18), static_pressure=8e6)
    assert z.P0 == pytest.approx(8e6 / 3, rel=1e-15)
    assert z.P0 * z.V0 == pytest.approx(8e6 * (z.V0 - z.piston_area * z.static_stroke), rel=1e-12)
    assert z.P0 * z.V0 == pytest.approx(9 * z.P0 * (z.V0 - z.piston_area * z.s_max), rel=1e-12)


def test_orifice_law_and_parameter_set(plain):
    fh = plain.strut_force - plain.P0 * plain.piston_area
    ah = plain.piston_area
    assert plain.orifice_area == pytest.approx(math.sqrt(850.0 * ah ** 3 * V * V / (2 * 0.6 ** 2 * fh)), rel=1e-12)
    prm = plain.params
    assert (prm.m1, prm.Aa, prm.Ah, prm.P0, prm.V0, prm.Ao, prm.s_max) == (
        M, plain.piston_area, plain.piston_area, plain.P0, plain.V0, plain.orifice_area, plain.s_max)
    assert prm.pin_s[-1] == pytest.approx(plain.s_max, rel=1e-12) and not any(prm.pin_a)
    base = sim.Model("nonlinear").params(mu=0.1, m2=300.0)
    z = size_shock_absorber("nonlinear", M, base=base)
    assert (z.params.mu, z.params.m2) == (0.1, 300.0)
    assert z.strut_force == pytest.approx(2.0 * M * G - 300.0 * G, rel=1e-15)
    json.dumps(plain.summary())


def test_tyre_efficiency_linear_and_table():
    z = size_shock_absorber("nonlinear", M, tyre={"k2": 7e5})
    assert z.tyre_efficiency == pytest.approx(0.5, abs=1e-12)
    assert z.tyre_deflection == pytest.approx(2.0 * M * G / 7e5, rel=1e-12)
    # a 3-knot table, the peak load beyond its last knot (continued along the last segment): by hand
    t = size_shock_absorber("nonlinear", M, tyre={"tyre_table": 1.0, "tyre_d": (0.0, 0.05, 0.1), "tyre_f": (0.0, 4e4, 1.2e5)})
    ft = 2.0 * M * G
    d = 0.1 + (ft - 1.2e5) / 1.6e6
    e = 0.5 * 0.05 * 4e4 + 0.5 * 0.05 * (4e4 + 1.2e5) + 0.5 * (d - 0.1) * (1.2e5 + ft)
    assert t.tyre_deflection == pytest.approx(d, rel=1e-10)
    assert t.tyre_efficiency == pytest.approx(e / (ft * d), rel=1e-10)


def test_twice_the_mass_at_the_same_static_pressure_doubles_the_piston_area(plain):
    z = size_shock_absorber("nonlinear", 2 * M, V, 2.0, 0.80)
    assert z.piston_area == pytest.approx(2 * plain.piston_area, rel=1e-12)
    assert z.P0 == pytest.approx(plain.P0, rel=1e-15)


@pytest.mark.parametrize("args, kwargs, error, match", [
    ((-5.0,), {}, ParameterError, r"mass_per_gear must be > 0 kg, got -5\.0"),
    ((M, 0.0), {}, ParameterError, "sink_speed must be > 0 m/s, got 0.0"),
    ((M, V, 2.0, 1.2), {}, ParameterError, r"efficiency must be in \(0, 1\], got 1\.2"),
    ((M,), {"lift_ratio": 1.5}, ParameterError, r"lift_ratio must be in \[0, 1\].*got 1\.5"),
    ((M,), {"static_pressure": float("nan")}, ParameterError, "static_pressure must be finite"),
    ((M,), {"stroke_margin": -0.01}, ParameterError, "stroke_margin must be >= 0 m, got -0.01"),
    ((M,), {"pressure_ratios": (1, 12, 4)}, InputError, "3 increasing positive numbers.*got \\(1, 12, 4\\)"),
    ((M,), {"pressure_ratios": 4}, InputError, "pressure_ratios must be 3 numbers"),
    ((M,), {"tyre": {"k3": 1.0}}, InputError, "unknown k3"),
    ((M,), {"tyre": {"k2": 1e5}}, InputError, "no positive stroke: the tyre absorbs"),
    (("passive", M), {}, InputError, "oleo"),
    ((M,), {"refine": "yes"}, InputError, "refine must be True or False"),
    ((M, V, 1.0), {"pressure_ratios": (1, 1.01, 12)}, InputError, "gas preload"),
    ((M, V, 0.02), {}, InputError, "positive strut force"),
    ((M, V, 0.5), {"lift_ratio": 0.0}, InputError, "unlifted weight"),
])
def test_bad_inputs_raise_typed_errors(args, kwargs, error, match):
    args = args if isinstance(args[0], str) else ("nonlinear", *args)
    with pytest.raises(error, match=match):
        size_shock_absorber(*args, **kwargs)


def test_unknown_options_are_errors():
    with pytest.raises(TypeError, match="stroke_margn"):
        size_shock_absorber("nonlinear", M, stroke_margn=0.0)
    with pytest.raises(TypeError):
        size_shock_absorber("nonlinear", M, V, 2.0, 0.8, None)          # options are keyword-only


def test_cli_size_json_equals_the_api(capsys, plain, refined):
    import json

    from sim.cli import main

    assert main(["size", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    for key, value in refined.summary().items():
        if isinstance(value, float):
            assert d["sizing"][key] == pytest.approx(value, rel=1e-12), key
    assert d["parameters"]["Ao"] == pytest.approx(refined.orifice_area, rel=1e-12)
    assert main(["size", "--textbook", "--json", "--mass", str(M)]) == 0
    t = json.loads(capsys.readouterr().out)["sizing"]
    assert t["orifice_area_m2"] == pytest.approx(plain.orifice_area, rel=1e-12) and "refined_drop" not in t
    assert main(["size", "--cases", "--textbook"]) == 1                 # an error before any work
    assert "do not give --textbook" in capsys.readouterr().err
