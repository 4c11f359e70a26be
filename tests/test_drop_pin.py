"""Metering-pin optimisation (docs/guide/drop.md, issue 4): IPOPT over the RK4 drop test, CVODES check.

The default optimisation runs in the default suite: its NLP functions are compiled to C and
cached on disk (~10-15 s cold including compilation, ~5 s warm).
"""

import json

import casadi as ca
import numpy as np
import pytest

from sim.cli import main
from sim.errors import InputError
from sim.oleo.drop import drop_test
from sim.numerics.nlpsol_cache import compiled_nlpsol
from sim.core.model import Model
from sim.oleo.pin import optimise_pin
from test_drop_test import scipy_drop

OleoParams = Model("nonlinear").params_class

DEFAULTS = OleoParams()
S_LIMIT = 0.95 * 0.40  # default s_max = 0.40 m, issue 4: stroke <= 0.95 s_max


@pytest.fixture(scope="module")
def pin():
    return optimise_pin()


def test_optimised_pin_limits_stroke_and_raises_efficiency(pin):
    base, opt = pin.baseline, pin.optimised
    assert pin.status == "Solve_Succeeded", pin.status
    assert len(pin.areas) >= 8
    rel = pin.areas / DEFAULTS.Ao
    assert np.all(rel >= 0.05 - 1e-9) and np.all(rel <= 3.0 + 1e-9), f"areas / Ao outside the bounds: {rel}"
    assert opt.max_stroke <= S_LIMIT, f"CVODES stroke {opt.max_stroke:.4f} m > 0.95 s_max"
    assert not opt.bottomed_out
    assert base.strut_efficiency < 0.85, f"baseline (constant orifice) efficiency {base.strut_efficiency:.4f}"
    assert opt.strut_efficiency > 0.85, f"optimised efficiency {opt.strut_efficiency:.4f}"
    assert opt.peak_strut_force < 0.95 * base.peak_strut_force, (
        f"peak strut force {opt.peak_strut_force:.0f} N vs baseline {base.peak_strut_force:.0f} N: expected a "
        "reduction of more than 5 %")
    # the RK4 discretisation (0.5 ms) of the NLP agrees with the independent CVODES check to 0.5 %
    assert pin.nlp_peak_force == pytest.approx(opt.peak_strut_force, rel=5e-3)
    # the compression stroke ends inside the shooting horizon
    assert opt.t[opt.compression_end] < pin.settings["horizon_s"]


def test_optimised_profile_is_smooth_and_single_humped(pin):
    rel = pin.areas / DEFAULTS.Ao
    d2 = np.diff(rel, 2)
    assert np.max(np.abs(d2)) <= 0.25 + 1e-6, f"second differences {d2} exceed 0.25 Ao"
    # no wiggles: the slope of the profile changes sign at most once (rises, then falls)
    signs = np.sign(np.diff(rel))
    changes = int(np.sum(signs[1:] != signs[:-1]))
    assert changes <= 1, f"profile {rel.round(3)} changes direction {changes} times"


def test_optimised_figures_match_independent_scipy_drop(pin):
    """The optimised gear re-simulated by the SciPy implementation of docs/theory/drop-test.md (pin table by np.interp)."""
    opt = pin.optimised
    ref = scipy_drop(DEFAULTS, 3.05, table=(DEFAULTS.pin_strokes, pin.areas))
    got = opt.figures()
    for k, v in ref.items():
        assert got[k] == pytest.approx(v, rel=1e-2), f"{k}: {got[k]} vs SciPy {v}"


def test_optimum_beats_every_constant_orifice_within_the_stroke_limit(pin):
    """The best constant orifice (scanned by CVODES) has a higher peak strut force than the pin."""
    peaks = {}
    for ratio in (0.8, 0.9, 1.0, 1.1, 1.2, 1.4):
        r = drop_test(Ao=ratio * DEFAULTS.Ao, t_end=0.5)
        if r.max_stroke <= S_LIMIT:
            peaks[ratio] = r.peak_strut_force
    assert peaks, "no constant orifice met the stroke limit"
    best = min(peaks.values())
    assert pin.optimised.peak_strut_force < best, f"pin {pin.optimised.peak_strut_force:.0f} N vs constant {peaks}"


def test_compiled_nlp_is_cached_and_matches_the_interpreted_solver(tmp_path, monkeypatch):
    """A small parametric NLP: compiled once (miss), then loaded (hit); same optimum as CasADi's VM."""
    monkeypatch.setenv("LANDING_GEAR_CACHE", str(tmp_path))
    x, p = ca.MX.sym("x", 2), ca.MX.sym("p")
    nlp = {"x": x, "p": p, "f": (1 - x[0]) ** 2 + p * (x[1] - x[0] ** 2) ** 2, "g": x[0] + x[1]}
    opts = {"ipopt.print_level": 0, "print_time": False, "ipopt.hessian_approximation": "limited-memory"}
    args = dict(x0=[-1.0, 1.0], p=100.0, lbg=-np.inf, ubg=1.5)
    s1, i1 = compiled_nlpsol("toy", nlp, opts)
    s2, i2 = compiled_nlpsol("toy", nlp, opts)
    s3, i3 = compiled_nlpsol("toy", nlp, opts, compile=False)
    assert (i1["cache"], i2["cache"], i3["cache"]) == ("miss", "hit", "off")
    assert len(list(tmp_path.glob("nlp_toy_*.so"))) == 1
    xs = [np.array(s(**args)["x"]).ravel() for s in (s1, s2, s3)]
    # Rosenbrock with x0 + x1 <= 1.5: the unconstrained optimum (1, 1) is cut off; all three agree
    np.testing.assert_allclose(xs[0], xs[2], atol=1e-6)
    np.testing.assert_allclose(xs[1], xs[2], atol=1e-6)
    assert xs[0].sum() == pytest.approx(1.5, abs=1e-7)


@pytest.mark.parametrize("kwargs,match", [
    ({"stroke_limit": 1.5}, r"stroke_limit must be in \(0, 1\]"),
    ({"area_bounds": (0.5, 0.2)}, r"area_bounds must satisfy 0 < lo < hi"),
    ({"smoothness": 0.0}, r"smoothness must be > 0"),
    ({"curvature_weight": -1.0}, r"curvature_weight must be >= 0"),
    ({"horizon": 0.4, "step": 3e-4}, r"horizon must be a whole number of RK4 steps"),
    ({"area_bounds": (1.5, 3.0)}, r"base orifice profile .* outside area_bounds"),
])
def test_optimise_pin_input_errors(kwargs, match):
    with pytest.raises(InputError, match=match):
        optimise_pin(**kwargs)


def test_cli_optimise_drop_json(capsys, pin):
    assert main(["optimise", "--drop", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["solver_status"] == "Solve_Succeeded"
    np.testing.assert_allclose(d["profile_orifice_area_m2"], pin.areas, rtol=1e-9)
    assert d["optimised"]["strut_efficiency"] == pytest.approx(pin.optimised.strut_efficiency, rel=1e-9)
    assert d["baseline"]["strut_efficiency"] < 0.85 < d["optimised"]["strut_efficiency"]
    assert d["settings"]["library_cache"] == "hit", "the fixture's run compiled the library already"
