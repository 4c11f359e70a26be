"""Certification landing cases (CS 25.473, 25.723) and one metering pin for every case.

Each case must be exactly the drop test of its inputs; the rig figures are the closed forms
h = v²/(2g), We = W(h + (1 − L)d)/(h + d); the verdicts follow the declared limits.  The
multi-case pin is checked against the constant orifice and the single-case pin by the CVODES
drop tests of every case.
"""

from __future__ import annotations

import json

import casadi as ca
import numpy as np
import pytest

from sim.cli import main
from sim.errors import InputError
from sim.core.model import Model
from sim.oleo.cases import CS25_CASES, TAKEOFF_MASS, CaseLimits, LandingCase, landing_cases
from sim.oleo.drop import drop_test
from sim.oleo.pin import optimise_pin
from sim.oleo.pin.nlp import pin_nlp

P = Model("nonlinear").params()


@pytest.fixture(scope="module")
def default():
    return landing_cases()


def test_each_case_is_the_drop_test_of_its_inputs(default):
    masses = {"landing": P.m1, "takeoff": TAKEOFF_MASS}
    assert [r.case.name for r in default.results] == ["limit_landing", "limit_takeoff", "reserve_energy"]
    for r, (v, weight) in zip(default.results, [(3.05, "landing"), (1.83, "takeoff"), (3.66, "landing")]):
        assert (r.case.sink_speed, r.case.weight, r.mass, r.lift_ratio) == (v, weight, masses[weight], 1.0)
        ref = drop_test(sink_speed=v, m1=masses[weight], lift_ratio=1.0)
        got, want = r.drop.figures(), ref.figures()
        for k, x in want.items():
            if isinstance(x, float):
                assert got[k] == pytest.approx(x, rel=1e-12, abs=1e-300), k
            else:
                assert got[k] == x, k
        assert r.load_factor == pytest.approx(ref.peak_tyre_force / (masses[weight] * P.g), rel=1e-12)


def test_reserve_case_reports_its_margin_and_bottoming(default):
    r = default["reserve_energy"]
    f = r.figures()
    assert f["stroke_margin_m"] == pytest.approx(P.s_max - r.drop.max_stroke, abs=1e-15)
    assert f["stroke_margin_percent"] == pytest.approx(100 * f["stroke_margin_m"] / P.s_max, rel=1e-12)
    # the default gear keeps 5.8 mm (1.4 %) at 12 ft/s: no bottoming, the case passes
    assert 0.004 < f["stroke_margin_m"] < 0.008 and not f["bottomed_out"] and f["bottoming_time_s"] is None
    assert r.checks == {"bottoming": (0.0, 0.0, True)} and default.passed
    hard = landing_cases(cases=[LandingCase("reserve_hard", 4.5, "landing", "reserve")])["reserve_hard"]
    assert hard.drop.bottomed_out and not hard.passed and hard.figures()["bottoming_time_s"] > 0
    assert hard.figures()["stroke_margin_m"] < 0


def test_rig_equivalent_is_the_closed_form(default):
    for r in default.results:
        rig, v, d = r.rig(), r.case.sink_speed, r.max_deflection
        h = v * v / (2 * P.g)
        assert rig["drop_height_m"] == pytest.approx(h, rel=1e-15)
        assert rig["effective_mass_kg"] == pytest.approx(r.mass * h / (h + d), rel=1e-12)  # L = 1
        o = r.drop.outputs
        assert d == pytest.approx(np.max(o["stroke"] + np.clip(o["tyre_deflection"], 0, None)), rel=1e-15)
    no_lift = landing_cases(lift_ratio=0.0, cases=CS25_CASES[:1]).results[0]
    assert no_lift.rig()["effective_mass_kg"] == pytest.approx(no_lift.mass, rel=1e-12)  # L = 0: We = W


def test_limits_decide_pass_and_fail(default):
    strict = landing_cases(limits=CaseLimits(max_load_factor=1.4))
    lf = default["limit_landing"].load_factor
    assert 1.4 < lf < 2.0
    assert not strict.passed and not strict["limit_landing"].passed and strict["limit_takeoff"].passed
    assert strict["limit_landing"].checks["load_factor"] == (pytest.approx(lf, rel=1e-12), 1.4, False)
    margin = landing_cases(limits=CaseLimits(min_stroke_margin=0.15))     # 60 mm: the landing case has 40
    assert not margin["limit_landing"].checks["stroke_margin_m"][2] and margin["limit_takeoff"].passed
    heavy = landing_cases(takeoff_mass=2 * TAKEOFF_MASS)
    assert heavy["limit_takeoff"].mass == 2 * TAKEOFF_MASS


