"""Monte Carlo of the nonlinear oleo gear: per-sample CVODES from static equilibrium (issue 5; asked for with
integrator="cvodes" since the fixed-step oleo batch is the default, tests/test_oleo_batch.py)."""

import numpy as np
import pytest

from sim.core import metrics as M
from sim.errors import InputError
from sim.montecarlo import monte_carlo, runway_seed
from sim.oleo.equilibrium import static_equilibrium, taxi
from sim.core.model import Model
from sim.runway import RandomRunway

OleoParams = Model("nonlinear").params_class

KW = dict(samples=3, seed=8, runway_class="C", speed=55.0, t_end=0.4, t_skip=0.1, chunk_size=2,
          uncertainty={"Ao": "normal:5%"}, progress=False, integrator="cvodes")


@pytest.fixture(scope="module")
def local():
    return monte_carlo("nonlinear", **KW)


def test_one_sample_matches_taxi_from_equilibrium(local):
    """Sample 1 vs taxi() on the same realisation and drawn parameters, metrics about the equilibrium.

    taxi() integrates the whole run with CVODES (rtol 1e-8) on the runway's CasADi spline; the
    Monte Carlo path restarts CVODES every 100 steps on the same spline given as data, so the two
    agree to integration tolerance (1e-5 relative leaves 1000x margin over rtol).
    """
    i = 1
    prm = OleoParams(lam=0.0).replace(Ao=float(local["Ao"][i]))
    rw = RandomRunway("C", 55.0, duration=0.4, seed=runway_seed(8, i))
    ref = taxi("nonlinear", prm, rw, lift_ratio=0.0, t_end=0.4)
    eq = static_equilibrium("nonlinear", prm)
    keep = ref.t >= 0.1 - 1e-12
    dev = {"body_acceleration_m_s2": ref["body_acceleration"], "body_displacement_m": ref["z1"] - eq.x[0],
           "stroke_m": ref["stroke"] - eq.stroke, "tyre_force_N": ref["tyre_force"] - eq.tyre_force,
           "tyre_deflection_m": ref["tyre_deflection"] - eq.tyre_deflection}
    for name, v in dev.items():
        for kind, ref_val in (("peak", M.peak(v)), ("rms", M.rms(ref.t[keep], v[keep]))):
            got = local[f"{kind}_{name}"][i]
            assert got == pytest.approx(ref_val, rel=1e-5), f"{kind} {name}: MC {got!r} vs taxi {ref_val!r}"
    assert local.info["integrator"] == "cvodes"
    assert local.config.overrides == {"lam": 0.0}, "the Monte Carlo nominal is the taxi case (lam = 0)"


def test_threads_chunks_and_resume_give_identical_rows(local, tmp_path, monkeypatch):
    """Same seed -> same table for other chunking/threads, and after an interrupted run resumes."""
    import sim.montecarlo.runner as runner

    other = monte_carlo("nonlinear", **{**KW, "chunk_size": 3}, workers=2)
    assert np.array_equal(other.table, local.table), "rows must not depend on chunking or threads"
    real, calls = runner.evaluate_chunk, []

    def interrupted(*a, **k):
        if calls:
            raise KeyboardInterrupt
        calls.append(1)
        return real(*a, **k)

    monkeypatch.setattr(runner, "evaluate_chunk", interrupted)
    with pytest.raises(KeyboardInterrupt):
        monte_carlo("nonlinear", out=tmp_path, **KW)
    monkeypatch.setattr(runner, "evaluate_chunk", real)
    resumed = monte_carlo("nonlinear", out=tmp_path, **KW)
    assert resumed.info["chunks_reused"] == 1 and resumed.info["chunks_computed"] == 1
    assert np.array_equal(resumed.table, local.table)


@pytest.mark.slow
def test_dask_path_identical_to_local(local):
    pytest.importorskip("distributed")
    dist = monte_carlo("nonlinear", backend="dask", workers=2, **KW)
    assert np.array_equal(dist.table, local.table), "Dask and local nonlinear results must be bit-identical"


def test_stiff_model_without_initialiser_is_refused_with_reason(monkeypatch):
    import sim.montecarlo.engines.cvodes as cb

    monkeypatch.setattr(cb, "INITIAL_STATES", {})
    with pytest.raises(InputError, match=r"declares the 'cvodes' integrator but has no static-equilibrium "
                                         r"initialiser"):
        monte_carlo("nonlinear", samples=2, t_end=0.2, t_skip=0.0, progress=False)
