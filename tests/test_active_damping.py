"""optimise_damping(): passive c1 and c1+k1 on the default objective; model "nonlinear" dispatches to the pin."""

import casadi as ca
import numpy as np
import pytest

from sim import Bump, Model, simulate
from sim.active.damping import optimise_damping
from sim.active.shooting import ShootingProblem
from sim.errors import InputError, UnknownParameterError
from sim.core.model import as_model

PASSIVE = Model("passive")
QuarterParams = PASSIVE.params_class

C1, K1 = 37411.0, 324578.6  # passive quarter defaults


@pytest.fixture(scope="module", params=[False, True], ids=["c1", "c1+k1"])
def result(request):
    return request.param, optimise_damping(optimise_k1=request.param)


def test_converges_and_beats_default(result):
    with_k1, r = result
    assert r.success and r.status == "Solve_Succeeded", r.status
    assert set(r.values) == ({"c1", "k1"} if with_k1 else {"c1"})
    assert r.start["c1"] == C1
    assert r.objective < 0.99 * r.objective_reference["initial"], \
        f"optimised ISE {r.objective:.5g} not 1 % below the default c1's {r.objective_reference['initial']:.5g}"


def test_constraints_and_objective_by_independent_resimulation(result):
    with_k1, r = result
    sim_ = simulate("passive", QuarterParams(**r.values), Bump(0.10), t_end=10.0)
    assert np.abs(sim_.outputs["stroke"]).max() <= 0.15, "stroke limit 0.15 m"
    ise = np.trapezoid(sim_.outputs["body_acceleration"] ** 2, sim_.t)
    assert ise == pytest.approx(r.objective, rel=2e-3), "NLP objective vs 1 ms re-simulation"
    ise0 = np.trapezoid(simulate("passive", runway=Bump(0.10), t_end=10.0).outputs["body_acceleration"] ** 2,
                        sim_.t)
    assert ise0 == pytest.approx(r.objective_reference["initial"], rel=2e-3), "default-c1 reference objective"
    lo, hi = (0.1, 10.0) if with_k1 else (0.01, 10.0)
    for name, default in (("c1", C1), ("k1", K1))[: 1 + with_k1]:
        # IPOPT relaxes bounds by 1e-8 relative (bound_relax_factor)
        assert lo * default * (1 - 1e-6) <= r.values[name] <= hi * default * (1 + 1e-6), f"{name} outside its bounds"


def test_local_optimum(result):
    with_k1, r = result
    names = ("c1", "k1") if with_k1 else ("c1",)
    scale = np.array([C1, K1][: len(names)])
    prob = ShootingProblem(PASSIVE, QuarterParams(), names, scale, Bump(0.10))
    f = prob.function(prob.cost(), ca.mmax(ca.fabs(prob.output("stroke"))))
    th = np.array([r.values[n] for n in names]) / scale
    for i in range(len(names)):
        for s in (-0.01, 0.01):
            tp = th.copy()
            tp[i] *= 1 + s
            J, smax = (float(v) for v in f(tp))
            at_bound = tp[i] < (0.1 if with_k1 else 0.01) or tp[i] > 10.0
            assert J >= r.objective * (1 - 1e-7) or smax > 0.15 or at_bound, \
                f"{names[i]} x{1 + s}: objective {J} below the optimum {r.objective} at a feasible point"


@pytest.mark.parametrize("names,points", [(("c1",), ([0.5], [1.0], [2.0])),
                                          (("c1", "k1"), ([0.5, 1.0], [1.0, 1.0], [1.5, 0.6]))])
def test_gradient_matches_central_differences(names, points):
    scale = np.array([C1, K1][: len(names)])
    prob = ShootingProblem(PASSIVE, QuarterParams(), names, scale, Bump(0.10))
    J = prob.cost()
    fg = prob.function(J, ca.gradient(J, prob.theta))
    for th in points:
        th = np.array(th)
        g = np.array(fg(th)[1]).ravel()
        for i in range(len(names)):
            e = np.zeros(len(names))
            e[i] = 1e-4 * th[i]
            fd = (float(fg(th + e)[0]) - float(fg(th - e)[0])) / (2 * e[i])
            assert g[i] == pytest.approx(fd, rel=1e-5), f"dJ/d{names[i]} at {th}: AD {g[i]} vs FD {fd}"


def test_pin_target_routes_to_optimise_pin(monkeypatch):
    import sim.oleo.pin as pin

    calls = []

    def spy(model="nonlinear", params=None, **kw):
        calls.append((as_model(model).name, params, kw))
        return "pin-result"

    monkeypatch.setattr(pin, "optimise_pin", spy)
    got = optimise_damping("nonlinear", sink_speed=2.5, stroke_limit=0.9, horizon=0.4)
    assert got == "pin-result", "optimise_damping('nonlinear') must return optimise_pin's result unchanged"
    assert calls == [("quarter_nonlinear", None,
                      {"verbose": False, "sink_speed": 2.5, "stroke_limit": 0.9, "horizon": 0.4})]


def test_pin_target_reaches_the_real_optimiser():
    # a real call into optimise_pin, stopped by its own argument check (no 10-minute optimisation)
    with pytest.raises(InputError, match=r"stroke_limit must be in \(0, 1\] \(fraction of s_max\), got 1.5"):
        optimise_damping("nonlinear", stroke_limit=1.5)


def test_damping_argument_errors():
    with pytest.raises(InputError, match="unknown model 'orifice'; expected one of passive, .*nonlinear"):
        optimise_damping("orifice")
    with pytest.raises(InputError, match="model 'nonlinear': .*objective='rms' / optimise_k1=False / runway "
                                         "apply to small-motion models only"):
        optimise_damping("nonlinear", objective="rms")
    # pin options are not parameters of the passive strut model
    with pytest.raises(UnknownParameterError, match="unknown parameter 'sink_speed' for quarter_passive"):
        optimise_damping(sink_speed=3.0)
    with pytest.raises(InputError, match="unknown objective 'max'"):
        optimise_damping(objective="max")