@pytest.mark.parametrize("kwargs, match", [
    ({"lift_ratio": 1.2}, r"lift_ratio must be in \[0, 1\]"),
    ({"landing_mass": -5.0}, r"landing_mass must be > 0 kg, got -5.0"),
    ({"cases": []}, "non-empty sequence of LandingCase"),
    ({"cases": [CS25_CASES[0], CS25_CASES[0]]}, "case names must be unique"),
    ({"limits": CaseLimits(min_stroke_margin=0.5), "lift_ratio": -0.1}, r"lift_ratio must be in \[0, 1\]"),
])
def test_bad_inputs_are_refused(kwargs, match):
    with pytest.raises(InputError, match=match):
        landing_cases(**kwargs)
    with pytest.raises(InputError, match=r"sink_speed must be > 0 m/s"):
        LandingCase("x", 0.0, "landing", "limit")
    with pytest.raises(InputError, match=r"min_stroke_margin must be in \[0, 1\)"):
        CaseLimits(min_stroke_margin=1.0)


def test_cli_exit_status_and_json(capsys):
    assert main(["cases", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["passed"] and [c["case"] for c in d["cases"]] == ["limit_landing", "limit_takeoff", "reserve_energy"]
    for c in d["cases"]:
        for key in ("peak_strut_force_n", "peak_tyre_force_n", "load_factor", "max_stroke_m", "stroke_margin_m",
                    "stroke_margin_percent", "bottomed_out", "strut_efficiency", "rebound_speed_m_s",
                    "drop_height_m", "effective_mass_kg", "checks", "passed"):
            assert key in c, key
    assert main(["cases", "--max-load-factor", "1.4"]) == 3          # a case fails: status 3
    assert "limit_landing" in capsys.readouterr().out
    assert main(["cases", "--lift-ratio", "2"]) == 1                   # an error: status 1


@pytest.fixture(scope="module")
def multi():
    return optimise_pin(cases="cs25")


def test_one_pin_for_every_case_lowers_the_worst_load_factor(multi, default):
    single = landing_cases("nonlinear", optimise_pin().params)
    after = multi.cases_after
    assert multi.status == "Solve_Succeeded"
    assert after.worst_load_factor < single.worst_load_factor < default.worst_load_factor
    assert after.passed and not after["reserve_energy"].drop.bottomed_out
    for r in after.results:
        if r.case.kind == "limit":     # the 5 % stroke margin at the limit cases (CVODES)
            assert P.s_max - r.drop.max_stroke >= 0.05 * P.s_max * (1 - 1e-3), r.case.name
    # every case before and after is reported, before = the base gear's cases
    assert [r.case.name for r in multi.cases_before.results] == [r.case.name for r in after.results]
    assert multi.cases_before.worst_load_factor == pytest.approx(default.worst_load_factor, rel=1e-12)
    s = multi.summary()
    assert s["cases_after"]["worst_load_factor"] == pytest.approx(after.worst_load_factor, rel=1e-12)


def test_multi_case_nlp_gradients_are_exact():
    """∂g/∂(knot areas) of the two-case NLP (tyre-force epigraph) by CasADi AD vs central differences."""
    m = Model("nonlinear")
    nlp = pin_nlp(m, 5e-4, 300, 2, "tyre_force")
    g = ca.Function("g", [nlp["x"], nlp["p"]], [nlp["g"]])
    jac = ca.Function("j", [nlp["x"], nlp["p"]], [ca.jacobian(nlp["g"], nlp["x"])])
    p = np.concatenate([m.parameter_vector(P), [3.05, P.m1 * P.g], m.parameter_vector(P.replace(m1=9180.0)),
                        [1.83, 9180.0 * P.g], [P.Ao, 0.1]])
    x = np.r_[np.linspace(0.8, 1.1, 10), 1.5]
    J = np.array(jac(x, p))
    h = 1e-7                         # relative area: central differences good to ~1e-8 here
    for k in (0, 4, 9):
        e = np.zeros(x.size)
        e[k] = h
        fd = (np.array(g(x + e, p)).ravel() - np.array(g(x - e, p)).ravel()) / (2 * h)
        assert np.max(np.abs(J[:, k] - fd)) < 1e-5 * np.max(np.abs(J[:, k])), k


@pytest.mark.slow
def test_size_pin_and_cases_in_one_call():
    """design_gear: the textbook sizing of the default inputs (8800 kg, 3.05 m/s, load factor 2.0,
    efficiency 0.8), one pin for the three cases, every case checked by CVODES; ~20 s."""
    from sim.oleo.design import design_gear
    from sim.oleo.sizing import size_shock_absorber

    d = design_gear()
    sized = size_shock_absorber("nonlinear", refine=True)
    assert d.sized.s_max == pytest.approx(sized.s_max, rel=1e-12) and d.params.s_max == sized.s_max
    before = landing_cases("nonlinear", sized.params)
    assert d.pin.cases_before.worst_load_factor == pytest.approx(before.worst_load_factor, rel=1e-12)
    after = d.pin.cases_after
    assert d.passed and after.worst_load_factor < before.worst_load_factor
    assert after["limit_landing"].load_factor <= 2.0 and not after["reserve_energy"].drop.bottomed_out
    assert len(d.params.pin_s) == 10 and d.summary()["passed"]
