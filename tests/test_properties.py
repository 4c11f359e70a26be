"""Property-based tests (hypothesis) over each parameter set's valid ranges.

Every draw either returns finite results or raises one of the project's typed errors
(:class:`~sim.errors.LandingGearError`); no NaN or inf reaches a result, and the drop test's
energy balance closes to 1e-6 of the input energy wherever it returns.

Draws: each positive parameter log-uniformly within a factor of 10 of its default, each signed
one (positions) within ±50 % of its scale; the drop tests also draw the sink speed.  In each
linear run the first tyre crosses a whole 22 m, 6 cm bump (:data:`BUMP`, 0.05-0.45 s at 55 m/s)
within its 0.5 s (an aircraft's main gears meet it later), and the states must move.  The
default suite runs :data:`QUICK` draws per linear model; ``pytest -m slow`` runs :data:`FULL`
draws of each model and :data:`DROPS` drop tests.
"""

from __future__ import annotations

import math
import warnings

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from sim import Model, drop_test, simulate
from sim.errors import LandingGearError
from sim.runway import Bump
from sim.simulation.validity import ModelLimitWarning

#: draws per linear model in the default suite; drop tests in the slow suite
QUICK, DROPS = 60, 200
#: the linear models drawn over, and their draws in the slow suite (6 000 in all).  A draw costs about
#: 0.015-0.02 s on the quarter models, 0.065 s on the pitch model and 0.15 s on the full aircraft
#: (measured; stiff draws need many RK4 substeps), so the aircraft get fewer: each model 35-50 s on one core.
FULL = {"passive": 2500, "active_force_open_loop": 2500, "pitch": 700, "full": 300}
LINEAR = tuple(FULL)
#: the excitation: the whole bump is crossed within t_end = 0.5 s (the default bump starts at 0.5 s)
BUMP = Bump(height=0.06, length=22.0, start=0.05)


def _params_strategy(model: Model, names=None):
    """Dicts of parameter overrides: positive ones x 10^U(-1, 1), signed ones ± half their scale."""
    rows = [r for r in model.params_class.info() if not r.get("table") and (names is None or r["name"] in names)]
    parts = {}
    for r in rows:
        d = r["default"]
        if r["rule"] in ("> 0", ">= 0") and d > 0:
            parts[r["name"]] = st.floats(-1.0, 1.0).map(lambda e, d=d: d * 10.0 ** e)
        elif r["rule"] == "finite":
            scale = max(abs(d), 1.0)
            parts[r["name"]] = st.floats(-0.5, 0.5).map(lambda f, d=d, s=scale: d + f * s)
    return st.fixed_dictionaries(parts)


def _check_run(model: Model, overrides: dict) -> None:
    runway = BUMP
    if model.kind == "aircraft":
        from sim.aircraft import gear_runways

        try:
            runway = gear_runways(model.params(**overrides), runway)
        except LandingGearError:
            return
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ModelLimitWarning)  # large motions are allowed, and warned about
        try:
            r = simulate(model, runway=runway, t_end=0.5, jit=False, **overrides)
        except LandingGearError:
            return
    values = [*r.metrics().to_dict().values(), *r.extra_metrics().to_dict().values()]
    assert all(v is None or math.isfinite(v) for v in values), (overrides, values)
    assert all(np.all(np.isfinite(v)) for v in (*r.states.values(), *r.outputs.values()))
    assert any(np.ptp(v) > 0 for v in r.states.values()), "the bump must excite the model"


def _linear_property(name: str, n: int):
    model = Model(name)

    @settings(max_examples=n, deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow])
    @given(_params_strategy(model))
    def prop(overrides):
        _check_run(model, overrides)

    return prop


@pytest.mark.parametrize("name", LINEAR)
def test_linear_models_return_finite_results_or_typed_errors(name):
    _linear_property(name, QUICK)()


@pytest.mark.slow
@pytest.mark.parametrize("name", LINEAR)
def test_linear_models_many_draws(name):
    _linear_property(name, FULL[name])()


DROP_NAMES = ("m1", "m2", "P0", "Ao", "k2", "c2", "mu")


@pytest.mark.slow
def test_drop_tests_close_their_energy_balance_or_raise_typed_errors():
    """200 drop tests: masses, gas charge, orifice, tyre and friction within a factor of 10 of the
    defaults, polytropic exponent 1..1.4, gas volume 1..10 x its default, sink speed 0.5..5 m/s."""
    outcome = {"returned": 0, "refused": 0}

    @settings(max_examples=DROPS, deadline=None, derandomize=True, database=None,
              suppress_health_check=[HealthCheck.too_slow])
    @given(_params_strategy(Model("nonlinear"), DROP_NAMES), st.floats(1.0, 1.4), st.floats(1.0, 10.0),
           st.floats(0.5, 5.0))
    def prop(overrides, n, v0_factor, sink_speed):
        try:
            r = drop_test("nonlinear", sink_speed=sink_speed, t_end=0.6, n=n, V0=5.655e-3 * v0_factor, **overrides)
        except LandingGearError:
            outcome["refused"] += 1
            return
        outcome["returned"] += 1
        figures = r.figures()
        assert all(v is None or isinstance(v, bool) or math.isfinite(v) for v in figures.values()), figures
        assert r.energy.relative_residual < 1e-6, (overrides, sink_speed, r.energy.relative_residual)

    prop()
    # the property must have been exercised, not only refused
    assert outcome["returned"] >= DROPS // 2, outcome


def test_one_drop_draw_in_the_default_suite():
    """A single off-default drop test keeps the energy-balance property in every run."""
    r = drop_test("nonlinear", sink_speed=2.0, m1=5000.0, P0=1.5e6)
    assert r.energy.relative_residual < 1e-6
