"""Every public function takes the model first, and a misspelt keyword is the project's error.

In the spirit of python-control's ``kwargs_test.py``: walk the public API, and for each function
that accepts parameter overrides (``**overrides``) check that an unknown name raises
:class:`~sim.errors.UnknownParameterError` naming it — before any simulation or optimisation
starts (each call below returns within a second).
"""

from __future__ import annotations

import inspect
import time

import pytest

import sim
from sim.errors import UnknownParameterError
from sim.oleo import equilibrium

#: public functions (name -> (callable, model to pass))
PUBLIC = {name: getattr(sim, name) for name in sim.__all__ if inspect.isfunction(getattr(sim, name))}
EXTRA = {"static_equilibrium": equilibrium.static_equilibrium, "taxi": equilibrium.taxi,
         "linearise_at_equilibrium": equilibrium.linearise_at_equilibrium}
MODEL_FOR = {"drop_test": "nonlinear", "optimise_pin": "nonlinear", "landing_cases": "nonlinear",
             "optimise_aircraft_pid": "pitch_active",
             "ziegler_nichols": "active", "optimise_pid": "active", "active_study": "active",
             "static_equilibrium": "nonlinear", "taxi": "nonlinear", "linearise_at_equilibrium": "nonlinear"}
WITH_OVERRIDES = {n: f for n, f in {**PUBLIC, **EXTRA}.items()
                  if any(p.kind is p.VAR_KEYWORD for p in inspect.signature(f).parameters.values())}


def test_the_walk_covers_the_api():
    assert {"simulate", "optimise_pid", "ziegler_nichols", "drop_test", "optimise_damping", "optimise_pin",
            "monte_carlo", "parametric_study", "optimise_aircraft_pid"} <= set(WITH_OVERRIDES)


@pytest.mark.parametrize("name", sorted({**PUBLIC, **EXTRA}))
def test_model_comes_first(name):
    f = {**PUBLIC, **EXTRA}[name]
    first = next(iter(inspect.signature(f).parameters.values()))
    assert first.name == "model", f"{name}: first parameter is {first.name!r}"


@pytest.mark.parametrize("name", sorted(WITH_OVERRIDES))
def test_misspelt_keyword_is_an_unknown_parameter_error(name):
    f = WITH_OVERRIDES[name]
    t0 = time.perf_counter()
    with pytest.raises(UnknownParameterError, match="k1_typo"):
        f(MODEL_FOR.get(name, "passive"), k1_typo=1.0)
    assert time.perf_counter() - t0 < 5.0, f"{name} did work before rejecting the keyword"


def test_model_params_rejects_unknown_names():
    with pytest.raises(UnknownParameterError, match="'m3'.*valid names: m1, m2"):
        sim.Model("passive").params(m3=1.0)
    with pytest.raises(UnknownParameterError, match="'Kq'"):
        sim.Model("active").params().replace(Kq=1.0)
